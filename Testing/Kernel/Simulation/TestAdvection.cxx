// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Advection.h"

#include "../Operations/OperationsTestSupport.h"

#include "Geometry/BoundaryMarkers.h"
#include "Geometry/Shapes.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/Maintenance.h"
#include "Operations/Triangulate.h"
#include "Simulation/Integrators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <iostream>
#include <limits>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
using test::expectSound;

CurvedMesh meshOf(const BoundaryLoop& loop, double maxSize)
{
  return test::meshOf(Boundary{ loop }, maxSize);
}

constexpr double Pi = 3.14159265358979323846;

CurvedMesh circleMesh(double maxSize = 0.35)
{
  return meshOf(BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 12) } }, maxSize);
}

bool allCertified(const CurvedMesh& mesh)
{
  for (const TriangleId t : mesh.triangleIds())
  {
    if (mesh.certify(t).validity != Validity::Valid)
    {
      return false;
    }
  }
  return true;
}

// Bit-for-bit comparison of geometry and topology.
void expectSameRecords(const CurvedMesh& a, const CurvedMesh& b)
{
  ASSERT_EQ(a.vertexIds(), b.vertexIds());
  ASSERT_EQ(a.edgeIds(), b.edgeIds());
  ASSERT_EQ(a.triangleIds(), b.triangleIds());
  for (const VertexId v : a.vertexIds())
  {
    EXPECT_EQ(a.position(v), b.position(v));
  }
  for (const EdgeId e : a.edgeIds())
  {
    EXPECT_EQ(a.controlPoint(e), b.controlPoint(e));
    EXPECT_EQ(a.edge(e).vertices, b.edge(e).vertices);
  }
  for (const TriangleId t : a.triangleIds())
  {
    EXPECT_EQ(a.triangle(t).v, b.triangle(t).v);
  }
}

// RK4 applied to the linear field dz/dt = i omega z multiplies z by the stability
// polynomial R(i y), y = omega h, exactly (up to rounding).
std::complex<double> rk4Factor(double y)
{
  const std::complex<double> z(0.0, y);
  return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
}

TEST(Advection, RigidRotationFullTurnReturnsToStart)
{
  CurvedMesh mesh = circleMesh();
  const CurvedMesh start = mesh;
  const double area0 = mesh.totalArea();
  // y = 2 pi / N: the RK4 area loss per step is 1 - |R(iy)|^2 = y^6 / 72 + O(y^8), so
  // N = 1500 loses 2 pi y^5 / 72 = 3.4e-13 of the area over the turn, below 1e-12.
  const int steps = 1500;
  const double omega = 1.0;
  const double h = 2.0 * Pi / steps;
  RigidRotationField field(omega);
  double t = 0.0;
  for (int k = 0; k < steps; ++k)
  {
    const AdvectionResult r = advect(mesh, field, t, h);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    ASSERT_EQ(r.subSteps, 1);
    // advect certifies every triangle before accepting a step.
    t = r.timeReached;
    if (k % 300 == 0)
    {
      expectSound(mesh);
    }
  }
  expectSound(mesh);
  EXPECT_TRUE(allCertified(mesh));

  const std::complex<double> factor = std::pow(rk4Factor(omega * h), steps);
  double predictedError = 0.0;
  double startError = 0.0;
  for (const VertexId v : mesh.vertexIds())
  {
    const Point2& p0 = start.position(v);
    const std::complex<double> z = factor * std::complex<double>(p0.x(), p0.y());
    // Interior vertices are RK4 points, boundary vertices knot points of the refit, which
    // is exact for a similarity: both equal R^N p0 up to rounding over N steps.
    predictedError = std::max(predictedError, (mesh.position(v) - Point2(z.real(), z.imag())).norm());
    startError = std::max(startError, (mesh.position(v) - p0).norm());
  }
  EXPECT_LT(predictedError, 1e-11);
  // The RK4 error of a full turn: |R^N - 1| ~ N y^5 / 120 = 2 pi y^4 / 120 ~ 1e-12.
  EXPECT_LT(startError, std::abs(factor - 1.0) + 1e-11);
  EXPECT_LT(startError, 1e-10);

  const double ratio = mesh.totalArea() / area0;
  const double predictedRatio = std::norm(factor);
  std::cout << "rigid rotation, " << steps << " RK4 steps: max vertex error " << startError
            << " (vs R^N: " << predictedError << "), area relative error " << ratio - 1.0
            << " (predicted |R|^2N - 1 = " << predictedRatio - 1.0 << ")\n";
  // The markers' interpolation adds a rounding of a few ulps a step (1500 steps).
  EXPECT_NEAR(ratio, predictedRatio, 1e-12);
  EXPECT_LT(std::abs(ratio - 1.0), 1e-12);
}

