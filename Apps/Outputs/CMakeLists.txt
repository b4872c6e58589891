# SPDX-License-Identifier: BSD-3-Clause
# The outputs of a run folder (frames, the .pvd series, stats.csv), shared by bezmesh and
# the examples: see RunOutputs.h.
add_library(bezmesh_outputs STATIC Files.cxx FrameSeries.cxx RunOutputs.cxx StatisticsTable.cxx)
target_include_directories(bezmesh_outputs PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(bezmesh_outputs
  PUBLIC bezmesh_kernel VTK::CommonDataModel
  PRIVATE Bezmesh::Filters VTK::IOXML)
target_compile_options(bezmesh_outputs PRIVATE ${bezmesh_warning_flags})
