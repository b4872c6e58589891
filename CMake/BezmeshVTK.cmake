# SPDX-License-Identifier: BSD-3-Clause
# Finds VTK (ParaView 5.11's VTK 9.2 on Debian by default, or any VTK >= 9.1 given by
# VTK_DIR) and builds the module Bezmesh::Filters declared in vtk.module.
if(NOT VTK_DIR AND EXISTS "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk/vtk-config.cmake")
  set(VTK_DIR "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk" CACHE PATH "VTK's CMake folder")
endif()

set(bezmesh_vtk_components CommonCore CommonDataModel CommonExecutionModel CommonMisc
  ParallelCore)
if(BUILD_TESTING)
  list(APPEND bezmesh_vtk_components IOXML TestingCore TestingRendering RenderingCore
    RenderingOpenGL2 InteractionStyle FiltersGeometry)
endif()
list(APPEND bezmesh_vtk_components IOXML RenderingCore RenderingOpenGL2 InteractionStyle
  FiltersGeometry IOImage CommonColor RenderingAnnotation)
list(REMOVE_DUPLICATES bezmesh_vtk_components)
# ParallelMPI: the test of the simulation on the processes of an MPI controller, built
# when VTK has it.
find_package(VTK 9.1 REQUIRED COMPONENTS ${bezmesh_vtk_components}
  OPTIONAL_COMPONENTS ParallelMPI)
message(STATUS "Bezmesh: VTK ${VTK_VERSION} from ${VTK_DIR}")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The module's directory is the repository root, which vtk_module_build would add again
# at CMAKE_BINARY_DIR itself; a function-local CMAKE_BINARY_DIR moves that pass to
# <build>/module, and BEZMESH_MODULE_PASS tells the root CMakeLists to only declare the module.
# Installed: the headers in include/bezmesh, the library, and in BEZMESH_INSTALL_CMAKEDIR
# the export Bezmesh (Bezmesh-targets.cmake), the module's properties and the packages its
# modules find (vtk_module_find_package), which BezmeshConfig.cmake reads.
function(bezmesh_build_module)
  vtk_module_scan(
    MODULE_FILES "${PROJECT_SOURCE_DIR}/vtk.module"
    REQUEST_MODULES Bezmesh::Filters
    PROVIDES_MODULES bezmesh_modules
    ENABLE_TESTS "${BUILD_TESTING}")
  set(BEZMESH_MODULE_PASS ON)
  set(CMAKE_BINARY_DIR "${CMAKE_BINARY_DIR}/module")
  vtk_module_build(
    MODULES ${bezmesh_modules}
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/bezmesh"
    INSTALL_EXPORT Bezmesh
    CMAKE_DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
    TEST_DIRECTORY_NAME Testing
    TEST_DATA_TARGET BezmeshData
    TEST_INPUT_DATA_DIRECTORY "${PROJECT_SOURCE_DIR}/Testing"
    TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/ExternalData/Testing")
  vtk_module_export_find_packages(
    CMAKE_DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
    FILE_NAME "Bezmesh-vtk-module-find-packages.cmake"
    MODULES ${bezmesh_modules})
endfunction()
bezmesh_build_module()

# The Python package (CMake/BezmeshPython.cmake): on by default when this VTK has Python
# wrapping, except in sanitizer builds (python3 cannot load an instrumented module).
if(VTK_WRAP_PYTHON AND NOT BEZMESH_SANITIZE)
  set(bezmesh_python_default ON)
else()
  set(bezmesh_python_default OFF)
endif()
option(BEZMESH_WITH_PYTHON "Build the Python package bezmesh (needs a VTK with Python wrapping)"
  ${bezmesh_python_default})
if(BEZMESH_WITH_PYTHON)
  include("${CMAKE_CURRENT_LIST_DIR}/BezmeshPython.cmake")
endif()

add_subdirectory(Examples)
add_subdirectory(Apps)
if(BUILD_TESTING)
  add_subdirectory(Testing/Fuzz/Restart) # after Testing/Fuzz, which defines the fuzz targets
endif()

# The ParaView plugin (Plugin/): on by default when ParaView's development files are found,
# except in sanitizer builds (pvbatch cannot load an AddressSanitizer-instrumented plugin).
find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)
if(ParaView_FOUND AND NOT BEZMESH_SANITIZE)
  set(bezmesh_plugin_default ON)
else()
  set(bezmesh_plugin_default OFF)
endif()
option(BEZMESH_WITH_PLUGIN "Build the ParaView plugin in Plugin/ (needs ParaView)" ${bezmesh_plugin_default})
if(BEZMESH_WITH_PLUGIN)
  add_subdirectory(Plugin)
endif()

if(BUILD_TESTING AND BEZMESH_WITH_PYTHON)
  add_subdirectory(Testing/Python)
endif()

# The installed package, built and used from outside (after the plugin and the Python
# package, which it installs).
if(BUILD_TESTING)
  add_subdirectory(Testing/Install)
endif()
