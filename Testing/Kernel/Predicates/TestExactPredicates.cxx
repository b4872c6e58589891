// SPDX-License-Identifier: BSD-3-Clause
// Tests of the adaptive exact predicates against exact rational arithmetic (GMP).
//
// Every double converts exactly to an mpq_class, so the reference determinant and its sign
// are exact. Each family counts the cases checked and how many of them the plain
// floating-point determinant (the former placeholder implementation) got wrong: a nonzero
// count on the near-degenerate families shows that the adaptive stages are exercised.
// The predicates must agree with the exact sign in every single case (no tolerance: the
// claim is exactness).
#include "Predicates/ExactPredicates.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
using bezmesh::incircle;
using bezmesh::orient2d;
using bezmesh::Point2;
using bezmesh::Sign;

constexpr double Pi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------
// References

Sign signOf(const mpq_class& value)
{
  const int s = sgn(value);
  return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero);
}

Sign signOf(double value)
{
  return value > 0 ? Sign::Positive : (value < 0 ? Sign::Negative : Sign::Zero);
}

Sign reversed(Sign s)
{
  return static_cast<Sign>(-static_cast<int>(s));
}

Sign exactOrient(const Point2& a, const Point2& b, const Point2& c)
{
  const mpq_class ax(a.x()), ay(a.y()), bx(b.x()), by(b.y()), cx(c.x()), cy(c.y());
  const mpq_class det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
  return signOf(det);
}

Sign exactIncircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const mpq_class dx(d.x()), dy(d.y());
  const mpq_class adx = mpq_class(a.x()) - dx, ady = mpq_class(a.y()) - dy;
  const mpq_class bdx = mpq_class(b.x()) - dx, bdy = mpq_class(b.y()) - dy;
  const mpq_class cdx = mpq_class(c.x()) - dx, cdy = mpq_class(c.y()) - dy;
  const mpq_class det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
    (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
    (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return signOf(det);
}

// The plain floating-point determinants that the adaptive predicates replace.
Sign naiveOrient(const Point2& a, const Point2& b, const Point2& c)
{
  return signOf(bezmesh::cross(b - a, c - a));
}

Sign naiveIncircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const Point2 ad = a - d, bd = b - d, cd = c - d;
  return signOf(ad.squaredNorm() * bezmesh::cross(bd, cd) -
    bd.squaredNorm() * bezmesh::cross(ad, cd) + cd.squaredNorm() * bezmesh::cross(ad, bd));
}

// ---------------------------------------------------------------------------------------
// Bookkeeping

struct FamilyStats
{
  std::string Name;
  long Cases = 0;
  long NaiveWrong = 0;
  long Failures = 0;
};

std::string describe(std::initializer_list<Point2> points)
{
  std::ostringstream out;
  out << std::hexfloat;
  for (const Point2& p : points)
  {
    out << " (" << p.x() << ", " << p.y() << ")";
  }
  return out.str();
}

const char* nameOf(Sign s)
{
  return s == Sign::Positive ? "Positive" : (s == Sign::Negative ? "Negative" : "Zero");
}

void recordFailure(FamilyStats& stats, const std::string& what)
{
  // Report the first few in full; the count is checked in report().
  if (++stats.Failures <= 5)
  {
    ADD_FAILURE() << stats.Name << ": " << what;
  }
}

// Checks orient2d(a, b, c) and all its permutations: an even permutation keeps the sign,
// a transposition reverses it.
void checkOrient(FamilyStats& stats, const Point2& a, const Point2& b, const Point2& c)
{
  const Sign expected = exactOrient(a, b, c);
  const Sign flipped = reversed(expected);
  ++stats.Cases;
  if (naiveOrient(a, b, c) != expected)
  {
    ++stats.NaiveWrong;
  }
  const Sign got = orient2d(a, b, c);
  const bool symmetric = orient2d(b, c, a) == expected && orient2d(c, a, b) == expected &&
    orient2d(b, a, c) == flipped && orient2d(a, c, b) == flipped && orient2d(c, b, a) == flipped;
  if (got != expected || !symmetric)
  {
    recordFailure(stats, std::string("orient2d") + describe({ a, b, c }) + " gave " + nameOf(got) +
        (symmetric ? "" : " (or a permutation disagreed)") + ", exact " + nameOf(expected));
  }
}

