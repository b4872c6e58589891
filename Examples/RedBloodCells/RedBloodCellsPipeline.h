// SPDX-License-Identifier: BSD-3-Clause
// The paper's experiment as a pipeline, shared by Examples/RedBloodCells and its image
// tests: Evans-Fung cells upstream of a cylinder, meshed and carried by the potential flow
// around it.
#ifndef RedBloodCellsPipeline_h
#define RedBloodCellsPipeline_h

#include "vtkBSplineBoundarySource.h"
#include "vtkBezierMeshSimulation.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "RenderCurvedMesh.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

namespace red_blood_cells
{
// The experiment's constants (micrometres; the free stream has unit speed).
constexpr double ObstacleRadius = 6.0;
constexpr double TimeStep = 0.1;
constexpr int Columns = 2;
constexpr int Rows = 4;

// Connects source -> triangulator -> simulation with the experiment's settings; the
// simulation advertises `steps` time steps of TimeStep from t = 0.
inline void connectExperiment(vtkBSplineBoundarySource* cells,
  vtkQuadraticBezierTriangulator* triangulator, vtkBezierMeshSimulation* simulation, int steps)
{
  // Two columns of four cells upstream, off the stagnation streamline y = 0 (a cell
  // across it would be torn in two by the flow, which is out of scope).
  cells->SetShapeToRedBloodCell();
  cells->SetCenter(-34.0, -8.25);
  cells->SetNumberOfCopies(Columns, Rows);
  cells->SetCopySpacing(10.0, 5.5);
  triangulator->SetInputConnection(cells->GetOutputPort());
  triangulator->SetMinimumAngle(0.45);
  simulation->SetInputConnection(triangulator->GetOutputPort());
  simulation->SetFlowTypeToCylinderFlow();
  simulation->SetFreeStreamSpeed(1.0);
  simulation->SetCylinderRadius(ObstacleRadius);
  simulation->SetCenter(0.0, 0.0);
  simulation->SetTimeStep(TimeStep);
  simulation->SetStartTime(0.0);
  simulation->SetEndTime(steps * TimeStep);
  simulation->SetNumberOfTimeSteps(steps);
  simulation->SetMinimumAngle(0.45);
  simulation->SetCoarsenEvery(20);
}
// The obstacle as a closed polyline, for the pictures.
inline void obstacleOutline(vtkPolyData* outline)
{
  constexpr double Pi = 3.14159265358979323846;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const int n = 256;
  lines->InsertNextCell(n + 1);
  for (int k = 0; k <= n; ++k)
  {
    const double a = 2.0 * Pi * (k % n) / n;
    lines->InsertCellPoint(
      points->InsertNextPoint(ObstacleRadius * std::cos(a), ObstacleRadius * std::sin(a), 0.0));
  }
  outline->SetPoints(points);
  outline->SetLines(lines);
}

inline bezmesh_examples::Overlay obstacleOverlay(vtkPolyData* outline)
{
  bezmesh_examples::Overlay overlay;
  overlay.lines = outline;
  overlay.color = { { 0.0, 0.0, 0.0 } };
  overlay.lineWidth = 3.0;
  return overlay;
}

// The experiment's pipeline for `steps` time steps, with the obstacle's outline for its
// pictures: what the example and the image tests both build.
struct Experiment
{
  explicit Experiment(int steps)
  {
    connectExperiment(this->cells, this->triangulator, this->simulation, steps);
    obstacleOutline(this->obstacle);
  }

  vtkNew<vtkBSplineBoundarySource> cells;
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  vtkNew<vtkBezierMeshSimulation> simulation;
  vtkNew<vtkPolyData> obstacle;
};

// The same region in every snapshot (the cells' whole way past the obstacle).
inline bezmesh_examples::PictureOptions snapshotOptions()
{
  bezmesh_examples::PictureOptions picture;
  picture.width = 1400;
  picture.height = 700;
  picture.view = { { -38.0, 30.0, -17.0, 17.0 } };
  return picture;
}
} // namespace red_blood_cells

#endif
