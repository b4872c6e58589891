// SPDX-License-Identifier: BSD-3-Clause
// The setup of a bezmesh run from its settings: the boundary (a built-in shape or a file,
// placed and copied on a grid) and its first triangulation, the flow, and the simulation's
// settings. Everything that can be checked before meshing is; bad values throw Failure.
#ifndef bezmesh_cli_Setup_h
#define bezmesh_cli_Setup_h

#include "Options.h"

#include "vtkBezmeshFlow.h"

#include "Geometry/BoundaryLoop.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"

#include <memory>
#include <string>

namespace bezmesh_cli
{

// --- Boundary and first mesh ------------------------------------------------------------
// The boundary of --shape, placed, copied and checked.
bezmesh::Boundary makeBoundary(const Values& values);
bezmesh::TriangulationSettings triangulationSettings(const Values& values);
// A size bound that needs more vertices than the first triangulation may insert is a usage
// error, said before meshing.
void requireSizeBoundWithinBudget(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings);
// The first mesh; a triangulation that ran out of its budget is kept, with a warning.
bezmesh::CurvedMesh triangulateBoundary(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings);
// A run ends at or after its start: t = 0, or the frame's time with --restart.
void requireEndNotBeforeStart(double endTime, double startTime, const std::string& restart);

// --- Flow -------------------------------------------------------------------------------
vtkBezmeshFlow::Parameters flowParameters(const Values& values);
// The flow of --flow dataset, defined over the run [startTime, endTime]: --dataset FILE is
// a dataset (steady), a .pvd or a file pattern (a time series; see vtkBezmeshFlowSeries).
std::unique_ptr<bezmesh::VelocityField> datasetFlow(
  const Values& values, const vtkBezmeshFlow::Parameters& flow, double startTime, double endTime);

// --- Simulation settings ----------------------------------------------------------------
bezmesh::SimulationSettings simulationSettings(
  const Values& values, const vtkBezmeshFlow::Parameters& flow);

} // namespace bezmesh_cli

#endif
