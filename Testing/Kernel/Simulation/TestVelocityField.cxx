// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/VelocityField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

using namespace bezmesh;

namespace
{

constexpr double pi = 3.14159265358979323846;

const PointList& samplePoints()
{
  static const PointList points = { Point2(0.3, 0.7), Point2(-1.25, 0.5), Point2(2.0, -1.5),
    Point2(0.1, 0.9), Point2(0.6, 0.2), Point2(-0.7, -0.4) };
  return points;
}

// Central-difference divergence. With h = 1e-5 the truncation error is ~h^2 |u'''| ~ 1e-10
// and the rounding error ~ eps |u| / h ~ 1e-11, both far below 1e-6.
double divergence(const VelocityField& f, const Point2& x, double t)
{
  const double h = 1e-5;
  const Point2 ex(h, 0.0), ey(0.0, h);
  return (f.velocity(x + ex, t).x() - f.velocity(x - ex, t).x()) / (2 * h) +
    (f.velocity(x + ey, t).y() - f.velocity(x - ey, t).y()) / (2 * h);
}

double curl(const VelocityField& f, const Point2& x, double t)
{
  const double h = 1e-5;
  const Point2 ex(h, 0.0), ey(0.0, h);
  return (f.velocity(x + ex, t).y() - f.velocity(x - ex, t).y()) / (2 * h) -
    (f.velocity(x + ey, t).x() - f.velocity(x - ey, t).x()) / (2 * h);
}

class NaNField : public VelocityField
{
public:
  Point2 velocity(const Point2&, double) const override
  {
    return Point2(std::numeric_limits<double>::quiet_NaN(), 0.0);
  }
};

} // namespace

TEST(VelocityField, UniformIsConstant)
{
  const UniformField f(Point2(2.0, -0.5));
  for (const Point2& x : samplePoints())
  {
    EXPECT_EQ(f.velocity(x, 3.0), Point2(2.0, -0.5));
  }
  EXPECT_TRUE(f.isSteady());
  EXPECT_EQ(UniformField().velocity(Point2(5, 5), 0.0), Point2(1.0, 0.0));
}

TEST(VelocityField, RigidRotationMatchesFormula)
{
  const Point2 c(0.5, -0.25);
  const RigidRotationField f(2.0, c);
  for (const Point2& x : samplePoints())
  {
    const Point2 u = f.velocity(x, 0.0);
    EXPECT_DOUBLE_EQ(u.x(), -2.0 * (x.y() - c.y()));
    EXPECT_DOUBLE_EQ(u.y(), 2.0 * (x.x() - c.x()));
    // Tangential: u . (x - c) = 0, up to rounding of the products.
    EXPECT_NEAR(u.dot(x - c), 0.0, 1e-15);
    EXPECT_NEAR(divergence(f, x, 0.0), 0.0, 1e-6);
    EXPECT_NEAR(curl(f, x, 0.0), 4.0, 1e-6); // vorticity 2 omega
  }
  EXPECT_EQ(f.velocity(c, 0.0), Point2(0.0, 0.0));
}

TEST(VelocityField, ShearMatchesFormula)
{
  const ShearField f(3.0);
  for (const Point2& x : samplePoints())
  {
    EXPECT_EQ(f.velocity(x, 1.0), Point2(3.0 * x.y(), 0.0));
    EXPECT_NEAR(divergence(f, x, 0.0), 0.0, 1e-6);
  }
}

TEST(VelocityField, CylinderMatchesFormula)
{
  const double U = 1.5, a = 0.5;
  const Point2 c(1.0, 2.0);
  const CylinderFlowField f(U, a, c);
  for (const Point2& p : samplePoints())
  {
    const Point2 x = c + 3.0 * p; // all outside r = a
    const Point2 d = x - c;
    const double r2 = d.squaredNorm();
    const FieldSample s = f.sample(x, 0.0);
    ASSERT_EQ(s.status, SampleStatus::Ok);
    EXPECT_NEAR(s.velocity.x(), U * (1 - a * a * (d.x() * d.x() - d.y() * d.y()) / (r2 * r2)), 1e-15);
    EXPECT_NEAR(s.velocity.y(), -2 * U * a * a * d.x() * d.y() / (r2 * r2), 1e-15);
    EXPECT_NEAR(divergence(f, x, 0.0), 0.0, 1e-6);
    EXPECT_NEAR(curl(f, x, 0.0), 0.0, 1e-6); // potential flow
  }
}

