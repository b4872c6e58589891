# SPDX-License-Identifier: BSD-3-Clause
# Test directory of the module Bezmesh::Filters (added by vtk_module_build).
# The kernel's unit tests (Testing/Kernel) need no VTK and are added by the root CMakeLists.
add_subdirectory(Cxx)
