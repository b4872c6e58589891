// SPDX-License-Identifier: BSD-3-Clause
// RedBloodCells: the paper's experiment (section 10, Figures 17-20), as a VTK pipeline.
//
// Evans-Fung red-blood-cell cross-sections upstream of a cylindrical obstacle are meshed
// with curved quadratic triangles (min logical angle 0.45 rad) and carried by the
// potential flow around the obstacle until they have wrapped around it and passed it;
// the mesh is maintained at every step (flips, smoothing, insertions) and coarsened
// every 20 steps. Only the cells are meshed, as in the paper:
//
//   vtkBSplineBoundarySource (cells) -> vtkQuadraticBezierTriangulator
//     -> vtkBezierMeshSimulation (requested at every step's time: it steps on from its cache)
//
// Output folder:
//   cells.pvd + frames/cells_NNNN.vtu   the time series (open cells.pvd in ParaView, Play)
//   cells_tNN.png                       snapshots at 0, 1/3, 2/3 and the end of the run
//   statistics.csv                      one row per step from step 0: time, triangles,
//                                       vertices, min angle, certified min |J|, area of
//                                       each cell, the counts of flips, insertions,
//                                       deletions and smoothings (bezmesh's stats.csv
//                                       columns, Apps/Outputs/StatisticsTable.h)
// At the end it prints the largest relative change of a cell's area since t = 0 (the flow
// is area-preserving: what changes is the tracking's error) and the smallest angle after
// any step.
// The series, frames and statistics are written by the run-folder outputs that bezmesh
// uses (Apps/Outputs/RunOutputs.h): a run killed at any instant leaves them whole and in
// agreement (the snapshots are written in place).
//
// Usage: RedBloodCells [output-folder] [end-time] [frame-every]
//   defaults: output/red-blood-cells 48 5 (time in units of cell radius / speed; dt = 0.1)
#include "RedBloodCellsPipeline.h"
#include "RenderCurvedMesh.h"
#include "RunOutputs.h"

#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using red_blood_cells::Columns;
using red_blood_cells::ObstacleRadius;
using red_blood_cells::Rows;
using red_blood_cells::TimeStep;

const char* usage = "Usage: RedBloodCells [output-folder] [end-time] [frame-every]\n"
                    "  defaults: output/red-blood-cells 48 5\n";

[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "RedBloodCells: " << message << "\n";
  std::exit(EXIT_FAILURE);
}

double positiveNumber(const char* text, const char* what)
{
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value <= 0.0)
  {
    fail(std::string(what) + " must be a positive number, got '" + text + "'\n" + usage);
  }
  return value;
}

