# SPDX-License-Identifier: BSD-3-Clause
# The Python package bezmesh from the build tree (PYTHONPATH: its folder), in the python3
# that VTK's wrapping was built for and, when the module is built for ParaView (ParaView
# found: its VTK is the default one), in ParaView's pvpython: the
# README's Python pipeline (Examples/Installed/cells_pipeline.py) run and its mesh checked
# (TestCellsPipeline.py). Install.Python runs the same test against the install prefix.
set(bezmesh_python_path "${CMAKE_BINARY_DIR}/${BEZMESH_PYTHON_DESTINATION}")
set(bezmesh_python_test
  "${CMAKE_CURRENT_SOURCE_DIR}/TestCellsPipeline.py"
  "${PROJECT_SOURCE_DIR}/Examples/Installed/cells_pipeline.py")

add_test(NAME Python.CellsPipeline
  COMMAND ${BEZMESH_PYTHON_EXECUTABLE} ${bezmesh_python_test}
    "${CMAKE_CURRENT_BINARY_DIR}/python3" "${CMAKE_BINARY_DIR}")
set(bezmesh_python_tests Python.CellsPipeline)

if(ParaView_FOUND)
  find_program(BEZMESH_PVPYTHON pvpython REQUIRED)
  add_test(NAME Python.CellsPipeline.pvpython
    COMMAND ${BEZMESH_PVPYTHON} ${bezmesh_python_test}
      "${CMAKE_CURRENT_BINARY_DIR}/pvpython" "${CMAKE_BINARY_DIR}")
  list(APPEND bezmesh_python_tests Python.CellsPipeline.pvpython)
endif()
set_tests_properties(${bezmesh_python_tests} PROPERTIES
  ENVIRONMENT "PYTHONPATH=${bezmesh_python_path}"
  TIMEOUT 120)
