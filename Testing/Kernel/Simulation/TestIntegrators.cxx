// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Integrators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace bezmesh;

namespace
{

constexpr double pi = 3.14159265358979323846;

// u = (3 t^2, 0): x(t) = x0 + t^3 - t0^3. RK4 reduces to Simpson's rule, exact for cubics.
class CubicInTimeField : public VelocityField
{
public:
  Point2 velocity(const Point2&, double t) const override { return Point2(3 * t * t, 0.0); }
};

// NaN everywhere x > 1, finite (1, 0) elsewhere: a point starting left runs into it.
class NaNBeyondField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double) const override
  {
    return x.x() > 1.0 ? Point2(std::numeric_limits<double>::quiet_NaN(), 0.0) : Point2(1.0, 0.0);
  }
};

// Uniform (1, 0) on the half-plane x <= 1, out of domain beyond.
class HalfPlaneField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double t) const override { return this->sample(x, t).velocity; }
  FieldSample sample(const Point2& x, double) const override
  {
    FieldSample s;
    s.velocity = Point2(1.0, 0.0);
    if (x.x() > 1.0)
    {
      s.status = SampleStatus::OutOfDomain;
      s.velocity = Point2(std::numeric_limits<double>::quiet_NaN(), 0.0);
    }
    return s;
  }
};

// The reversed vortex where x <= 1, NaN beyond (x > 1 is left by a point near the line in
// any of the four stages); counts its sampleBatch calls and the points they sample.
class CountingVortexField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double t) const override
  {
    return x.x() > 1.0 ? Point2(std::numeric_limits<double>::quiet_NaN(), 0.0)
                       : ReversedVortexField(8.0).velocity(x, t);
  }
  void sampleBatch(const Point2* x, std::size_t n, double t, FieldSample* out) const override
  {
    ++this->Calls;
    this->Points += n;
    VelocityField::sampleBatch(x, n, t, out);
  }
  mutable int Calls = 0;
  mutable std::size_t Points = 0;
};

double rk4TurnError(int steps)
{
  const RigidRotationField rotation(1.0);
  const Point2 start(1.0, 0.5);
  Point2 x = start;
  const double dt = 2 * pi / steps;
  for (int i = 0; i < steps; ++i)
  {
    const PointAdvance r = rk4Step(rotation, x, i * dt, dt);
    EXPECT_TRUE(r.status.isOk());
    x = r.position;
  }
  return (x - start).norm();
}

} // namespace

TEST(Integrators, RK4IsFourthOrderOnRotation)
{
  // One full turn. Per step the amplification is the degree-4 Taylor polynomial of
  // exp(i dt): error ~ |x0| dt^5 / 120 per step, ~ 2 pi |x0| dt^4 / 120 per turn.
  const double e32 = rk4TurnError(32);
  const double e64 = rk4TurnError(64);
  const double order = std::log2(e32 / e64);
  // Measured: e32 = 8.7e-5, e64 = 5.4e-6, order 4.00; the prediction below gives 8.67e-5.
  EXPECT_GE(order, 3.8);
  EXPECT_LE(order, 4.2);
  const double dt = 2 * pi / 32;
  const double predicted = 2 * pi * std::sqrt(1.25) * std::pow(dt, 4) / 120;
  EXPECT_NEAR(e32, predicted, 0.1 * predicted);
}

TEST(Integrators, RK4ExactOnUniformAndCubicTime)
{
  const UniformField uniform(Point2(2.0, -1.0));
  const PointAdvance r = rk4Step(uniform, Point2(0.5, 0.25), 0.0, 0.25);
  ASSERT_TRUE(r.status.isOk());
  EXPECT_EQ(r.position, Point2(1.0, 0.0));
  // The stages sample at t, t + dt/2, t + dt: Simpson's rule integrates 3 t^2 exactly.
  const CubicInTimeField cubic;
  const PointAdvance c = rk4Step(cubic, Point2(0.0, 1.0), 1.0, 0.5);
  ASSERT_TRUE(c.status.isOk());
  EXPECT_NEAR(c.position.x(), 1.5 * 1.5 * 1.5 - 1.0, 1e-15);
  EXPECT_EQ(c.position.y(), 1.0);
}

