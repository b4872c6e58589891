// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkRemesh: one Bezmesh simulation step against what a user would do without
// Bezmesh, remeshing every time step from scratch with a high-order mesher (Gmsh at element
// order 2), for the same shapes at the same number of triangles, side by side.
//
// Cases (arguments: triangles wanted, threads):
//   RedBloodCells  Evans-Fung cells (redBloodCell, 24 de Boor points, triangulated with the
//                  defaults: min angle 0.45 rad, no size bound) copied on the experiment's
//                  grid (Examples/RedBloodCells: spacing 10 x 5.5 um), as many as give the
//                  wanted count, carried by potential flow past a cylinder half a radius
//                  downstream of the block. The experiment's flow (U = 1, a = 6 for a block
//                  of 4 rows, 22 um) is scaled with the block: a = 6/22 of its height and
//                  U = a / 6, so the velocity gradients (U / a) are the experiment's at
//                  every size and dt = 0.1 is its step.
//   Disc           one disc of radius 1 (circleSpline, 64 de Boor points) triangulated with
//                  a size bound h chosen for the wanted count; a shear of rate 1 with
//                  dt = 1/60, the strain per step of the cells' flow (U / a dt). The
//                  maintenance keeps the same size bound h, as a user holding a resolution
//                  would, and coarsening spaces by the mesh's own edges (grading 0: the
//                  default grading would thin the middle and refinement fill it again).
// Everything else is the default SimulationSettings (maintenance, collision detection,
// the mesh check after every step, coarsening every 10 steps). The timed steps are steps
// 1.., so no coarsening falls in them; one coarsening step is timed after them, from the
// mesh they leave, and Bezmesh's cost is amortized over the period (9 plain steps and
// one coarsening step).
//
// Each iteration times, separately:
//   Bezmesh  one MeshSimulation::advance (advect, maintain, checks);
//   Gmsh     a remesh from scratch of the boundary that step left (mesh.boundary()):
//            the geometry (every loop an OpenCASCADE periodic B-spline of degree 2 through
//            its de Boor points with its knots, i.e. exactly our curve, one plane surface
//            per loop), generate(2) and setOrder(2) (what generate(2) does by itself at
//            Mesh.ElementOrder = 2; Gmsh's defaults otherwise, Frontal-Delaunay, but see
//            configureGmsh), at a uniform mesh size calibrated once, before the timed
//            loop, on about 16 of the loops, so that Gmsh's count matches ours after the
//            warm-up step (within 3%). Taking the boundary out of
//            our mesh is not timed (a user without Bezmesh would have it from their own
//            advection). Gmsh's results are checked once: only 6-node triangles, and every
//            curve node (mid-edge ones included) on our curve to 1e-9.
//            Gmsh's surface meshing slows down as the boundary B-spline gets more poles, and
//            our curves have a knot at every boundary vertex (poles_per_loop): the cells
//            carry 28 instead of their 24, but the disc hundreds instead of its 64, so its
//            Gmsh time is larger than for a user's own 64-pole spline.
// The benchmark's time is the Bezmesh step (manual time); the counters give both sides:
//   triangles, gmsh_triangles           mean counts over the iterations (equal within ~10%)
//   loops                               objects (boundary loops)
//   bezmesh_ms_per_step, gmsh_ms_per_remesh, and Gmsh's parts: gmsh_ms_geometry,
//   gmsh_ms_curves, gmsh_ms_surfaces, gmsh_ms_order
//   bezmesh_ms_per_1000_triangles       amortized over the coarsening period, from
//   bezmesh_plain_step_ms_per_1000_triangles and
//   bezmesh_coarsening_step_ms_per_1000_triangles
//   gmsh_ms_per_1000_triangles
//   speedup_vs_gmsh                     Gmsh's time per triangle over ours (at near-equal
//                                       counts this is the ratio of the times; per
//                                       triangle, the few % of count mismatch cancel)
//   gmsh_threads, bezmesh_threads       threads each side used (Bezmesh: its objects in
//                                       parallel through threadedFor; one disc is one object)
// BEZMESH_BENCH_QUICK=1 in the environment skips the 1e5-triangle cases; BEZMESH_BENCH_LARGE=1
// adds 1e6 (Gmsh takes minutes a remesh there; Benchmarks/RESULTS.md has the figures).
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"
#include "Simulation/VelocityField.h"

