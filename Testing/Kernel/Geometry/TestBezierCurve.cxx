// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BezierCurve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace bezmesh;

namespace
{
double binomial(int n, int k)
{
  double value = 1.0;
  for (int i = 1; i <= k; ++i)
  {
    value = value * (n - k + i) / i;
  }
  return value;
}

// Explicit Bernstein sum, independent of de Casteljau.
Point2 bernsteinSum(const PointList& p, double t)
{
  const int n = static_cast<int>(p.size()) - 1;
  Point2 sum = Point2::Zero();
  for (int i = 0; i <= n; ++i)
  {
    sum += binomial(n, i) * std::pow(t, i) * std::pow(1.0 - t, n - i) * p[i];
  }
  return sum;
}

PointList randomPoints(std::mt19937& rng, int count)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PointList p;
  for (int i = 0; i < count; ++i)
  {
    p.emplace_back(u(rng), u(rng));
  }
  return p;
}

// Power-basis polynomial coefficients a_k (k = 0..n) for x and y, and the Bernstein
// control points of the same polynomial: P_i = sum_{k<=i} C(i,k)/C(n,k) a_k.
struct PolynomialCurve
{
  std::vector<double> ax, ay;

  Point2 value(double t) const
  {
    Point2 v = Point2::Zero();
    for (std::size_t k = ax.size(); k-- > 0;)
    {
      v = v * t + Point2(ax[k], ay[k]);
    }
    return v;
  }

  Point2 slope(double t) const
  {
    Point2 v = Point2::Zero();
    for (std::size_t k = ax.size(); k-- > 1;)
    {
      v = v * t + static_cast<double>(k) * Point2(ax[k], ay[k]);
    }
    return v;
  }

  PointList bernstein() const
  {
    const int n = static_cast<int>(ax.size()) - 1;
    PointList p(n + 1, Point2::Zero());
    for (int i = 0; i <= n; ++i)
    {
      for (int k = 0; k <= i; ++k)
      {
        p[i] += binomial(i, k) / binomial(n, k) * Point2(ax[k], ay[k]);
      }
    }
    return p;
  }
};
}

TEST(BezierCurve, EvaluateMatchesBernsteinSumDegrees1To6)
{
  std::mt19937 rng(1);
  for (int n = 1; n <= 6; ++n)
  {
    const PointList p = randomPoints(rng, n + 1);
    const BezierCurve curve(p);
    EXPECT_EQ(curve.degree(), n);
    for (int k = 0; k <= 100; ++k)
    {
      const double t = -0.25 + 1.5 * k / 100.0;
      // Both are sums of at most 2^n terms of size <= 2.25^n with coordinates <= 1; a
      // few hundred ulps cover the rounding of either.
      EXPECT_LT((curve.evaluate(t) - bernsteinSum(p, t)).norm(), 1e-13) << "n=" << n << " t=" << t;
    }
    // End points are reproduced exactly (the recurrence only mixes with weight 0).
    EXPECT_EQ(curve.evaluate(0.0), p.front());
    EXPECT_EQ(curve.evaluate(1.0), p.back());
  }
}

TEST(BezierCurve, DerivativeMatchesPolynomialAndDifferences)
{
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 6; ++n)
  {
    PolynomialCurve poly;
    for (int k = 0; k <= n; ++k)
    {
      poly.ax.push_back(u(rng));
      poly.ay.push_back(u(rng));
    }
    const BezierCurve curve(poly.bernstein());
    const BezierCurve hodograph = curve.derivative();
    EXPECT_EQ(hodograph.degree(), std::max(n - 1, 1));
    for (int k = 0; k <= 50; ++k)
    {
      const double t = k / 50.0;
      // Coefficients are O(1) and n <= 6: rounding stays far below 1e-12.
      EXPECT_LT((curve.evaluate(t) - poly.value(t)).norm(), 1e-12);
      EXPECT_LT((curve.derivativeAt(t) - poly.slope(t)).norm(), 1e-12) << "n=" << n;
      EXPECT_LT((hodograph.evaluate(t) - poly.slope(t)).norm(), 1e-12) << "n=" << n;
      // Central difference: truncation h^2/6 |C'''| <= 1e-10 * 6 * 6^3, rounding 1e-16/h.
      const double h = 1e-5;
      const Point2 difference = (curve.evaluate(t + h) - curve.evaluate(t - h)) / (2.0 * h);
      EXPECT_LT((difference - curve.derivativeAt(t)).norm(), 2e-7);
    }
  }
}

TEST(BezierCurve, DerivativeOfSegmentIsConstantDegreeOne)
{
  const BezierCurve segment({ Point2(1, 2), Point2(4, -2) });
  const BezierCurve d = segment.derivative();
  ASSERT_EQ(d.degree(), 1);
  EXPECT_EQ(d.controlPoint(0), Point2(3, -4));
  EXPECT_EQ(d.controlPoint(1), Point2(3, -4));
  EXPECT_EQ(segment.derivativeAt(0.3), Point2(3, -4));
}

