# Small programs: the main job and the benchmark cases.
add_library(bezmesh_example_render STATIC Common/RenderCurvedMesh.cxx)
target_include_directories(bezmesh_example_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(bezmesh_example_render
  PUBLIC VTK::CommonDataModel
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage
          VTK::CommonColor VTK::FiltersGeometry VTK::RenderingAnnotation)
target_compile_options(bezmesh_example_render PRIVATE ${bezmesh_warning_flags})
vtk_module_autoinit(TARGETS bezmesh_example_render MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(BSplineDisk BSplineDisk/BSplineDisk.cxx)
target_link_libraries(BSplineDisk PRIVATE Bezmesh::Filters bezmesh_kernel bezmesh_example_render VTK::IOXML)
target_compile_options(BSplineDisk PRIVATE ${bezmesh_warning_flags})

if(BUILD_TESTING)
  # The main job must keep working: run it and check what it wrote.
  add_test(NAME Example.BSplineDisk
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:BSplineDisk>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/BSplineDisk-output
            -P ${CMAKE_CURRENT_SOURCE_DIR}/BSplineDisk/CheckBSplineDisk.cmake)
  bezmesh_mark_opengl_test(Example.BSplineDisk)
endif()