#include <benchmark/benchmark.h>
#include <gmsh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace bezmesh;
using Clock = std::chrono::steady_clock;
constexpr double Pi = 3.14159265358979323846;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// --- The cases -----------------------------------------------------------------------------

// A triangulated start and the flow that carries it.
struct Scenario
{
  CurvedMesh mesh;
  std::unique_ptr<VelocityField> flow;
  SimulationSettings settings;
};

CurvedMesh triangulated(const Boundary& boundary, double maxSize = 0.0)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(boundary, settings);
  if (!result.status.isOk())
  {
    throw std::runtime_error("triangulate: " + result.status.message());
  }
  return std::move(result.mesh);
}

// The experiment's cell, grid spacing and obstacle (Examples/RedBloodCells).
const Point2 cellSpacing(10.0, 5.5);
constexpr int experimentRows = 4;
constexpr double experimentRadius = 6.0;

BoundaryLoop experimentCell()
{
  const RedBloodCellFit fit = redBloodCell();
  if (!fit.spline)
  {
    throw std::runtime_error("redBloodCell: " + fit.status.message());
  }
  return BoundaryLoop{ { *fit.spline } };
}

// Rows and columns of a block of about `cells` cells that is about as high as it is wide.
CopyLayout cellBlock(int cells)
{
  CopyLayout layout;
  layout.rows = std::max(1, static_cast<int>(std::lround(
                              std::sqrt(cells * cellSpacing.x() / cellSpacing.y()))));
  layout.columns = std::max(1, static_cast<int>(std::lround(double(cells) / layout.rows)));
  layout.spacing = cellSpacing;
  return layout;
}

Scenario redBloodCells(int wantedTriangles)
{
  const BoundaryLoop cell = experimentCell();
  // Every copy is meshed alike, so one cell tells how many copies the count needs.
  const int perCell = triangulated(Boundary{ cell }).triangleCount();
  const CopyLayout layout = cellBlock(std::max(1, wantedTriangles / perCell));
  Scenario scenario;
  scenario.mesh = triangulated(copyLoop(cell, layout));

  // The experiment's flow scaled with the block (see the file comment), the cylinder half
  // a radius downstream of the block's last column, level with its middle.
  const double cellHalfWidth = RedBloodCellOptions().shape.R0;
  const double blockHeight = layout.rows * cellSpacing.y();
  const double radius = experimentRadius * blockHeight / (experimentRows * cellSpacing.y());
  const double lastColumn = (layout.columns - 1) * cellSpacing.x() + cellHalfWidth;
  const Point2 centre(lastColumn + 1.5 * radius, 0.5 * (layout.rows - 1) * cellSpacing.y());
  scenario.flow = std::make_unique<CylinderFlowField>(radius / 6.0, radius, centre);
  scenario.settings.dt = 0.1;
  return scenario;
}

Scenario disc(int wantedTriangles)
{
  const Boundary boundary{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 64) } } };
  // The count goes as 1 / h^2: a coarse trial (a sixteenth of the count) gives the constant.
  const double trialSize = std::sqrt(16.0 * Pi / wantedTriangles);
  const int trialCount = triangulated(boundary, trialSize).triangleCount();
  const double size = trialSize * std::sqrt(double(trialCount) / wantedTriangles);
  Scenario scenario;
  scenario.mesh = triangulated(boundary, size);
  scenario.flow = std::make_unique<ShearField>(1.0);
  scenario.settings.dt = 1.0 / 60.0;
  scenario.settings.maintenance.maxSize = size;
  scenario.settings.maintenance.coarsening.grading = 0.0;
  return scenario;
}

// --- Gmsh ---------------------------------------------------------------------------------

// Gmsh's settings for every remesh: quiet (its warnings and errors logged, for
// gmshTrouble), and curves meshed with a looser integration of the size field
// (Mesh.LcIntegrationPrecision 1e-5 rather than the default 1e-9: the same curve nodes to
// the eye and the same counts at a small fraction of the cost, so that Gmsh's default does
// not inflate the comparison). Gmsh 4.8's logger is not thread-safe: at its default
// verbosity the curves meshed on 2 threads log an Info line each, and concurrent lines
// corrupt the logger's vector of strings (a double free, from meshGEdge in an OpenMP
// region). Verbosity 2 keeps warnings and errors only.
void configureGmsh()
{
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 2);
  gmsh::option::setNumber("Mesh.LcIntegrationPrecision", 1e-5);
  gmsh::logger::start();
}

