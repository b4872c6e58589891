# SPDX-License-Identifier: BSD-3-Clause
# Writes and installs the package configuration that find_package(Bezmesh) reads:
# BezmeshConfig.cmake (from BezmeshConfig.cmake.in) and BezmeshConfigVersion.cmake, in
# BEZMESH_INSTALL_CMAKEDIR beside the exports of the kernel, the module and the plugin.
include(CMakePackageConfigHelpers)

# The VTK the module was built against: the configuration looks there first, so that a
# project gets the same VTK (on Debian, ParaView's) without naming it; VTK_DIR overrides it.
set(BEZMESH_PACKAGE_VTK_DIR "")
set(BEZMESH_PACKAGE_VTK_VERSION "")
if(BEZMESH_WITH_VTK)
  set(BEZMESH_PACKAGE_VTK_DIR "${VTK_DIR}")
  set(BEZMESH_PACKAGE_VTK_VERSION "${VTK_VERSION_MAJOR}.${VTK_VERSION_MINOR}")
endif()

set(bezmesh_package_build_dir "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/BezmeshPackage")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/BezmeshConfig.cmake.in"
  "${bezmesh_package_build_dir}/BezmeshConfig.cmake"
  INSTALL_DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
  NO_SET_AND_CHECK_MACRO)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(
  "${bezmesh_package_build_dir}/BezmeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${bezmesh_package_build_dir}/BezmeshConfig.cmake"
  "${bezmesh_package_build_dir}/BezmeshConfigVersion.cmake"
  DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
  COMPONENT development)
