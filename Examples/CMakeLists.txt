# SPDX-License-Identifier: BSD-3-Clause
# Small programs: the main job and the benchmark cases.
add_library(bezmesh_example_render STATIC Common/RenderCurvedMesh.cxx)
target_include_directories(bezmesh_example_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(bezmesh_example_render
  PUBLIC VTK::CommonDataModel
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage
          VTK::CommonColor VTK::FiltersGeometry VTK::RenderingAnnotation)
target_compile_options(bezmesh_example_render PRIVATE ${bezmesh_warning_flags})
vtk_module_autoinit(TARGETS bezmesh_example_render MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(MeshCells MeshCells/MeshCells.cxx)
target_link_libraries(MeshCells PRIVATE Bezmesh::Filters bezmesh_example_render VTK::IOXML)
target_compile_options(MeshCells PRIVATE ${bezmesh_warning_flags})

# The paper's experiment: red blood cells carried past a cylinder (the main job).
add_executable(RedBloodCells RedBloodCells/RedBloodCells.cxx)
target_link_libraries(RedBloodCells PRIVATE Bezmesh::Filters bezmesh_example_render bezmesh_outputs)
target_compile_options(RedBloodCells PRIVATE ${bezmesh_warning_flags})

# The triangulator's figures (kernel only).
add_executable(MeshFigures MeshFigures/MeshFigures.cxx)
target_link_libraries(MeshFigures PRIVATE bezmesh_kernel)
target_compile_options(MeshFigures PRIVATE ${bezmesh_warning_flags})

# The moving mesh's figures (kernel only): rotation, shear, reversed vortex, cells past a
# cylinder.
add_executable(MovingMeshFigures MovingMeshFigures/MovingMeshFigures.cxx)
target_link_libraries(MovingMeshFigures PRIVATE bezmesh_kernel)
target_compile_options(MovingMeshFigures PRIVATE ${bezmesh_warning_flags})

if(BUILD_TESTING)
  add_test(NAME Example.MeshFigures COMMAND MeshFigures 1)
  # The two short cases; the vortex and the cylinder take minutes (run them by hand).
  add_test(NAME Example.MovingMeshFigures COMMAND MovingMeshFigures rotation shear)
  # The main job must keep working: run it and check what it wrote.
  add_test(NAME Example.MeshCells
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:MeshCells>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/MeshCells-output
            -P ${CMAKE_CURRENT_SOURCE_DIR}/MeshCells/CheckMeshCells.cmake)
  bezmesh_mark_opengl_test(Example.MeshCells)
  # A short run of the experiment (t = 3): every output written and consistent.
  add_test(NAME Example.RedBloodCells
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:RedBloodCells>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/RedBloodCells-output
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RedBloodCells/CheckRedBloodCells.cmake)
  bezmesh_mark_opengl_test(Example.RedBloodCells)
endif()

# LeVeque's reversed single vortex, one run's figures (kernel only);
# scripts/run-vortex-grid.sh runs the grid of settings.
add_executable(ReversedVortex ReversedVortex/ReversedVortex.cxx)
target_link_libraries(ReversedVortex PRIVATE bezmesh_kernel)
target_compile_options(ReversedVortex PRIVATE ${bezmesh_warning_flags})

if(BUILD_TESTING)
  # A reduced grid of the vortex (scripts/run-vortex-grid.sh runs all 36 settings): each run
  # completes and keeps its figures (MAX_BELOW: steps allowed below the angle bound, 0: every
  # step keeps it; MAX_PEAK_RATIO: the peak triangle count over a fresh triangulation's at T/2).
  function(bezmesh_vortex_test name)
    cmake_parse_arguments(V "" "MAX_BELOW;MAX_RADIAL;MAX_AREA;MAX_PEAK_RATIO" "ARGS" ${ARGN})
    set(limits "")
    foreach(limit MAX_BELOW MAX_RADIAL MAX_AREA MAX_PEAK_RATIO)
      if(DEFINED V_${limit})
        list(APPEND limits "-D${limit}=${V_${limit}}")
      endif()
    endforeach()
    string(REPLACE ";" " " args "${V_ARGS}")
    add_test(NAME Example.ReversedVortex.${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:ReversedVortex> "-DARGS=${args}" ${limits}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/ReversedVortex/CheckReversedVortex.cmake)
  endfunction()
  bezmesh_vortex_test(Accuracy ARGS 24 0.01 0.01
    MAX_BELOW 0 MAX_RADIAL 1e-5 MAX_AREA 1e-6 MAX_PEAK_RATIO 2)
  bezmesh_vortex_test(AngleBound ARGS 24 0.02 0.01 MAX_BELOW 0 MAX_RADIAL 2e-5 MAX_AREA 1e-6
    MAX_PEAK_RATIO 3)
  bezmesh_vortex_test(NoSizeBound ARGS 16 0 0.01 MAX_BELOW 0 MAX_RADIAL 5e-5 MAX_AREA 1e-5)
  bezmesh_vortex_test(CoarseStep ARGS 24 0.05 0.02 MAX_BELOW 0 MAX_RADIAL 5e-5 MAX_AREA 1e-5
    MAX_PEAK_RATIO 3)
  bezmesh_vortex_test(CoarseStepFineSize ARGS 16 0.01 0.02 MAX_BELOW 0 MAX_RADIAL 1e-5
    MAX_AREA 1e-6 MAX_PEAK_RATIO 3)
  bezmesh_vortex_test(FineTolerance ARGS 24 0.01 0.005 1e-8 MAX_BELOW 0 MAX_RADIAL 1e-7
    MAX_AREA 1e-8)
endif()
