// Image baseline of the paper's experiment (Examples/RedBloodCells): the cells reaching the obstacle (t = 10).
#include "ExperimentImageTest.h"
#include "RedBloodCellsPipeline.h"

int TestRedBloodCellsEarly(int argc, char* argv[])
{
  const double time = 10.0;
  const int steps = static_cast<int>(time / red_blood_cells::TimeStep + 0.5);
  vtkNew<vtkBSplineBoundarySource> cells;
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  vtkNew<vtkBezierMeshSimulation> simulation;
  red_blood_cells::connectExperiment(cells, triangulator, simulation, steps);
  vtkNew<vtkPolyData> obstacle;
  red_blood_cells::obstacleOutline(obstacle);
  bezmesh_examples::PictureOptions options = red_blood_cells::snapshotOptions();
  options.width = 700;
  options.height = 350;
  return compareSimulationPicture(simulation, time, { red_blood_cells::obstacleOverlay(obstacle) },
    options, argc, argv);
}
