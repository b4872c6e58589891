// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Simulation.h"

#include "../Operations/OperationsTestSupport.h"
#include "Geometry/OutlineFit.h"
#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Simulation/Integrators.h"
#include "SimulationTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <iostream>
#include <limits>
#include <string>

namespace bezmesh
{
namespace
{
using test::ApproachField;
using test::expectSound;
using test::meshOf;
using test::sideBySide;

// Bit for bit, every record (a failed step must leave the state exactly as it was).
void expectSameMesh(const CurvedMesh& a, const CurvedMesh& b)
{
  std::string why;
  EXPECT_TRUE(identicalRecords(a, b, &why)) << why;
}

constexpr double Pi = 3.14159265358979323846;

CurvedMesh discMesh(const Point2& centre, double radius, double maxSize, int controlPoints = 12)
{
  return meshOf(Boundary{ BoundaryLoop{ { circleSpline(centre, radius, controlPoints) } } },
    maxSize);
}

class NaNField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double t) const override
  {
    return t > 0.05 ? Point2(std::nan(""), 0.0) : Point2(x.y(), 0.0);
  }
};

// One full turn of a red blood cell about an off-centre point. The shape is carried rigidly,
// so maintenance has nothing to repair: no vertex is inserted, and the area changes only by
// RK4's amplification factor g of a rotation step, |g|^2 = 1 - h^6/72 + h^8/576 per step, a
// 1e-13 effect at h = 2 pi / 1500: the area is kept to 1e-12 relative.
TEST(Simulation, RigidRotationKeepsShapeAndArea)
{
  RedBloodCellOptions cell;
  cell.controlPoints = 16;
  cell.samplesPerControlPoint = 16;
  cell.placement.scale = 0.25;
  cell.placement.centre = Point2(1.5, 0.5);
  const RedBloodCellFit fit = redBloodCell(cell);
  ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
  CurvedMesh start = meshOf(Boundary{ BoundaryLoop{ { *fit.spline } } }, 0.0);
  SimulationSettings settings;
  settings.coarsenEvery = 0; // coarsening would trade vertices for others (see below)
  const int steps = 1500;
  settings.dt = 2.0 * Pi / steps;
  MeshSimulation simulation(start, settings);
  const RigidRotationField rotation(1.0, Point2(1.0, 0.0));
  const MeshStatistics before = meshStatistics(simulation.mesh());
  long inserted = 0;
  const MeshSimulation::RunReport run = simulation.runTo(rotation, 2.0 * Pi,
    [&inserted](const StepReport& step)
    {
      inserted += step.maintenance.circumcentres + step.maintenance.boundarySplits;
      return true;
    });
  ASSERT_TRUE(run.status.isOk()) << run.status.message();
  EXPECT_EQ(run.steps, steps);
  EXPECT_EQ(simulation.time(), 2.0 * Pi);
  EXPECT_EQ(simulation.step(), steps);
  EXPECT_EQ(inserted, 0);
  const MeshStatistics after = meshStatistics(simulation.mesh());
  EXPECT_EQ(after.triangles, before.triangles);
  EXPECT_NEAR(after.area, before.area, 1e-12 * before.area);
  EXPECT_NEAR(after.objectAreas[0], before.objectAreas[0], 1e-12 * before.objectAreas[0]);
  EXPECT_NEAR(after.minAngle, before.minAngle, 1e-6);
  // Back where it started, up to RK4's phase error over a turn (h^4 / 120 per unit time).
  double worst = 0.0;
  for (const VertexId v : start.vertexIds())
  {
    worst = std::max(worst, (simulation.mesh().position(v) - start.position(v)).norm());
  }
  EXPECT_LT(worst, 1e-8);
  expectSound(simulation.mesh());
  std::cout << "rotation: area relative error " << (after.area - before.area) / before.area
            << ", largest displacement after a turn " << worst << "\n";
}

