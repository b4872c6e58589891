// SPDX-License-Identifier: BSD-3-Clause
#include "Setup.h"

#include "Failure.h"
#include "Files.h"

#include "Geometry/BoundaryFile.h"
#include "Geometry/Shapes.h"
#include "Operations/TriangulationDemand.h"

#include "vtkBezmeshFlowSeries.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

namespace bezmesh_cli
{
using bezmesh_outputs::exists;

// --- Boundary ---------------------------------------------------------------------------
namespace
{
constexpr double Pi = 3.14159265358979323846;

bezmesh::BoundaryLoop builtInLoop(const Values& values, const std::string& shape)
{
  const int n = static_cast<int>(integer(values, "control-points"));
  if (shape == "circle")
  {
    return bezmesh::BoundaryLoop{ { bezmesh::circleSpline(
      bezmesh::Point2::Zero(), number(values, "circle-radius"), n) } };
  }
  if (shape == "ellipse")
  {
    const bezmesh::Point2 axes = pair(values, "semi-axes");
    return bezmesh::BoundaryLoop{ { bezmesh::ellipseSpline(
      bezmesh::Point2::Zero(), axes.x(), axes.y(), 0.0, n) } };
  }
  if (shape == "cell")
  {
    bezmesh::RedBloodCellOptions options;
    options.controlPoints = n;
    const std::string& knots = values.at("cell-knots");
    if (knots != "uniform" && knots != "equal-error")
    {
      throw Failure("--cell-knots: unknown kind '" + knots + "' (uniform or equal-error)", 2);
    }
    options.knots = knots == "equal-error" ? bezmesh::RedBloodCellKnots::EqualError
                                           : bezmesh::RedBloodCellKnots::UniformInPhi;
    const bezmesh::RedBloodCellFit fit = bezmesh::redBloodCell(options);
    if (!fit.spline)
    {
      throw Failure("--shape cell: " + fit.status.message());
    }
    return bezmesh::BoundaryLoop{ { *fit.spline } };
  }
  if (shape == "rectangle")
  {
    const bezmesh::Point2 box = pair(values, "box");
    const bezmesh::Point2 pieces = pair(values, "pieces");
    if (pieces.x() != std::floor(pieces.x()) || pieces.y() != std::floor(pieces.y()))
    {
      throw Failure("--pieces: whole numbers wanted", 2);
    }
    return bezmesh::rectangleLoop(-0.5 * box, 0.5 * box, static_cast<int>(pieces.x()),
      static_cast<int>(pieces.y()));
  }
  throw Failure("--shape: unknown shape '" + shape +
      "' (circle, ellipse, cell, rectangle or file=PATH)", 2);
}
} // namespace

bezmesh::Boundary makeBoundary(const Values& values)
{
  const std::string shape = values.at("shape");
  bezmesh::Placement placement;
  placement.centre = pair(values, "shape-centre");
  placement.rotation = number(values, "shape-rotation") * Pi / 180.0;
  placement.scale = number(values, "shape-scale");
  bezmesh::Boundary loops;
  if (shape.rfind("file=", 0) == 0)
  {
    const std::string path = shape.substr(5);
    if (!exists(path))
    {
      throw Failure("--shape: no such file '" + path + "'");
    }
    const bezmesh::BoundaryReadResult read = bezmesh::readBoundaryFile(path);
    if (!read.status.isOk())
    {
      throw Failure(path + ": " + read.status.message());
    }
    for (const bezmesh::BoundaryLoop& loop : read.boundary)
    {
      loops.push_back(bezmesh::placeLoop(loop, placement));
    }
  }
  else
  {
    loops.push_back(bezmesh::placeLoop(builtInLoop(values, shape), placement));
  }

  const long copies = integer(values, "copies");
  const long rows = integer(values, "rows");
  if (copies < 1 || rows < 1 || copies % rows != 0)
  {
    throw Failure("--copies must be >= 1 and a multiple of --rows (>= 1)", 2);
  }
  bezmesh::CopyLayout layout;
  layout.columns = static_cast<int>(copies / rows);
  layout.rows = static_cast<int>(rows);
  layout.spacing = pair(values, "spacing");
  layout.rotationPerCopy = number(values, "copy-rotation") * Pi / 180.0;
  layout.pivot = placement.centre;
  bezmesh::Boundary boundary;
  for (const bezmesh::BoundaryLoop& loop : loops)
  {
    for (bezmesh::BoundaryLoop& copy : bezmesh::copyLoop(loop, layout))
    {
      boundary.push_back(std::move(copy));
    }
  }
  const bezmesh::Status checked = bezmesh::checkBoundary(boundary);
  if (!checked.isOk())
  {
    throw Failure("the boundary is not valid: " + checked.message());
  }
  return boundary;
}

bezmesh::TriangulationSettings triangulationSettings(const Values& values)
{
  bezmesh::TriangulationSettings settings;
  settings.refinement.minAngle = number(values, "min-angle");
  settings.refinement.maxSize = number(values, "max-size");
  settings.refinement.maxBoundaryTurn = number(values, "max-boundary-turn");
  const long insertions = integer(values, "triangulation-insertions");
  constexpr long perInsertion = bezmesh::RefinementSettings::IterationsPerInsertion;
  if (insertions < 1 || insertions > std::numeric_limits<long>::max() / perInsertion)
  {
    throw Failure("--triangulation-insertions must be >= 1", 2);
  }
  settings.refinement.setInsertionBudget(insertions);
  return settings;
}

// A size bound that needs more vertices than the first triangulation may insert is a usage
// error, found before meshing in time linear in the boundary's pieces instead of after the
// whole budget is spent. The figures are proved lower bounds
// (Operations/TriangulationDemand.h), so a triangulation that could meet the bound is never
// refused; a boundary the triangulation refuses anyway is left to it.
void requireSizeBoundWithinBudget(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings)
{
  const bezmesh::TriangulationDemand demand = bezmesh::triangulationDemand(boundary, settings);
  if (!demand.status.isOk() || !demand.exceedsInsertionBudget)
  {
    return;
  }
  char message[512];
  std::snprintf(message, sizeof message,
    "--max-size %s needs at least %.3g triangles (meshed area %.6g, at most %.3g per "
    "triangle) and %.3g vertex insertions, more than --triangulation-insertions %ld; raise "
    "--max-size or --triangulation-insertions",
    readable(settings.refinement.maxSize).c_str(), demand.fewestTriangles, demand.meshedArea,
    std::sqrt(3.0) / 4.0 * settings.refinement.maxSize * settings.refinement.maxSize,
    demand.fewestInsertions, settings.refinement.maxInsertions);
  throw Failure(message, 2);
}

bezmesh::CurvedMesh triangulateBoundary(
  const bezmesh::Boundary& boundary, const bezmesh::TriangulationSettings& settings)
{
  bezmesh::TriangulationResult result = bezmesh::triangulate(boundary, settings);
  const bool budgetHit = result.status.code() == bezmesh::StatusCode::BudgetExhausted;
  const std::string remedy = budgetHit ? " (raise --triangulation-insertions)" : "";
  if (result.mesh.triangleCount() == 0)
  {
    throw Failure("triangulation failed: " + result.status.message() + remedy);
  }
  if (budgetHit)
  {
    // A valid mesh, coarser than asked: the simulation can run on it, the user must know.
    std::cerr << "bezmesh: warning: " << result.status.message()
              << "; the first mesh may not meet --min-angle and --max-size everywhere" << remedy
              << "\n";
  }
  return std::move(result.mesh);
}

// A run ends at or after its start: t = 0, or the frame's time with --restart.
void requireEndNotBeforeStart(double endTime, double startTime, const std::string& restart)
{
  if (endTime >= startTime)
  {
    return;
  }
  throw Failure("--end-time " + readable(endTime) + " is before the start time " +
      readable(startTime) + (restart.empty() ? "" : " of the frame '" + restart + "'"),
    2);
}

// --- Flow -------------------------------------------------------------------------------
namespace
{
int flowType(const std::string& name)
{
  const std::map<std::string, int> types = { { "uniform", vtkBezmeshFlowTypes::UNIFORM },
    { "rotation", vtkBezmeshFlowTypes::RIGID_ROTATION }, { "shear", vtkBezmeshFlowTypes::SHEAR },
    { "cylinder", vtkBezmeshFlowTypes::CYLINDER_FLOW },
    { "channel", vtkBezmeshFlowTypes::CHANNEL_CYLINDER_FLOW },
    { "vortex", vtkBezmeshFlowTypes::REVERSED_VORTEX }, { "formula", vtkBezmeshFlowTypes::FORMULA },
    { "dataset", vtkBezmeshFlowTypes::DATA_SET } };
  const auto found = types.find(name);
  if (found == types.end())
  {
    throw Failure("--flow: unknown flow '" + name +
        "' (uniform, rotation, shear, cylinder, channel, vortex, formula, dataset)", 2);
  }
  return found->second;
}
} // namespace

vtkBezmeshFlow::Parameters flowParameters(const Values& values)
{
  vtkBezmeshFlow::Parameters p;
  p.FlowType = flowType(values.at("flow"));
  const bezmesh::Point2 velocity = pair(values, "velocity");
  p.Velocity[0] = velocity.x();
  p.Velocity[1] = velocity.y();
  p.Omega = number(values, "omega");
  const bezmesh::Point2 centre = pair(values, "centre");
  p.Center[0] = centre.x();
  p.Center[1] = centre.y();
  p.ShearRate = number(values, "rate");
  p.FreeStreamSpeed = number(values, "speed");
  p.CylinderRadius = number(values, "radius");
  p.ChannelHalfWidth = number(values, "half-width");
  p.NumberOfImages = static_cast<int>(integer(values, "images"));
  p.VortexPeriod = number(values, "period");
  p.UFormula = values.at("u");
  p.VFormula = values.at("v");
  p.VectorArrayName = values.at("vectors");
  const std::string integrator = values.at("integrator");
  if (integrator != "rk4" && integrator != "adaptive")
  {
    throw Failure("--integrator: '" + integrator + "' is not rk4 or adaptive", 2);
  }
  p.Integrator = integrator == "adaptive" ? vtkBezmeshFlowTypes::ADAPTIVE : vtkBezmeshFlowTypes::RK4;
  p.AdaptiveTolerance = number(values, "tolerance");
  p.MaximumSubSteps = static_cast<int>(integer(values, "max-sub-steps"));
  return p;
}

// The flow of --flow dataset, defined over the run [startTime, endTime]: --dataset FILE is
// a dataset (steady), a .pvd or a file pattern (a time series; see vtkBezmeshFlowSeries).
std::unique_ptr<bezmesh::VelocityField> datasetFlow(
  const Values& values, const vtkBezmeshFlow::Parameters& flow, double startTime, double endTime)
{
  const std::string& path = values.at("dataset");
  if (path.empty())
  {
    throw Failure("--flow dataset needs --dataset FILE", 2);
  }
  std::vector<double> times;
  if (!values.at("dataset-times").empty())
  {
    const bezmesh::Point2 t0dt = pair(values, "dataset-times");
    times = { t0dt.x(), t0dt.y() };
  }
  std::string error;
  std::unique_ptr<vtkBezmeshFlowSeries> series =
    vtkBezmeshFlowSeries::FromFile(path, times, flow.VectorArrayName, error);
  if (series)
  {
    error = series->CheckTimes(startTime, endTime);
  }
  if (!error.empty())
  {
    throw Failure("--dataset '" + path + "': " + error);
  }
  return series;
}

// --- Simulation settings ----------------------------------------------------------------
bezmesh::SimulationSettings simulationSettings(const Values& values, const vtkBezmeshFlow::Parameters& flow)
{
  bezmesh::SimulationSettings s;
  s.dt = number(values, "dt");
  s.advection = vtkBezmeshFlow::AdvectionOptions(flow);
  s.coarsenEvery = static_cast<int>(integer(values, "coarsen-every"));
  s.maintainBetweenSubSteps = flag(values, "sub-step-maintenance");
  s.detectCollisions = flag(values, "collisions");
  s.checkEveryStep = flag(values, "check");
  s.parallelFor = vtkBezmeshFlow::SMPParallelFor();
  bezmesh::MaintenanceSettings& m = s.maintenance;
  m.minAngle = number(values, "min-angle");
  m.maxSize = number(values, "max-size");
  m.maxBoundaryTurn = number(values, "max-boundary-turn");
  m.flip = flag(values, "flip");
  m.smooth = flag(values, "smooth");
  m.refine = flag(values, "refine");
  m.smoothing.curvatureThreshold = number(values, "smoothing-threshold");
  m.smoothing.improve = flag(values, "smoothing-improve");
  m.smoothing.maxEvaluations = static_cast<int>(integer(values, "smoothing-evaluations"));
  m.smoothing.positionTolerance = number(values, "smoothing-tolerance");
  m.smoothing.maxBacktracks = static_cast<int>(integer(values, "smoothing-backtracks"));
  m.smoothing.validity.maxSubTriangles = static_cast<int>(integer(values, "subdivision-budget"));
  m.maxFlips = integer(values, "max-flips");
  m.maxInsertions = integer(values, "max-insertions");
  m.coarsening.spacingScale = number(values, "coarsening-scale");
  m.coarsening.grading = number(values, "coarsening-grading");
  m.coarsening.maxDeletions = static_cast<int>(integer(values, "max-deletions"));
  m.boundaryTolerance = number(values, "boundary-tolerance");
  return s;
}

} // namespace bezmesh_cli
