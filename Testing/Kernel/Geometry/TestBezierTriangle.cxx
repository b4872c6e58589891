// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BezierTriangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace bezmesh;

namespace
{

double factorial(int n)
{
  return n <= 1 ? 1.0 : n * factorial(n - 1);
}

double bernstein(int i, int j, int k, const Barycentric& b)
{
  return factorial(i + j + k) / (factorial(i) * factorial(j) * factorial(k)) *
    std::pow(b.u, i) * std::pow(b.v, j) * std::pow(b.w, k);
}

double zeroOf(double)
{
  return 0.0;
}

Point2 zeroOf(const Point2&)
{
  return Point2::Zero();
}

double magnitude(double x)
{
  return std::abs(x);
}

double magnitude(const Point2& p)
{
  return p.norm();
}

// The explicit sum of b_{ijk} B_{ijk}: an evaluation independent of de Casteljau.
template <typename T>
T bernsteinSum(const BezierTriangle<T>& t, const Barycentric& b)
{
  const int n = t.degree();
  T sum = zeroOf(t.controlPoints()[0]);
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n - i; ++j)
    {
      sum = sum + bernstein(i, j, n - i - j, b) * t.at(i, j);
    }
  }
  return sum;
}

// n sum (b_{i+1,j,k} - b_{i,j,k+1}) B^{n-1}_{ijk} (and with j + 1 for d/dv), explicitly.
template <typename T>
T bernsteinDerivative(const BezierTriangle<T>& t, const Barycentric& b, bool alongV)
{
  const int n = t.degree();
  T sum = zeroOf(t.controlPoints()[0]);
  for (int i = 0; i <= n - 1; ++i)
  {
    for (int j = 0; j <= n - 1 - i; ++j)
    {
      const T diff = alongV ? T(t.at(i, j + 1) - t.at(i, j)) : T(t.at(i + 1, j) - t.at(i, j));
      sum = sum + bernstein(i, j, n - 1 - i - j, b) * diff;
    }
  }
  return static_cast<double>(n) * sum;
}

class Random
{
public:
  explicit Random(unsigned seed)
    : Engine(seed)
  {
  }
  double uniform(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Engine);
  }
  // Uniform in the reference triangle.
  Barycentric barycentric()
  {
    double u = this->uniform(0.0, 1.0);
    double v = this->uniform(0.0, 1.0);
    if (u + v > 1.0)
    {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    return Barycentric{ u, v, 1.0 - u - v };
  }
  Point2 point(double lo, double hi) { return Point2(this->uniform(lo, hi), this->uniform(lo, hi)); }
  void fill(std::vector<double>& values)
  {
    for (double& x : values)
    {
      x = this->uniform(-1.0, 1.0);
    }
  }
  void fill(std::vector<Point2>& values)
  {
    for (Point2& x : values)
    {
      x = this->point(-1.0, 1.0);
    }
  }

private:
  std::mt19937_64 Engine;
};

template <typename T>
BezierTriangle<T> randomTriangle(Random& random, int degree)
{
  std::vector<T> points(BezierTriangle<T>::pointCount(degree));
  random.fill(points);
  return BezierTriangle<T>(degree, points);
}

// Composition of barycentrics: local coordinates `x` in the sub-triangle with corners
// a, b, c (barycentrics of the parent) give these parent barycentrics.
Barycentric compose(const Barycentric& a, const Barycentric& b, const Barycentric& c,
  const Barycentric& x)
{
  return Barycentric{ x.u * a.u + x.v * b.u + x.w * c.u, x.u * a.v + x.v * b.v + x.w * c.v,
    x.u * a.w + x.v * b.w + x.w * c.w };
}

// A quadratic triangle (VTK order) from a straight triangle with each mid-edge control
// point pushed along the edge normal by `bulge` times the edge length (positive: outward
// for a counter-clockwise triangle).
QuadraticTriangle bulgedTriangle(const Point2& a, const Point2& b, const Point2& c,
  const std::array<double, 3>& bulge)
{
  QuadraticTriangle q{ a, b, c, Point2::Zero(), Point2::Zero(), Point2::Zero() };
  for (int e = 0; e < 3; ++e)
  {
    const Point2& s = q[e];
    const Point2& t = q[(e + 1) % 3];
    const Point2 d = t - s;
    const Point2 outward(d.y(), -d.x());
    q[3 + e] = 0.5 * (s + t) + bulge[e] * outward;
  }
  return q;
}