TEST(Advection, UniformTranslationIsExactUpToRounding)
{
  for (int shape = 0; shape < 2; ++shape)
  {
    // A circle (one closed curve) and a rectangle (four open curves meeting at corners).
    CurvedMesh mesh = shape == 0
      ? circleMesh()
      : meshOf(rectangleLoop(Point2(0.0, 0.0), Point2(2.0, 1.0), 4, 2), 0.4);
    const CurvedMesh start = mesh;
    const Point2 U(0.3, -0.2);
    UniformField field(U);
    double t = 0.0;
    double firstTrackingError = -1.0;
    for (int k = 0; k < 10; ++k)
    {
      const AdvectionResult r = advect(mesh, field, t, 0.1);
      ASSERT_TRUE(r.status.isOk()) << r.status.message();
      EXPECT_EQ(r.subSteps, 1);
      // The translated curve is the same curve: the same tracking error estimate.
      if (k == 0)
      {
        firstTrackingError = r.maxRefitResidual;
      }
      EXPECT_NEAR(r.maxRefitResidual, firstTrackingError, 1e-12);
      t = r.timeReached;
    }
    EXPECT_DOUBLE_EQ(t, 1.0);
    const Point2 shift = t * U;
    // Ten steps of x + 0.1 U and least squares refits: a few ulps of coordinates ~2.
    for (const VertexId v : mesh.vertexIds())
    {
      EXPECT_LT((mesh.position(v) - (start.position(v) + shift)).norm(), 1e-13);
    }
    for (const EdgeId e : mesh.edgeIds())
    {
      EXPECT_LT((mesh.controlPoint(e) - (start.controlPoint(e) + shift)).norm(), 1e-13);
    }
    EXPECT_NEAR(mesh.totalArea(), start.totalArea(), 1e-13 * start.totalArea());
    expectSound(mesh);
  }
}

// The vortex's disc: radius 0.15 at (0.5, 0.75), 12 de Boor points.
CurvedMesh vortexDisc()
{
  return meshOf(BoundaryLoop{ { circleSpline(Point2(0.5, 0.75), 0.15, 12) } }, 0.05);
}

