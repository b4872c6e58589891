# libFuzzer target for the boundary file reader. The main build may use g++, and libFuzzer
# needs clang, so the target is compiled by a custom command that invokes clang++ directly
# on the fuzz driver and the few kernel sources the reader needs (Eigen only, header-only).
# Skipped, with a message, when clang++ or its libFuzzer runtime is missing (Debian:
# packages clang and libclang-rt-14-dev, see scripts/install-deps.sh).
find_program(BEZMESH_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT BEZMESH_CLANGXX)
  message(STATUS "Bezmesh: clang++ not found; fuzz target FuzzBoundaryFile skipped")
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
    "runtime missing?); fuzz target FuzzBoundaryFile skipped")
  return()
endif()
message(STATUS "Bezmesh: fuzz target FuzzBoundaryFile with ${BEZMESH_CLANGXX}")

set(kernel "${PROJECT_SOURCE_DIR}/Filters/Kernel")
set(fuzz_sources
  "${CMAKE_CURRENT_SOURCE_DIR}/FuzzBoundaryFile.cxx"
  "${kernel}/Geometry/BoundaryFile.cxx"
  "${kernel}/Geometry/Shapes.cxx"
  "${kernel}/Geometry/OutlineFit.cxx"
  "${kernel}/Geometry/QuadraticBSpline.cxx"
  "${kernel}/Geometry/BezierCurve.cxx"
  "${kernel}/Predicates/ExactPredicates.cxx")
file(GLOB kernel_headers "${kernel}/*.h" "${kernel}/Geometry/*.h" "${kernel}/Predicates/*.h")
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(include_flags "-I${kernel}")
foreach(dir IN LISTS eigen_includes)
  list(APPEND include_flags "-I${dir}")
endforeach()

set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/FuzzBoundaryFile")
add_custom_command(OUTPUT "${fuzzer}"
  COMMAND "${BEZMESH_CLANGXX}" ${bezmesh_fuzz_flags} ${include_flags} ${fuzz_sources}
          -o "${fuzzer}"
  DEPENDS ${fuzz_sources} ${kernel_headers}
  COMMENT "Building fuzz target FuzzBoundaryFile with clang++ (libFuzzer, ASan, UBSan)"
  VERBATIM)
add_custom_target(FuzzBoundaryFile ALL DEPENDS "${fuzzer}")

# A bounded run: new inputs go to a corpus in the build tree, seeded by the example
# boundaries; any crash, leak, UB report, timeout or broken property fails the test.
set(BEZMESH_FUZZ_SECONDS 20 CACHE STRING "Seconds the FuzzBoundaryFile test fuzzes")
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus")
set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
file(MAKE_DIRECTORY "${corpus}" "${artifacts}")
add_test(NAME FuzzBoundaryFile
  COMMAND "${fuzzer}" -max_total_time=${BEZMESH_FUZZ_SECONDS} -timeout=10 -max_len=8192
          -rss_limit_mb=2048 -seed=1 -print_final_stats=1
          "-dict=${CMAKE_CURRENT_SOURCE_DIR}/boundary.dict"
          "-artifact_prefix=${artifacts}/"
          "${corpus}" "${PROJECT_SOURCE_DIR}/Data/Boundaries")
set_tests_properties(FuzzBoundaryFile PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