double jacobian(const BezierTriangle<Point2>& t, const Barycentric& b)
{
  return cross(t.derivativeU(b), t.derivativeV(b));
}

// Smallest Jacobian over a fine grid of the reference triangle: positive on a valid
// triangle (used to keep random test triangles clearly valid).
double smallestJacobianOnGrid(const BezierTriangle<Point2>& t)
{
  const int steps = 20;
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= steps; ++i)
  {
    for (int j = 0; j <= steps - i; ++j)
    {
      const double u = double(i) / steps;
      const double v = double(j) / steps;
      smallest = std::min(smallest, jacobian(t, Barycentric{ u, v, 1.0 - u - v }));
    }
  }
  return smallest;
}

} // namespace

// ---------------------------------------------------------------------------------------
// Construction and indexing

TEST(BezierTriangle, RejectsBadInput)
{
  EXPECT_THROW(BezierTriangle<double>(0, { 1.0 }), InputError);
  EXPECT_THROW(BezierTriangle<double>(2, { 1.0, 2.0, 3.0 }), InputError);
  EXPECT_THROW(BezierTriangle<double>(1, { 1.0, 2.0, 3.0, 4.0 }), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BezierTriangle<double>(1, { 1.0, nan, 3.0 }), InputError);
  EXPECT_THROW(BezierTriangle<double>(1, { 1.0, 2.0, -inf }), InputError);
  EXPECT_THROW(BezierTriangle<Point2>(1, { Point2(0, 0), Point2(1, 0) }), InputError);
  EXPECT_THROW(
    BezierTriangle<Point2>(1, { Point2(0, 0), Point2(1, nan), Point2(0, 1) }), InputError);
  EXPECT_THROW(
    BezierTriangle<Point2>(1, { Point2(inf, 0), Point2(1, 0), Point2(0, 1) }), InputError);
  EXPECT_NO_THROW(BezierTriangle<Point2>(1, { Point2(0, 0), Point2(1, 0), Point2(0, 1) }));
}

TEST(BezierTriangle, IndexIsLexicographicByIThenJDescending)
{
  for (int n = 1; n <= 6; ++n)
  {
    int expected = 0;
    for (int i = n; i >= 0; --i)
    {
      for (int j = n - i; j >= 0; --j)
      {
        EXPECT_EQ(BezierTriangle<double>::index(n, i, j), expected) << n << " " << i << " " << j;
        ++expected;
      }
    }
    EXPECT_EQ(expected, BezierTriangle<double>::pointCount(n));
  }
  // Degree 2 spelled out: b200 b110 b101 b020 b011 b002.
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 2, 0), 0);
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 1, 1), 1);
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 1, 0), 2);
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 0, 2), 3);
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 0, 1), 4);
  EXPECT_EQ(BezierTriangle<Point2>::index(2, 0, 0), 5);

  const BezierTriangle<double> t(2, { 0.0, 1.0, 2.0, 3.0, 4.0, 5.0 });
  EXPECT_EQ(t.at(1, 0), 2.0);
  EXPECT_EQ(t.at(0, 2), 3.0);
}

// ---------------------------------------------------------------------------------------
// Evaluation and derivatives

template <typename T>
void checkEvaluationAgainstBernsteinSums(unsigned seed)
{
  Random random(seed);
  for (int n = 1; n <= 5; ++n)
  {
    for (int trial = 0; trial < 10; ++trial)
    {
      const BezierTriangle<T> t = randomTriangle<T>(random, n);
      // Corners interpolate exactly (de Casteljau with a unit weight copies the point).
      EXPECT_EQ(t.evaluate(Barycentric{ 1, 0, 0 }), t.at(n, 0));
      EXPECT_EQ(t.evaluate(Barycentric{ 0, 1, 0 }), t.at(0, n));
      EXPECT_EQ(t.evaluate(Barycentric{ 0, 0, 1 }), t.at(0, 0));
      for (int s = 0; s < 50; ++s)
      {
        const Barycentric b = random.barycentric();
        // Both are sums of at most 21 terms of size <= |b| <= sqrt(2) with convex weights:
        // rounding stays below 1e-14.
        EXPECT_LT(magnitude(T(t.evaluate(b) - bernsteinSum(t, b))), 1e-14) << "degree " << n;
      }
    }
  }
}

