# SPDX-License-Identifier: BSD-3-Clause
# Declares the module Bezmesh::Filters; included by the root CMakeLists during
# vtk_module_build's pass over the repository root.
set(classes
  Filters/vtkBezierFlowAdvector
  Filters/vtkBezierMeshMaintenance
  Filters/vtkBezierMeshQuality
  Filters/vtkBezierMeshSimulation
  Filters/vtkBSplineBoundarySource
  Filters/vtkQuadraticBezierTriangulator
)
set(headers
  Filters/vtkBezmeshArrays.h
  Filters/vtkBezmeshFlowTypes.h
)
set(private_headers
  Filters/vtkBezmeshPool.h
)
# The conversion speaks the kernel's types, which the module keeps private.
set(private_classes
  Filters/vtkBezmeshCellLocation
  Filters/vtkBezmeshControllerExchange
  Filters/vtkBezmeshConversion
  Filters/vtkBezmeshFlow
  Filters/vtkBezmeshFlowSeries
  Filters/vtkBezmeshGridTime
  Filters/vtkBezmeshInputValidity
  Filters/vtkBezmeshMaintenanceSettings
  Filters/vtkBezmeshTemporalFlowInput
  Filters/vtkBezmeshVelocityFields
)
vtk_module_add_module(Bezmesh::Filters
  CLASSES ${classes}
  HEADERS ${headers}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(Bezmesh::Filters PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>")
vtk_module_link(Bezmesh::Filters PRIVATE bezmesh_kernel)
vtk_module_compile_options(Bezmesh::Filters PRIVATE ${bezmesh_warning_flags})
