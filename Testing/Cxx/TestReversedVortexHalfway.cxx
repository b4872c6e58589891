// SPDX-License-Identifier: BSD-3-Clause
// Image baseline of the reversed single vortex (T = 8) at T/2: the disc of radius 0.15 at
// (0.5, 0.75) wound into its spiral, meshed and maintained all the way.
#include "ExperimentImageTest.h"

#include "vtkBSplineBoundarySource.h"
#include "vtkQuadraticBezierTriangulator.h"

int TestReversedVortexHalfway(int argc, char* argv[])
{
  vtkNew<vtkBSplineBoundarySource> disc;
  disc->SetShapeToCircle();
  disc->SetRadius(0.15);
  disc->SetCenter(0.5, 0.75);
  disc->SetNumberOfControlPoints(16);
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(disc->GetOutputPort());
  triangulator->SetMaximumSize(0.05);
  vtkNew<vtkBezierMeshSimulation> simulation;
  simulation->SetInputConnection(triangulator->GetOutputPort());
  simulation->SetFlowTypeToReversedVortex();
  simulation->SetVortexPeriod(8.0);
  simulation->SetTimeStep(0.01);
  simulation->SetStartTime(0.0);
  simulation->SetEndTime(4.0);
  simulation->SetNumberOfTimeSteps(400);
  bezmesh_examples::PictureOptions options;
  options.width = 500;
  options.height = 500;
  options.view = { { 0.0, 1.0, 0.0, 1.0 } };
  return compareSimulationPicture(simulation, 4.0, {}, options, argc, argv);
}
