# SPDX-License-Identifier: BSD-3-Clause
# The installed Bezmesh as a project outside this build sees it, in a prefix under this
# folder that Install.Prefix makes afresh (the tests that use it require it: fixture
# BezmeshInstalled):
# - Install.Prefix: `cmake --install` of this build into the prefix; the headers, the
#   libraries, the package configuration, the bezmesh command, the plugin and the Python
#   package are there, and the command, the plugin and the package's module load the
#   module's library from the prefix;
# - Install.Example: Examples/Installed configured with CMAKE_PREFIX_PATH alone (its
#   find_package(Bezmesh) finds the prefix and VTK), built and run, its mesh file checked;
# - Install.Plugin: pvbatch loads the installed plugin and meshes a cell with it;
# - Install.Python: the README's Python pipeline run with the package bezmesh imported from
#   the prefix, its mesh checked (Testing/Python/TestCellsPipeline.py);
# - Install.ReadmeExample: the README's C++ and Python pipelines are the example's code.
set(bezmesh_install_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(bezmesh_installed_plugin "")
if(BEZMESH_WITH_PLUGIN)
  set(bezmesh_installed_plugin "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/Bezmesh/$<TARGET_FILE_NAME:Bezmesh>")
endif()
set(bezmesh_installed_python_module "")
if(BEZMESH_WITH_PYTHON)
  set(bezmesh_installed_python_module
    "${BEZMESH_PYTHON_DESTINATION}/bezmesh/$<TARGET_FILE_NAME:BezmeshFiltersPython>")
endif()

add_test(NAME Install.Prefix
  COMMAND ${CMAKE_COMMAND}
    "-DBUILD=${CMAKE_BINARY_DIR}"
    "-DPREFIX=${bezmesh_install_prefix}"
    "-DBINDIR=${CMAKE_INSTALL_BINDIR}"
    "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
    "-DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}"
    "-DCMAKEDIR=${BEZMESH_INSTALL_CMAKEDIR}"
    "-DMODULE_LIBRARY=$<TARGET_FILE_NAME:Bezmesh::Filters>"
    "-DKERNEL_LIBRARY=$<TARGET_FILE_NAME:bezmesh_kernel>"
    "-DPLUGIN=${bezmesh_installed_plugin}"
    "-DPYTHON_MODULE=${bezmesh_installed_python_module}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallPrefix.cmake")
set_tests_properties(Install.Prefix PROPERTIES FIXTURES_SETUP BezmeshInstalled)

# The example is compiled as this build is (compiler, build type, sanitizers: an
# instrumented library needs an instrumented program).
set(bezmesh_example_flags "")
set(bezmesh_example_link_flags "")
if(BEZMESH_SANITIZE)
  set(bezmesh_example_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
  set(bezmesh_example_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME Install.Example
  COMMAND ${CMAKE_COMMAND}
    "-DSOURCE=${PROJECT_SOURCE_DIR}/Examples/Installed"
    "-DBINARY=${CMAKE_CURRENT_BINARY_DIR}/example"
    "-DPREFIX=${bezmesh_install_prefix}"
    "-DCMAKEDIR=${BEZMESH_INSTALL_CMAKEDIR}"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCXX_FLAGS=${bezmesh_example_flags}"
    "-DLINK_FLAGS=${bezmesh_example_link_flags}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckInstalledExample.cmake")
set_tests_properties(Install.Example PROPERTIES FIXTURES_REQUIRED BezmeshInstalled TIMEOUT 300)

if(BEZMESH_WITH_PLUGIN)
  # Under Xvfb, as the plugin's other pvbatch tests.
  add_test(NAME Install.Plugin
    COMMAND ${BEZMESH_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" ${BEZMESH_PVBATCH}
      "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledPlugin.py"
      "${bezmesh_install_prefix}/${bezmesh_installed_plugin}"
      "${bezmesh_install_prefix}"
      "$<TARGET_FILE_NAME:Bezmesh::Filters>")
  set_tests_properties(Install.Plugin PROPERTIES FIXTURES_REQUIRED BezmeshInstalled TIMEOUT 120)
endif()

if(BEZMESH_WITH_PYTHON)
  add_test(NAME Install.Python
    COMMAND ${BEZMESH_PYTHON_EXECUTABLE} "${PROJECT_SOURCE_DIR}/Testing/Python/TestCellsPipeline.py"
      "${PROJECT_SOURCE_DIR}/Examples/Installed/cells_pipeline.py"
      "${CMAKE_CURRENT_BINARY_DIR}/python" "${bezmesh_install_prefix}")
  set_tests_properties(Install.Python PROPERTIES
    ENVIRONMENT "PYTHONPATH=${bezmesh_install_prefix}/${BEZMESH_PYTHON_DESTINATION}"
    FIXTURES_REQUIRED BezmeshInstalled TIMEOUT 120)
endif()

if(BEZMESH_PYTHON3)
  add_test(NAME Install.ReadmeExample
    COMMAND ${BEZMESH_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_example.py"
      "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/Examples/Installed")
endif()