// Checks incircle(a, b, c, d) and four rearrangements: incircle is the 4x4 determinant of
// the rows (x, y, x^2 + y^2, 1), so a cyclic shift of a, b, c keeps its sign and swapping any
// two of the four points reverses it (in particular a clockwise a, b, c reverses it).
void checkIncircle(
  FamilyStats& stats, const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const Sign expected = exactIncircle(a, b, c, d);
  const Sign flipped = reversed(expected);
  ++stats.Cases;
  if (naiveIncircle(a, b, c, d) != expected)
  {
    ++stats.NaiveWrong;
  }
  const Sign got = incircle(a, b, c, d);
  const bool symmetric = incircle(b, c, a, d) == expected && incircle(b, a, c, d) == flipped &&
    incircle(a, b, d, c) == flipped && incircle(d, b, c, a) == flipped;
  if (got != expected || !symmetric)
  {
    recordFailure(stats, std::string("incircle") + describe({ a, b, c, d }) + " gave " +
        nameOf(got) + (symmetric ? "" : " (or a rearrangement disagreed)") + ", exact " +
        nameOf(expected));
  }
}

void report(const FamilyStats& stats, long expectedCases, bool expectNaiveFailures)
{
  std::cout << "[ stats    ] " << stats.Name << ": " << stats.Cases
            << " cases, naive floating-point sign wrong in " << stats.NaiveWrong << "\n";
  ::testing::Test::RecordProperty(stats.Name + "Cases", static_cast<int>(stats.Cases));
  ::testing::Test::RecordProperty(stats.Name + "NaiveWrong", static_cast<int>(stats.NaiveWrong));
  EXPECT_EQ(stats.Cases, expectedCases);
  EXPECT_EQ(stats.Failures, 0) << stats.Name << ": predicate disagreed with the exact sign";
  if (expectNaiveFailures)
  {
    EXPECT_GT(stats.NaiveWrong, 0) << stats.Name
                                   << ": the naive determinant never failed, so the adaptive"
                                      " stages were not exercised";
  }
}

// ---------------------------------------------------------------------------------------
// Generators (fixed seeds: the families are reproducible)

class Generator
{
public:
  explicit Generator(std::uint64_t seed)
    : Engine(seed)
  {
  }

  double uniform(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Engine);
  }
  long integer(long lo, long hi)
  {
    return std::uniform_int_distribution<long>(lo, hi)(this->Engine);
  }
  Point2 point(double lo, double hi) { return { this->uniform(lo, hi), this->uniform(lo, hi) }; }
  double sign() { return this->integer(0, 1) ? 1.0 : -1.0; }

  // Moves each nonzero coordinate by up to three ulps in either direction.
  Point2 nudge(const Point2& p)
  {
    return { nudgeUlps(p.x(), static_cast<int>(this->integer(-3, 3))),
      nudgeUlps(p.y(), static_cast<int>(this->integer(-3, 3))) };
  }

  // Zero stays zero: its neighbours are subnormal, outside the predicates' range of
  // exactness (see ExactPredicates.h).
  static double nudgeUlps(double x, int ulps)
  {
    if (x == 0.0)
    {
      return x;
    }
    const double direction = ulps > 0 ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(ulps); ++i)
    {
      x = std::nextafter(x, direction);
    }
    return x;
  }

private:
  std::mt19937_64 Engine;
};

Point2 scaled(const Point2& p, int exponent)
{
  return { std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent) };
}

struct Triple
{
  Point2 A, B, C;
};

struct Quad
{
  Point2 A, B, C, D;
};

// c on the line through a and b (rounded), then nudged by a few ulps.
Triple nearCollinear(Generator& gen, const Point2& a, const Point2& b, double t)
{
  const Point2 c = a + t * (b - a);
  return { a, b, gen.nudge(c) };
}

// Circumcenter of a, b, c in plain floating point.
Point2 circumcenter(const Point2& a, const Point2& b, const Point2& c)
{
  const Point2 ba = b - a, ca = c - a;
  const double denominator = 2.0 * bezmesh::cross(ba, ca);
  const double baLift = ba.squaredNorm(), caLift = ca.squaredNorm();
  return a + Point2(ca.y() * baLift - ba.y() * caLift, ba.x() * caLift - ca.x() * baLift) /
    denominator;
}

