# SPDX-License-Identifier: BSD-3-Clause
# The plugin wraps the module Bezmesh::Filters (built by CMake/BezmeshVTK.cmake) for the
# server manager; Bezmesh.xml declares its proxies. No Qt here: no XML documentation.
paraview_add_plugin(Bezmesh
  VERSION "${PROJECT_VERSION}"
  MODULES Bezmesh::Filters
  SERVER_MANAGER_XML Bezmesh.xml
  XML_DOCUMENTATION OFF)