// Shear stretches a disc into a slanted ellipse: maintenance refines, the mesh stays valid
// and the area is kept (the shear is affine and area-preserving, RK4 integrates it exactly,
// and insertions, flips and knot insertions do not change the domain).
TEST(Simulation, ShearRefinesAndKeepsValidity)
{
  CurvedMesh start = discMesh(Point2::Zero(), 1.0, 0.4);
  SimulationSettings settings;
  settings.dt = 0.05;
  settings.coarsenEvery = 0;
  MeshSimulation simulation(start, settings);
  const ShearField shear(1.0);
  const double area = meshStatistics(start).area;
  long refined = 0;
  long flips = 0;
  const MeshSimulation::RunReport run = simulation.runTo(shear, 3.0,
    [&](const StepReport& step)
    {
      refined += step.maintenance.circumcentres + step.maintenance.boundarySplits;
      flips += step.maintenance.flips;
      EXPECT_GE(step.statistics.minAngle, 0.45 - 1e-12) << "step " << step.step;
      // The step's figures, the certificates of its check reused, are the mesh's own.
      EXPECT_EQ(step.statistics.minJacobian, meshStatistics(simulation.mesh()).minJacobian);
      return true;
    });
  ASSERT_TRUE(run.status.isOk()) << run.status.message();
  EXPECT_GT(refined, 0);
  EXPECT_GT(flips, 0);
  expectSound(simulation.mesh());
  const MeshStatistics after = meshStatistics(simulation.mesh());
  EXPECT_NEAR(after.area, area, 1e-11 * area);
  std::cout << "shear to t = 3: " << start.triangleCount() << " -> " << after.triangles
            << " triangles, " << refined << " insertions, " << flips << " flips, min angle "
            << after.minAngle << " rad, area relative error " << (after.area - area) / area
            << "\n";
}

// A point field rides with the material: under the shear, f(x0) = 2 x0 + 3 y0 + 1 is, in
// current coordinates, 2 (x - t y) + 3 y + 1, linear, so it is carried exactly through
// every insertion and flip.
TEST(Simulation, CarriesMaterialFieldThroughMaintenance)
{
  MeshSimulation simulation(discMesh(Point2::Zero(), 1.0, 0.4));
  SimulationSettings settings;
  settings.dt = 0.05;
  simulation.setSettings(settings);
  const int f = simulation.fields().addField("f", 1);
  simulation.fields().setFromFunction(simulation.mesh(), f,
    [](const Point2& p) { return std::vector<double>{ 2.0 * p.x() + 3.0 * p.y() + 1.0 }; });
  const ShearField shear(1.0);
  long interpolated = 0;
  const MeshSimulation::RunReport run = simulation.runTo(shear, 2.0,
    [&interpolated](const StepReport& step)
    {
      interpolated += step.maintenance.fieldNodesInterpolated;
      return true;
    });
  ASSERT_TRUE(run.status.isOk()) << run.status.message();
  EXPECT_GT(interpolated, 0);
  const double t = simulation.time();
  auto expected = [t](const Point2& p) { return 2.0 * (p.x() - t * p.y()) + 3.0 * p.y() + 1.0; };
  const CurvedMesh& mesh = simulation.mesh();
  double worst = 0.0;
  for (const VertexId v : mesh.vertexIds())
  {
    worst = std::max(worst, std::abs(simulation.fields().vertexValues(f, v)[0] - expected(mesh.position(v))));
  }
  // Boundary vertices sit on the refitted curve, off their advected positions by the
  // refit's residual, which is rounding only for this affine flow.
  EXPECT_LT(worst, 1e-10);
  std::cout << "material field after shear to t = 2: max error " << worst << ", "
            << interpolated << " node values interpolated\n";
}

// A step far too large for the flow is saved by sub-stepping, with maintenance between the
// sub-steps.
TEST(Simulation, TooLargeStepIsSubStepped)
{
  MeshSimulation simulation(discMesh(Point2(0.0, 0.0), 1.0, 0.3));
  // Differential rotation u = (3 - r^2 / 2) (-y, x): one RK4 step of dt = 1 scales radii
  // by 1.5 at the centre and 0.51 at r = 1, so the disc would fold (Advection's test).
  class DifferentialRotation : public VelocityField
  {
  public:
    Point2 velocity(const Point2& x, double) const override
    {
      return (3.0 - 0.5 * x.squaredNorm()) * Point2(-x.y(), x.x());
    }
    bool isSteady() const override { return true; }
  } swirl;
  const StepReport step = simulation.advance(swirl, 1.0);
  ASSERT_TRUE(step.status.isOk()) << step.status.message();
  EXPECT_GT(step.advection.subSteps, 1);
  EXPECT_EQ(simulation.time(), 1.0);
  expectSound(simulation.mesh());
  std::cout << "dt = 1 in a differential rotation: " << step.advection.subSteps << " sub-steps, smallest "
            << step.advection.smallestFraction << " of dt\n";
}