// a, b, c at random angles on a circle; d on their circumcircle (computed in double), then
// nudged by a few ulps.
Quad nearCocircular(Generator& gen, const Point2& center, double radius)
{
  auto onCircle = [&](double angle) -> Point2 {
    return center + radius * Point2(std::cos(angle), std::sin(angle));
  };
  const Point2 a = onCircle(gen.uniform(0, 2 * Pi));
  const Point2 b = onCircle(gen.uniform(0, 2 * Pi));
  const Point2 c = onCircle(gen.uniform(0, 2 * Pi));
  const Point2 o = circumcenter(a, b, c);
  const double r = (a - o).norm();
  const double angle = gen.uniform(0, 2 * Pi);
  const Point2 d = o + r * Point2(std::cos(angle), std::sin(angle));
  return { a, b, c, gen.nudge(d) };
}

// A coordinate sign * [1, 2) * 2^exponent with a random exponent in [lo, hi].
double mixedMagnitude(Generator& gen, long lo, long hi)
{
  return gen.sign() * std::ldexp(gen.uniform(1, 2), static_cast<int>(gen.integer(lo, hi)));
}

// A point s * (p, q) on the line through the origin with small integer direction (p, q):
// s = m * 2^e with a 47-bit m, so s * p and s * q are exact, and the exponent varies widely
// so that differences of such points are inexact (nonzero tails) though the points are
// exactly collinear.
Point2 onLineThroughOrigin(Generator& gen, long p, long q)
{
  const double m = static_cast<double>(gen.integer(1, (1L << 47) - 1));
  const double s = gen.sign() * std::ldexp(m, static_cast<int>(gen.integer(-40, 40)));
  return { s * static_cast<double>(p), s * static_cast<double>(q) };
}

std::pair<long, long> smallDirection(Generator& gen)
{
  long p = 0, q = 0;
  while (p == 0 && q == 0)
  {
    p = gen.integer(-16, 16);
    q = gen.integer(-16, 16);
  }
  return { p, q };
}

// All integer points on the circle x^2 + y^2 = R^2 for R = 5 * 13 * 17 * 29 (324 of them).
std::vector<Point2> latticePointsOnCircle()
{
  const std::int64_t radius = 5 * 13 * 17 * 29;
  std::vector<Point2> points;
  for (std::int64_t x = -radius; x <= radius; ++x)
  {
    const std::int64_t rest = radius * radius - x * x;
    auto y = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(rest))));
    if (y * y == rest)
    {
      points.emplace_back(static_cast<double>(x), static_cast<double>(y));
      if (y != 0)
      {
        points.emplace_back(static_cast<double>(x), static_cast<double>(-y));
      }
    }
  }
  return points;
}

// ---------------------------------------------------------------------------------------
// orient2d

TEST(Orient2d, SimpleConfigurations)
{
  const Point2 o(0, 0), x(1, 0), y(0, 1);
  EXPECT_EQ(orient2d(o, x, y), Sign::Positive);
  EXPECT_EQ(orient2d(o, y, x), Sign::Negative);
  EXPECT_EQ(orient2d(o, x, Point2(2, 0)), Sign::Zero);
  EXPECT_EQ(orient2d(o, o, y), Sign::Zero); // coincident points
  EXPECT_EQ(orient2d(x, x, x), Sign::Zero);
}

TEST(Orient2d, UniformRandom)
{
  Generator gen(1);
  FamilyStats stats{ "Orient2dUniformRandom" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    checkOrient(stats, gen.point(-1, 1), gen.point(-1, 1), gen.point(-1, 1));
  }
  report(stats, count, false);
}

TEST(Orient2d, NearCollinearNudged)
{
  Generator gen(2);
  FamilyStats stats{ "Orient2dNearCollinear" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    // Half the lines sit far from the origin, so the coordinate differences round.
    const Point2 offset = i % 2 ? gen.point(-1024, 1024) : Point2(0, 0);
    const Triple t =
      nearCollinear(gen, offset + gen.point(-1, 1), offset + gen.point(-1, 1), gen.uniform(-1, 2));
    checkOrient(stats, t.A, t.B, t.C);
  }
  report(stats, count, true);
}