// Gmsh's last warning or error since the last call, or "no message" (the log is emptied).
std::string gmshTrouble()
{
  std::vector<std::string> log;
  gmsh::logger::get(log);
  gmsh::logger::stop();
  gmsh::logger::start();
  for (auto line = log.rbegin(); line != log.rend(); ++line)
  {
    if (line->rfind("Warning", 0) == 0 || line->rfind("Error", 0) == 0)
    {
      return *line;
    }
  }
  return "no message";
}

void useGmshThreads(int threads)
{
  gmsh::option::setNumber("General.NumThreads", threads);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", threads);
}

// A closed quadratic B-spline as an OpenCASCADE periodic B-spline of degree 2 with the same
// knots (multiplicity 1): the same curve. Gmsh makes the curve periodic when the first and
// last point tags are equal, and OCC's span [u_0, u_1] is weighted by its poles 1..3, so
// the poles start at d_{n-1} (checkGmshMeshesOurCurve confirms it to rounding).
int addGmshCurve(const QuadraticBSpline& curve)
{
  if (!curve.isClosed())
  {
    throw std::runtime_error("the Gmsh remesh takes closed loops only");
  }
  const int n = curve.deBoorPointCount();
  std::vector<int> poles;
  poles.reserve(n + 1);
  for (int k = 0; k < n; ++k)
  {
    const Point2& p = curve.deBoorPoint((k + n - 1) % n);
    poles.push_back(gmsh::model::occ::addPoint(p.x(), p.y(), 0.0));
  }
  poles.push_back(poles.front());
  return gmsh::model::occ::addBSpline(poles, -1, 2, {}, curve.knots(), std::vector<int>(n + 1, 1));
}

// One plane surface per loop (the cases have no holes). Returns the curve tags.
std::vector<int> buildGmshGeometry(const Boundary& boundary)
{
  gmsh::model::add("remesh");
  std::vector<int> curves;
  for (const BoundaryLoop& loop : boundary)
  {
    if (loop.curves.size() != 1)
    {
      throw std::runtime_error("the Gmsh remesh takes loops of one closed curve only");
    }
    curves.push_back(addGmshCurve(loop.curves.front()));
    gmsh::model::occ::addPlaneSurface({ gmsh::model::occ::addCurveLoop({ curves.back() }) });
  }
  gmsh::model::occ::synchronize();
  return curves;
}

// Seconds of each part of a Gmsh remesh from scratch.
struct RemeshTimes
{
  double geometry = 0.0; // OpenCASCADE points, curves, loops, surfaces, synchronize
  double curves = 0.0;   // generate(1)
  double surfaces = 0.0; // generate(2) after generate(1): the surfaces only
  double order = 0.0;    // setOrder(2): mid-edge nodes, on the curves at the boundary
  double total() const { return geometry + curves + surfaces + order; }
  void add(const RemeshTimes& other)
  {
    geometry += other.geometry;
    curves += other.curves;
    surfaces += other.surfaces;
    order += other.order;
  }
};

// The remesh a user without Bezmesh would run every step: the geometry, generate(2) (split
// into its curve and surface parts, to show where the time goes) and setOrder(2). The mesh
// is left in Gmsh's current model.
RemeshTimes remeshFromScratch(const Boundary& boundary)
{
  RemeshTimes times;
  Clock::time_point start = Clock::now();
  buildGmshGeometry(boundary);
  times.geometry = secondsSince(start);
  start = Clock::now();
  gmsh::model::mesh::generate(1);
  times.curves = secondsSince(start);
  start = Clock::now();
  gmsh::model::mesh::generate(2);
  times.surfaces = secondsSince(start);
  start = Clock::now();
  gmsh::model::mesh::setOrder(2);
  times.order = secondsSince(start);
  return times;
}

void meshAtOrderTwo()
{
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(2);
}

// Triangles of the current mesh; throws unless every 2D element is a 6-node triangle
// (Gmsh element type 9), i.e. the mesh really is of order 2.
long gmshQuadraticTriangles()
{
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 2);
  if (types != std::vector<int>{ 9 })
  {
    throw std::runtime_error("Gmsh produced 2D elements other than 6-node triangles");
  }
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(9, tags, nodes);
  return static_cast<long>(tags.size());
}

void useGmshSize(double size)
{
  gmsh::option::setNumber("Mesh.MeshSizeMin", size);
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
}

