# SPDX-License-Identifier: BSD-3-Clause
# VTK tests of the module's filters. Baselines live in Testing/Data/Baseline.
vtk_add_test_cxx(BezmeshFiltersCxxTests tests
  NO_VALID NO_OUTPUT
  TestBezmeshConversion.cxx
  TestCanonicalMeshRoundTrip.cxx
  TestBezmeshVelocityFields.cxx
  TestBezmeshFlowSeries.cxx
  TestBezierFlowAdvector.cxx
  TestBezierMeshMaintenance.cxx
  TestBezierMeshQuality.cxx
  TestBezierMeshSimulation.cxx
  TestBSplineBoundarySource.cxx
  TestQuadraticBezierTriangulator.cxx
)
vtk_test_cxx_executable(BezmeshFiltersCxxTests tests)
target_link_libraries(BezmeshFiltersCxxTests PRIVATE bezmesh_kernel)
target_compile_definitions(BezmeshFiltersCxxTests PRIVATE "BEZMESH_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
  "BEZMESH_SERIES_DIR=\"${CMAKE_BINARY_DIR}/Testing/FlowSeries\"")
# The flow series it writes are read by the bezmesh app's test App.bezmesh.DatasetSeries.
set_tests_properties(Bezmesh::FiltersCxx-TestBezmeshFlowSeries PROPERTIES
  FIXTURES_SETUP BezmeshFlowSeries)

# Image-baseline tests (Xvfb): pictures compared with Testing/Data/Baseline/<Test>.png.
# Mesa raises floating-point exceptions of its own, hence no FP exceptions in this driver.
vtk_add_test_cxx(BezmeshFiltersImageTests imageTests
  NO_OUTPUT
  TestMeshedRedBloodCell.cxx
  TestMeshedAnnulus.cxx
  TestRedBloodCellsEarly.cxx
  TestRedBloodCellsLate.cxx
  TestReversedVortexHalfway.cxx
)
vtk_test_cxx_executable(BezmeshFiltersImageTests imageTests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(BezmeshFiltersImageTests PRIVATE bezmesh_example_render)
target_include_directories(BezmeshFiltersImageTests PRIVATE "${PROJECT_SOURCE_DIR}/Examples/RedBloodCells")
target_compile_definitions(BezmeshFiltersImageTests PRIVATE "BEZMESH_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
foreach(source IN LISTS imageTests)
  get_filename_component(test "${source}" NAME_WE)
  bezmesh_mark_opengl_test(Bezmesh::FiltersCxx-${test})
endforeach()

# The simulation on the processes of an MPI controller, without ParaView: run on 2
# processes, each checks its outcome against a run of one process.
if(TARGET VTK::ParallelMPI)
  add_executable(TestBezierMeshSimulationProcesses TestBezierMeshSimulationProcesses.cxx)
  target_link_libraries(TestBezierMeshSimulationProcesses
    PRIVATE Bezmesh::Filters bezmesh_kernel VTK::ParallelMPI)
  target_compile_options(TestBezierMeshSimulationProcesses PRIVATE ${bezmesh_warning_flags})
  find_program(BEZMESH_MPIRUN mpirun)
  if(BEZMESH_MPIRUN)
    add_test(NAME Bezmesh::FiltersCxx-TestBezierMeshSimulationProcesses
      COMMAND ${BEZMESH_MPIRUN} --allow-run-as-root --oversubscribe -np 2
        $<TARGET_FILE:TestBezierMeshSimulationProcesses>)
    set_tests_properties(Bezmesh::FiltersCxx-TestBezierMeshSimulationProcesses
      PROPERTIES TIMEOUT 300)
  endif()
endif()