TEST(VelocityField, CylinderStagnationTopSpeedAndFarField)
{
  const double U = 2.0, a = 0.5; // powers of two: the special values come out exactly
  const CylinderFlowField f(U, a);
  EXPECT_EQ(f.velocity(Point2(a, 0.0), 0.0), Point2(0.0, 0.0));
  EXPECT_EQ(f.velocity(Point2(-a, 0.0), 0.0), Point2(0.0, 0.0));
  EXPECT_EQ(f.velocity(Point2(0.0, a), 0.0), Point2(2 * U, 0.0));
  EXPECT_EQ(f.velocity(Point2(0.0, -a), 0.0), Point2(2 * U, 0.0));
  // |u - U| = U a^2 / r^2 exactly (the doublet's speed).
  for (double angle : { 0.0, 0.7, 1.9, 3.0, 4.4 })
  {
    const double r = 1000.0 * a;
    const Point2 x(r * std::cos(angle), r * std::sin(angle));
    EXPECT_NEAR((f.velocity(x, 0.0) - Point2(U, 0.0)).norm(), U * a * a / (r * r), 1e-15);
  }
  // The surface is a streamline: u . n = 0 on r = a.
  for (double angle : { 0.3, 1.2, 2.5, 4.0, 5.5 })
  {
    const Point2 n(std::cos(angle), std::sin(angle));
    EXPECT_NEAR(f.velocity(a * n, 0.0).dot(n), 0.0, 1e-14);
  }
}

TEST(VelocityField, CylinderInsideIsOutOfDomain)
{
  const CylinderFlowField f(1.0, 1.0, Point2(1.0, 0.0));
  const FieldSample s = f.sample(Point2(1.5, 0.2), 0.0);
  EXPECT_EQ(s.status, SampleStatus::OutOfDomain);
  EXPECT_FALSE(isFinite(s.velocity));
  EXPECT_FALSE(isFinite(f.velocity(Point2(1.0, 0.0), 0.0))); // the centre
  const Status st = sampleError(s, Point2(1.5, 0.2), 0.0, "test");
  EXPECT_EQ(st.code(), StatusCode::InvalidInput);
  EXPECT_NE(st.message().find("outside the domain"), std::string::npos) << st.message();
}

TEST(VelocityField, ChannelWallsAreStreamlines)
{
  const double U = 1.0, a = 0.25, H = 1.0;
  for (int K : { 10, 40 })
  {
    const ChannelCylinderFlowField f(U, a, H, K);
    // Header estimate U (a/H)^2 / (4 K^3): 1.56e-5 (K = 10), 2.44e-7 (K = 40); measured max
    // |v| on the walls for |x| <= H: 1.34e-5 and 2.35e-7 (the estimate is nearly sharp, at
    // x = +-H). Without the tail, the unpaired image alone would give ~ U a^2 / ((2K+1)H)^2.
    const double tolerance = U * (a / H) * (a / H) / (4.0 * K * K * K);
    double worst = 0.0;
    for (int i = -20; i <= 20; ++i)
    {
      const double x = H * i / 20.0;
      for (double y : { -H, H })
      {
        const FieldSample s = f.sample(Point2(x, y), 0.0);
        ASSERT_EQ(s.status, SampleStatus::Ok);
        worst = std::max(worst, std::abs(s.velocity.y()));
      }
    }
    EXPECT_LT(worst, tolerance) << "K = " << K;
  }
  // The infinite row: the walls are streamlines to rounding, however far downstream.
  const ChannelCylinderFlowField exact(U, a, H, ChannelCylinderFlowField::allImages);
  for (double x : { -6.0, -1.0, 0.0, 0.5, 3.0, 6.0 })
  {
    EXPECT_NEAR(exact.velocity(Point2(x, H), 0.0).y(), 0.0, 1e-14);
    EXPECT_NEAR(exact.velocity(Point2(x, -H), 0.0).y(), 0.0, 1e-14);
  }
}

TEST(VelocityField, ChannelTruncationMatchesClosedForm)
{
  const double U = 1.0, a = 0.25, H = 1.0;
  const ChannelCylinderFlowField exact(U, a, H, ChannelCylinderFlowField::allImages);
  const ChannelCylinderFlowField truncated(U, a, H, 20);
  for (const Point2& x : { Point2(0.5, 0.0), Point2(-0.3, 0.6), Point2(1.0, -0.9), Point2(0.0, 0.3) })
  {
    // Error bound of the header: 2 U a^2 |z|^2 / (K^3 (2H)^4).
    const double bound = 2 * U * a * a * x.squaredNorm() / (20.0 * 20 * 20 * 16 * H * H * H * H);
    EXPECT_LT((exact.velocity(x, 0.0) - truncated.velocity(x, 0.0)).norm(), bound + 1e-15);
    EXPECT_NEAR(divergence(truncated, x, 0.0), 0.0, 1e-6);
    EXPECT_NEAR(curl(truncated, x, 0.0), 0.0, 1e-6);
  }
  // Far upstream the channel flow is the stream U (exponentially).
  EXPECT_NEAR((exact.velocity(Point2(-20.0, 0.3), 0.0) - Point2(U, 0.0)).norm(), 0.0, 1e-12);
  // A wide channel tends to the free cylinder: the images add ~ U a^2 pi^2 / (12 H^2).
  const double wide = 100.0;
  const ChannelCylinderFlowField channel(U, a, wide, ChannelCylinderFlowField::allImages);
  const CylinderFlowField free(U, a);
  const Point2 x(0.0, 0.5);
  EXPECT_NEAR(channel.velocity(x, 0.0).x() - free.velocity(x, 0.0).x(),
    U * a * a * pi * pi / (12 * wide * wide), 1e-9);
}