TEST(Integrators, RK4BatchMatchesSinglePoints)
{
  const ReversedVortexField vortex;
  const PointList points = { Point2(0.5, 0.75), Point2(0.2, 0.3), Point2(0.9, 0.1) };
  const BatchAdvance batch = rk4Step(vortex, points, 1.0, 0.1);
  ASSERT_TRUE(batch.status.isOk());
  ASSERT_EQ(batch.positions.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_EQ(batch.positions[i], rk4Step(vortex, points[i], 1.0, 0.1).position);
  }
  EXPECT_EQ(batch.acceptedSteps, 3);
  EXPECT_TRUE(rk4Step(vortex, PointList(), 0.0, 0.1).positions.empty());
}

TEST(Integrators, RK4BatchSamplesStageByStage)
{
  // 1000 points on the vortex's square (4 chunks of at most 256): the batch samples each
  // stage of each chunk in one call, and every point moves as it moves alone.
  PointList points;
  for (int i = 0; i < 1000; ++i)
  {
    points.emplace_back(std::fmod(0.618034 * i, 1.0), std::fmod(0.414214 * i, 1.0));
  }
  const CountingVortexField field;
  const BatchAdvance batch = rk4Step(field, points, 1.3, 0.05);
  ASSERT_TRUE(batch.status.isOk()) << batch.status.message();
  EXPECT_EQ(field.Calls, 16);
  EXPECT_EQ(field.Points, 4000u);
  EXPECT_EQ(batch.acceptedSteps, 1000);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    ASSERT_EQ(batch.positions[i], rk4Step(field, points[i], 1.3, 0.05).position) << i;
  }
}

TEST(Integrators, RK4BatchFailsAtTheFirstPointThatFailsAlone)
{
  // In u = (1, 0) left of x = 1, NaN beyond, with dt = 0.1: a point at x = 0.95 fails in its
  // fourth stage (x = 1.05), one at 2 in its first. Whatever the stages, the batch reports
  // the lowest index that fails alone, with the message it has alone.
  const NaNBeyondField field;
  for (const std::size_t late : { std::size_t(3), std::size_t(300), std::size_t(700) })
  {
    PointList points(800, Point2(0.0, 0.0));
    points[late] = Point2(0.95, 0.0);    // fails in stage 4
    points[late + 5] = Point2(2.0, 0.0); // fails in stage 1
    points[late + 300 < 800 ? late + 300 : 799] = Point2(0.97, 0.0);
    const BatchAdvance batch = rk4Step(field, points, 0.0, 0.1);
    const PointAdvance alone = rk4Step(field, points[late], 0.0, 0.1);
    ASSERT_FALSE(alone.status.isOk());
    EXPECT_EQ(batch.failedIndex, late);
    EXPECT_EQ(batch.fieldStatus, SampleStatus::NonFinite);
    EXPECT_EQ(
      batch.status.message(), "point " + std::to_string(late) + ": " + alone.status.message());
    EXPECT_EQ(batch.acceptedSteps, static_cast<int>(late));
    EXPECT_EQ(batch.positions, points);
  }
  // Velocities that overflow the position fail the point at the end of its step.
  const UniformField huge(Point2(1e307, 0.0));
  const PointList points = { Point2(0.0, 0.0), Point2(1.7e308, 0.0) };
  const BatchAdvance batch = rk4Step(huge, points, 0.0, 1.0);
  EXPECT_EQ(batch.failedIndex, 1u);
  EXPECT_EQ(
    batch.status.message(), "point 1: " + rk4Step(huge, points[1], 0.0, 1.0).status.message());
}