TEST(BezierTriangle, EvaluateMatchesBernsteinSumsScalar)
{
  checkEvaluationAgainstBernsteinSums<double>(1);
}

TEST(BezierTriangle, EvaluateMatchesBernsteinSumsPoint)
{
  checkEvaluationAgainstBernsteinSums<Point2>(2);
}

TEST(BezierTriangle, EvaluateKnownQuadratic)
{
  // f = u^2 + 2 u v * 2 + 2 u w * 3 + v^2 * 4 + 2 v w * 5 + w^2 * 6 at (1/4, 1/4, 1/2):
  // 1/16 + 4/16 + 12/16 + 4/16 + 20/16 + 24/16 = 65/16, all dyadic so exact.
  const BezierTriangle<double> t(2, { 1, 2, 3, 4, 5, 6 });
  EXPECT_EQ(t.evaluate(Barycentric{ 0.25, 0.25, 0.5 }), 65.0 / 16.0);
  // The same patch at degree 3 goes through de Casteljau (no closed form): same value.
  EXPECT_DOUBLE_EQ(t.elevated().evaluate(Barycentric{ 0.25, 0.25, 0.5 }), 65.0 / 16.0);
}

template <typename T>
void checkDerivatives(unsigned seed)
{
  Random random(seed);
  for (int n = 1; n <= 5; ++n)
  {
    for (int trial = 0; trial < 10; ++trial)
    {
      const BezierTriangle<T> t = randomTriangle<T>(random, n);
      for (int s = 0; s < 20; ++s)
      {
        const Barycentric b = random.barycentric();
        // Analytic formula: only rounding differs (sums of O(n) terms of size O(n)).
        EXPECT_LT(magnitude(T(t.derivativeU(b) - bernsteinDerivative(t, b, false))), 1e-13);
        EXPECT_LT(magnitude(T(t.derivativeV(b) - bernsteinDerivative(t, b, true))), 1e-13);

        // Central differences along (u - w) and (v - w): truncation h^2/6 |f'''| with
        // |f'''| <= n^3 max|b| ~ 125, plus rounding 1e-16 / h: about 1e-8 at h = 1e-5.
        const double h = 1e-5;
        const T du = (t.evaluate(Barycentric{ b.u + h, b.v, b.w - h }) -
                       t.evaluate(Barycentric{ b.u - h, b.v, b.w + h })) /
          (2 * h);
        const T dv = (t.evaluate(Barycentric{ b.u, b.v + h, b.w - h }) -
                       t.evaluate(Barycentric{ b.u, b.v - h, b.w + h })) /
          (2 * h);
        EXPECT_LT(magnitude(T(t.derivativeU(b) - du)), 1e-7);
        EXPECT_LT(magnitude(T(t.derivativeV(b) - dv)), 1e-7);

        T value = zeroOf(t.controlPoints()[0]);
        T eu = value;
        T ev = value;
        t.evaluateWithDerivatives(b, value, eu, ev);
        EXPECT_LT(magnitude(T(value - t.evaluate(b))), 1e-14);
        EXPECT_EQ(eu, t.derivativeU(b));
        EXPECT_EQ(ev, t.derivativeV(b));
      }
    }
  }
}

TEST(BezierTriangle, DerivativesScalar)
{
  checkDerivatives<double>(3);
}

TEST(BezierTriangle, DerivativesPoint)
{
  checkDerivatives<Point2>(4);
}

