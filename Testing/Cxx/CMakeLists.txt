# VTK tests of the module's filters. Baselines live in Testing/Data/Baseline.
vtk_add_test_cxx(BezmeshFiltersCxxTests tests
  NO_VALID NO_OUTPUT
  TestBezmeshConversion.cxx
  TestBezierMeshQuality.cxx
  TestBSplineBoundarySource.cxx
  TestQuadraticBezierTriangulator.cxx
)
vtk_test_cxx_executable(BezmeshFiltersCxxTests tests)
target_link_libraries(BezmeshFiltersCxxTests PRIVATE bezmesh_kernel)
target_compile_definitions(BezmeshFiltersCxxTests PRIVATE "BEZMESH_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
