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
//   statistics.csv                      one row per step: time, triangles, vertices, min
//                                       angle, certified min |J|, area of each cell, and
//                                       the counts of flips, insertions, deletions and
//                                       smoothings
//
// Usage: RedBloodCells [output-folder] [end-time] [frame-every]
//   defaults: output/red-blood-cells 48 5 (time in units of cell radius / speed; dt = 0.1)
#include "vtkBezmeshArrays.h"

#include "RedBloodCellsPipeline.h"
#include "RenderCurvedMesh.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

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

double fieldValue(vtkFieldData* data, const char* name, int component = 0)
{
  vtkDataArray* array = data ? data->GetArray(name) : nullptr;
  if (!array || component >= array->GetNumberOfTuples() * array->GetNumberOfComponents())
  {
    return std::nan("");
  }
  return array->GetComponent(component / array->GetNumberOfComponents(),
    component % array->GetNumberOfComponents());
}

vtkIdType fieldSize(vtkFieldData* data, const char* name)
{
  vtkDataArray* array = data ? data->GetArray(name) : nullptr;
  return array ? array->GetNumberOfTuples() * array->GetNumberOfComponents() : 0;
}

class StatisticsFile
{
public:
  StatisticsFile(const std::filesystem::path& path, int cells)
    : Out(path)
  {
    if (!this->Out)
    {
      fail("could not write " + path.string());
    }
    this->Out << "step,time,triangles,vertices,min_angle_deg,min_jacobian";
    for (int k = 0; k < cells; ++k)
    {
      this->Out << ",area_cell_" << k;
    }
    this->Out << ",flips,insertions,deletions,smoothings,sub_steps,refused_flips,"
                 "refused_insertions,boundary_residual";
    for (int k = 0; k < cells; ++k)
    {
      this->Out << ",markers_cell_" << k;
    }
    this->Out << "\n" << std::setprecision(10);
  }

  void add(vtkFieldData* data)
  {
    this->Out << fieldValue(data, vtkBezmeshArrays::Step) << ","
              << fieldValue(data, vtkBezmeshArrays::Time) << ","
              << fieldValue(data, vtkBezmeshArrays::NumberOfTriangles) << ","
              << fieldValue(data, vtkBezmeshArrays::NumberOfVertices) << ","
              << fieldValue(data, vtkBezmeshArrays::MinimumAngle) * 180.0 / Pi << ","
              << fieldValue(data, vtkBezmeshArrays::MinimumJacobian);
    const vtkIdType cells = fieldSize(data, vtkBezmeshArrays::ObjectAreas);
    for (vtkIdType k = 0; k < cells; ++k)
    {
      this->Out << "," << fieldValue(data, vtkBezmeshArrays::ObjectAreas, static_cast<int>(k));
    }
    const double insertions = fieldValue(data, vtkBezmeshArrays::Circumcentres) +
      fieldValue(data, vtkBezmeshArrays::BoundarySplits);
    this->Out << "," << fieldValue(data, vtkBezmeshArrays::Flips) << "," << insertions << ","
              << fieldValue(data, vtkBezmeshArrays::Deletions) << ","
              << fieldValue(data, vtkBezmeshArrays::Smoothings) << ","
              << fieldValue(data, vtkBezmeshArrays::SubSteps) << ","
              << fieldValue(data, vtkBezmeshArrays::RefusedFlips) << ","
              << fieldValue(data, vtkBezmeshArrays::RefusedInsertions) << ","
              << fieldValue(data, vtkBezmeshArrays::BoundaryResidual);
    for (vtkIdType k = 0; k < fieldSize(data, vtkBezmeshArrays::ObjectMarkers); ++k)
    {
      this->Out << "," << fieldValue(data, vtkBezmeshArrays::ObjectMarkers, static_cast<int>(k));
    }
    this->Out << "\n";
  }

private:
  std::ofstream Out;
};

// A ParaView data collection: one DataSet per frame, with its time.
void writeSeries(const std::filesystem::path& path,
  const std::vector<std::pair<double, std::string>>& frames)
{
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  out << std::setprecision(17);
  for (const auto& [time, file] : frames)
  {
    out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file
        << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  if (!out)
  {
    fail("could not write " + path.string());
  }
}

void writeFrame(vtkUnstructuredGrid* grid, const std::filesystem::path& path)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  if (writer->Write() == 0)
  {
    fail("could not write " + path.string());
  }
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
  StatisticsFile statistics(out / "statistics.csv", Columns * Rows);
  std::vector<std::pair<double, std::string>> frames;
  const std::vector<int> snapshots = { 0, steps / 3, (2 * steps) / 3, steps };
  std::cout << "Carrying " << Columns * Rows << " red blood cells past a cylinder of radius "
            << ObstacleRadius << " um: " << steps << " steps of " << TimeStep << "\n";
  for (int k = 0; k <= steps; ++k)
  {
    const double time = k == steps ? steps * TimeStep : k * TimeStep;
    simulation->UpdateTimeStep(time);
    vtkUnstructuredGrid* grid = simulation->GetOutput();
    if (grid->GetNumberOfCells() == 0)
    {
      writeSeries(out / "cells.pvd", frames);
      fail("the simulation failed at t = " + std::to_string(time) +
        " (see the error above); the frames so far are in " + out.string());
    }
    if (k > 0)
    {
      statistics.add(grid->GetFieldData());
    }
    if (k % frameEvery == 0 || k == steps)
    {
      char name[64];
      std::snprintf(name, sizeof(name), "frames/cells_%04d.vtu", k);
      writeFrame(grid, out / name);
      frames.emplace_back(time, name);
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
                << " triangles, min angle " << std::setprecision(3)
                << fieldValue(grid->GetFieldData(), vtkBezmeshArrays::MinimumAngle) * 180.0 / Pi
                << " deg" << std::setprecision(6) << "\n";
    }
  }
  writeSeries(out / "cells.pvd", frames);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << (out / "cells.pvd").string() << " (" << frames.size()
            << " frames) and " << (out / "statistics.csv").string() << " in " << seconds
            << " s\nDone: every step certified valid.\n";
  return EXIT_SUCCESS;
}