// The boundary interpolates its markers, the pieces' midpoints, which move exactly as RK4
// moves points: after a step of a nonlinear flow the new curve's midpoints are the RK4
// images of the old ones, and the vertices are its knot points.
TEST(Advection, BoundaryInterpolatesTheAdvectedMarkers)
{
  CurvedMesh mesh = vortexDisc();
  const ReversedVortexField vortex(2.0);
  const QuadraticBSpline before = mesh.boundaryCurve(0, 0);
  const AdvectionResult r = advect(mesh, vortex, 0.1, 0.05);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  ASSERT_EQ(r.subSteps, 1);
  const QuadraticBSpline after = mesh.boundaryCurve(0, 0);
  ASSERT_EQ(after.knots(), before.knots());
  const std::vector<double> markers = markerParameters(before);
  ASSERT_EQ(markers.size(), static_cast<std::size_t>(before.pieceCount()));
  for (std::size_t k = 0; k < markers.size(); ++k)
  {
    const Point2 image = rk4Step(vortex, before.evaluate(markers[k]), 0.1, 0.05).position;
    EXPECT_LT((after.evaluate(markers[k]) - image).norm(), 1e-14) << "marker " << k;
  }
  // The flow is not affine: the check points' images are off the new curve, and every
  // piece reports what its refit added, per distance travelled.
  EXPECT_GT(r.maxRefitResidual, 0.0);
  ASSERT_EQ(r.pieceResiduals.size(), static_cast<std::size_t>(after.pieceCount()));
  for (std::size_t k = 1; k < r.pieceResiduals.size(); ++k)
  {
    EXPECT_LT(r.pieceResiduals[k - 1].edge, r.pieceResiduals[k].edge);
  }
  for (const PieceResidual& piece : r.pieceResiduals)
  {
    EXPECT_TRUE(mesh.edge(piece.edge).boundary.isTagged());
    EXPECT_GT(piece.residualPerDisplacement, 0.0);
    EXPECT_LT(piece.residualPerDisplacement, 1e-2);
  }
}

// Errors do not accumulate: in the vortex of period 1, unwound at t = 1, the markers come
// back to within RK4's own error, and with them the whole curve (the knots never change
// without maintenance). A refit to samples of the last refit left 1e-6 here.
TEST(Advection, MarkersComeBackWithTheFlow)
{
  CurvedMesh mesh = vortexDisc();
  const QuadraticBSpline start = mesh.boundaryCurve(0, 0);
  const ReversedVortexField vortex(1.0);
  double t = 0.0;
  for (int k = 0; k < 100; ++k)
  {
    const AdvectionResult r = advect(mesh, vortex, t, 0.01);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    t = r.timeReached;
  }
  ASSERT_NEAR(t, 1.0, 1e-12);
  const QuadraticBSpline end = mesh.boundaryCurve(0, 0);
  double returned = 0.0;
  double rk4 = 0.0;
  for (const double u : markerParameters(start))
  {
    Point2 p = start.evaluate(u);
    for (int k = 0; k < 100; ++k)
    {
      p = rk4Step(vortex, p, 0.01 * k, 0.01).position;
    }
    rk4 = std::max(rk4, (p - start.evaluate(u)).norm());
    returned = std::max(returned, (end.evaluate(u) - p).norm());
  }
  EXPECT_LT(returned, 1e-13); // the markers are the RK4 points themselves
  double deBoor = 0.0;
  for (int i = 0; i < start.deBoorPointCount(); ++i)
  {
    deBoor = std::max(deBoor, (end.deBoorPoint(i) - start.deBoorPoint(i)).norm());
  }
  EXPECT_LT(deBoor, 4.0 * rk4 + 1e-13);
  std::cout << "vortex of period 1: RK4 error of the markers " << rk4
            << ", largest de Boor point change " << deBoor << "\n";
}

// Affine flows map the spline to the spline of the mapped de Boor points: every piece's
// residual is rounding (0).
TEST(Advection, AffineFlowsHaveNoRefitResidual)
{
  CurvedMesh mesh = circleMesh(0.35);
  const ShearField shear(0.7);
  const AdvectionResult r = advect(mesh, shear, 0.0, 0.1);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_LT(r.maxRefitResidual, 1e-15);
  ASSERT_FALSE(r.pieceResiduals.empty());
  for (const PieceResidual& piece : r.pieceResiduals)
  {
    EXPECT_EQ(piece.residualPerDisplacement, 0.0);
  }
}