long gmshCountAtSize(const Boundary& boundary, double size)
{
  useGmshSize(size);
  buildGmshGeometry(boundary);
  meshAtOrderTwo();
  const long count = gmshQuadraticTriangles();
  gmsh::clear();
  return count;
}

double enclosedArea(const Boundary& boundary)
{
  double area = 0.0;
  for (const BoundaryLoop& loop : boundary)
  {
    area += std::abs(loopSignedArea(loop));
  }
  return area;
}

// About `loops` loops spread evenly through the boundary. With a uniform size Gmsh's count
// grows with the area meshed, so a sample of alike loops (the cells) calibrates the size
// for all of them at a fraction of the cost.
Boundary calibrationSample(const Boundary& boundary, int loops)
{
  const std::size_t stride = std::max<std::size_t>(1, boundary.size() / loops);
  Boundary sample;
  for (std::size_t k = 0; k < boundary.size(); k += stride)
  {
    sample.push_back(boundary[k]);
  }
  return sample;
}

// The count goes as 1 / size^2.
double sizeForCount(double size, long count, double wanted)
{
  return size * std::sqrt(count / wanted);
}

// The uniform size at which Gmsh gives `wanted` triangles over the whole boundary (within
// 3% on the calibration sample): start from equilateral triangles of that count, fix the
// constant of the 1 / size^2 law on a trial at a sixteenth of the count (cheap), then
// correct at full size until the count is within 3%. Throws, with every trial, when six
// corrections leave it more than 10% off (a ratio at unequal counts would mean nothing).
double calibrateGmshSize(const Boundary& boundary, long wanted)
{
  const Boundary sample = calibrationSample(boundary, 16);
  const double target = wanted * enclosedArea(sample) / enclosedArea(boundary);
  const double equilateral = std::sqrt(4.0 / std::sqrt(3.0) * enclosedArea(sample) / target);
  std::string trials;
  auto countAt = [&](double size)
  {
    const long count = gmshCountAtSize(sample, size);
    trials += " " + std::to_string(count) + " at size " + std::to_string(size) + ";";
    return count;
  };
  double size = sizeForCount(4.0 * equilateral, countAt(4.0 * equilateral), target);
  double error = 1.0;
  for (int round = 0; round < 6 && error >= 0.03; ++round)
  {
    const long count = countAt(size);
    error = std::abs(count / target - 1.0);
    if (error >= 0.03)
    {
      size = sizeForCount(size, count, target);
    }
  }
  if (error > 0.1)
  {
    throw std::runtime_error("Gmsh's triangle count did not come within 10% of " +
      std::to_string(static_cast<long>(target)) + " (trials:" + trials + ")");
  }
  return size;
}

double controlPolygonDiagonal(const QuadraticBSpline& curve)
{
  Eigen::AlignedBox2d box;
  for (const Point2& p : curve.deBoorPoints())
  {
    box.extend(p);
  }
  return box.diagonal().norm();
}

// Largest distance between Gmsh's points of curve `tag` at the given parameters and ours.
double deviationFromOurCurve(
  const QuadraticBSpline& curve, int tag, const std::vector<double>& parameters)
{
  std::vector<double> xyz;
  gmsh::model::getValue(1, tag, parameters, xyz);
  double worst = 0.0;
  for (std::size_t k = 0; k < parameters.size(); ++k)
  {
    const Point2 gmshPoint(xyz[3 * k], xyz[3 * k + 1]);
    worst = std::max(worst, (gmshPoint - curve.evaluate(parameters[k])).norm());
  }
  return worst;
}

// Throws unless Gmsh's curve is ours (at 64 parameters, to rounding) and its order-2 mesh
// of the loop at `size` puts every curve node, the mid-edge ones included, on our curve:
// a wrong pole order or knot convention, or straight mid-edge nodes, would show here.
void checkGmshMeshesOurCurve(const BoundaryLoop& loop, double size)
{
  const QuadraticBSpline& curve = loop.curves.front();
  const int tag = buildGmshGeometry(Boundary{ loop }).front();
  std::vector<double> samples;
  for (int k = 0; k < 64; ++k)
  {
    samples.push_back(curve.firstParameter() +
      (curve.lastParameter() - curve.firstParameter()) * k / 64.0);
  }
  const double curveDeviation = deviationFromOurCurve(curve, tag, samples);
  useGmshSize(size);
  meshAtOrderTwo();
  gmshQuadraticTriangles(); // throws unless the mesh is of 6-node triangles
  std::vector<std::size_t> nodes;
  std::vector<double> xyz, parameters;
  gmsh::model::mesh::getNodes(nodes, xyz, parameters, 1, tag, false, true);
  const double nodeDeviation = deviationFromOurCurve(curve, tag, parameters);
  gmsh::clear();
  const double tolerance = 1e-9 * controlPolygonDiagonal(curve);
  if (!(curveDeviation <= tolerance && nodeDeviation <= tolerance))
  {
    throw std::runtime_error("Gmsh's B-spline or its curve nodes are off ours by " +
      std::to_string(std::max(curveDeviation, nodeDeviation)));
  }
}

