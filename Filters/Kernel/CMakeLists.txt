# SPDX-License-Identifier: BSD-3-Clause
# The geometry kernel: plain C++17 over Eigen and NLopt. No VTK header may appear here
# (the test KernelHasNoVTKHeader checks it).
set(bezmesh_kernel_sources
  Geometry/BezierCurve.cxx
  Geometry/BezierTriangle.cxx
  Geometry/QuadraticBSpline.cxx
  Geometry/BoundaryMarkers.cxx
  Geometry/OutlineFit.cxx
  Predicates/ExactPredicates.cxx
  Predicates/ProtectiveLens.cxx
  Predicates/CurveSide.cxx
  Predicates/PointInCurvedTriangle.cxx
  Predicates/TriangleValidity.cxx
  Geometry/Shapes.cxx
  Geometry/BoundaryFile.cxx
  Geometry/MortonOrder.cxx
  Geometry/TriangleGeometry.cxx
  Mesh/EdgeTable.cxx
  Mesh/LargePages.cxx
  Mesh/CurvedMesh.cxx
  Mesh/CurvedMeshBuild.cxx
  Mesh/CurvedMeshBoundary.cxx
  Mesh/CurvedMeshOperations.cxx
  Mesh/CurvedMeshCheck.cxx
  Mesh/CurvedMeshBuilder.cxx
  Mesh/PointLocation.cxx
  Mesh/CanonicalMesh.cxx
  Mesh/LogicalTriangulation.cxx
  Operations/Smoothing.cxx
  Operations/Triangulate.cxx
  Operations/TriangulationDemand.cxx
  Operations/Refinement.cxx
  Simulation/VelocityField.cxx
  Simulation/Integrators.cxx
  Simulation/Advection.cxx
  Operations/EarClipping.cxx
  Operations/VertexDeletion.cxx
  Operations/Coarsening.cxx
  Operations/Maintenance.cxx
  Operations/MaintenanceRefinement.cxx
  Simulation/ThreadPool.cxx
  Simulation/Simulation.cxx
  Simulation/ObjectParts.cxx
  Simulation/Collisions.cxx
  Simulation/MeshStatistics.cxx
  Operations/BoundaryDeletion.cxx
  Operations/FieldTransfer.cxx
  Operations/KnotSliding.cxx
)

add_library(bezmesh_kernel STATIC ${bezmesh_kernel_sources})
add_library(Bezmesh::Kernel ALIAS bezmesh_kernel)
set_target_properties(bezmesh_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(bezmesh_kernel PUBLIC cxx_std_17)
set(bezmesh_kernel_include_destination "${CMAKE_INSTALL_INCLUDEDIR}/bezmesh/Kernel")
target_include_directories(bezmesh_kernel PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${bezmesh_kernel_include_destination}>")
target_link_libraries(bezmesh_kernel PUBLIC Eigen3::Eigen ${bezmesh_nlopt_target})
target_compile_options(bezmesh_kernel PRIVATE ${bezmesh_warning_flags})

# Installed as Bezmesh::Kernel with its headers (in the folders they are included by;
# not the *Internal.h headers private to a few sources): the kernel alone for programs
# without VTK, and what a static Bezmesh::Filters links. BezmeshConfig.cmake finds Eigen
# and NLopt for it.
set_target_properties(bezmesh_kernel PROPERTIES EXPORT_NAME Kernel)
install(TARGETS bezmesh_kernel
  EXPORT BezmeshKernel
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/"
  DESTINATION "${bezmesh_kernel_include_destination}"
  COMPONENT development
  FILES_MATCHING PATTERN "*.h" PATTERN "*.txx"
  PATTERN "*Internal.h" EXCLUDE)
install(EXPORT BezmeshKernel
  NAMESPACE Bezmesh::
  FILE BezmeshKernel-targets.cmake
  DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
  COMPONENT development)
# The build tree's copy, which a static module's build-tree export refers to.
export(EXPORT BezmeshKernel
  NAMESPACE Bezmesh::
  FILE "${CMAKE_BINARY_DIR}/${BEZMESH_INSTALL_CMAKEDIR}/BezmeshKernel-targets.cmake")
