# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)

# The repository is the VTK module Bezmesh::Filters (vtk.module beside this file).
# vtk_module_build adds a module's directory as a subdirectory, which here is this very
# directory: that second pass only declares the module (see the guard below).
if(BEZMESH_MODULE_PASS)
  include("${CMAKE_CURRENT_LIST_DIR}/Filters/Module.cmake")
  return()
endif()

project(Bezmesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the VTK module as a shared library" ON)
option(BUILD_TESTING "Build the tests" ON)
option(BEZMESH_WITH_VTK "Build the VTK module, its tests and examples (off: kernel only)" ON)
option(BEZMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BEZMESH_BENCHMARKS "Build the Google Benchmark programs in Benchmarks/ (scripts/run-benchmarks.sh)" OFF)

set(bezmesh_warning_flags -Wall -Wextra)
if(BEZMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Tests that open an OpenGL context: Mesa unloads its driver at exit, and the driver's
# last allocations then show as leaks with no usable stack. Such tests keep every
# AddressSanitizer and UBSan check but leak detection.
function(bezmesh_mark_opengl_test name)
  if(BEZMESH_SANITIZE)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
endfunction()

# Where `cmake --install` puts things (GNU layout); the package configuration's folder is
# shared by the kernel's, the module's and the plugin's exports.
include(GNUInstallDirs)
set(BEZMESH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Bezmesh")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED CONFIG)
if(TARGET NLopt::nlopt_cxx)
  set(bezmesh_nlopt_target NLopt::nlopt_cxx)
else()
  set(bezmesh_nlopt_target NLopt::nlopt)
endif()

add_subdirectory(Filters/Kernel)

if(BUILD_TESTING)
  enable_testing()
  include(CTest)
  find_package(GTest REQUIRED)
  find_library(bezmesh_gmpxx_library gmpxx REQUIRED)
  find_library(bezmesh_gmp_library gmp REQUIRED)
  set(bezmesh_gmp_libraries ${bezmesh_gmpxx_library} ${bezmesh_gmp_library})
  add_subdirectory(Testing/Kernel)
  add_subdirectory(Testing/Fuzz)
  # The benchmarks' table (standard library Python, the interpreter run-benchmarks.sh uses):
  # tested without building the benchmarks. find_program, not find_package(Python3), which
  # would cache an interpreter before ParaView's config looks for its own.
  find_program(BEZMESH_PYTHON3 NAMES python3 HINTS /usr/bin)
  if(BEZMESH_PYTHON3)
    add_test(NAME Benchmarks.PrintTable
      COMMAND ${BEZMESH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/Testing/Benchmarks/test_print_table.py
              ${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/print_table.py)
  endif()
endif()

if(BEZMESH_WITH_VTK)
  include("${CMAKE_CURRENT_LIST_DIR}/CMake/BezmeshVTK.cmake")
endif()

# After the module: BenchmarkStep measures the formula flow when Bezmesh::Filters is built.
if(BEZMESH_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()

include("${CMAKE_CURRENT_LIST_DIR}/CMake/BezmeshPackage.cmake")