// --- The benchmark ------------------------------------------------------------------------

struct Totals
{
  double bezmeshSeconds = 0.0;
  double coarseningSeconds = 0.0;   // one coarsening step, after the timed ones
  double coarseningTriangles = 0.0; // its count
  int coarsenEvery = 0;
  RemeshTimes gmsh;
  double bezmeshTriangles = 0.0;
  double gmshTriangles = 0.0;
  double poles = 0.0; // de Boor points handed to Gmsh, all loops
  double loops = 0.0;
};

double deBoorPointCount(const Boundary& boundary)
{
  double count = 0.0;
  for (const BoundaryLoop& loop : boundary)
  {
    for (const QuadraticBSpline& curve : loop.curves)
    {
      count += curve.deBoorPointCount();
    }
  }
  return count;
}

void reportCounters(benchmark::State& state, const Totals& totals, int threads)
{
  const double n = static_cast<double>(state.iterations());
  const double plainMsPer1000 = 1e6 * totals.bezmeshSeconds / totals.bezmeshTriangles;
  // Amortized over a coarsening period: every - 1 plain steps and one coarsening step.
  double ourMsPer1000 = plainMsPer1000;
  if (totals.coarsenEvery > 0 && totals.coarseningTriangles > 0.0)
  {
    const double coarseningMsPer1000 = 1e6 * totals.coarseningSeconds / totals.coarseningTriangles;
    ourMsPer1000 = (plainMsPer1000 * (totals.coarsenEvery - 1) + coarseningMsPer1000) / totals.coarsenEvery;
    state.counters["bezmesh_coarsening_step_ms_per_1000_triangles"] = coarseningMsPer1000;
  }
  state.counters["bezmesh_plain_step_ms_per_1000_triangles"] = plainMsPer1000;
  const double gmshMsPer1000 = 1e6 * totals.gmsh.total() / totals.gmshTriangles;
  state.counters["triangles"] = totals.bezmeshTriangles / n;
  state.counters["gmsh_triangles"] = totals.gmshTriangles / n;
  state.counters["loops"] = totals.loops / n;
  state.counters["bezmesh_ms_per_step"] = 1e3 * totals.bezmeshSeconds / n;
  state.counters["gmsh_ms_per_remesh"] = 1e3 * totals.gmsh.total() / n;
  state.counters["gmsh_ms_geometry"] = 1e3 * totals.gmsh.geometry / n;
  state.counters["gmsh_ms_curves"] = 1e3 * totals.gmsh.curves / n;
  state.counters["gmsh_ms_surfaces"] = 1e3 * totals.gmsh.surfaces / n;
  state.counters["gmsh_ms_order"] = 1e3 * totals.gmsh.order / n;
  state.counters["bezmesh_ms_per_1000_triangles"] = ourMsPer1000;
  state.counters["gmsh_ms_per_1000_triangles"] = gmshMsPer1000;
  state.counters["speedup_vs_gmsh"] = gmshMsPer1000 / ourMsPer1000;
  state.counters["poles_per_loop"] = totals.poles / totals.loops;
  state.counters["gmsh_threads"] = threads;
  state.counters["bezmesh_threads"] = threads; // objects in parallel (one disc: no gain)
}

// Throws unless Gmsh's remesh, at the calibrated size, has about our count (within 15%):
// a remesh of a few thousand triangles where we have a million is Gmsh failing on the
// surface, not a fast remesh.
void requireComparableCounts(long gmshTriangles, long ours)
{
  if (std::abs(static_cast<double>(gmshTriangles) / ours - 1.0) > 0.15)
  {
    throw std::runtime_error("Gmsh's remesh gave " + std::to_string(gmshTriangles) +
      " triangles where Bezmesh has " + std::to_string(ours) + " (Gmsh: " + gmshTrouble() + ")");
  }
}