// Shewchuk's classic experiment: the points (0.5 + i u, 0.5 + j u), u = 2^-53, against the
// line through (12, 12) and (24, 24).
TEST(Orient2d, ShewchukUlpGrid)
{
  FamilyStats stats{ "Orient2dShewchukGrid" };
  const Point2 q(12, 12), r(24, 24);
  const int n = 256;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const Point2 p(0.5 + std::ldexp(i, -53), 0.5 + std::ldexp(j, -53));
      checkOrient(stats, p, q, r);
    }
  }
  report(stats, static_cast<long>(n) * n, true);
}

// Exactly collinear points: on a line through the origin with widely varying exponents
// (the differences round, so the tail stages run), or on a dyadic line through an integer
// point (every difference is exact); every tenth case has two coincident points.
Triple exactlyCollinear(Generator& gen, long i)
{
  const auto [p, q] = smallDirection(gen);
  Triple t;
  if (i % 2)
  {
    t = { onLineThroughOrigin(gen, p, q), onLineThroughOrigin(gen, p, q),
      onLineThroughOrigin(gen, p, q) };
  }
  else
  {
    // o + s (p, q): o integer below 2^20, s a multiple of 2^-28 below 2^25; every
    // coordinate fits in 53 bits, so the points are exact.
    const Point2 o(static_cast<double>(gen.integer(-(1L << 20), 1L << 20)),
      static_cast<double>(gen.integer(-(1L << 20), 1L << 20)));
    auto along = [&]() -> Point2 {
      const double s = std::ldexp(static_cast<double>(gen.integer(-(1L << 25), 1L << 25)),
        -static_cast<int>(gen.integer(0, 28)));
      return o + s * Point2(static_cast<double>(p), static_cast<double>(q));
    };
    t = { along(), along(), along() };
  }
  if (i % 10 == 0)
  {
    t.C = t.A;
  }
  return t;
}

TEST(Orient2d, ExactlyCollinearIsZero)
{
  Generator gen(3);
  FamilyStats stats{ "Orient2dExactlyCollinear" };
  const long count = 20000;
  for (long i = 0; i < count; ++i)
  {
    const Triple t = exactlyCollinear(gen, i);
    ASSERT_EQ(exactOrient(t.A, t.B, t.C), Sign::Zero)
      << "generator bug" << describe({ t.A, t.B, t.C });
    checkOrient(stats, t.A, t.B, t.C);
  }
  report(stats, count, true);
}

// Exactly collinear points with one point then moved by a few ulps: the determinant is
// tiny but usually nonzero, and with rounded differences only the exact last stage decides.
TEST(Orient2d, NudgedFromExactlyCollinear)
{
  Generator gen(5);
  FamilyStats stats{ "Orient2dNudgedCollinear" };
  const long count = 20000;
  for (long i = 0; i < count; ++i)
  {
    const Triple t = exactlyCollinear(gen, i);
    checkOrient(stats, t.A, gen.nudge(t.B), t.C);
  }
  report(stats, count, true);
}

// Coordinates from 2^-397 to 2^499: inside the documented range of exactness.
TEST(Orient2d, WideDynamicRange)
{
  Generator gen(4);
  FamilyStats stats{ "Orient2dWideRange" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    if (i % 3 == 0)
    {
      auto mixed = [&]() -> Point2 {
        return { mixedMagnitude(gen, -397, 498), mixedMagnitude(gen, -397, 498) };
      };
      checkOrient(stats, mixed(), mixed(), mixed());
    }
    else
    {
      const int exponent = static_cast<int>(gen.integer(-397, 498));
      const Triple t = nearCollinear(gen, gen.point(1, 2), gen.point(1, 2), gen.uniform(0, 1));
      checkOrient(stats, scaled(t.A, exponent), scaled(t.B, exponent), scaled(t.C, exponent));
    }
  }
  report(stats, count, true);
}

// ---------------------------------------------------------------------------------------
// incircle

TEST(Incircle, SimpleConfigurations)
{
  const Point2 a(1, 0), b(0, 1), c(-1, 0);
  EXPECT_EQ(incircle(a, b, c, Point2(0, 0)), Sign::Positive);
  EXPECT_EQ(incircle(a, b, c, Point2(0, -1)), Sign::Zero);
  EXPECT_EQ(incircle(a, b, c, Point2(2, 2)), Sign::Negative);
  // Clockwise a, b, c reverse the sign.
  EXPECT_EQ(incircle(a, c, b, Point2(0, 0)), Sign::Negative);
  EXPECT_EQ(incircle(a, c, b, Point2(2, 2)), Sign::Positive);
  EXPECT_EQ(incircle(a, b, c, a), Sign::Zero); // d coincides with a vertex
}