TEST(Advection, ShearKeepsValidityAndArea)
{
  CurvedMesh mesh = circleMesh(0.25);
  const CurvedMesh start = mesh;
  const double rate = 1.0;
  ShearField field(rate);
  double t = 0.0;
  for (int k = 0; k < 10; ++k)
  {
    const AdvectionResult r = advect(mesh, field, t, 0.06);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    t = r.timeReached;
    EXPECT_TRUE(allCertified(mesh));
  }
  expectSound(mesh);
  // The flow map x + rate y t is linear and RK4 integrates it exactly (x(t) is linear in t);
  // the refit of an affine image is exact: every node is at its exact image.
  for (const VertexId v : mesh.vertexIds())
  {
    const Point2& p = start.position(v);
    EXPECT_LT((mesh.position(v) - Point2(p.x() + rate * p.y() * t, p.y())).norm(), 1e-13);
  }
  EXPECT_NEAR(mesh.totalArea(), start.totalArea(), 1e-12 * start.totalArea());
}

// Differential rotation u = omega(r) (-y, x), omega = 3 - r^2 / 2: the flow keeps radii and
// turns a point by omega(r) t (a twist of 0.5 rad across the unit disc at t = 1). One RK4
// step with omega dt = 3 - r^2 / 2 scales radii by |R(i omega dt)|: 1.5 at the centre, 1.12
// at r = 0.5, 0.51 at r = 1, so the disc folds over.
class DifferentialRotation : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double) const override
  {
    return (3.0 - 0.5 * x.squaredNorm()) * Point2(-x.y(), x.x());
  }
  bool isSteady() const override { return true; }
};

TEST(Advection, TooLargeStepIsSavedBySubStepping)
{
  CurvedMesh mesh = circleMesh();
  const CurvedMesh start = mesh;
  DifferentialRotation field;
  const double dt = 1.0;

  // Without sub-stepping (a sub-step must be the whole dt) the step fails and the mesh
  // is the input one, exactly.
  AdvectionOptions strict;
  strict.minFraction = 1.0;
  const AdvectionResult refused = advect(mesh, field, 0.0, dt, strict);
  EXPECT_EQ(refused.status.code(), StatusCode::Degenerate);
  EXPECT_EQ(refused.subSteps, 0);
  EXPECT_EQ(refused.timeReached, 0.0);
  expectSameRecords(mesh, start);

  AdvectionOptions options;
  int hookCalls = 0;
  double lastHookTime = 0.0;
  options.betweenSubSteps = [&](CurvedMesh& m, double time)
  {
    ++hookCalls;
    EXPECT_GT(time, lastHookTime);
    EXPECT_TRUE(allCertified(m));
    lastHookTime = time;
  };
  const AdvectionResult r = advect(mesh, field, 0.0, dt, options);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_GT(r.subSteps, 1);
  EXPECT_LE(r.subSteps, 4); // keeps the accuracy bound below meaningful
  EXPECT_EQ(hookCalls, r.subSteps - 1);
  EXPECT_EQ(r.timeReached, dt);
  EXPECT_LT(r.smallestFraction, 1.0);
  EXPECT_TRUE(allCertified(mesh));
  expectSound(mesh);
  std::cout << "too large step: " << r.subSteps << " sub-steps, " << r.attempts
            << " attempts, smallest fraction " << r.smallestFraction << "\n";

  // The exact flow keeps radii and turns by omega(r) dt. Sub-stepping looks for validity,
  // not accuracy: with two sub-steps of omega h <= 1.5 each, RK4 errs by at most
  // |R(1.5 i) - exp(1.5 i)| = 0.062 of the radius per sub-step, so 0.13 in all, where the
  // single folded step would be off by 1 - |R(2.5 i)| = 0.49 at r = 1.
  double radiusError = 0.0;
  for (const VertexId v : mesh.vertexIds())
  {
    if (!mesh.vertex(v).boundary.isBoundary())
    {
      const Point2& p0 = start.position(v);
      radiusError = std::max(radiusError, std::abs(mesh.position(v).norm() - p0.norm()));
      const double angle = (3.0 - 0.5 * p0.squaredNorm()) * dt;
      const Point2 exact = Eigen::Rotation2Dd(angle) * p0;
      EXPECT_LT((mesh.position(v) - exact).norm(), 0.13);
    }
  }
  std::cout << "too large step: max radius error of interior vertices " << radiusError << "\n";
  EXPECT_LT(radiusError, 0.13);
}

