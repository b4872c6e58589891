// SPDX-License-Identifier: BSD-3-Clause
// Shared by the image-baseline tests of moving meshes: a simulation's output at one time,
// drawn as the examples draw it, compared with the test's baseline.
#ifndef ExperimentImageTest_h
#define ExperimentImageTest_h

#include "vtkBezierMeshSimulation.h"

#include "RedBloodCellsPipeline.h"
#include "RenderCurvedMesh.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <vector>

// Returns the test's exit code: EXIT_SUCCESS when the picture at `time` matches.
inline int compareSimulationPicture(vtkBezierMeshSimulation* simulation, double time,
  const std::vector<bezmesh_examples::Overlay>& overlays,
  const bezmesh_examples::PictureOptions& options, int argc, char* argv[])
{
  simulation->UpdateTimeStep(time);
  vtkUnstructuredGrid* grid = simulation->GetOutput();
  if (grid->GetNumberOfCells() == 0)
  {
    std::cerr << "FAILED: the simulation produced no cells at t = " << time << "\n";
    return EXIT_FAILURE;
  }
  std::cout << grid->GetNumberOfCells() << " curved triangles at t = " << time << "\n";
  vtkNew<vtkRenderWindow> window;
  bezmesh_examples::setUpMeshWindow(window, grid, overlays, options);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The paper's experiment (Examples/RedBloodCells) at `time`, against the baseline.
inline int compareExperimentFrame(double time, int argc, char* argv[])
{
  const int steps = static_cast<int>(time / red_blood_cells::TimeStep + 0.5);
  red_blood_cells::Experiment experiment(steps);
  bezmesh_examples::PictureOptions options = red_blood_cells::snapshotOptions();
  options.width = 700;
  options.height = 350;
  return compareSimulationPicture(experiment.simulation, time,
    { red_blood_cells::obstacleOverlay(experiment.obstacle) }, options, argc, argv);
}

#endif
