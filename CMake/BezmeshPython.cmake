# SPDX-License-Identifier: BSD-3-Clause
# The Python package bezmesh: the module's public classes wrapped by VTK's own wrapping
# (vtk_module_wrap_python against the VTK the module is built with), so that any Python
# that imports that VTK (on Debian, python3 and pvpython import ParaView's vtkmodules)
# runs `from bezmesh import vtkQuadraticBezierTriangulator`.
#
# The package is bezmesh/ in BEZMESH_PYTHON_DESTINATION, both in the build tree and under
# the install prefix: bezmesh/BezmeshFilters.so (the wrapped classes; it imports the
# vtkmodules it depends on, and its RPATH finds libBezmeshFilters in the prefix's
# libdir) and bezmesh/__init__.py (Python/bezmesh/__init__.py). Put the folder on
# PYTHONPATH to import it.
#
# Sets BEZMESH_PYTHON_EXECUTABLE, the interpreter VTK's Python module finds (its
# find_package(Python3) asks for the Interpreter with the development files).
find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
set(BEZMESH_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}")

vtk_module_python_default_destination(bezmesh_python_default_destination)
set(BEZMESH_PYTHON_DESTINATION "${bezmesh_python_default_destination}" CACHE STRING
  "Where the Python package bezmesh goes, relative to the build tree and to the install prefix")
mark_as_advanced(BEZMESH_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES Bezmesh::Filters
  TARGET Bezmesh::FiltersPython
  PYTHON_PACKAGE bezmesh
  MODULE_DESTINATION "${BEZMESH_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  INTERPRETER DISABLE)

# The build tree's copy is rewritten when the source changes (configure_file depends on it).
set(bezmesh_python_package_dir "${CMAKE_BINARY_DIR}/${BEZMESH_PYTHON_DESTINATION}/bezmesh")
configure_file("${PROJECT_SOURCE_DIR}/Python/bezmesh/__init__.py"
  "${bezmesh_python_package_dir}/__init__.py" COPYONLY)
install(FILES "${bezmesh_python_package_dir}/__init__.py"
  DESTINATION "${BEZMESH_PYTHON_DESTINATION}/bezmesh"
  COMPONENT python)