TEST(Advection, LargestFractionWithoutBackoffStalls)
{
  // Taking the largest valid fraction itself (Mmg's rule, without maintenance between the
  // sub-steps) leaves an element at the brink of inversion, and the rest of the step finds
  // no valid fraction above minFraction: Degenerate, and the mesh is the last valid state.
  CurvedMesh mesh = circleMesh();
  DifferentialRotation field;
  AdvectionOptions options;
  options.subStepBackoff = 1.0;
  const AdvectionResult r = advect(mesh, field, 0.0, 1.0, options);
  std::cout << "no backoff: " << r.status.message() << ", " << r.subSteps << " sub-steps\n";
  EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
  EXPECT_GT(r.subSteps, 0);
  EXPECT_GT(r.timeReached, 0.0);
  EXPECT_LT(r.timeReached, 1.0);
  EXPECT_TRUE(allCertified(mesh));
  expectSound(mesh);
}

TEST(Advection, RigidRotationOfARedBloodCell)
{
  RedBloodCellOptions cell;
  cell.controlPoints = 16;
  cell.samplesPerControlPoint = 16;
  cell.placement.scale = 0.25;
  const RedBloodCellFit fit = redBloodCell(cell);
  ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
  CurvedMesh mesh = meshOf(BoundaryLoop{ { *fit.spline } }, 0.0);
  const CurvedMesh start = mesh;
  // A quarter turn about an off-centre point in 100 RK4 steps.
  const int steps = 100;
  const double omega = 2.0;
  const double h = 0.25 * Pi / omega / steps;
  const Point2 centre(0.3, -0.1);
  RigidRotationField field(omega, centre);
  double t = 0.0;
  for (int k = 0; k < steps; ++k)
  {
    const AdvectionResult r = advect(mesh, field, t, h);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    t = r.timeReached;
  }
  expectSound(mesh);
  // Every node is R^N (p0 - centre) + centre up to rounding (see the full-turn test), and
  // the area scales by |R|^2N exactly.
  const std::complex<double> factor = std::pow(rk4Factor(omega * h), steps);
  double error = 0.0;
  for (const VertexId v : mesh.vertexIds())
  {
    const Point2 d = start.position(v) - centre;
    const std::complex<double> z = factor * std::complex<double>(d.x(), d.y());
    error = std::max(error, (mesh.position(v) - centre - Point2(z.real(), z.imag())).norm());
  }
  EXPECT_LT(error, 1e-12);
  const double ratio = mesh.totalArea() / start.totalArea();
  std::cout << "red blood cell quarter turn: " << mesh.triangleCount() << " triangles, area ratio - 1 = "
            << ratio - 1.0 << " (predicted " << std::norm(factor) - 1.0 << ")\n";
  // Rounding: 100 least squares refits and an area sum over 75 triangles, ~1e-15 each.
  EXPECT_NEAR(ratio, std::norm(factor), 2e-13);
}