void stepAgainstRemesh(benchmark::State& state, Scenario (*makeScenario)(int))
{
  const int wanted = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Totals totals;
  try
  {
    Scenario scenario = makeScenario(wanted);
    scenario.settings.parallelFor = threads > 1 ? threadedFor(threads) : ParallelFor();
    MeshSimulation simulation(std::move(scenario.mesh), scenario.settings);
    // One step before the timed ones, so that none of them is the first after meshing.
    if (!simulation.advance(*scenario.flow).status.isOk())
    {
      throw std::runtime_error("the warm-up step failed");
    }
    useGmshThreads(threads);
    const Boundary start = simulation.mesh().boundary();
    const double gmshSize = calibrateGmshSize(start, simulation.mesh().triangleCount());
    checkGmshMeshesOurCurve(start.front(), gmshSize);
    useGmshSize(gmshSize);

    for (auto _ : state)
    {
      const Clock::time_point stepStart = Clock::now();
      const StepReport step = simulation.advance(*scenario.flow);
      const double stepSeconds = secondsSince(stepStart);
      if (!step.status.isOk())
      {
        throw std::runtime_error("Bezmesh step failed: " + step.status.message());
      }
      const Boundary boundary = simulation.mesh().boundary();

      const RemeshTimes remesh = remeshFromScratch(boundary);
      const long gmshTriangles = gmshQuadraticTriangles();
      gmsh::clear();
      requireComparableCounts(gmshTriangles, simulation.mesh().triangleCount());
      totals.gmshTriangles += gmshTriangles;
      totals.bezmeshTriangles += simulation.mesh().triangleCount();
      totals.bezmeshSeconds += stepSeconds;
      totals.gmsh.add(remesh);
      totals.poles += deBoorPointCount(boundary);
      totals.loops += static_cast<double>(boundary.size());
      state.SetIterationTime(stepSeconds);
    }
    // The coarsening step the timed ones leave out (steps 1.. of 20), on the mesh they
    // left: a simulation from it whose next step is the one that coarsens.
    totals.coarsenEvery = scenario.settings.coarsenEvery;
    if (totals.coarsenEvery > 0)
    {
      MeshSimulation coarsening(simulation.mesh(), scenario.settings, simulation.time(),
        totals.coarsenEvery - 1);
      const Clock::time_point start = Clock::now();
      const StepReport step = coarsening.advance(*scenario.flow);
      totals.coarseningSeconds = secondsSince(start);
      if (!step.status.isOk() || !step.coarsened)
      {
        throw std::runtime_error("the coarsening step failed: " + step.status.message());
      }
      totals.coarseningTriangles = coarsening.mesh().triangleCount();
    }
  }
  catch (const std::exception& error)
  {
    state.SkipWithError(error.what());
    return;
  }
  catch (const std::string& gmshError) // Gmsh's API throws its message as a string
  {
    state.SkipWithError(gmshError.c_str());
    return;
  }
  reportCounters(state, totals, threads);
}

// Few iterations at the large sizes: every one is a step and a full remesh, and the step
// count stays below the first coarsening (step 20).
int iterationsFor(int triangles)
{
  return triangles >= 100000 ? 1 : triangles >= 10000 ? 3 : 10;
}

void registerCase(const char* name, Scenario (*makeScenario)(int), bool quick, bool large)
{
  for (const int triangles : { 1000, 10000, 100000, 1000000 })
  {
    if ((quick && triangles > 10000) || (!large && triangles > 100000))
    {
      continue;
    }
    for (const int threads : { 1, 2 })
    {
      benchmark::RegisterBenchmark(name, stepAgainstRemesh, makeScenario)
        ->Args({ triangles, threads })
        ->ArgNames({ "triangles", "threads" })
        ->Iterations(iterationsFor(triangles))
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
  }
}

bool setInEnvironment(const char* name)
{
  const char* value = std::getenv(name);
  return value && std::string(value) == "1";
}
} // namespace

int main(int argc, char** argv)
{
  gmsh::initialize();
  configureGmsh();
  const bool quick = setInEnvironment("BEZMESH_BENCH_QUICK");
  const bool large = setInEnvironment("BEZMESH_BENCH_LARGE");
  registerCase("StepVsGmshRemesh/RedBloodCells", redBloodCells, quick, large);
  registerCase("StepVsGmshRemesh/Disc", disc, quick, large);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  gmsh::finalize();
  return 0;
}