TEST(Integrators, AdaptiveMeetsToleranceOnRotation)
{
  const RigidRotationField rotation(1.0, Point2(0.5, 0.5));
  const Point2 start(1.5, 0.5);
  for (double tol : { 1e-6, 1e-9, 1e-12 })
  {
    AdaptiveOptions options;
    options.absoluteTolerance = tol;
    options.relativeTolerance = tol;
    const PointAdvance r = integrateAdaptive(rotation, start, 0.0, 2 * pi, options);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    // The local error per step is <= tol (in the 4th-order estimate; the kept 5th-order
    // solution is better): over a turn of N accepted steps the global error stays below
    // N tol. Measured: 2.4e-6, 2.2e-9, 2.2e-12 (about 2 tol) with 24, 96, 383 steps.
    const double error = (r.position - start).norm();
    EXPECT_LT(error, r.acceptedSteps * tol) << "tol " << tol << ", " << r.acceptedSteps << " steps";
    EXPECT_GT(r.acceptedSteps, 1);
    // Radius preserved to the same accuracy.
    EXPECT_NEAR((r.position - Point2(0.5, 0.5)).norm(), 1.0, r.acceptedSteps * tol);
  }
}

TEST(Integrators, AdaptiveMatchesFineRK4OnVortex)
{
  const ReversedVortexField vortex(8.0);
  const Point2 start(0.5, 0.75);
  // Reference: RK4 with dt = 1/1000 over [0, 2]: error ~ 1e-13 (C dt^4 with C ~ 0.1).
  Point2 reference = start;
  const int steps = 2000;
  for (int i = 0; i < steps; ++i)
  {
    reference = rk4Step(vortex, reference, i * 1e-3, 1e-3).position;
  }
  AdaptiveOptions options;
  options.absoluteTolerance = 1e-10;
  options.relativeTolerance = 1e-10;
  const PointAdvance r = integrateAdaptive(vortex, start, 0.0, 2.0, options);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_LT((r.position - reference).norm(), r.acceptedSteps * 1e-10);
  // The batch version gives the same, point by point.
  const BatchAdvance batch = integrateAdaptive(vortex, PointList{ start, start }, 0.0, 2.0, options);
  ASSERT_TRUE(batch.status.isOk());
  EXPECT_EQ(batch.positions[0], r.position);
  EXPECT_EQ(batch.positions[1], r.position);
  EXPECT_EQ(batch.acceptedSteps, 2 * r.acceptedSteps);
}

TEST(Integrators, VortexIsReversibleAtPeriod)
{
  // The flow map over [0, T] is the identity. Points on LeVeque's disc of radius 0.15
  // about (0.5, 0.75), stretched into a thin spiral at T/2, come back.
  const double T = 8.0;
  const ReversedVortexField vortex(T);
  AdaptiveOptions options;
  options.absoluteTolerance = 1e-10;
  options.relativeTolerance = 1e-10;
  double worst = 0.0;
  for (int i = 0; i < 8; ++i)
  {
    const double angle = 2 * pi * i / 8;
    const Point2 start(0.5 + 0.15 * std::cos(angle), 0.75 + 0.15 * std::sin(angle));
    const PointAdvance r = integrateAdaptive(vortex, start, 0.0, T, options);
    ASSERT_TRUE(r.status.isOk()) << r.status.message();
    worst = std::max(worst, (r.position - start).norm());
  }
  // Measured: 8.9e-9 at tolerance 1e-10 (313 steps per point; 6.8e-7 at 1e-8, 3.9e-5 at
  // 1e-6): the spiral's stretching amplifies the local errors by ~100.
  EXPECT_LT(worst, 3e-8);
  // RK4 with 400 steps over [0, T] also comes back, to O(dt^4): measured 2.6e-7.
  Point2 x(0.5, 0.6);
  const int steps = 400;
  const double dt = T / steps;
  for (int i = 0; i < steps; ++i)
  {
    x = rk4Step(vortex, x, i * dt, dt).position;
  }
  EXPECT_LT((x - Point2(0.5, 0.6)).norm(), 1e-6);
}