TEST(BezierTriangle, LinearPrecision)
{
  // Control points at the images of the domain points (i, j, k) / n under an affine map
  // L(u, v, w) = u P0 + v P1 + w P2 reproduce L exactly; the derivatives are P0 - P2 and
  // P1 - P2 everywhere.
  const Point2 p0(0.3, -1.2);
  const Point2 p1(2.5, 0.7);
  const Point2 p2(-0.4, 1.9);
  Random random(5);
  for (int n : { 2, 3 })
  {
    std::vector<Point2> points(BezierTriangle<Point2>::pointCount(n));
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n - i; ++j)
      {
        const int k = n - i - j;
        points[BezierTriangle<Point2>::index(n, i, j)] = (i * p0 + j * p1 + k * p2) / n;
      }
    }
    const BezierTriangle<Point2> t(n, points);
    for (int s = 0; s < 200; ++s)
    {
      const Barycentric b = random.barycentric();
      const Point2 expected = b.u * p0 + b.v * p1 + b.w * p2;
      // Exact up to rounding of coordinates of size ~2: 1e-14.
      EXPECT_LT((t.evaluate(b) - expected).norm(), 1e-14);
      EXPECT_LT((t.derivativeU(b) - (p0 - p2)).norm(), 1e-13);
      EXPECT_LT((t.derivativeV(b) - (p1 - p2)).norm(), 1e-13);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Subdivision and degree elevation
//
// Tolerances: de Casteljau is a chain of convex combinations (inside the triangle), so
// each level adds at most a few ulps of max|b| ~ 1.4; splitting and then evaluating is
// about 2n levels, n <= 5: well below 1e-13 for the coordinates used here.

template <typename T>
void checkSplitAt(unsigned seed)
{
  Random random(seed);
  const Barycentric corner[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int n = 1; n <= 5; ++n)
  {
    for (int trial = 0; trial < 5; ++trial)
    {
      const BezierTriangle<T> t = randomTriangle<T>(random, n);
      const Barycentric b = random.barycentric();
      const std::array<BezierTriangle<T>, 3> parts = t.splitAt(b);
      for (int s = 0; s < 3; ++s)
      {
        ASSERT_EQ(parts[s].degree(), n);
        // Sub-triangle s has p in place of corner s.
        Barycentric c[3] = { corner[0], corner[1], corner[2] };
        c[s] = b;
        EXPECT_LT(magnitude(T(parts[s].controlPoints()[0] - t.evaluate(c[0]))), 1e-13);
        for (int q = 0; q < 40; ++q)
        {
          const Barycentric x = random.barycentric();
          const T local = parts[s].evaluate(x);
          const T global = t.evaluate(compose(c[0], c[1], c[2], x));
          EXPECT_LT(magnitude(T(local - global)), 1e-13) << "degree " << n << " part " << s;
        }
      }
      // The edge of sub-triangle s opposite p is the parent's edge, unchanged.
      for (int j = 0; j <= n; ++j)
      {
        EXPECT_EQ(parts[0].at(0, j), t.at(0, j));
        EXPECT_EQ(parts[1].at(j, 0), t.at(j, 0));
      }
    }
  }
}

TEST(BezierTriangle, SplitAtReproducesParentScalar)
{
  checkSplitAt<double>(6);
}

TEST(BezierTriangle, SplitAtReproducesParentPoint)
{
  checkSplitAt<Point2>(7);
}

template <typename T>
void checkSubdivideFour(unsigned seed)
{
  Random random(seed);
  const Barycentric c0{ 1, 0, 0 }, c1{ 0, 1, 0 }, c2{ 0, 0, 1 };
  const Barycentric m12{ 0, 0.5, 0.5 }, m20{ 0.5, 0, 0.5 }, m01{ 0.5, 0.5, 0 };
  const Barycentric corners[4][3] = { { c0, m01, m20 }, { m01, c1, m12 }, { m20, m12, c2 },
    { m12, m20, m01 } };
  for (int n = 1; n <= 5; ++n)
  {
    for (int trial = 0; trial < 5; ++trial)
    {
      const BezierTriangle<T> t = randomTriangle<T>(random, n);
      const std::array<BezierTriangle<T>, 4> parts = t.subdivideFour();
      for (int s = 0; s < 4; ++s)
      {
        for (int q = 0; q < 40; ++q)
        {
          const Barycentric x = random.barycentric();
          const T local = parts[s].evaluate(x);
          const T global = t.evaluate(compose(corners[s][0], corners[s][1], corners[s][2], x));
          EXPECT_LT(magnitude(T(local - global)), 1e-13) << "degree " << n << " part " << s;
        }
      }
    }
  }
}

TEST(BezierTriangle, SubdivideFourReproducesParentScalar)
{
  checkSubdivideFour<double>(8);
}

TEST(BezierTriangle, SubdivideFourReproducesParentPoint)
{
  checkSubdivideFour<Point2>(9);
}

TEST(BezierTriangle, SubdivideFourKeepsOrientationAndArea)
{
  const QuadraticTriangle q =
    bulgedTriangle(Point2(0, 0), Point2(2, 0.2), Point2(0.5, 1.7), { 0.1, -0.08, 0.12 });
  const BezierTriangle<Point2> t = toBezierTriangle(q);
  const std::array<BezierTriangle<Point2>, 4> parts = t.subdivideFour();
  double sum = 0.0;
  for (const BezierTriangle<Point2>& part : parts)
  {
    const double area = signedArea(toQuadraticTriangle(part));
    EXPECT_GT(area, 0.0);
    sum += area;
  }
  // The four pieces tile the parent; areas are exact formulas of the control points.
  EXPECT_NEAR(sum, signedArea(q), 1e-14);

  // The middle one: corner s opposite parent corner s, at the parameter midpoints.
  const BezierTriangle<Point2>& middle = parts[3];
  EXPECT_LT((middle.at(2, 0) - t.evaluate(Barycentric{ 0, 0.5, 0.5 })).norm(), 1e-15);
  EXPECT_LT((middle.at(0, 2) - t.evaluate(Barycentric{ 0.5, 0, 0.5 })).norm(), 1e-15);
  EXPECT_LT((middle.at(0, 0) - t.evaluate(Barycentric{ 0.5, 0.5, 0 })).norm(), 1e-15);
  // Straight parent: the middle triangle's corners are the edge midpoints, counter-clockwise.
  const BezierTriangle<Point2> straight(1, { Point2(0, 0), Point2(4, 0), Point2(0, 4) });
  const BezierTriangle<Point2> mid = straight.subdivideFour()[3];
  EXPECT_EQ(mid.at(1, 0), Point2(2, 2));
  EXPECT_EQ(mid.at(0, 1), Point2(0, 2));
  EXPECT_EQ(mid.at(0, 0), Point2(2, 0));
  EXPECT_GT(cross(mid.at(0, 1) - mid.at(1, 0), mid.at(0, 0) - mid.at(1, 0)), 0.0);
}

template <typename T>
void checkElevation(unsigned seed)
{
  Random random(seed);
  for (int n = 1; n <= 5; ++n)
  {
    const BezierTriangle<T> t = randomTriangle<T>(random, n);
    const BezierTriangle<T> e = t.elevated();
    ASSERT_EQ(e.degree(), n + 1);
    EXPECT_EQ(e.at(n + 1, 0), t.at(n, 0));
    EXPECT_EQ(e.at(0, n + 1), t.at(0, n));
    EXPECT_EQ(e.at(0, 0), t.at(0, 0));
    for (int q = 0; q < 50; ++q)
    {
      const Barycentric x = random.barycentric();
      EXPECT_LT(magnitude(T(e.evaluate(x) - t.evaluate(x))), 1e-14);
    }
  }
}

TEST(BezierTriangle, ElevationKeepsThePatch)
{
  checkElevation<double>(10);
  checkElevation<Point2>(11);
}

// ---------------------------------------------------------------------------------------
// Degree 2: VTK order, Lagrange <-> Bezier, area

TEST(QuadraticTriangle, LagrangeBezierRoundTripIsBitExactForDyadicCoordinates)
{
  Random random(12);
  for (int trial = 0; trial < 100; ++trial)
  {
    QuadraticTriangle nodes;
    for (Point2& p : nodes)
    {
      // Multiples of 1/64 below 16: every operation of both maps is exact.
      p = Point2(std::round(random.uniform(-16, 16) * 64) / 64,
        std::round(random.uniform(-16, 16) * 64) / 64);
    }
    const QuadraticTriangle control = bezierFromLagrange(nodes);
    const QuadraticTriangle back = lagrangeFromBezier(control);
    for (int i = 0; i < 6; ++i)
    {
      EXPECT_EQ(back[i], nodes[i]);
    }
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_EQ(control[i], nodes[i]);
    }
    EXPECT_EQ(bezierFromLagrange(lagrangeFromBezier(control)), control);

    // Each mid-edge node is the curve at t = 1/2, i.e. the patch at the edge's midpoint.
    const BezierTriangle<Point2> t = toBezierTriangle(control);
    EXPECT_EQ(t.evaluate(Barycentric{ 0.5, 0.5, 0 }), nodes[3]);
    EXPECT_EQ(t.evaluate(Barycentric{ 0, 0.5, 0.5 }), nodes[4]);
    EXPECT_EQ(t.evaluate(Barycentric{ 0.5, 0, 0.5 }), nodes[5]);
  }
  // The documented formula on one example: M = (P0 + 2 P1 + P2) / 4.
  const QuadraticTriangle c{ Point2(0, 0), Point2(4, 0), Point2(0, 4), Point2(2, -2),
    Point2(2, 2), Point2(0, 2) };
  EXPECT_EQ(lagrangeFromBezier(c)[3], Point2(2, -1));
}