TEST(VelocityField, ChannelOutsideIsOutOfDomain)
{
  const ChannelCylinderFlowField f(1.0, 0.25, 1.0, 10, Point2(0.0, 1.0));
  EXPECT_EQ(f.sample(Point2(0.1, 1.0), 0.0).status, SampleStatus::OutOfDomain); // inside
  EXPECT_EQ(f.sample(Point2(3.0, 2.5), 0.0).status, SampleStatus::OutOfDomain); // above
  EXPECT_EQ(f.sample(Point2(3.0, -0.5), 0.0).status, SampleStatus::OutOfDomain); // below
  EXPECT_EQ(f.sample(Point2(3.0, 0.0), 0.0).status, SampleStatus::Ok); // on the wall
  EXPECT_EQ(f.imageCount(), 10);
}

TEST(VelocityField, ReversedVortexMatchesFormula)
{
  const double T = 8.0;
  const ReversedVortexField f(T);
  EXPECT_FALSE(f.isSteady());
  for (const Point2& x : samplePoints())
  {
    for (double t : { 0.0, 1.3, 4.0, 6.1 })
    {
      const double c = std::cos(pi * t / T);
      const Point2 u = f.velocity(x, t);
      const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y());
      EXPECT_NEAR(u.x(), sx * sx * std::sin(2 * pi * x.y()) * c, 1e-15);
      EXPECT_NEAR(u.y(), -std::sin(2 * pi * x.x()) * sy * sy * c, 1e-15);
      EXPECT_NEAR(divergence(f, x, t), 0.0, 1e-6);
      // Reversal: u(x, T - t) = -u(x, t).
      EXPECT_NEAR((f.velocity(x, T - t) + u).norm(), 0.0, 1e-15);
    }
  }
  // At t = T/2 the flow stops.
  EXPECT_NEAR(f.velocity(Point2(0.3, 0.7), T / 2).norm(), 0.0, 1e-16);
  // The unit square is invariant: no normal velocity on its sides (sin(pi) ~ 1.2e-16).
  for (double s : { 0.1, 0.45, 0.8 })
  {
    EXPECT_NEAR(f.velocity(Point2(0.0, s), 0.0).x(), 0.0, 1e-15);
    EXPECT_NEAR(f.velocity(Point2(1.0, s), 0.0).x(), 0.0, 1e-15);
    EXPECT_NEAR(f.velocity(Point2(s, 0.0), 0.0).y(), 0.0, 1e-15);
    EXPECT_NEAR(f.velocity(Point2(s, 1.0), 0.0).y(), 0.0, 1e-15);
  }
}

TEST(VelocityField, NonFiniteVelocityIsReported)
{
  const NaNField f;
  const FieldSample s = f.sample(Point2(0.0, 0.0), 0.0);
  EXPECT_EQ(s.status, SampleStatus::NonFinite);
  const Status st = sampleError(s, Point2(0.0, 0.0), 0.0, "where");
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("NaN or infinite velocity"), std::string::npos) << st.message();
  EXPECT_TRUE(sampleError(FieldSample(), Point2(0, 0), 0.0, "where").isOk());
  // A NaN point in a field with a domain is a non-finite sample, not an out-of-domain one.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CylinderFlowField().sample(Point2(nan, 0.0), 0.0).status, SampleStatus::NonFinite);
  EXPECT_EQ(ChannelCylinderFlowField().sample(Point2(nan, 0.0), 0.0).status, SampleStatus::NonFinite);
  EXPECT_EQ(UniformField().sample(Point2(nan, 0.0), 0.0).status, SampleStatus::Ok); // constant
}

TEST(VelocityField, BadParametersThrow)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(UniformField(Point2(nan, 0.0)), InputError);
  EXPECT_THROW(RigidRotationField{ inf }, InputError);
  EXPECT_THROW(RigidRotationField(1.0, Point2(0.0, nan)), InputError);
  EXPECT_THROW(ShearField{ nan }, InputError);
  EXPECT_THROW(CylinderFlowField(1.0, 0.0), InputError);
  EXPECT_THROW(CylinderFlowField(1.0, -1.0), InputError);
  EXPECT_THROW(CylinderFlowField(nan, 1.0), InputError);
  EXPECT_THROW(ChannelCylinderFlowField(1.0, 1.0, 1.0), InputError);  // a = H
  EXPECT_THROW(ChannelCylinderFlowField(1.0, 0.25, 1.0, -2), InputError);
  EXPECT_THROW(ChannelCylinderFlowField(1.0, 0.25, inf), InputError);
  EXPECT_THROW(ReversedVortexField(0.0), InputError);
  EXPECT_THROW(ReversedVortexField{ nan }, InputError);
}