TEST(Incircle, UniformRandom)
{
  Generator gen(11);
  FamilyStats stats{ "IncircleUniformRandom" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    checkIncircle(stats, gen.point(-1, 1), gen.point(-1, 1), gen.point(-1, 1), gen.point(-1, 1));
  }
  report(stats, count, false);
}

TEST(Incircle, NearCocircularNudged)
{
  Generator gen(12);
  FamilyStats stats{ "IncircleNearCocircular" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    const Point2 center = i % 2 ? gen.point(-1024, 1024) : gen.point(-1, 1);
    const Quad q = nearCocircular(gen, center, gen.uniform(0.0625, 4));
    checkIncircle(stats, q.A, q.B, q.C, q.D);
  }
  report(stats, count, true);
}

// d on an ulp grid around points of the unit circle through (1, 0), (0, 1), (-1, 0). Half
// the configurations are shifted by a tiny offset, which keeps a, b, c exact but makes
// their differences with d round, so the tail stages run.
TEST(Incircle, UlpGridAroundUnitCircle)
{
  FamilyStats stats{ "IncircleUlpGrid" };
  const int angles = 100;
  const int half = 8;
  for (int k = 0; k < angles; ++k)
  {
    const Point2 shift = k % 2 ? Point2(std::ldexp(3.0, -40), std::ldexp(5.0, -41)) : Point2(0, 0);
    const Point2 a = Point2(1, 0) + shift, b = Point2(0, 1) + shift, c = Point2(-1, 0) + shift;
    const double angle = 2 * Pi * (k + 0.5) / angles;
    const Point2 onCircle = Point2(std::cos(angle), std::sin(angle)) + shift;
    for (int i = -half; i <= half; ++i)
    {
      for (int j = -half; j <= half; ++j)
      {
        const Point2 d(
          Generator::nudgeUlps(onCircle.x(), i), Generator::nudgeUlps(onCircle.y(), j));
        checkIncircle(stats, a, b, c, d);
      }
    }
  }
  report(stats, static_cast<long>(angles) * (2 * half + 1) * (2 * half + 1), true);
}

// Exactly degenerate quadruples: cocircular lattice points (scaled and translated by
// powers of two, so they stay exact) or four collinear points on a line through the origin
// with widely varying exponents (the lifted rows are then linearly dependent, and the
// differences round); every tenth case has d coinciding with b.
Quad exactlyDegenerate(Generator& gen, const std::vector<Point2>& lattice, long i)
{
  auto latticePoint = [&]() -> const Point2& {
    return lattice[static_cast<std::size_t>(gen.integer(0, static_cast<long>(lattice.size()) - 1))];
  };
  Quad q;
  if (i % 4 == 3)
  {
    const auto [p, r] = smallDirection(gen);
    q = { onLineThroughOrigin(gen, p, r), onLineThroughOrigin(gen, p, r),
      onLineThroughOrigin(gen, p, r), onLineThroughOrigin(gen, p, r) };
  }
  else
  {
    // Coordinates are multiples of 2^e below 2^(e + 31): exact.
    const int e = static_cast<int>(gen.integer(-60, 60));
    const Point2 shift(static_cast<double>(gen.integer(-(1L << 30), 1L << 30)),
      static_cast<double>(gen.integer(-(1L << 30), 1L << 30)));
    auto place = [&](const Point2& p) { return scaled(p + shift, e); };
    q = { place(latticePoint()), place(latticePoint()), place(latticePoint()),
      place(latticePoint()) };
  }
  if (i % 10 == 0)
  {
    q.D = q.B;
  }
  return q;
}

TEST(Incircle, ExactlyDegenerateIsZero)
{
  Generator gen(13);
  FamilyStats stats{ "IncircleExactlyDegenerate" };
  const std::vector<Point2> lattice = latticePointsOnCircle();
  ASSERT_EQ(lattice.size(), 324u); // r2(R^2) = 4 * 3^4
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    const Quad q = exactlyDegenerate(gen, lattice, i);
    ASSERT_EQ(exactIncircle(q.A, q.B, q.C, q.D), Sign::Zero)
      << "generator bug" << describe({ q.A, q.B, q.C, q.D });
    checkIncircle(stats, q.A, q.B, q.C, q.D);
  }
  report(stats, count, true);
}