TEST(Advection, SubStepBudgetKeepsTheLastValidState)
{
  CurvedMesh mesh = circleMesh();
  DifferentialRotation field;
  AdvectionOptions options;
  options.maxSubSteps = 1;
  const AdvectionResult r = advect(mesh, field, 0.0, 1.0, options);
  EXPECT_EQ(r.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(r.subSteps, 1);
  EXPECT_GT(r.timeReached, 0.0);
  EXPECT_LT(r.timeReached, 1.0);
  // The partial step taken is valid and is what the mesh holds.
  EXPECT_TRUE(allCertified(mesh));
  expectSound(mesh);
}

// advect(from, to) leaves `from` as it is and gives `to` what the in-place advect gives
// its mesh, record for record: on success (one step, and sub-steps with maintenance
// between them), and on each kind of failure (no valid sub-step, the sub-step budget, a
// field failure), where `to` is the last valid state, `from` itself when there is none.
class LambdaField : public VelocityField
{
public:
  explicit LambdaField(std::function<Point2(const Point2&)> velocity)
    : Velocity(std::move(velocity))
  {
  }
  Point2 velocity(const Point2& x, double) const override { return this->Velocity(x); }

private:
  std::function<Point2(const Point2&)> Velocity;
};

TEST(Advection, FromIntoIsTheInPlaceAdvect)
{
  const CurvedMesh start = circleMesh();
  struct Case
  {
    const char* name;
    std::function<Point2(const Point2&)> velocity;
    AdvectionOptions options;
    double dt;
  };
  AdvectionOptions strict;
  strict.minFraction = 1.0;
  AdvectionOptions oneSubStep;
  oneSubStep.maxSubSteps = 1;
  AdvectionOptions hooked;
  hooked.betweenSubSteps = [](CurvedMesh& m, double) { flipAndSmooth(m, MaintenanceSettings()); };
  const DifferentialRotation rotation;
  auto rotate = [&rotation](const Point2& x) { return rotation.velocity(x, 0.0); };
  const std::vector<Case> cases{ { "one step", rotate, AdvectionOptions(), 0.1 },
    { "sub-steps", rotate, hooked, 1.0 }, { "no valid sub-step", rotate, strict, 1.0 },
    { "sub-step budget", rotate, oneSubStep, 1.0 },
    { "field failure",
      [](const Point2& x) { return x.x() > 0.5 ? Point2(std::nan(""), 0.0) : Point2(1.0, 0.0); },
      AdvectionOptions(), 0.1 } };
  for (const Case& c : cases)
  {
    const LambdaField field(c.velocity);
    CurvedMesh inPlace = start;
    const AdvectionResult expected = advect(inPlace, field, 0.0, c.dt, c.options);
    CurvedMesh to = circleMesh(); // holding records of its own
    CurvedMeshBuilder(to).setVertexPosition(0, to.position(0) * 0.5);
    const AdvectionResult got = advect(start, to, field, 0.0, c.dt, c.options);
    EXPECT_EQ(got.status.code(), expected.status.code()) << c.name;
    EXPECT_EQ(got.subSteps, expected.subSteps) << c.name;
    EXPECT_EQ(got.timeReached, expected.timeReached) << c.name;
    expectSameRecords(to, inPlace);
    expectSameRecords(start, circleMesh());
  }
}

// Fitters kept from step to step (AdvectionCache) give what fresh ones give, bit for bit,
// also after refinement has inserted boundary knots between the steps (those curves get
// new fitters), and after a loop has gone (fewer curves than fitters).
TEST(Advection, KeptFittersGiveTheFreshFittersResult)
{
  const ShearField shear(1.0);
  MaintenanceSettings refine;
  refine.maxSize = 0.2;
  CurvedMesh kept = circleMesh();
  CurvedMesh fresh = kept;
  AdvectionCache cache;
  long splits = 0;
  for (int s = 0; s < 4; ++s)
  {
    const double t = 0.1 * s;
    ASSERT_TRUE(advect(kept, kept, shear, t, 0.1, AdvectionOptions(), cache).status.isOk());
    ASSERT_TRUE(advect(fresh, shear, t, 0.1).status.isOk());
    expectSameRecords(kept, fresh);
    splits += maintainMesh(kept, refine).boundarySplits;
    maintainMesh(fresh, refine);
  }
  EXPECT_GT(splits, 0);
  CurvedMesh other = circleMesh(0.5); // a mesh of its own, with the same cache
  CurvedMesh otherFresh = other;
  ASSERT_TRUE(advect(other, other, shear, 0.0, 0.1, AdvectionOptions(), cache).status.isOk());
  ASSERT_TRUE(advect(otherFresh, shear, 0.0, 0.1).status.isOk());
  expectSameRecords(other, otherFresh);
}

class NaNField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double) const override
  {
    return x.x() > 0.5 ? Point2(std::numeric_limits<double>::quiet_NaN(), 0.0) : Point2(1.0, 0.0);
  }
};