// Neighbours traverse their shared edge in opposite directions; the grid merges their
// mid-edge nodes only if both compute bit-identical coordinates (random, non-dyadic input).
TEST(QuadraticTriangle, SharedEdgeGivesBitIdenticalMidEdgeNodeBothWays)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  for (int trial = 0; trial < 1000; ++trial)
  {
    const Point2 a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const Point2 control(coord(rng), coord(rng));
    const Point2 left(coord(rng), coord(rng)), right(coord(rng), coord(rng));
    // Triangle (a, b, left) has the edge as (0,1); triangle (b, a, right) too, reversed.
    const QuadraticTriangle one = { a, b, left, control, 0.5 * (b + left), 0.5 * (left + a) };
    const QuadraticTriangle two = { b, a, right, control, 0.5 * (a + right), 0.5 * (right + b) };
    const Point2 m1 = lagrangeFromBezier(one)[3];
    const Point2 m2 = lagrangeFromBezier(two)[3];
    ASSERT_EQ(m1.x(), m2.x());
    ASSERT_EQ(m1.y(), m2.y());
  }
}

TEST(QuadraticTriangle, VTKOrderMapsToLexicographicOrder)
{
  QuadraticTriangle q;
  for (int i = 0; i < 6; ++i)
  {
    q[i] = Point2(i, 10 * i);
  }
  const BezierTriangle<Point2> t = toBezierTriangle(q);
  ASSERT_EQ(t.degree(), 2);
  EXPECT_EQ(t.at(2, 0), q[0]); // corner 0
  EXPECT_EQ(t.at(0, 2), q[1]); // corner 1
  EXPECT_EQ(t.at(0, 0), q[2]); // corner 2
  EXPECT_EQ(t.at(1, 1), q[3]); // edge (0, 1)
  EXPECT_EQ(t.at(0, 1), q[4]); // edge (1, 2)
  EXPECT_EQ(t.at(1, 0), q[5]); // edge (2, 0)
  EXPECT_EQ(toQuadraticTriangle(t), q);

  const BezierTriangle<Point2> cubic(3, std::vector<Point2>(10, Point2(1, 1)));
  EXPECT_THROW(toQuadraticTriangle(cubic), InputError);
  QuadraticTriangle bad = q;
  bad[4].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(toBezierTriangle(bad), InputError);
  EXPECT_THROW(bezierFromLagrange(bad), InputError);
  EXPECT_THROW(lagrangeFromBezier(bad), InputError);
  EXPECT_THROW(signedArea(bad), InputError);
}