// Two discs driven into each other: the step at which they would touch fails with a clear
// message, and the state before it is kept.
TEST(Simulation, CollisionIsDetectedAndStateKept)
{
  Boundary two{ BoundaryLoop{ { circleSpline(Point2(-1.2, 0.0), 1.0, 12) } },
    BoundaryLoop{ { circleSpline(Point2(1.2, 0.0), 1.0, 12) } } };
  SimulationSettings settings;
  settings.dt = 0.02;
  MeshSimulation simulation(meshOf(two, 0.0), settings);
  const ApproachField approach;
  CurvedMesh lastGood;
  double lastTime = 0.0;
  int lastStep = 0;
  StepReport failed;
  for (int i = 0; i < 200; ++i)
  {
    lastGood = simulation.mesh();
    lastTime = simulation.time();
    lastStep = simulation.step();
    failed = simulation.advance(approach);
    if (!failed.status.isOk())
    {
      break;
    }
  }
  ASSERT_FALSE(failed.status.isOk()) << "the discs never met";
  EXPECT_EQ(failed.status.code(), StatusCode::Degenerate);
  EXPECT_NE(failed.status.message().find("collide"), std::string::npos) << failed.status.message();
  EXPECT_EQ(simulation.time(), lastTime);
  EXPECT_EQ(simulation.step(), lastStep);
  expectSameMesh(simulation.mesh(), lastGood);
  // The gap of 0.4 between the discs closes at t = 0.2 (the flow translates each disc,
  // which the markers' refit follows exactly). On the axis each spline has a piece middle,
  // 3.0e-4 outside its circle (dense samples): the step that ends at t = 0.2 makes them
  // overlap, and the one before leaves them 0.04 - 6e-4 apart.
  EXPECT_NEAR(lastTime, 0.18, 1e-12);
  // The objects' loops are checked part by part and then against each other: the same
  // finding as detectCollisions on the joined mesh of that step (replayed unchecked).
  SimulationSettings unchecked = settings;
  unchecked.detectCollisions = false;
  MeshSimulation replay(lastGood, unchecked, lastTime, lastStep);
  ASSERT_TRUE(replay.advance(approach).status.isOk());
  const Status joined = detectCollisions(replay.mesh());
  ASSERT_FALSE(joined.isOk());
  EXPECT_NE(failed.status.message().find(joined.message()), std::string::npos)
    << failed.status.message() << "\n" << joined.message();
  std::cout << "collision detected at step " << lastStep << " (t = " << lastTime << "): "
            << failed.status.message() << "\n";
}

// A horseshoe (outer radius 1, inner 0.55, opening 70 degrees wide towards +x) as one
// fitted closed B-spline.
QuadraticBSpline horseshoe()
{
  PointList outline;
  const double open = 35.0 * Pi / 180.0;
  const int arc = 120;
  for (int k = 0; k <= arc; ++k)
  {
    const double a = open + (2.0 * Pi - 2.0 * open) * k / arc;
    outline.emplace_back(std::cos(a), std::sin(a));
  }
  for (int k = arc; k >= 0; --k)
  {
    const double a = open + (2.0 * Pi - 2.0 * open) * k / arc;
    outline.emplace_back(0.55 * std::cos(a), 0.55 * std::sin(a));
  }
  const OutlineFitResult fit = fitClosedOutline(outline, 40);
  EXPECT_TRUE(fit.status.isOk()) << fit.status.message();
  return *fit.spline;
}

// A pinch: the two arms of one object pushed through each other (every node of the upper
// arm right of x = 0.3 moved down by 0.8, so its tip crosses into the lower arm). The mesh
// is not valid there any more, but detectCollisions judges the boundary alone: the loop
// meets itself. (In a Lipschitz flow two material points never meet in finite time, and
// a squeeze inverts elements before the boundary touches itself: MeshSimulation then
// reports the inversion, or the contact when the last valid sub-step shows it.)
TEST(Simulation, PinchIsDetected)
{
  CurvedMesh mesh = meshOf(Boundary{ BoundaryLoop{ { horseshoe() } } }, 0.0);
  ASSERT_TRUE(detectCollisions(mesh).isOk()) << detectCollisions(mesh).message();
  const Point2 down(0.0, -0.8);
  auto inUpperArm = [](const Point2& p) { return p.x() > 0.3 && p.y() > 0.0; };
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    if (inUpperArm(mesh.position(edge.vertices[0])) && inUpperArm(mesh.position(edge.vertices[1])))
    {
      CurvedMeshBuilder(mesh).setEdgeControlPoint(e, edge.controlPoint + down);
    }
  }
  for (const VertexId v : mesh.vertexIds())
  {
    if (inUpperArm(mesh.position(v)))
    {
      CurvedMeshBuilder(mesh).setVertexPosition(v, mesh.position(v) + down);
    }
  }
  const Status pinch = detectCollisions(mesh);
  EXPECT_EQ(pinch.code(), StatusCode::Degenerate);
  EXPECT_NE(pinch.message().find("pinch"), std::string::npos) << pinch.message();
  EXPECT_NE(pinch.message().find("loop 0"), std::string::npos) << pinch.message();
  std::cout << pinch.message() << "\n";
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
      for (int k = 0; k < 2048; ++k)
      {
        const double u = u0 + (u1 - u0) * k / 2048.0;
        worst = std::max(worst, std::abs((spline.evaluate(u) - centre).norm() - radius));
      }
    }
  }
  return worst;
}