TEST(Advection, FieldFailuresLeaveTheMeshUnchanged)
{
  CurvedMesh mesh = circleMesh();
  const CurvedMesh start = mesh;
  const AdvectionResult nan = advect(mesh, NaNField(), 0.0, 0.1);
  EXPECT_EQ(nan.status.code(), StatusCode::InvalidInput);
  EXPECT_EQ(nan.fieldStatus, SampleStatus::NonFinite);
  EXPECT_NE(nan.status.message().find("NaN or infinite velocity"), std::string::npos)
    << nan.status.message();
  EXPECT_EQ(nan.subSteps, 0);
  expectSameRecords(mesh, start);

  // A cylinder of radius 0.5 inside the unit disc: the mesh is not in the flow's domain.
  const CylinderFlowField cylinder(1.0, 0.5);
  const AdvectionResult outside = advect(mesh, cylinder, 0.0, 0.1);
  EXPECT_EQ(outside.status.code(), StatusCode::InvalidInput);
  EXPECT_EQ(outside.fieldStatus, SampleStatus::OutOfDomain);
  EXPECT_NE(outside.status.message().find("outside the domain"), std::string::npos)
    << outside.status.message();
  expectSameRecords(mesh, start);

  // The same with the adaptive integrator.
  AdvectionOptions adaptive;
  adaptive.integrator = AdvectionIntegrator::Adaptive;
  const AdvectionResult nanAdaptive = advect(mesh, NaNField(), 0.0, 0.1, adaptive);
  EXPECT_EQ(nanAdaptive.status.code(), StatusCode::InvalidInput);
  expectSameRecords(mesh, start);
}

TEST(Advection, AdaptiveIntegratorTranslatesExactly)
{
  CurvedMesh mesh = circleMesh();
  const CurvedMesh start = mesh;
  AdvectionOptions options;
  options.integrator = AdvectionIntegrator::Adaptive;
  const AdvectionResult r = advect(mesh, UniformField(Point2(-1.0, 2.0)), 0.0, 0.5, options);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  for (const VertexId v : mesh.vertexIds())
  {
    EXPECT_LT((mesh.position(v) - (start.position(v) + Point2(-0.5, 1.0))).norm(), 1e-13);
  }
}

TEST(Advection, BadInputThrows)
{
  CurvedMesh mesh = circleMesh();
  const CurvedMesh start = mesh;
  UniformField field;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(advect(mesh, field, 0.0, 0.0), InputError);
  EXPECT_THROW(advect(mesh, field, 0.0, -0.1), InputError);
  EXPECT_THROW(advect(mesh, field, 0.0, nan), InputError);
  EXPECT_THROW(advect(mesh, field, 0.0, inf), InputError);
  EXPECT_THROW(advect(mesh, field, nan, 0.1), InputError);
  AdvectionOptions bad;
  bad.minFraction = 0.0;
  EXPECT_THROW(advect(mesh, field, 0.0, 0.1, bad), InputError);
  bad = AdvectionOptions();
  bad.maxSubSteps = 0;
  EXPECT_THROW(advect(mesh, field, 0.0, 0.1, bad), InputError);
  expectSameRecords(mesh, start);
}

TEST(Advection, RawVertexSetterChecksItsInput)
{
  CurvedMesh mesh = circleMesh();
  const VertexId v = mesh.vertexIds().front();
  CurvedMeshBuilder(mesh).setVertexPosition(v, Point2(0.125, -0.25));
  EXPECT_EQ(mesh.position(v), Point2(0.125, -0.25));
  EXPECT_THROW(CurvedMeshBuilder(mesh).setVertexPosition(v, Point2(std::nan(""), 0.0)), InputError);
  EXPECT_THROW(
    CurvedMeshBuilder(mesh).setVertexPosition(mesh.vertexIdEnd(), Point2::Zero()), InputError);
}

} // namespace
} // namespace bezmesh