TEST(BezierCurve, SplitPiecesReproduceTheCurve)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 1; n <= 6; ++n)
  {
    const PointList p = randomPoints(rng, n + 1);
    const BezierCurve curve(p);
    for (int trial = 0; trial < 20; ++trial)
    {
      const double t = trial == 0 ? 0.5 : unit(rng);
      const auto [left, right] = curve.split(t);
      ASSERT_EQ(left.degree(), n);
      ASSERT_EQ(right.degree(), n);
      // The pieces meet exactly at C(t) (same arithmetic as evaluate) and keep the ends.
      EXPECT_EQ(left.endPoint(), right.startPoint());
      EXPECT_EQ(left.endPoint(), curve.evaluate(t));
      EXPECT_EQ(left.startPoint(), p.front());
      EXPECT_EQ(right.endPoint(), p.back());
      for (int k = 0; k <= 40; ++k)
      {
        const double s = k / 40.0;
        // Relative 1e-14 of the coordinate scale (<= 1): n levels of convex combinations.
        EXPECT_LT((left.evaluate(s) - curve.evaluate(t * s)).norm(), 1e-14);
        EXPECT_LT((right.evaluate(s) - curve.evaluate(t + (1.0 - t) * s)).norm(), 1e-14);
      }
    }
  }
}

TEST(BezierCurve, ElevationKeepsTheCurve)
{
  std::mt19937 rng(4);
  for (int n = 1; n <= 6; ++n)
  {
    const BezierCurve curve(randomPoints(rng, n + 1));
    BezierCurve higher = curve.elevated();
    ASSERT_EQ(higher.degree(), n + 1);
    higher = higher.elevated().elevated();
    ASSERT_EQ(higher.degree(), n + 3);
    EXPECT_EQ(higher.startPoint(), curve.startPoint());
    EXPECT_EQ(higher.endPoint(), curve.endPoint());
    for (int k = 0; k <= 50; ++k)
    {
      const double t = k / 50.0;
      EXPECT_LT((higher.evaluate(t) - curve.evaluate(t)).norm(), 1e-14);
    }
  }
  // Degree 1 -> 2 puts the new point at the segment's midpoint.
  const BezierCurve q = BezierCurve({ Point2(0, 0), Point2(2, 4) }).elevated();
  EXPECT_EQ(q.controlPoint(1), Point2(1, 2));
}

TEST(BezierCurve, BoundsContainSamplesAndPolygonBoundsLength)
{
  std::mt19937 rng(5);
  for (int n = 1; n <= 6; ++n)
  {
    const BezierCurve curve(randomPoints(rng, n + 1));
    const Eigen::AlignedBox2d box = curve.controlPolygonBounds();
    // A floating-point convex combination can land one ulp past a face the curve touches.
    Eigen::AlignedBox2d grown = box;
    grown.min().array() -= 1e-15;
    grown.max().array() += 1e-15;
    double chordal = 0.0;
    Point2 previous = curve.startPoint();
    for (int k = 0; k < 1000; ++k)
    {
      const Point2 c = curve.evaluate(k / 999.0);
      EXPECT_TRUE(grown.contains(c)) << "n=" << n << " k=" << k;
      chordal += (c - previous).norm();
      previous = c;
    }
    // Inscribed polyline <= arc length <= control polygon length.
    EXPECT_LE(chordal, curve.controlPolygonLength() * (1.0 + 1e-12));
    for (const Point2& p : curve.controlPoints())
    {
      EXPECT_TRUE(box.contains(p));
    }
  }
  // A straight, uniformly parametrised segment: all three lengths agree.
  const BezierCurve straight({ Point2(0, 0), Point2(1, 1), Point2(2, 2) });
  EXPECT_NEAR(straight.controlPolygonLength(), 2.0 * std::sqrt(2.0), 1e-15);
}

TEST(BezierCurve, Flatness)
{
  EXPECT_DOUBLE_EQ(BezierCurve({ Point2(0, 0), Point2(1, 2), Point2(2, 0) }).flatness(), 2.0);
  // Collinear control points beyond the chord still make a straight curve.
  EXPECT_EQ(BezierCurve({ Point2(0, 0), Point2(3, 0), Point2(-1, 0), Point2(2, 0) }).flatness(), 0.0);
  EXPECT_EQ(BezierCurve({ Point2(0, 0), Point2(5, 5) }).flatness(), 0.0);
  // Cubic with interior points at distances 1 and 3 from the x axis.
  EXPECT_DOUBLE_EQ(BezierCurve({ Point2(0, 0), Point2(1, 1), Point2(2, -3), Point2(4, 0) }).flatness(), 3.0);
  // Closed curve: distance from the start point.
  EXPECT_DOUBLE_EQ(BezierCurve({ Point2(0, 0), Point2(3, 4), Point2(0, 0) }).flatness(), 5.0);
}

TEST(BezierCurve, BadInputThrows)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BezierCurve(PointList{}), InputError);
  EXPECT_THROW(BezierCurve({ Point2(0, 0) }), InputError);
  EXPECT_THROW(BezierCurve({ Point2(0, 0), Point2(nan, 1) }), InputError);
  EXPECT_THROW(BezierCurve({ Point2(0, inf), Point2(1, 1), Point2(2, 0) }), InputError);
  const BezierCurve curve({ Point2(0, 0), Point2(1, 1), Point2(2, 0) });
  EXPECT_THROW(curve.evaluate(nan), InputError);
  EXPECT_THROW(curve.derivativeAt(inf), InputError);
  EXPECT_THROW(curve.split(nan), InputError);
  try
  {
    BezierCurve single({ Point2(0, 0) });
    ADD_FAILURE() << "a one-point curve was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("BezierCurve"), std::string::npos);
  }
}