// LeVeque's reversed single vortex, T = 8: the disc of radius 0.15 at (0.5, 0.75) is wound
// into a spiral until T/2 and unwound by T, where the exact solution is the disc again.
// Every step must succeed with a sound mesh. Figures (dt = 0.01, default maintenance):
// 160 triangles at t = 0, 1633 at T/2, area error 2.3e-7 and max radial error 1.9e-5 from
// the exact circle at T, of which 1.4e-5 is the 16-point spline's own distance from the
// circle at t = 0 (dense samples): the boundary markers and
// the tracking tolerance (1e-6) keep the round trip's error near the start's. The bounds
// below are about twice those figures: a regression in the tracking or the coarsening
// shows.
TEST(Simulation, ReversedVortexReturnsTheDisc)
{
  const Point2 centre(0.5, 0.75);
  const double radius = 0.15;
  SimulationSettings settings;
  settings.dt = 0.01;
  MeshSimulation simulation(discMesh(centre, radius, 0.05, 16), settings);
  const double area = meshStatistics(simulation.mesh()).area;
  const ReversedVortexField vortex(8.0);
  int atHalf = 0;
  const MeshSimulation::RunReport run = simulation.runTo(vortex, 8.0,
    [&atHalf](const StepReport& step)
    {
      if (step.step == 399)
      {
        atHalf = step.statistics.triangles;
      }
      return true;
    });
  ASSERT_TRUE(run.status.isOk()) << run.status.message();
  EXPECT_EQ(run.steps, 800);
  expectSound(simulation.mesh());
  const double areaError = std::abs(meshStatistics(simulation.mesh()).area - area) / area;
  const double shapeError = radialError(simulation.mesh(), centre, radius);
  EXPECT_LT(areaError, 5e-7);
  EXPECT_LT(shapeError, 4e-5);
  EXPECT_GT(atHalf, 2 * meshStatistics(discMesh(centre, radius, 0.05, 16)).triangles);
  std::cout << "reversed vortex T = 8: " << atHalf << " triangles at T/2, "
            << simulation.mesh().triangleCount() << " at T, area error " << areaError
            << ", max radial error " << shapeError << "\n";
}

// Corners are markers that the flow carries as points: a rectangle (four open curves meeting
// at corners) keeps four corners through a full rigid rotation and through a reversed
// vortex, each where RK4 takes the corner's starting point (the same steps), up to
// rounding, with the maintenance (splits, coarsening) running on its curves.
TEST(Simulation, CornersAreKeptExactly)
{
  struct Case
  {
    const char* name;
    std::function<std::unique_ptr<VelocityField>()> field;
    double dt;
    double end;
  };
  const std::vector<Case> cases = {
    { "rotation", [] { return std::make_unique<RigidRotationField>(1.0, Point2(0.5, 0.5)); },
      2.0 * Pi / 400, 2.0 * Pi },
    { "vortex", [] { return std::make_unique<ReversedVortexField>(2.0); }, 0.01, 2.0 } };
  for (const Case& c : cases)
  {
    const std::unique_ptr<VelocityField> field = c.field();
    CurvedMesh mesh = meshOf(Boundary{ rectangleLoop(Point2(0.35, 0.6), Point2(0.65, 0.8), 3, 2) }, 0.05);
    std::vector<Point2> corners;
    for (const VertexId v : mesh.vertexIds())
    {
      if (mesh.vertex(v).corner)
      {
        corners.push_back(mesh.position(v));
      }
    }
    ASSERT_EQ(corners.size(), 4u);
    SimulationSettings settings;
    settings.dt = c.dt;
    MeshSimulation simulation(std::move(mesh), settings);
    std::vector<Point2> expected = corners;
    double from = 0.0;
    const MeshSimulation::RunReport run = simulation.runTo(*field, c.end,
      [&](const StepReport& step)
      {
        EXPECT_EQ(step.advection.subSteps, 1) << c.name << " step " << step.step;
        for (Point2& p : expected)
        {
          p = rk4Step(*field, p, from, step.time - from).position;
        }
        from = step.time;
        return true;
      });
    ASSERT_TRUE(run.status.isOk()) << c.name << ": " << run.status.message();
    std::vector<Point2> found;
    for (const VertexId v : simulation.mesh().vertexIds())
    {
      if (simulation.mesh().vertex(v).corner)
      {
        found.push_back(simulation.mesh().position(v));
      }
    }
    ASSERT_EQ(found.size(), 4u) << c.name;
    for (const Point2& p : expected)
    {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Point2& q : found)
      {
        nearest = std::min(nearest, (p - q).norm());
      }
      EXPECT_LT(nearest, 1e-13) << c.name;
    }
    expectSound(simulation.mesh());
  }
}