namespace
{

// 1/2 closed integral of (x y' - y x') along the three boundary curves. Each integrand is
// a polynomial of degree 2 in t, which Simpson's rule integrates exactly.
double greenArea(const QuadraticTriangle& c)
{
  double area = 0.0;
  for (int e = 0; e < 3; ++e)
  {
    const Point2 p0 = c[e];
    const Point2 p1 = c[3 + e];
    const Point2 p2 = c[(e + 1) % 3];
    auto integrand = [&](double t) {
      const Point2 x = (1 - t) * (1 - t) * p0 + 2 * t * (1 - t) * p1 + t * t * p2;
      const Point2 dx = 2 * (1 - t) * (p1 - p0) + 2 * t * (p2 - p1);
      return cross(x, dx);
    };
    area += 0.5 * (integrand(0) + 4 * integrand(0.5) + integrand(1)) / 6.0;
  }
  return area;
}

// Integral of the Jacobian over the reference triangle. The Jacobian has degree 2; the
// edge-midpoint rule (weights 1/6) is exact for degree 2.
double jacobianIntegral(const QuadraticTriangle& c)
{
  const BezierTriangle<Point2> t = toBezierTriangle(c);
  return (jacobian(t, Barycentric{ 0.5, 0.5, 0 }) + jacobian(t, Barycentric{ 0, 0.5, 0.5 }) +
           jacobian(t, Barycentric{ 0.5, 0, 0.5 })) /
    6.0;
}

} // namespace

