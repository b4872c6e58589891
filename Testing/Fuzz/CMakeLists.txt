# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets. The main build may use g++, and libFuzzer needs clang, so a target is
# compiled by custom commands that invoke clang++ directly on the fuzz driver and the
# sources it exercises (bezmesh_add_fuzz_target below); libraries it only calls (VTK's,
# NLopt) are linked as built. Skipped, with a message, when clang++ or its libFuzzer
# runtime is missing (Debian: packages clang and libclang-rt-14-dev, see
# scripts/install-deps.sh). FuzzBoundaryFile is defined here; FuzzRestart, which needs
# VTK, in Restart/ (added by CMake/BezmeshVTK.cmake).
find_program(BEZMESH_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT BEZMESH_CLANGXX)
  message(STATUS "Bezmesh: clang++ not found; fuzz targets skipped")
  return()
endif()

set(bezmesh_fuzz_flags -std=c++17 -g -O1 -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(probe_source "${CMAKE_CURRENT_BINARY_DIR}/probe.cxx")
file(WRITE "${probe_source}"
  "#include <cstddef>\n#include <cstdint>\n"
  "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
execute_process(
  COMMAND "${BEZMESH_CLANGXX}" ${bezmesh_fuzz_flags} "${probe_source}"
          -o "${CMAKE_CURRENT_BINARY_DIR}/probe"
  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "Bezmesh: ${BEZMESH_CLANGXX} cannot link -fsanitize=fuzzer (libFuzzer "
    "runtime missing?); fuzz targets skipped")
  return()
endif()
message(STATUS "Bezmesh: fuzz targets with ${BEZMESH_CLANGXX}")
set(BEZMESH_FUZZ_FLAGS ${bezmesh_fuzz_flags} CACHE INTERNAL "clang++ flags of the fuzz targets")
# A smaller quarantine and shorter allocation stacks than AddressSanitizer's defaults:
# fresh pages for the quarantine and stack recording otherwise take most of a run's time
# (use-after-free is still caught within the last 64 MB freed).
set(BEZMESH_FUZZ_ASAN_OPTIONS "quarantine_size_mb=64:malloc_context_size=8:max_malloc_fill_size=256"
  CACHE INTERNAL "ASAN_OPTIONS of the fuzz tests")

# bezmesh_add_fuzz_target(NAME SOURCES s... [INCLUDE_DIRECTORIES d...] [DEFINITIONS x...]
#   [LINK l...] [HEADERS h...] [SECONDS n] [LEAK_SUPPRESSIONS file] [ARGUMENTS a...]
#   [SEED_CORPORA dir...])
# The executable NAME in the current binary folder: each source compiled by clang++ with
# BEZMESH_FUZZ_FLAGS (a custom command each, so that they build in parallel and again
# only when it or one of HEADERS changes), linked with LINK. And the test NAME: a bounded
# run of SECONDS seconds (the cache variable BEZMESH_FUZZ_SECONDS_<NAME>), new inputs
# going to a corpus in the build tree, any crash, leak, UB report, timeout or broken
# property failing it; ARGUMENTS follow libFuzzer's own (e.g. -dict=); SEED_CORPORA follow
# the build tree's corpus, which comes first so that new inputs go there.
# LEAK_SUPPRESSIONS: LeakSanitizer's suppressions, for leaks in libraries it only calls.
function(bezmesh_add_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzz ""
    "SECONDS;LEAK_SUPPRESSIONS" "SOURCES;INCLUDE_DIRECTORIES;DEFINITIONS;LINK;HEADERS;ARGUMENTS;SEED_CORPORA")
  set(flags ${BEZMESH_FUZZ_FLAGS})
  foreach(dir IN LISTS fuzz_INCLUDE_DIRECTORIES)
    list(APPEND flags "-I${dir}")
  endforeach()
  foreach(definition IN LISTS fuzz_DEFINITIONS)
    list(APPEND flags "-D${definition}")
  endforeach()
  set(objects)
  foreach(source IN LISTS fuzz_SOURCES)
    file(RELATIVE_PATH relative "${PROJECT_SOURCE_DIR}" "${source}")
    set(object "${CMAKE_CURRENT_BINARY_DIR}/${name}.objects/${relative}.o")
    get_filename_component(object_dir "${object}" DIRECTORY)
    file(MAKE_DIRECTORY "${object_dir}")
    add_custom_command(OUTPUT "${object}"
      COMMAND "${BEZMESH_CLANGXX}" ${flags} -c "${source}" -o "${object}"
      DEPENDS "${source}" ${fuzz_HEADERS}
      COMMENT "Compiling ${relative} for ${name} (clang++, libFuzzer, ASan, UBSan)"
      VERBATIM)
    list(APPEND objects "${object}")
  endforeach()
  set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  add_custom_command(OUTPUT "${fuzzer}"
    COMMAND "${BEZMESH_CLANGXX}" ${BEZMESH_FUZZ_FLAGS} ${objects} ${fuzz_LINK} -o "${fuzzer}"
    DEPENDS ${objects}
    COMMENT "Linking fuzz target ${name}"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS "${fuzzer}")

  set(BEZMESH_FUZZ_SECONDS_${name} ${fuzz_SECONDS} CACHE STRING "Seconds the ${name} test fuzzes")
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/${name}.corpus")
  set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/${name}.artifacts")
  file(MAKE_DIRECTORY "${corpus}" "${artifacts}")
  add_test(NAME ${name}
    COMMAND "${fuzzer}" -max_total_time=${BEZMESH_FUZZ_SECONDS_${name}} -timeout=10
            -rss_limit_mb=2048 -seed=1 -print_final_stats=1 "-artifact_prefix=${artifacts}/"
            ${fuzz_ARGUMENTS} "${corpus}" ${fuzz_SEED_CORPORA})
  set(environment "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "ASAN_OPTIONS=${BEZMESH_FUZZ_ASAN_OPTIONS}")
  if(fuzz_LEAK_SUPPRESSIONS)
    list(APPEND environment "LSAN_OPTIONS=suppressions=${fuzz_LEAK_SUPPRESSIONS}")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "${environment}")
endfunction()

set(kernel "${PROJECT_SOURCE_DIR}/Filters/Kernel")
file(GLOB kernel_headers "${kernel}/*.h" "${kernel}/Geometry/*.h" "${kernel}/Predicates/*.h")
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# The boundary file reader: on any input, an error or a boundary that writes and reads
# back exactly (FuzzBoundaryFile.cxx); seeded by the example boundaries.
bezmesh_add_fuzz_target(FuzzBoundaryFile
  SOURCES
    "${CMAKE_CURRENT_SOURCE_DIR}/FuzzBoundaryFile.cxx"
    "${kernel}/Geometry/BoundaryFile.cxx"
    "${kernel}/Geometry/Shapes.cxx"
    "${kernel}/Geometry/OutlineFit.cxx"
    "${kernel}/Geometry/QuadraticBSpline.cxx"
    "${kernel}/Geometry/BezierCurve.cxx"
    "${kernel}/Predicates/ExactPredicates.cxx"
  INCLUDE_DIRECTORIES "${kernel}" ${eigen_includes}
  HEADERS ${kernel_headers}
  SECONDS 20
  ARGUMENTS -max_len=8192 "-dict=${CMAKE_CURRENT_SOURCE_DIR}/boundary.dict"
  SEED_CORPORA "${PROJECT_SOURCE_DIR}/Data/Boundaries")