// The paper's experiment in small: two red blood cells (micrometres) carried past a
// cylinder of radius 6 in the potential flow around it, one on each side of the
// stagnation streamline, until they are downstream. The flow is area-preserving: each
// cell's area is kept up to the refit and the boundary coarsening.
TEST(Simulation, RedBloodCellsPastACylinder)
{
  Boundary cells;
  for (const Point2& c : { Point2(-16.0, -3.5), Point2(-16.0, 3.5) })
  {
    RedBloodCellOptions cell;
    cell.placement.centre = c;
    const RedBloodCellFit fit = redBloodCell(cell);
    ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
    cells.push_back(BoundaryLoop{ { *fit.spline } });
  }
  SimulationSettings settings;
  settings.dt = 0.2;
  MeshSimulation simulation(meshOf(cells, 0.0), settings);
  const std::vector<double> areas = meshStatistics(simulation.mesh()).objectAreas;
  const CylinderFlowField flow(1.0, 6.0);
  double smallestAngle = Pi;
  const MeshSimulation::RunReport run = simulation.runTo(flow, 32.0,
    [&smallestAngle](const StepReport& step)
    {
      smallestAngle = std::min(smallestAngle, step.statistics.minAngle);
      return true;
    });
  ASSERT_TRUE(run.status.isOk()) << run.status.message();
  expectSound(simulation.mesh());
  const MeshStatistics end = meshStatistics(simulation.mesh());
  ASSERT_EQ(end.objectAreas.size(), 2u);
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_NEAR(end.objectAreas[k], areas[k], 1e-3 * areas[k]) << "cell " << k;
  }
  // Downstream: every vertex right of the cylinder's centre.
  for (const VertexId v : simulation.mesh().vertexIds())
  {
    EXPECT_GT(simulation.mesh().position(v).x(), 0.0);
  }
  std::cout << "2 cells past a cylinder to t = 32: " << end.triangles << " triangles, areas "
            << (end.objectAreas[0] - areas[0]) / areas[0] << ", "
            << (end.objectAreas[1] - areas[1]) / areas[1] << " relative, min angle over the run "
            << smallestAngle << " rad\n";
}

TEST(Simulation, NonFiniteVelocityKeepsState)
{
  SimulationSettings settings;
  settings.dt = 0.04;
  MeshSimulation simulation(discMesh(Point2::Zero(), 1.0, 0.5), settings);
  const NaNField field;
  ASSERT_TRUE(simulation.advance(field).status.isOk());
  const CurvedMesh good = simulation.mesh();
  const StepReport failed = simulation.advance(field);
  EXPECT_EQ(failed.status.code(), StatusCode::InvalidInput);
  EXPECT_NE(failed.status.message().find("NaN"), std::string::npos) << failed.status.message();
  EXPECT_EQ(simulation.step(), 1);
  EXPECT_EQ(simulation.time(), 0.04);
  expectSameMesh(simulation.mesh(), good);
}

TEST(Simulation, BadInputThrows)
{
  CurvedMesh mesh = discMesh(Point2::Zero(), 1.0, 0.5);
  SimulationSettings settings;
  settings.dt = 0.0;
  EXPECT_THROW(MeshSimulation(mesh, settings), InputError);
  settings.dt = std::numeric_limits<double>::infinity();
  EXPECT_THROW(MeshSimulation(mesh, settings), InputError);
  settings = SimulationSettings();
  settings.coarsenEvery = -1;
  EXPECT_THROW(MeshSimulation(mesh, settings), InputError);
  EXPECT_THROW(MeshSimulation(CurvedMesh(), SimulationSettings()), InputError);
  MeshSimulation simulation(mesh);
  const UniformField uniform;
  EXPECT_THROW(simulation.advance(uniform, -0.1), InputError);
  EXPECT_THROW(simulation.runTo(uniform, std::nan("")), InputError);
}

