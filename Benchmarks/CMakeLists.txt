# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark programs: speed and memory, measured and printed, never asserted
# (their figures go to Benchmarks/RESULTS.md). scripts/run-benchmarks.sh builds them in
# build-bench/ and prints the table.
# They use the kernel; BenchmarkStep also uses the VTK module when it is built (the formula
# flow of BM_StepVortex). Gmsh (Debian's libgmsh-dev) is optional and enables the
# remesh-from-scratch comparison.
find_package(benchmark REQUIRED)
find_path(bezmesh_gmsh_include gmsh.h)
find_library(bezmesh_gmsh_library gmsh)
if(bezmesh_gmsh_include AND bezmesh_gmsh_library)
  set(BEZMESH_HAVE_GMSH ON)
  message(STATUS "Benchmarks: Gmsh found (${bezmesh_gmsh_library}), remesh comparison on")
else()
  set(BEZMESH_HAVE_GMSH OFF)
  message(STATUS "Benchmarks: Gmsh not found (apt install libgmsh-dev), remesh comparison off")
endif()

# bezmesh_add_benchmark(<name> <sources>...): a benchmark program over the kernel, in bin/.
function(bezmesh_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bezmesh_kernel benchmark::benchmark)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${bezmesh_warning_flags})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endfunction()

# Programs (one per figure that matters):
# BenchmarkStep counts its allocations with the tests' CountedHeap (memory per triangle).
bezmesh_add_benchmark(BenchmarkStep BenchmarkStep.cxx "${PROJECT_SOURCE_DIR}/Testing/Kernel/CountedHeap.cxx")
target_include_directories(BenchmarkStep PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Kernel")
if(TARGET Bezmesh::Filters)
  target_link_libraries(BenchmarkStep PRIVATE Bezmesh::Filters)
  target_compile_definitions(BenchmarkStep PRIVATE BEZMESH_BENCH_HAVE_FORMULA=1)
endif()
bezmesh_add_benchmark(BenchmarkBoundaryError BenchmarkBoundaryError.cxx)
if(BEZMESH_HAVE_GMSH)
  # Remeshing from scratch with Gmsh at order 2 against a Bezmesh step, side by side.
  bezmesh_add_benchmark(BenchmarkRemesh BenchmarkRemesh.cxx)
  target_include_directories(BenchmarkRemesh PRIVATE "${bezmesh_gmsh_include}")
  target_link_libraries(BenchmarkRemesh PRIVATE "${bezmesh_gmsh_library}")
  target_compile_definitions(BenchmarkRemesh PRIVATE BEZMESH_HAVE_GMSH=1)
endif()
bezmesh_add_benchmark(BenchmarkKernel BenchmarkKernel.cxx)