TEST(QuadraticTriangle, SignedAreaOfStraightTrianglesIsTheShoelaceArea)
{
  Random random(13);
  for (int trial = 0; trial < 200; ++trial)
  {
    // Multiples of 1/8 below 32 and midpoints of them: every product and sum is exact,
    // and the three chord terms are exactly zero (parallel vectors, same products).
    Point2 corner[3];
    for (Point2& p : corner)
    {
      p = Point2(std::round(random.uniform(-32, 32) * 8) / 8,
        std::round(random.uniform(-32, 32) * 8) / 8);
    }
    const QuadraticTriangle q{ corner[0], corner[1], corner[2], 0.5 * (corner[0] + corner[1]),
      0.5 * (corner[1] + corner[2]), 0.5 * (corner[2] + corner[0]) };
    const double shoelace = 0.5 *
      (corner[0].x() * (corner[1].y() - corner[2].y()) +
        corner[1].x() * (corner[2].y() - corner[0].y()) +
        corner[2].x() * (corner[0].y() - corner[1].y()));
    EXPECT_EQ(signedArea(q), shoelace);
  }
  const QuadraticTriangle unit{ Point2(0, 0), Point2(1, 0), Point2(0, 1), Point2(0.5, 0),
    Point2(0.5, 0.5), Point2(0, 0.5) };
  EXPECT_EQ(signedArea(unit), 0.5);
  const QuadraticTriangle clockwise{ Point2(0, 0), Point2(0, 1), Point2(1, 0), Point2(0, 0.5),
    Point2(0.5, 0.5), Point2(0.5, 0) };
  EXPECT_EQ(signedArea(clockwise), -0.5);
}

TEST(QuadraticTriangle, SignedAreaOfCurvedTrianglesMatchesGreenAndJacobianIntegral)
{
  Random random(14);
  for (int trial = 0; trial < 500; ++trial)
  {
    QuadraticTriangle q;
    for (Point2& p : q)
    {
      p = random.point(-3, 3);
    }
    const double area = signedArea(q);
    // Three different exact formulas evaluated in floating point: coordinates up to 3,
    // sums of a dozen products up to ~36: rounding below 1e-13.
    EXPECT_NEAR(area, greenArea(q), 1e-13);
    EXPECT_NEAR(area, jacobianIntegral(q), 1e-13);
  }
  // One bulge by hand: the parabola from (0,0) to (2,0) with control (1,-3) adds 2/3 of
  // the triangle (start, control, end) of area 3 to the straight triangle of area 2.
  const QuadraticTriangle q{ Point2(0, 0), Point2(2, 0), Point2(0, 2), Point2(1, -3),
    Point2(1, 1), Point2(0, 1) };
  EXPECT_DOUBLE_EQ(signedArea(q), 2.0 + 2.0);
}

// ---------------------------------------------------------------------------------------
// Inversion

TEST(BezierTriangleInvert, RecoversParametersOfRandomValidTriangles)
{
  Random random(15);
  int triangles = 0;
  int points = 0;
  double worst = 0.0;
  int worstIterations = 0;
  while (triangles < 1000)
  {
    const Point2 a = random.point(-2, 2);
    const Point2 b = random.point(-2, 2);
    const Point2 c = random.point(-2, 2);
    if (cross(b - a, c - a) < 0.3)
    {
      continue; // keep counter-clockwise, not too flat
    }
    const QuadraticTriangle q = bulgedTriangle(a, b, c,
      { random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2) });
    const BezierTriangle<Point2> t = toBezierTriangle(q);
    if (smallestJacobianOnGrid(t) < 0.05)
    {
      continue;
    }
    ++triangles;
    for (int s = 0; s < 20; ++s)
    {
      const Barycentric xi = random.barycentric();
      const InversionResult r = invert(t, t.evaluate(xi));
      ASSERT_TRUE(r.status.isOk()) << r.status.message();
      const double error = std::max(std::abs(r.coords.u - xi.u), std::abs(r.coords.v - xi.v));
      worst = std::max(worst, error);
      worstIterations = std::max(worstIterations, r.iterations);
      EXPECT_LT(error, 1e-12) << "xi " << xi.u << " " << xi.v << " got " << r.coords.u << " "
                              << r.coords.v << " minJ " << smallestJacobianOnGrid(t);
      EXPECT_NEAR(r.coords.u + r.coords.v + r.coords.w, 1.0, 1e-15);
      EXPECT_LT(r.residual, 1e-14);
      ++points;
    }
  }
  RecordProperty("points", points);
  std::printf("invert: %d points on %d triangles, worst parameter error %.3g, worst iterations %d\n",
    points, triangles, worst, worstIterations);
}