// Equal state and settings give identical steps, and coarsening runs on schedule.
TEST(Simulation, DeterministicWithCoarseningOnSchedule)
{
  SimulationSettings settings;
  settings.dt = 0.05;
  settings.coarsenEvery = 5;
  const CurvedMesh start = discMesh(Point2::Zero(), 1.0, 0.3);
  MeshSimulation first(start, settings);
  MeshSimulation second(start, settings);
  const ShearField shear(1.0);
  for (int i = 0; i < 12; ++i)
  {
    const StepReport a = first.advance(shear);
    const StepReport b = second.advance(shear);
    ASSERT_TRUE(a.status.isOk()) << a.status.message();
    EXPECT_EQ(a.coarsened, (i + 1) % 5 == 0) << "step " << i;
    EXPECT_EQ(a.statistics.triangles, b.statistics.triangles);
  }
  expectSameMesh(first.mesh(), second.mesh());
}

// The unit disc (size bound 0.3) in a simulation of step dt, coarsened every `every` steps.
MeshSimulation discSimulation(double dt, int every)
{
  SimulationSettings settings;
  settings.dt = dt;
  settings.coarsenEvery = every;
  return MeshSimulation(discMesh(Point2::Zero(), 1.0, 0.3), settings);
}

// Restarting from a copy of the state (what a written frame holds) continues identically.
TEST(Simulation, RestartFromStateContinuesIdentically)
{
  MeshSimulation whole = discSimulation(0.05, 4);
  const SimulationSettings& settings = whole.settings();
  const ShearField shear(1.0);
  for (int i = 0; i < 6; ++i)
  {
    ASSERT_TRUE(whole.advance(shear).status.isOk());
  }
  MeshSimulation restarted(whole.mesh(), settings, whole.time(), whole.step());
  for (int i = 0; i < 6; ++i)
  {
    ASSERT_TRUE(whole.advance(shear).status.isOk());
    ASSERT_TRUE(restarted.advance(shear).status.isOk());
  }
  EXPECT_EQ(whole.time(), restarted.time());
  expectSameMesh(whole.mesh(), restarted.mesh());
}

// A simulation of one object overwrites the memory of its earlier steps' meshes (stale
// records of a mesh larger or smaller than the next one, after refinement or coarsening):
// every step must be what a fresh simulation of the same state makes of it, a failed one
// included.
TEST(Simulation, StepInReusedMemoryIsTheStepOfAFreshSimulation)
{
  MeshSimulation run = discSimulation(0.1, 3);
  const SimulationSettings& settings = run.settings();
  const ShearField shear(1.5);
  for (int s = 0; s < 8; ++s)
  {
    MeshSimulation fresh(run.mesh(), settings, run.time(), run.step());
    const StepReport step = run.advance(shear);
    ASSERT_TRUE(step.status.isOk()) << step.status.message();
    ASSERT_TRUE(fresh.advance(shear).status.isOk());
    expectSameMesh(run.mesh(), fresh.mesh());
  }
  const CurvedMesh before = run.mesh();
  const NaNField nan;
  ASSERT_FALSE(run.advance(nan, 10.0).status.isOk());
  expectSameMesh(run.mesh(), before);
  MeshSimulation fresh(run.mesh(), settings, run.time(), run.step());
  ASSERT_TRUE(run.advance(shear).status.isOk());
  ASSERT_TRUE(fresh.advance(shear).status.isOk());
  expectSameMesh(run.mesh(), fresh.mesh());
}

} // namespace
} // namespace bezmesh

namespace bezmesh
{
namespace
{
// The loops meshed, in a shear simulation coarsened every 2 steps, with the material
// field f = x + 2 y.
MeshSimulation shearedObjects(const Boundary& loops, const ParallelFor& parallelFor)
{
  SimulationSettings settings;
  settings.dt = 0.1;
  settings.coarsenEvery = 2;
  settings.parallelFor = parallelFor;
  MeshSimulation simulation(meshOf(loops, 0.3), settings);
  const int f = simulation.fields().addField("f", 1);
  simulation.fields().setFromFunction(simulation.mesh(), f,
    [](const Point2& x) { return std::vector<double>{ x.x() + 2.0 * x.y() }; });
  return simulation;
}

// Two discs that never meet in a shear (rows y = -2 and y = 2): the mesh falls apart into
// two parts.
MeshSimulation twoDiscs(const ParallelFor& parallelFor)
{
  return shearedObjects(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, -2.0), 1.0, 12) } },
                          BoundaryLoop{ { circleSpline(Point2(0.0, 2.0), 1.0, 12) } } },
    parallelFor);
}

