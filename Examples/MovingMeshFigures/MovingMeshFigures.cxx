// SPDX-License-Identifier: BSD-3-Clause
// MovingMeshFigures: the moving mesh's figures for the record. Each case carries a
// curved mesh through a flow with the default maintenance (min angle 0.45 rad, coarsening
// every 10 steps) and prints what a reader compares: triangles at the start, the middle
// and the end, the smallest logical angle and certified det J over the run, the area
// error, the operation counts, and the wall time per step per 1000 triangles.
//
//   rotation  a red blood cell turned once about an off-centre point (1500 RK4 steps)
//   shear     a disc in simple shear to t = 3
//   vortex    LeVeque's reversed single vortex, T = 8: a disc of radius 0.15 at (0.5, 0.75)
//             is wound into a spiral until T/2 and unwound by T; the max radial error of
//             the boundary at T measures the whole round trip
//   cylinder  six Evans-Fung cells carried past a cylinder in the potential flow around
//             it, until they have wrapped around it (the paper's section 10)
//
// Usage: MovingMeshFigures [case ...]   (default: all). Exits non-zero if a run fails.
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
using namespace bezmesh;
constexpr double Pi = 3.14159265358979323846;

struct Figures
{
  std::string name;
  int steps = 0;
  int trianglesStart = 0;
  int trianglesMiddle = 0;
  int trianglesEnd = 0;
  int trianglesMax = 0;
  double minAngle = Pi;
  double minJacobian = std::numeric_limits<double>::infinity();
  double areaError = 0.0; // relative, end against start
  double shapeError = std::nan(""); // case-specific (vortex: max radial error at T)
  long flips = 0;
  long insertions = 0;
  long deletions = 0;
  long smoothings = 0;
  double microsecondsPerStepPer1000 = 0.0;
  std::string status = "ok";
};

CurvedMesh triangulated(const Boundary& boundary, double maxSize)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(boundary, settings);
  if (!result.status.isOk())
  {
    std::fprintf(stderr, "MovingMeshFigures: triangulation failed: %s\n",
      result.status.message().c_str());
    std::exit(EXIT_FAILURE);
  }
  return std::move(result.mesh);
}

QuadraticBSpline fittedCell(double scale, const Point2& centre)
{
  RedBloodCellOptions options;
  options.placement.scale = scale;
  options.placement.centre = centre;
  const RedBloodCellFit fit = redBloodCell(options);
  if (!fit.status.isOk())
  {
    std::fprintf(stderr, "MovingMeshFigures: the Evans-Fung fit failed: %s\n",
      fit.status.message().c_str());
    std::exit(EXIT_FAILURE);
  }
  return *fit.spline;
}

// Runs the simulation to endTime, collecting the figures (the middle count at endTime / 2).
Figures run(const std::string& name, CurvedMesh mesh, const VelocityField& field,
  const SimulationSettings& settings, double endTime,
  const std::function<double(const CurvedMesh&)>& shapeError = {})
{
  Figures figures;
  figures.name = name;
  MeshSimulation simulation(std::move(mesh), settings);
  const MeshStatistics start = meshStatistics(simulation.mesh());
  figures.trianglesStart = start.triangles;
  figures.trianglesMax = start.triangles;
  double triangleSteps = 0.0;
  bool middleSeen = false;
  const auto began = std::chrono::steady_clock::now();
  const MeshSimulation::RunReport report = simulation.runTo(field, endTime,
    [&](const StepReport& step)
    {
      const MeshStatistics& s = step.statistics;
      figures.trianglesMax = std::max(figures.trianglesMax, s.triangles);
      figures.minAngle = std::min(figures.minAngle, s.minAngle);
      figures.minJacobian = std::min(figures.minJacobian, s.minJacobian);
      figures.flips += step.maintenance.flips;
      figures.insertions += step.maintenance.circumcentres + step.maintenance.boundarySplits;
      figures.deletions += step.maintenance.deletions;
      figures.smoothings += step.maintenance.smoothings;
      triangleSteps += s.triangles;
      if (!middleSeen && step.time >= 0.5 * endTime - 1e-9 * endTime)
      {
        figures.trianglesMiddle = s.triangles;
        middleSeen = true;
      }
      return true;
    });
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  figures.steps = simulation.step();
  figures.trianglesEnd = simulation.mesh().triangleCount();
  if (!report.status.isOk())
  {
    figures.status = report.status.message();
  }
  const MeshStatistics end = meshStatistics(simulation.mesh());
  figures.areaError = (end.area - start.area) / start.area;
  if (shapeError)
  {
    figures.shapeError = shapeError(simulation.mesh());
  }
  figures.microsecondsPerStepPer1000 = triangleSteps > 0 ? 1e6 * seconds / (triangleSteps / 1000.0) : 0.0;
  return figures;
}

