# Kernel unit tests: GoogleTest, no VTK. Test files mirror the kernel's header paths.
include(GoogleTest)

function(bezmesh_add_kernel_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE bezmesh_kernel GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${bezmesh_warning_flags})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

bezmesh_add_kernel_test(TestExactPredicates Predicates/TestExactPredicates.cxx)
target_link_libraries(TestExactPredicates PRIVATE ${bezmesh_gmp_libraries})
bezmesh_add_kernel_test(TestBezierCurve Geometry/TestBezierCurve.cxx)
bezmesh_add_kernel_test(TestCurveSide Predicates/TestCurveSide.cxx)
target_link_libraries(TestCurveSide PRIVATE ${bezmesh_gmp_libraries})
bezmesh_add_kernel_test(TestBezierTriangle Geometry/TestBezierTriangle.cxx)
bezmesh_add_kernel_test(TestPointInCurvedTriangle Predicates/TestPointInCurvedTriangle.cxx)
bezmesh_add_kernel_test(TestTriangleValidity Predicates/TestTriangleValidity.cxx)
bezmesh_add_kernel_test(TestQuadraticBSpline Geometry/TestQuadraticBSpline.cxx)
bezmesh_add_kernel_test(TestOutlineFit Geometry/TestOutlineFit.cxx)
bezmesh_add_kernel_test(TestShapes Geometry/TestShapes.cxx)
bezmesh_add_kernel_test(TestBoundaryFile Geometry/TestBoundaryFile.cxx)
bezmesh_add_kernel_test(TestCurvedMesh Mesh/TestCurvedMesh.cxx)
bezmesh_add_kernel_test(TestPointLocation Mesh/TestPointLocation.cxx)
bezmesh_add_kernel_test(TestSmoothing Operations/TestSmoothing.cxx)
bezmesh_add_kernel_test(TestTriangulate Operations/TestTriangulate.cxx)
bezmesh_add_kernel_test(TestRefinement Operations/TestRefinement.cxx)
bezmesh_add_kernel_test(TestVertexDeletion Operations/TestVertexDeletion.cxx)
bezmesh_add_kernel_test(TestCoarsening Operations/TestCoarsening.cxx)
bezmesh_add_kernel_test(TestTriangulateRegressions Operations/TestTriangulateRegressions.cxx)
bezmesh_add_kernel_test(TestVelocityField Simulation/TestVelocityField.cxx)
bezmesh_add_kernel_test(TestIntegrators Simulation/TestIntegrators.cxx)
bezmesh_add_kernel_test(TestAdvection Simulation/TestAdvection.cxx)
bezmesh_add_kernel_test(TestFieldTransfer Operations/TestFieldTransfer.cxx)

# The kernel must stay free of VTK: fail if any file under Filters/Kernel includes a vtk header.
add_test(NAME KernelHasNoVTKHeader
  COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${PROJECT_SOURCE_DIR}/Filters/Kernel
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKHeader.cmake)