// Exactly degenerate quadruples with d then moved by a few ulps: tiny, usually nonzero
// determinants; the collinear ones with rounded differences need the exact last stage.
TEST(Incircle, NudgedFromExactlyDegenerate)
{
  Generator gen(16);
  FamilyStats stats{ "IncircleNudgedDegenerate" };
  const std::vector<Point2> lattice = latticePointsOnCircle();
  const long count = 20000;
  for (long i = 0; i < count; ++i)
  {
    const Quad q = exactlyDegenerate(gen, lattice, i);
    checkIncircle(stats, q.A, q.B, q.C, gen.nudge(q.D));
  }
  report(stats, count, true);
}

// Coordinates from 2^-167 to 2^249: inside the documented range of exactness.
TEST(Incircle, WideDynamicRange)
{
  Generator gen(14);
  FamilyStats stats{ "IncircleWideRange" };
  const long count = 30000;
  for (long i = 0; i < count; ++i)
  {
    if (i % 3 == 0)
    {
      auto mixed = [&]() -> Point2 {
        return { mixedMagnitude(gen, -167, 248), mixedMagnitude(gen, -167, 248) };
      };
      checkIncircle(stats, mixed(), mixed(), mixed(), mixed());
    }
    else
    {
      // Circles inside the box [1, 2]^2, so every coordinate has its last bit at or above
      // 2^-53 before scaling by 2^exponent.
      const int exponent = static_cast<int>(gen.integer(-167, 248));
      const Point2 center = Point2(1.5, 1.5) + gen.point(-0.05, 0.05);
      const Quad q = nearCocircular(gen, center, gen.uniform(0.05, 0.4));
      checkIncircle(stats, scaled(q.A, exponent), scaled(q.B, exponent), scaled(q.C, exponent),
        scaled(q.D, exponent));
    }
  }
  report(stats, count, true);
}

// The centroid lies inside the triangle, hence inside its circumcircle: incircle with it
// must have the sign of orient2d(a, b, c), and the opposite sign for the clockwise order.
TEST(Incircle, CentroidFollowsOrientation)
{
  Generator gen(15);
  long checked = 0;
  for (int i = 0; i < 5000; ++i)
  {
    const Point2 a = gen.point(-1, 1), b = gen.point(-1, 1), c = gen.point(-1, 1);
    const Point2 centroid = (a + b + c) / 3.0;
    const Sign orientation = exactOrient(a, b, c);
    if (orientation == Sign::Zero || exactOrient(a, b, centroid) != orientation ||
      exactOrient(b, c, centroid) != orientation || exactOrient(c, a, centroid) != orientation)
    {
      continue; // rounding put the centroid on or outside an edge: not this property's case
    }
    ++checked;
    ASSERT_EQ(orient2d(a, b, c), orientation);
    ASSERT_EQ(incircle(a, b, c, centroid), orientation) << describe({ a, b, c, centroid });
    ASSERT_EQ(incircle(a, c, b, centroid), reversed(orientation))
      << describe({ a, b, c, centroid });
  }
  EXPECT_GT(checked, 4900);
}

// ---------------------------------------------------------------------------------------
// Outside the precondition: the result is unspecified, but the call must return normally.

TEST(ExactPredicates, NonFiniteInputReturnsSomeSign)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto valid = [](Sign s) { return s == Sign::Negative || s == Sign::Zero || s == Sign::Positive; };
  const Point2 bad[] = { Point2(nan, 0), Point2(0, inf), Point2(-inf, inf), Point2(nan, nan) };
  const Point2 a(0, 0), b(1, 0), c(0, 1);
  for (const Point2& p : bad)
  {
    EXPECT_TRUE(valid(orient2d(p, b, c)));
    EXPECT_TRUE(valid(orient2d(a, p, c)));
    EXPECT_TRUE(valid(orient2d(a, b, p)));
    EXPECT_TRUE(valid(incircle(p, b, c, a)));
    EXPECT_TRUE(valid(incircle(a, b, c, p)));
    EXPECT_TRUE(valid(incircle(p, p, p, p)));
  }
}

} // namespace