TEST(Integrators, AdaptiveBudgetIsReported)
{
  const RigidRotationField rotation;
  AdaptiveOptions options;
  options.absoluteTolerance = 1e-12;
  options.relativeTolerance = 1e-12;
  options.maxSteps = 5;
  const Point2 start(1.0, 0.0);
  const PointAdvance r = integrateAdaptive(rotation, start, 0.0, 2 * pi, options);
  EXPECT_EQ(r.status.code(), StatusCode::BudgetExhausted);
  EXPECT_NE(r.status.message().find("budget"), std::string::npos) << r.status.message();
  EXPECT_EQ(r.position, start); // nothing moved
  EXPECT_EQ(r.acceptedSteps + r.rejectedSteps, 5);
  const BatchAdvance b =
    integrateAdaptive(rotation, PointList{ Point2(0.0, 0.0), start }, 0.0, 2 * pi, options);
  EXPECT_EQ(b.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(b.failedIndex, 1u); // the centre does not move: its steps are cheap
  EXPECT_EQ(b.positions[1], start);
}

// A batch advanced in the memory of a buffer that held other points (more, or fewer) is
// the batch advanced in fresh memory; so is a failure's (positions: the input).
TEST(Integrators, BatchInAReusedBufferIsTheBatch)
{
  const ReversedVortexField vortex;
  const PointList points = { Point2(0.5, 0.75), Point2(0.2, 0.3), Point2(0.9, 0.1) };
  const PointList more(7, Point2(-1.0, 4.0));
  const PointList fewer(1, Point2(3.0, 3.0));
  for (const PointList& held : { more, fewer })
  {
    EXPECT_EQ(rk4Step(vortex, points, 1.0, 0.1, held).positions,
      rk4Step(vortex, points, 1.0, 0.1).positions);
    EXPECT_EQ(integrateAdaptive(vortex, points, 1.0, 0.1, AdaptiveOptions(), held).positions,
      integrateAdaptive(vortex, points, 1.0, 0.1).positions);
  }
  const NaNBeyondField field;
  const PointList failing = { Point2(0.0, 0.0), Point2(2.0, 1.0) };
  EXPECT_EQ(rk4Step(field, failing, 0.0, 0.1, more).positions, failing);
}

TEST(Integrators, NonFiniteVelocityIsReported)
{
  const NaNBeyondField field;
  // Starting in the NaN region: both integrators fail at once.
  const PointAdvance r = rk4Step(field, Point2(2.0, 0.0), 0.0, 0.1);
  EXPECT_FALSE(r.status.isOk());
  EXPECT_EQ(r.fieldStatus, SampleStatus::NonFinite);
  EXPECT_NE(r.status.message().find("NaN or infinite velocity"), std::string::npos);
  EXPECT_EQ(r.position, Point2(2.0, 0.0));
  const PointAdvance a = integrateAdaptive(field, Point2(2.0, 0.0), 0.0, 0.1);
  EXPECT_EQ(a.fieldStatus, SampleStatus::NonFinite);
  EXPECT_NE(a.status.message().find("NaN or infinite velocity"), std::string::npos);
  // RK4: a stage lands in the NaN region.
  const PointAdvance stage = rk4Step(field, Point2(0.5, 0.0), 0.0, 1.0);
  EXPECT_EQ(stage.fieldStatus, SampleStatus::NonFinite);
  // Adaptive: the point runs into the NaN region before t + dt; steps shrink to nothing,
  // then the field failure is reported, and the point stays where it started.
  const PointAdvance runs = integrateAdaptive(field, Point2(0.5, 0.0), 0.0, 1.0);
  EXPECT_EQ(runs.fieldStatus, SampleStatus::NonFinite);
  EXPECT_EQ(runs.position, Point2(0.5, 0.0));
  // Batch: the failing point is named, positions are the input.
  const PointList points = { Point2(0.0, 0.0), Point2(2.0, 1.0) };
  const BatchAdvance b = rk4Step(field, points, 0.0, 0.1);
  EXPECT_FALSE(b.status.isOk());
  EXPECT_EQ(b.failedIndex, 1u);
  EXPECT_EQ(b.positions, points);
  EXPECT_NE(b.status.message().find("point 1"), std::string::npos) << b.status.message();
}

TEST(Integrators, OutOfDomainIsReported)
{
  const HalfPlaneField field;
  const PointAdvance r = rk4Step(field, Point2(0.5, 0.0), 0.0, 1.0);
  EXPECT_EQ(r.fieldStatus, SampleStatus::OutOfDomain);
  EXPECT_NE(r.status.message().find("outside the domain"), std::string::npos) << r.status.message();
  const PointAdvance a = integrateAdaptive(field, Point2(0.5, 0.0), 0.0, 1.0);
  EXPECT_EQ(a.fieldStatus, SampleStatus::OutOfDomain);
  EXPECT_EQ(a.position, Point2(0.5, 0.0));
  // Inside the domain all the way: fine, and exact (uniform field).
  const PointAdvance ok = integrateAdaptive(field, Point2(0.0, 0.0), 0.0, 0.75);
  ASSERT_TRUE(ok.status.isOk());
  EXPECT_NEAR(ok.position.x(), 0.75, 1e-15);
  // Starting inside the cylinder.
  const CylinderFlowField cylinder(1.0, 1.0);
  EXPECT_EQ(rk4Step(cylinder, Point2(0.2, 0.1), 0.0, 0.1).fieldStatus, SampleStatus::OutOfDomain);
}

TEST(Integrators, AdaptiveRejectsTrialStepsThatLeaveTheDomain)
{
  // Near the front stagnation point a one-shot step of dt = 4 lands inside the cylinder;
  // the adaptive pair backs off and passes around it. Streamlines of potential flow keep
  // the stream function psi = U y (1 - a^2 / r^2) constant.
  const CylinderFlowField cylinder(1.0, 1.0);
  const Point2 start(-2.0, 0.05);
  EXPECT_EQ(rk4Step(cylinder, start, 0.0, 4.0).fieldStatus, SampleStatus::OutOfDomain);
  AdaptiveOptions options;
  options.absoluteTolerance = 1e-10;
  options.relativeTolerance = 1e-10;
  const PointAdvance r = integrateAdaptive(cylinder, start, 0.0, 4.0, options);
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_GE(r.position.norm(), 1.0);
  auto psi = [](const Point2& x) { return x.y() * (1.0 - 1.0 / x.squaredNorm()); };
  EXPECT_NEAR(psi(r.position), psi(start), 1e-8);
}

TEST(Integrators, BadInputThrows)
{
  const RigidRotationField rotation;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Point2 x(1.0, 0.0);
  for (double dt : { 0.0, -0.1, nan, inf })
  {
    EXPECT_THROW(rk4Step(rotation, x, 0.0, dt), InputError);
    EXPECT_THROW(rk4Step(rotation, PointList{ x }, 0.0, dt), InputError);
    EXPECT_THROW(integrateAdaptive(rotation, x, 0.0, dt), InputError);
    EXPECT_THROW(integrateAdaptive(rotation, PointList{ x }, 0.0, dt), InputError);
  }
  EXPECT_THROW(rk4Step(rotation, x, nan, 0.1), InputError);
  EXPECT_THROW(integrateAdaptive(rotation, x, inf, 0.1), InputError);
  EXPECT_THROW(rk4Step(rotation, Point2(nan, 0.0), 0.0, 0.1), InputError);
  EXPECT_THROW(rk4Step(rotation, PointList{ x, Point2(0.0, inf) }, 0.0, 0.1), InputError);
  EXPECT_THROW(integrateAdaptive(rotation, Point2(0.0, nan), 0.0, 0.1), InputError);
  AdaptiveOptions bad;
  bad.absoluteTolerance = 0.0;
  EXPECT_THROW(integrateAdaptive(rotation, x, 0.0, 0.1, bad), InputError);
  bad = AdaptiveOptions();
  bad.relativeTolerance = nan;
  EXPECT_THROW(integrateAdaptive(rotation, x, 0.0, 0.1, bad), InputError);
  bad = AdaptiveOptions();
  bad.maxSteps = 0;
  EXPECT_THROW(integrateAdaptive(rotation, x, 0.0, 0.1, bad), InputError);
  bad = AdaptiveOptions();
  bad.maxFactor = 0.5;
  EXPECT_THROW(integrateAdaptive(rotation, x, 0.0, 0.1, bad), InputError);
}
