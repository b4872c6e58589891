// SPDX-License-Identifier: BSD-3-Clause
// The statistics table of a run (stats.csv): a header, then one row per step,
//
//   step,time,triangles,vertices,min_angle_deg,min_jacobian,area_<k>...,flips,insertions,
//   deletions,smoothings,sub_steps,refused_flips,refused_insertions,boundary_residual,
//   markers_<k>...
//
// with one area_<k> and one markers_<k> column per boundary loop k (an object). Real
// numbers are written with 17 significant digits (they read back exactly); insertions
// count circumcentres and boundary splits, deletions interior and boundary vertices.
#ifndef bezmesh_outputs_StatisticsTable_h
#define bezmesh_outputs_StatisticsTable_h

#include "Simulation/Simulation.h"

#include <string>
#include <vector>

class vtkFieldData;

namespace bezmesh_outputs
{

struct StatisticsRow
{
  long step = 0;
  double time = 0.0;
  long triangles = 0;
  long vertices = 0;
  double minAngleDegrees = 0.0; // smallest logical angle
  double minJacobian = 0.0;     // certified lower bound of det J
  std::vector<double> objectAreas;
  long flips = 0;
  long insertions = 0;
  long deletions = 0;
  long smoothings = 0;
  long subSteps = 0;
  long refusedFlips = 0;
  long refusedInsertions = 0;
  double boundaryResidual = 0.0; // the step's largest refit residual, relative
  std::vector<long> objectMarkers;
};

// The row of a step of bezmesh::MeshSimulation: the mesh's statistics after it and its
// report (none for the first row, step 0: no maintenance, no sub-steps).
StatisticsRow statisticsRow(long step, double time, const bezmesh::MeshStatistics& statistics,
  const bezmesh::StepReport* report);

// The row of a vtkBezierMeshSimulation output, from its field data (vtkBezmeshArrays.h):
// a missing count reads 0, a missing real number NaN.
StatisticsRow statisticsRow(vtkFieldData* data);

// The header line of a table of `objects` loops, and a row's line (areas past the row's
// own read NaN, markers 0); both end with a newline.
std::string statisticsHeader(int objects);
std::string statisticsLine(const StatisticsRow& row, int objects);

} // namespace bezmesh_outputs

#endif