// Objects are stepped apart, each on a mesh of its own: on two threads, bit for bit as on
// one, and the joined mesh is already canonical (a frame of it restarts identically).
TEST(Simulation, ObjectsSteppedInParallelAsInSeries)
{
  MeshSimulation serial = twoDiscs(ParallelFor());
  MeshSimulation parallel = twoDiscs(threadedFor(2));
  const ShearField shear(0.5);
  for (int s = 0; s < 5; ++s)
  {
    ASSERT_TRUE(serial.advance(shear).status.isOk());
    const StepReport step = parallel.advance(shear);
    ASSERT_TRUE(step.status.isOk());
    const MeshStatistics joined = meshStatistics(parallel.mesh());
    EXPECT_EQ(step.statistics.minJacobian, joined.minJacobian);
    EXPECT_EQ(step.statistics.triangles, joined.triangles);
    EXPECT_EQ(step.statistics.objectAreas, joined.objectAreas);
    expectSameMesh(serial.mesh(), parallel.mesh());
    expectSameMesh(parallel.mesh(), canonicalMesh(parallel.mesh()));
    expectSound(parallel.mesh());
  }
  for (const VertexId v : serial.mesh().vertexIds())
  {
    EXPECT_EQ(*serial.fields().vertexValues(0, v), *parallel.fields().vertexValues(0, v));
  }
  EXPECT_EQ(serial.mesh().loopCount(), 2);
}

// The values of field 0 at every vertex and edge.
std::vector<double> fieldValues(const MeshSimulation& simulation)
{
  std::vector<double> values;
  for (const VertexId v : simulation.mesh().vertexIds())
  {
    values.push_back(*simulation.fields().vertexValues(0, v));
  }
  for (const EdgeId e : simulation.mesh().edgeIds())
  {
    values.push_back(*simulation.fields().edgeValues(0, e));
  }
  return values;
}

// Released between steps (one object, then two), the memory kept for the next step is
// rebuilt by it: each step is the same as that of a twin that kept its memory, through
// coarsenings (every 2 steps) and with the field carried.
TEST(Simulation, StepAfterReleasedMemoryIsTheSameStep)
{
  const Boundary oneDisc{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 12) } } };
  for (const bool several : { false, true })
  {
    SCOPED_TRACE(several ? "two discs" : "one disc");
    MeshSimulation released = several ? twoDiscs(threadedFor(2)) : shearedObjects(oneDisc, ParallelFor());
    MeshSimulation kept = released;
    const ShearField shear(1.0);
    for (int s = 0; s < 6; ++s)
    {
      ASSERT_TRUE(kept.advance(shear).status.isOk());
      if (s % 2 == 1)
      {
        released.releaseStepMemory();
      }
      ASSERT_TRUE(released.advance(shear).status.isOk());
      expectSameMesh(released.mesh(), kept.mesh());
      EXPECT_EQ(fieldValues(released), fieldValues(kept));
    }
  }
}

// A disc beside a ring (an object of two loops), as shearedObjects, on 2 threads.
MeshSimulation discAndRing()
{
  return shearedObjects(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, -2.0), 1.0, 12) } },
                          BoundaryLoop{ { circleSpline(Point2(0.0, 2.0), 1.0, 12) } },
                          BoundaryLoop{ { circleSpline(Point2(0.0, 2.0), 0.5, 8) } } },
    threadedFor(2));
}

// A step keeps its objects' meshes for the next step, which starts from them instead of
// splitting the state: they must be what the split gives. A simulation restarted from
// the state before every step (it splits the state) and a copy (which keeps no objects)
// step exactly as the run does, through coarsenings, an object with a hole included.
TEST(Simulation, KeptObjectsStepAsTheStateSplitAgain)
{
  MeshSimulation run = discAndRing();
  ASSERT_EQ(run.mesh().loopCount(), 3);
  const ShearField shear(0.5);
  for (int s = 0; s < 6; ++s)
  {
    MeshSimulation restarted(run.mesh(), run.settings(), run.time(), run.step());
    restarted.fields() = run.fields();
    MeshSimulation copy(run);
    const StepReport step = run.advance(shear);
    ASSERT_TRUE(step.status.isOk()) << step.status.message();
    ASSERT_TRUE(restarted.advance(shear).status.isOk());
    ASSERT_TRUE(copy.advance(shear).status.isOk());
    expectSameMesh(run.mesh(), restarted.mesh());
    expectSameMesh(run.mesh(), copy.mesh());
    EXPECT_EQ(fieldValues(run), fieldValues(restarted)) << "step " << s;
    EXPECT_EQ(step.statistics.objectAreas, meshStatistics(run.mesh()).objectAreas);
  }
}

