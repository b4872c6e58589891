# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: Bezmesh/ holds paraview.plugin, the plugin's CMakeLists and the
# server-manager XML; Testing/ the pvbatch tests.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)
message(STATUS "Bezmesh: ParaView ${ParaView_VERSION} plugin")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Bezmesh/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON
  PROVIDES_PLUGINS bezmesh_plugins)
# Installed as in the build tree, <prefix>/<libdir>/paraview-plugins/Bezmesh/Bezmesh.so (its
# RPATH finds the module in <prefix>/<libdir>), listed in bezmesh.plugins.xml beside it; the
# export BezmeshPlugins gives find_package(Bezmesh) the plugin library Bezmesh::Bezmesh and
# Bezmesh::ParaViewPlugins, whose INTERFACE_paraview_plugin_plugins_file is that list (for
# paraview_plugin_write_conf in an application).
paraview_plugin_build(
  PLUGINS ${bezmesh_plugins}
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS_FILE_NAME "bezmesh.plugins.xml"
  TARGET Bezmesh::ParaViewPlugins
  INSTALL_EXPORT BezmeshPlugins
  CMAKE_DESTINATION "${BEZMESH_INSTALL_CMAKEDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/bezmesh"
  DISABLE_XML_DOCUMENTATION ON)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
