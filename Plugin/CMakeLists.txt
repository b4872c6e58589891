# The ParaView plugin: Bezmesh/ holds paraview.plugin, the plugin's CMakeLists and the
# server-manager XML; Testing/ the pvbatch tests.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)
message(STATUS "Bezmesh: ParaView ${ParaView_VERSION} plugin")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Bezmesh/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON
  PROVIDES_PLUGINS bezmesh_plugins)
paraview_plugin_build(
  PLUGINS ${bezmesh_plugins}
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  DISABLE_XML_DOCUMENTATION ON)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
