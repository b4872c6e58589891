# SPDX-License-Identifier: BSD-3-Clause
# Install.Prefix: installs the build BUILD into a fresh PREFIX and checks what a user of the
# install needs is there (BINDIR, LIBDIR, INCLUDEDIR, CMAKEDIR: the install folders;
# MODULE_LIBRARY, KERNEL_LIBRARY: library file names; PLUGIN: the plugin under the prefix,
# empty without one; PYTHON_MODULE: the wrapped module of the Python package under the
# prefix, empty without one), and that the bezmesh command, the plugin and the Python
# module load the module's library from the prefix, not from the build.
#   cmake -DBUILD=... -DPREFIX=... ... -P InstallPrefix.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status}):\n${output}\n${errors}")
endif()

set(expected
  "${INCLUDEDIR}/bezmesh/vtkBSplineBoundarySource.h"
  "${INCLUDEDIR}/bezmesh/vtkQuadraticBezierTriangulator.h"
  "${INCLUDEDIR}/bezmesh/vtkBezierMeshSimulation.h"
  "${INCLUDEDIR}/bezmesh/vtkBezmeshArrays.h"
  "${INCLUDEDIR}/bezmesh/vtkBezmeshFlowTypes.h"
  "${INCLUDEDIR}/bezmesh/BezmeshFiltersModule.h"
  "${INCLUDEDIR}/bezmesh/Kernel/Status.h"
  "${INCLUDEDIR}/bezmesh/Kernel/Simulation/Simulation.h"
  "${INCLUDEDIR}/bezmesh/Kernel/Simulation/Collisions.h"
  "${INCLUDEDIR}/bezmesh/Kernel/Simulation/MeshStatistics.h"
  "${INCLUDEDIR}/bezmesh/Kernel/Geometry/BezierTriangle.txx"
  "${LIBDIR}/${MODULE_LIBRARY}"
  "${LIBDIR}/${KERNEL_LIBRARY}"
  "${CMAKEDIR}/BezmeshConfig.cmake"
  "${CMAKEDIR}/BezmeshConfigVersion.cmake"
  "${CMAKEDIR}/BezmeshKernel-targets.cmake"
  "${CMAKEDIR}/Bezmesh-targets.cmake"
  "${CMAKEDIR}/Bezmesh-vtk-module-properties.cmake"
  "${CMAKEDIR}/Bezmesh-vtk-module-find-packages.cmake"
  "${BINDIR}/bezmesh")
if(PLUGIN)
  get_filename_component(plugin_folder "${PLUGIN}" DIRECTORY)
  get_filename_component(plugins_folder "${plugin_folder}" DIRECTORY)
  list(APPEND expected
    "${PLUGIN}"
    "${plugins_folder}/bezmesh.plugins.xml"
    "${CMAKEDIR}/BezmeshPlugins-targets.cmake"
    "${CMAKEDIR}/BezmeshPlugins-paraview-plugin-properties.cmake")
endif()
if(PYTHON_MODULE)
  get_filename_component(python_package "${PYTHON_MODULE}" DIRECTORY)
  list(APPEND expected "${PYTHON_MODULE}" "${python_package}/__init__.py")
endif()
set(missing "")
foreach(file IN LISTS expected)
  if(NOT EXISTS "${PREFIX}/${file}")
    string(APPEND missing "\n  ${file}")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "missing under ${PREFIX}:${missing}\ncmake --install said:\n${output}")
endif()
# The *Internal.h headers are private to a few kernel sources.
file(GLOB_RECURSE private_headers "${PREFIX}/${INCLUDEDIR}/*Internal.h")
if(private_headers)
  message(FATAL_ERROR "private headers installed under ${PREFIX}: ${private_headers}")
endif()

# Where the dynamic loader finds the module's library for `binary`: in the prefix.
function(check_loads_module_from_prefix binary)
  execute_process(COMMAND ldd "${PREFIX}/${binary}"
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ldd ${binary} failed (${status}): ${errors}")
  endif()
  string(REGEX MATCH "${MODULE_LIBRARY} => ([^ \n]+)" found "${output}")
  get_filename_component(wanted "${PREFIX}/${LIBDIR}/${MODULE_LIBRARY}" REALPATH)
  if(NOT found OR NOT EXISTS "${CMAKE_MATCH_1}")
    message(FATAL_ERROR "${binary} does not find ${MODULE_LIBRARY}:\n${output}")
  endif()
  get_filename_component(loaded "${CMAKE_MATCH_1}" REALPATH)
  if(NOT loaded STREQUAL wanted)
    message(FATAL_ERROR "${binary} loads ${loaded}, not the installed ${wanted}")
  endif()
endfunction()
check_loads_module_from_prefix("${BINDIR}/bezmesh")
if(PLUGIN)
  check_loads_module_from_prefix("${PLUGIN}")
endif()
if(PYTHON_MODULE)
  check_loads_module_from_prefix("${PYTHON_MODULE}")
endif()

execute_process(COMMAND "${PREFIX}/${BINDIR}/bezmesh" --help
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0 OR NOT output MATCHES "--flow")
  message(FATAL_ERROR "the installed bezmesh --help exited ${status}:\n${output}\n${errors}")
endif()
list(LENGTH expected count)
message(STATUS "installed into ${PREFIX}: the ${count} files checked are there; bezmesh, the plugin and the Python module load ${LIBDIR}/${MODULE_LIBRARY} from the prefix")
