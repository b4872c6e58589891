# Declares the module Bezmesh::Filters; included by the root CMakeLists during
# vtk_module_build's pass over the repository root.
set(classes
  Filters/vtkBezmeshConversion
)
set(headers
  Filters/vtkBezmeshArrays.h
)
vtk_module_add_module(Bezmesh::Filters
  CLASSES ${classes}
  HEADERS ${headers})
vtk_module_include(Bezmesh::Filters PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>")
vtk_module_link(Bezmesh::Filters PRIVATE bezmesh_kernel)
vtk_module_compile_options(Bezmesh::Filters PRIVATE ${bezmesh_warning_flags})
