# SPDX-License-Identifier: BSD-3-Clause
# FuzzRestart: bezmesh's restart path (Apps/bezmesh/SavedState.h) on valid frames with
# edits (see FuzzRestart.cxx). The path's sources and the whole kernel are compiled by
# clang++ with the sanitizers; VTK's libraries (its XML reader and writer) and NLopt are
# linked as built. The frames in frames/ are bezmesh's own, written by
#   bezmesh --shape circle --control-points 8 --flow shear --end-time 0.3 --dt 0.1
#     (frame_000000.vtu, frame_000003.vtu: circle_step0.vtu, circle_step3.vtu)
#   bezmesh --shape rectangle --pieces 2,1 --flow vortex --end-time 0.2 --dt 0.1
#     (frame_000002.vtu: rectangle_step2.vtu)
if(NOT COMMAND bezmesh_add_fuzz_target)
  return() # no clang++ with libFuzzer (see ../CMakeLists.txt)
endif()

set(kernel "${PROJECT_SOURCE_DIR}/Filters/Kernel")
get_target_property(kernel_sources bezmesh_kernel SOURCES)
list(TRANSFORM kernel_sources PREPEND "${kernel}/")
file(GLOB_RECURSE kernel_headers "${kernel}/*.h")
file(GLOB module_headers "${PROJECT_SOURCE_DIR}/Filters/*.h")

set(include_dirs "${kernel}" "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Apps/bezmesh")
foreach(target IN ITEMS Eigen3::Eigen ${bezmesh_nlopt_target} VTK::CommonCore
                        VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    list(APPEND include_dirs ${dirs})
  endif()
endforeach()
list(REMOVE_DUPLICATES include_dirs)

set(link)
foreach(target IN ITEMS VTK::IOXML VTK::IOXMLParser VTK::IOCore VTK::CommonExecutionModel
                        VTK::CommonDataModel VTK::CommonCore VTK::vtksys ${bezmesh_nlopt_target})
  list(APPEND link "$<TARGET_FILE:${target}>")
endforeach()
list(APPEND link -lpthread)

bezmesh_add_fuzz_target(FuzzRestart
  SOURCES
    "${CMAKE_CURRENT_SOURCE_DIR}/FuzzRestart.cxx"
    "${PROJECT_SOURCE_DIR}/Apps/bezmesh/SavedState.cxx"
    "${PROJECT_SOURCE_DIR}/Filters/vtkBezmeshConversion.cxx"
    "${PROJECT_SOURCE_DIR}/Filters/vtkBezmeshGridTime.cxx"
    "${PROJECT_SOURCE_DIR}/Filters/vtkBezmeshInputValidity.cxx"
    ${kernel_sources}
  INCLUDE_DIRECTORIES ${include_dirs}
  DEFINITIONS "BEZMESH_FUZZ_FRAMES=\"${CMAKE_CURRENT_SOURCE_DIR}/frames\""
  LINK ${link}
  HEADERS ${kernel_headers} ${module_headers}
  SECONDS 30
  LEAK_SUPPRESSIONS "${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  ARGUMENTS -max_len=512)