Figures rotationCase()
{
  const CurvedMesh mesh =
    triangulated(Boundary{ BoundaryLoop{ { fittedCell(0.25, Point2(1.5, 0.5)) } } }, 0.0);
  SimulationSettings settings;
  settings.dt = 2.0 * Pi / 1500;
  return run("rotation (1 turn, RBC)", mesh, RigidRotationField(1.0, Point2(1.0, 0.0)), settings,
    2.0 * Pi);
}

Figures shearCase()
{
  const CurvedMesh mesh =
    triangulated(Boundary{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 12) } } }, 0.4);
  SimulationSettings settings;
  settings.dt = 0.05;
  return run("shear (disc, t = 3)", mesh, ShearField(1.0), settings, 3.0);
}

// Largest | |x - c| - r | over dense samples of the boundary curves.
double radialError(const CurvedMesh& mesh, const Point2& centre, double radius)
{
  double worst = 0.0;
  for (int loop = 0; loop < mesh.loopCount(); ++loop)
  {
    for (int curve = 0; curve < mesh.curveCount(loop); ++curve)
    {
      const QuadraticBSpline spline = mesh.boundaryCurve(loop, curve);
      const double u0 = spline.knots().front();
      const double u1 = spline.knots().back();
      const int samples = 4096;
      for (int k = 0; k < samples; ++k)
      {
        const double u = u0 + (u1 - u0) * k / samples;
        worst = std::max(worst, std::abs((spline.evaluate(u) - centre).norm() - radius));
      }
    }
  }
  return worst;
}

Figures vortexCase()
{
  const Point2 centre(0.5, 0.75);
  const double radius = 0.15;
  const CurvedMesh mesh =
    triangulated(Boundary{ BoundaryLoop{ { circleSpline(centre, radius, 16) } } }, 0.05);
  SimulationSettings settings;
  settings.dt = 0.01;
  return run("reversed vortex (T = 8)", mesh, ReversedVortexField(8.0), settings, 8.0,
    [&](const CurvedMesh& m) { return radialError(m, centre, radius); });
}

Figures cylinderCase()
{
  // Micrometres: a cylinder of radius 6 at the origin, cells (diameter 7.8, thickness
  // 2.6) upstream, off the stagnation streamline y = 0 (a cell across it would be torn in
  // two, which is out of scope).
  const double a = 6.0;
  Boundary cells;
  const std::vector<Point2> starts = { { -20.0, -3.0 }, { -20.0, 3.0 }, { -28.0, -7.0 },
    { -28.0, 7.0 }, { -36.0, -2.5 }, { -36.0, 2.5 } };
  for (const Point2& c : starts)
  {
    cells.push_back(BoundaryLoop{ { fittedCell(1.0, c) } });
  }
  const CurvedMesh mesh = triangulated(cells, 0.0);
  SimulationSettings settings;
  settings.dt = 0.1;
  return run("6 RBCs past a cylinder", mesh, CylinderFlowField(1.0, a), settings, 60.0);
}

void print(const std::vector<Figures>& all)
{
  std::printf("| case | steps | triangles start / T/2 / end (max) | min angle (deg) | "
              "min det J | area error | shape error | flips | insertions | deletions | "
              "smoothings | us / step / 1000 tri | status |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Figures& f : all)
  {
    std::printf("| %s | %d | %d / %d / %d (%d) | %.2f | %.3g | %.2e | %.3g | %ld | %ld | %ld | "
                "%ld | %.0f | %s |\n",
      f.name.c_str(), f.steps, f.trianglesStart, f.trianglesMiddle, f.trianglesEnd,
      f.trianglesMax, f.minAngle * 180.0 / Pi, f.minJacobian, f.areaError, f.shapeError,
      f.flips, f.insertions, f.deletions, f.smoothings, f.microsecondsPerStepPer1000,
      f.status.c_str());
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const std::vector<std::pair<std::string, std::function<Figures()>>> cases = {
    { "rotation", rotationCase }, { "shear", shearCase }, { "vortex", vortexCase },
    { "cylinder", cylinderCase } };
  std::vector<std::string> wanted(argv + 1, argv + argc);
  std::vector<Figures> all;
  for (const auto& [name, make] : cases)
  {
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), name) != wanted.end())
    {
      std::fprintf(stderr, "MovingMeshFigures: running %s...\n", name.c_str());
      all.push_back(make());
    }
  }
  print(all);
  for (const Figures& f : all)
  {
    if (f.status != "ok")
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