TEST(BezierTriangleInvert, CornersAndEdges)
{
  const QuadraticTriangle q =
    bulgedTriangle(Point2(0, 0), Point2(2, 0.2), Point2(0.5, 1.7), { 0.1, -0.08, 0.12 });
  const BezierTriangle<Point2> t = toBezierTriangle(q);
  for (const Barycentric& xi : { Barycentric{ 1, 0, 0 }, Barycentric{ 0, 1, 0 },
         Barycentric{ 0, 0, 1 }, Barycentric{ 0.5, 0.5, 0 }, Barycentric{ 0, 0.25, 0.75 } })
  {
    const InversionResult r = invert(t, t.evaluate(xi));
    ASSERT_TRUE(r.status.isOk());
    EXPECT_NEAR(r.coords.u, xi.u, 1e-12);
    EXPECT_NEAR(r.coords.v, xi.v, 1e-12);
  }
}

TEST(BezierTriangleInvert, FarPointsGiveOutsideCoordinatesOrNotConverged)
{
  const QuadraticTriangle q =
    bulgedTriangle(Point2(0, 0), Point2(2, 0.2), Point2(0.5, 1.7), { 0.1, -0.08, 0.12 });
  const BezierTriangle<Point2> t = toBezierTriangle(q);
  for (const Point2& p : { Point2(100, 100), Point2(-1e6, 3), Point2(5, -7), Point2(1e12, -1e12) })
  {
    const InversionResult r = invert(t, p);
    EXPECT_TRUE(std::isfinite(r.coords.u) && std::isfinite(r.coords.v) &&
      std::isfinite(r.coords.w) && std::isfinite(r.residual));
    if (r.status.isOk())
    {
      EXPECT_LT(std::min({ r.coords.u, r.coords.v, r.coords.w }), 0.0);
      // A converged answer really solves B(xi) = p (relative to |p|).
      EXPECT_LT(r.residual, 1e-12 * std::max(1.0, p.norm()));
    }
    else
    {
      EXPECT_EQ(r.status.code(), StatusCode::NotConverged);
    }
  }
}

TEST(BezierTriangleInvert, DegenerateTrianglesGiveAStatus)
{
  const Point2 o(1, 1);
  const BezierTriangle<Point2> coincident(2, std::vector<Point2>(6, o));
  InversionResult r = invert(coincident, Point2(0.5, 0.5));
  EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
  EXPECT_TRUE(std::isfinite(r.coords.u) && std::isfinite(r.coords.v));

  // Everything on the line y = x.
  const BezierTriangle<Point2> collinear(2,
    { Point2(0, 0), Point2(1, 1), Point2(2, 2), Point2(3, 3), Point2(-1, -1), Point2(5, 5) });
  r = invert(collinear, Point2(1, 1));
  EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
  r = invert(collinear, Point2(1, 0));
  EXPECT_EQ(r.status.code(), StatusCode::Degenerate);

  // Corners coincide but the patch is not flat: some status, finite numbers, no throw.
  const BezierTriangle<Point2> pinched(2,
    { Point2(0, 0), Point2(1, 0), Point2(0, 1), Point2(0, 0), Point2(-1, 0), Point2(0, 0) });
  for (const Point2& p : { Point2(0, 0), Point2(0.1, 0.2), Point2(-3, 4) })
  {
    r = invert(pinched, p);
    EXPECT_TRUE(std::isfinite(r.coords.u) && std::isfinite(r.coords.v) &&
      std::isfinite(r.residual));
  }
}

TEST(BezierTriangleInvert, RejectsBadInput)
{
  const BezierTriangle<Point2> t(1, { Point2(0, 0), Point2(1, 0), Point2(0, 1) });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(invert(t, Point2(nan, 0)), InputError);
  EXPECT_THROW(invert(t, Point2(0, std::numeric_limits<double>::infinity())), InputError);
  EXPECT_THROW(invert(t, Point2(0, 0), 0.0), InputError);
  EXPECT_THROW(invert(t, Point2(0, 0), -1.0), InputError);
  EXPECT_THROW(invert(t, Point2(0, 0), 1e-12, 0), InputError);
  // Degree 1: Newton is exact in one step.
  const InversionResult r = invert(t, Point2(0.25, 0.5));
  ASSERT_TRUE(r.status.isOk());
  EXPECT_NEAR(r.coords.v, 0.25, 1e-15);
  EXPECT_NEAR(r.coords.w, 0.5, 1e-15);
}