// The state's fields are what the objects carry: values set between steps, and a field
// added between steps, ride with the material from then on (the kept objects take them
// from the state). A constant rides exactly up to rounding.
TEST(Simulation, FieldsSetBetweenStepsAreCarried)
{
  MeshSimulation run = twoDiscs(threadedFor(2));
  const ShearField shear(0.5);
  ASSERT_TRUE(run.advance(shear).status.isOk());
  run.fields().setFromFunction(run.mesh(), 0, [](const Point2&) { return std::vector<double>{ 7.0 }; });
  const int g = run.fields().addField("g", 1);
  run.fields().setFromFunction(run.mesh(), g, [](const Point2&) { return std::vector<double>{ -3.0 }; });
  MeshSimulation restarted(run.mesh(), run.settings(), run.time(), run.step());
  restarted.fields() = run.fields();
  for (int s = 0; s < 3; ++s)
  {
    ASSERT_TRUE(run.advance(shear).status.isOk());
    ASSERT_TRUE(restarted.advance(shear).status.isOk());
  }
  EXPECT_EQ(fieldValues(run), fieldValues(restarted));
  ASSERT_EQ(run.fields().fieldCount(), 2);
  double worst = 0.0;
  for (const VertexId v : run.mesh().vertexIds())
  {
    worst = std::max(worst, std::abs(*run.fields().vertexValues(0, v) - 7.0));
    worst = std::max(worst, std::abs(*run.fields().vertexValues(g, v) + 3.0));
  }
  for (const EdgeId e : run.mesh().edgeIds())
  {
    worst = std::max(worst, std::abs(*run.fields().edgeValues(0, e) - 7.0));
    worst = std::max(worst, std::abs(*run.fields().edgeValues(g, e) + 3.0));
  }
  EXPECT_LT(worst, 1e-12);
}

// A part's step is its object's step alone: the lower disc stepped beside the upper one
// is the lower disc stepped by itself, vertex for vertex (the joined mesh lists the parts
// in order), and the material field rides along exactly (f is linear, the shear is too).
TEST(Simulation, ObjectSteppedApartIsTheObjectAlone)
{
  const CurvedMesh lowerDisc = canonicalMesh(
    meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, -2.0), 1.0, 12) } } }, 0.3));
  const CurvedMesh upperDisc =
    meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, 2.0), 1.0, 12) } } }, 0.3);
  SimulationSettings settings;
  settings.dt = 0.1;
  settings.coarsenEvery = 2;
  settings.parallelFor = threadedFor(2);
  MeshSimulation both(sideBySide(lowerDisc, upperDisc), settings);
  const int f = both.fields().addField("f", 1);
  both.fields().setFromFunction(both.mesh(), f,
    [](const Point2& x) { return std::vector<double>{ x.x() + 2.0 * x.y() }; });
  MeshSimulation alone(lowerDisc, settings);
  const ShearField shear(0.5);
  for (int s = 0; s < 4; ++s)
  {
    ASSERT_TRUE(both.advance(shear).status.isOk());
    ASSERT_TRUE(alone.advance(shear).status.isOk());
  }
  const CurvedMesh& lower = alone.mesh();
  ASSERT_LT(lower.vertexIdEnd(), both.mesh().vertexIdEnd());
  for (VertexId v = 0; v < lower.vertexIdEnd(); ++v)
  {
    EXPECT_EQ(lower.position(v), both.mesh().position(v));
  }
  EXPECT_EQ(meshStatistics(both.mesh()).objectAreas.front(), meshStatistics(lower).objectAreas.front());
  double worst = 0.0;
  const double t = both.time();
  for (const VertexId v : both.mesh().vertexIds())
  {
    // f rides with the material: f(x) = x0 + 2 y0 with x0 = x - 0.5 t y, y0 = y.
    const Point2 x = both.mesh().position(v);
    worst = std::max(worst, std::abs(*both.fields().vertexValues(0, v) - (x.x() - 0.5 * t * x.y() + 2.0 * x.y())));
  }
  EXPECT_LT(worst, 1e-12);
}
} // namespace
} // namespace bezmesh