void writeSnapshot(vtkUnstructuredGrid* grid, vtkPolyData* obstacle, double time,
  const std::filesystem::path& path)
{
  bezmesh_examples::PictureOptions picture = red_blood_cells::snapshotOptions();
  std::ostringstream title;
  title << "t = " << std::fixed << std::setprecision(1) << time << ": " << Columns * Rows
        << " red blood cells, " << grid->GetNumberOfCells() << " curved triangles";
  picture.title = title.str();
  if (!bezmesh_examples::writeMeshPicture(
        grid, { red_blood_cells::obstacleOverlay(obstacle) }, picture, path.string()))
  {
    fail("could not write " + path.string());
  }
  std::cout << "Wrote " << path.string() << "\n";
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
  {
    std::cout << usage
              << "Carries Evans-Fung red blood cells past a cylinder (the paper's experiment)\n"
                 "and writes cells.pvd, frames/*.vtu, cells_t*.png and statistics.csv.\n";
    return EXIT_SUCCESS;
  }
  const std::filesystem::path out = argc > 1 ? argv[1] : "output/red-blood-cells";
  const double endTime = argc > 2 ? positiveNumber(argv[2], "the end time") : 48.0;
  const int frameEvery =
    argc > 3 ? static_cast<int>(positiveNumber(argv[3], "the frame interval")) : 5;
  const int steps = static_cast<int>(std::ceil(endTime / TimeStep - 1e-9));
  std::filesystem::create_directories(out / "frames");
  const auto start = std::chrono::steady_clock::now();

  red_blood_cells::Experiment experiment(steps);
  vtkBezierMeshSimulation* simulation = experiment.simulation;
  vtkPolyData* obstacle = experiment.obstacle;
  bezmesh_outputs::RunLayout layout;
  layout.directory = out.string();
  layout.seriesFile = "cells.pvd";
  layout.statisticsFile = "statistics.csv";
  layout.framePrefix = "frames/cells_";
  layout.frameDigits = 4;
  bezmesh_outputs::RunOutputs outputs(layout, Columns * Rows);
  int frames = 0;
  std::vector<double> startAreas;
  struct
  {
    double change = 0.0;
    int cell = 0;
    int step = 0;
  } largestAreaChange;
  double smallestAngle = 180.0;
  const std::vector<int> snapshots = { 0, steps / 3, (2 * steps) / 3, steps };
  std::cout << "Carrying " << Columns * Rows << " red blood cells past a cylinder of radius "
            << ObstacleRadius << " um: " << steps << " steps of " << TimeStep << "\n";
  try
  {
    outputs.start();
    for (int k = 0; k <= steps; ++k)
    {
      const double time = k == steps ? steps * TimeStep : k * TimeStep;
      simulation->UpdateTimeStep(time);
      vtkUnstructuredGrid* grid = simulation->GetOutput();
      if (grid->GetNumberOfCells() == 0)
      {
        fail("the simulation failed at t = " + std::to_string(time) +
          " (see the error above); the frames so far are in " + out.string());
      }
      const bezmesh_outputs::StatisticsRow row =
        bezmesh_outputs::statisticsRow(grid->GetFieldData());
      outputs.addRow(row);
      if (k == 0)
      {
        startAreas = row.objectAreas;
      }
      for (std::size_t cell = 0; cell < startAreas.size() && cell < row.objectAreas.size(); ++cell)
      {
        const double change =
          std::abs(row.objectAreas[cell] - startAreas[cell]) / std::abs(startAreas[cell]);
        if (!(change <= largestAreaChange.change)) // NaN counts as the largest
        {
          largestAreaChange = { change, static_cast<int>(cell), k };
        }
      }
      smallestAngle = std::min(smallestAngle, row.minAngleDegrees);
      if (k % frameEvery == 0 || k == steps)
      {
        outputs.addFrame(grid, time, k);
        ++frames;
      }
      for (std::size_t s = 0; s < snapshots.size(); ++s)
      {
        if (snapshots[s] == k)
        {
          char name[32];
          std::snprintf(name, sizeof(name), "cells_t%d.png", static_cast<int>(s));
          writeSnapshot(grid, obstacle, time, out / name);
        }
      }
      if (k > 0 && (k % std::max(1, steps / 10) == 0 || k == steps))
      {
        std::cout << "  t = " << std::setw(5) << std::fixed << std::setprecision(1) << time
                  << std::defaultfloat << ": " << grid->GetNumberOfCells()
                  << " triangles, min angle " << std::setprecision(3) << row.minAngleDegrees
                  << " deg" << std::setprecision(6) << "\n";
      }
    }
  }
  catch (const bezmesh_outputs::OutputError& error)
  {
    fail(error.what());
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << (out / "cells.pvd").string() << " (" << frames
            << " frames) and " << (out / "statistics.csv").string() << " in " << seconds
            << " s\nLargest change of a cell's area since t = 0: " << std::setprecision(3)
            << largestAreaChange.change << " (relative; cell " << largestAreaChange.cell
            << ", step " << largestAreaChange.step << ")\nSmallest angle after any step: "
            << std::setprecision(10) << smallestAngle
            << " deg\nDone: every step certified valid.\n";
  return EXIT_SUCCESS;
}
