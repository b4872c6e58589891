// SPDX-License-Identifier: BSD-3-Clause
// Certified validity against exact rational arithmetic (GMP), on elements whose det J
// minimum lies within a few ulps of zero.
//
// Every double converts exactly to an mpq_class, so det J of the given control points is
// an exact quadratic form lambda^T Q lambda on the simplex {lambda >= 0, sum lambda = 1},
// and its minimum is exact too: it is attained in the relative interior of some face F
// (a corner, an edge or the whole triangle), where the Lagrange conditions
//   Q_FF lambda_F = mu 1,  1^T lambda_F = 1   (then the value is lambda^T Q lambda = mu)
// hold. When that linear system is singular, f is constant along a line of F through the
// minimiser, which reaches the boundary of F: the same value is found on a smaller face.
// So the minimum is the smallest mu over the faces whose system has a unique solution with
// lambda_F > 0. Every decided answer and every bound of the certificate is checked
// against it; undecided answers are allowed.
#include "Predicates/TriangleValidity.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace
{
using bezmesh::Point2;
using bezmesh::QuadraticTriangle;
using bezmesh::Validity;

template <typename Number>
using Symmetric3 = std::array<std::array<Number, 3>, 3>;

// det J = cross(dB/du, dB/dv) with, from the power form B = P0 u^2 + P1 v^2 + P2 w^2
// + 2 P3 uv + 2 P4 vw + 2 P5 wu (w = 1 - u - v), dB/du = 2 (P0 - P5) u + 2 (P3 - P4) v
// + 2 (P5 - P2) w and dB/dv = 2 (P3 - P5) u + 2 (P1 - P4) v + 2 (P4 - P2) w: a quadratic
// form in (u, v, w) with Q = (C + C^T) / 2, C_lm = cross(a_l, b_m).
template <typename Number>
Symmetric3<Number> jacobianForm(const QuadraticTriangle& p)
{
  std::array<std::array<Number, 2>, 6> x;
  for (int i = 0; i < 6; ++i)
  {
    x[i] = { Number(p[i].x()), Number(p[i].y()) };
  }
  const auto difference = [&](int i, int j) {
    return std::array<Number, 2>{ 2 * (x[i][0] - x[j][0]), 2 * (x[i][1] - x[j][1]) };
  };
  const std::array<std::array<Number, 2>, 3> a = { difference(0, 5), difference(3, 4),
    difference(5, 2) };
  const std::array<std::array<Number, 2>, 3> b = { difference(3, 5), difference(1, 4),
    difference(4, 2) };
  Symmetric3<Number> c;
  for (int l = 0; l < 3; ++l)
  {
    for (int m = 0; m < 3; ++m)
    {
      c[l][m] = a[l][0] * b[m][1] - a[l][1] * b[m][0];
    }
  }
  Symmetric3<Number> q;
  for (int l = 0; l < 3; ++l)
  {
    for (int m = 0; m < 3; ++m)
    {
      q[l][m] = (c[l][m] + c[m][l]) / 2;
    }
  }
  return q;
}

bool isZero(const mpq_class& x, const mpq_class&)
{
  return sgn(x) == 0;
}

// In double (used only to build test elements), pivots below 1e-13 of the matrix's scale
// count as zero.
bool isZero(double x, double scale)
{
  return std::abs(x) <= 1e-13 * scale;
}

double magnitude(double x)
{
  return std::abs(x);
}

mpq_class magnitude(const mpq_class& x)
{
  return abs(x);
}

// The Lagrange system of face `face` (a bit set of corners): mu when it has a unique
// solution with every lambda of the face > 0.
template <typename Number>
std::optional<Number> faceCandidate(const Symmetric3<Number>& q, int face)
{
  std::array<int, 3> corners{};
  int k = 0;
  for (int l = 0; l < 3; ++l)
  {
    if (face & (1 << l))
    {
      corners[k++] = l;
    }
  }
  // Unknowns lambda_0..lambda_{k-1}, mu; equations Q_FF lambda - mu 1 = 0, 1^T lambda = 1.
  const int n = k + 1;
  std::array<std::array<Number, 5>, 4> m{};
  Number scale = 1;
  for (int r = 0; r < k; ++r)
  {
    for (int s = 0; s < k; ++s)
    {
      m[r][s] = q[corners[r]][corners[s]];
      scale = std::max(scale, magnitude(m[r][s]));
    }
    m[r][k] = -1;
    m[r][n] = 0;
  }
  for (int s = 0; s < k; ++s)
  {
    m[k][s] = 1;
  }
  m[k][k] = 0;
  m[k][n] = 1;
  for (int col = 0; col < n; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
    {
      if (magnitude(m[r][col]) > magnitude(m[pivot][col]))
      {
        pivot = r;
      }
    }
    if (isZero(m[pivot][col], scale))
    {
      return std::nullopt; // singular: the minimum is also on a smaller face
    }
    std::swap(m[pivot], m[col]);
    for (int r = 0; r < n; ++r)
    {
      if (r != col && !isZero(m[r][col], Number(0)))
      {
        const Number factor = m[r][col] / m[col][col];
        for (int s = col; s <= n; ++s)
        {
          m[r][s] -= factor * m[col][s];
        }
      }
    }
  }
  for (int r = 0; r < k; ++r)
  {
    if (!(m[r][n] / m[r][r] > 0))
    {
      return std::nullopt; // the critical point is not inside the face
    }
  }
  return Number(m[k][n] / m[k][k]);
}

// min of lambda^T Q lambda over the closed simplex (see the file comment).
template <typename Number>
Number minimumOverTriangle(const Symmetric3<Number>& q)
{
  Number best = q[0][0];
  for (int face = 2; face < 8; ++face)
  {
    const std::optional<Number> candidate = faceCandidate(q, face);
    if (candidate && *candidate < best)
    {
      best = *candidate;
    }
  }
  return best;
}

mpq_class exactMinimum(const QuadraticTriangle& p)
{
  return minimumOverTriangle(jacobianForm<mpq_class>(p));
}

double approximateMinimum(const QuadraticTriangle& p)
{
  return minimumOverTriangle(jacobianForm<double>(p));
}

QuadraticTriangle straightTriangle(const Point2& a, const Point2& b, const Point2& c)
{
  return { a, b, c, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a) };
}

QuadraticTriangle withEdgePoints(const Point2& p3, const Point2& p4, const Point2& p5)
{
  return { Point2(0, 0), Point2(1, 0), Point2(0, 1), p3, p4, p5 };
}

// Moves x by `ulps` units in the last place (towards +infinity when positive).
double nudgeUlps(double x, int ulps)
{
  const double direction =
    ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i)
  {
    x = std::nextafter(x, direction);
  }
  return x;
}

// The largest |A_l| |B_m|: the scale of det J's values, in which "ulps of det J" are counted.
double detJScale(const QuadraticTriangle& p)
{
  const std::array<Point2, 3> a = { 2.0 * (p[0] - p[5]), 2.0 * (p[3] - p[4]), 2.0 * (p[5] - p[2]) };
  const std::array<Point2, 3> b = { 2.0 * (p[3] - p[5]), 2.0 * (p[1] - p[4]), 2.0 * (p[4] - p[2]) };
  double scale = 0.0;
  for (const Point2& x : a)
  {
    for (const Point2& y : b)
    {
      scale = std::max(scale, x.norm() * y.norm());
    }
  }
  return scale;
}

// A random counter-clockwise straight element (twice its area >= 0.2) and random edge
// control point offsets of length up to 1.
struct CurvingFamily
{
  QuadraticTriangle straight;
  std::array<Point2, 3> offsets;

  QuadraticTriangle at(double s) const
  {
    QuadraticTriangle p = this->straight;
    for (int e = 0; e < 3; ++e)
    {
      p[3 + e] += s * this->offsets[e];
    }
    return p;
  }
};

CurvingFamily randomFamily(std::mt19937_64& random)
{
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  while (true)
  {
    const Point2 a(coordinate(random), coordinate(random));
    const Point2 b(coordinate(random), coordinate(random));
    const Point2 c(coordinate(random), coordinate(random));
    if (bezmesh::cross(b - a, c - a) < 0.2)
    {
      continue;
    }
    CurvingFamily family{ straightTriangle(a, b, c), {} };
    for (Point2& o : family.offsets)
    {
      o = Point2(coordinate(random), coordinate(random));
    }
    return family;
  }
}

// The family's element at an s in (0, 64] where the minimum of det J, computed in double,
// reaches zero, found by bisection down to adjacent doubles: its exact minimum is a few
// ulps of det J's scale from zero. validSide picks the side where the computed minimum is
// positive.
std::optional<QuadraticTriangle> elementAtTheLimit(const CurvingFamily& family, bool validSide)
{
  double valid = 0.0;
  double invalid = 1.0;
  while (approximateMinimum(family.at(invalid)) > 0.0)
  {
    invalid *= 2.0;
    if (invalid > 64.0)
    {
      return std::nullopt;
    }
  }
  while (true)
  {
    const double middle = 0.5 * (valid + invalid);
    if (middle <= valid || middle >= invalid)
    {
      break;
    }
    (approximateMinimum(family.at(middle)) > 0.0 ? valid : invalid) = middle;
  }
  return family.at(validSide ? valid : invalid);
}

// Elements whose det J touches zero exactly, before the rounding of their control points
// (random affine images): the fold (u - 2v)^2 along an edge, and a corner where the
// control net's corner triangle is flat.
QuadraticTriangle touchingElement(std::mt19937_64& random, int kind)
{
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const QuadraticTriangle base = kind == 0
    ? withEdgePoints(Point2(0.5, 0.75), Point2(2.0, 0.5), Point2(0, 0.5))
    : withEdgePoints(Point2(0, 0.25), Point2(0.5, 0.5), Point2(0, 0.5));
  Eigen::Matrix2d m;
  do
  {
    m << coordinate(random), coordinate(random), coordinate(random), coordinate(random);
  }
  while (m.determinant() < 0.2);
  const Point2 shift(coordinate(random), coordinate(random));
  QuadraticTriangle p;
  for (int i = 0; i < 6; ++i)
  {
    p[i] = m * base[i] + shift;
  }
  return p;
}

// The element with one coordinate of one control point moved by a random number of ulps,
// from 1 to 2^10 in either direction, log-uniformly.
QuadraticTriangle nudged(const QuadraticTriangle& p, std::mt19937_64& random)
{
  std::uniform_int_distribution<int> which(0, 11);
  std::uniform_int_distribution<int> power(0, 10);
  std::uniform_int_distribution<int> sign(0, 1);
  QuadraticTriangle q = p;
  const int index = which(random);
  const int ulps = (1 << power(random)) * (sign(random) ? 1 : -1);
  double& x = index % 2 == 0 ? q[index / 2].x() : q[index / 2].y();
  x = nudgeUlps(x, ulps);
  return q;
}

struct Tally
{
  long elements = 0;
  long nearLimit = 0; // |exact minimum| <= 64 ulps of det J's scale
  long decidedNearLimit = 0;
  long valid = 0;
  long invalid = 0;
  long undecided = 0;
  long wrongDecisions = 0;
  long boundsViolated = 0;
  long exactlyZero = 0;
};

// Certifies p with the budget `budget` three ways (the certificate, the fast decision and
// the fast bound; with the default budget only the first, which the other two repeat bit
// for bit when they do not decide at once) and checks every decision and bound against the
// exact minimum.
void checkAgainstExactMinimum(const QuadraticTriangle& p, int budget, Tally& tally)
{
  const mpq_class minimum = exactMinimum(p);
  const double scale = detJScale(p);
  ++tally.elements;
  tally.exactlyZero += sgn(minimum) == 0;
  const bool nearLimit =
    abs(minimum) <= mpq_class(64.0 * std::numeric_limits<double>::epsilon() * scale);
  tally.nearLimit += nearLimit;
  const bezmesh::SubdivisionOptions options{ budget, 0.0 };
  const bool alsoFast = budget < bezmesh::SubdivisionOptions().maxSubTriangles;
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p, options);
  const bezmesh::ValidityBound fast = alsoFast ? bezmesh::certifiedLowerBound(p, options)
                                               : bezmesh::ValidityBound{ c.validity, c.lowerBound };
  const bool fastValid =
    alsoFast ? bezmesh::isCertifiedValid(p, options) : c.validity == Validity::Valid;
  const auto wrong = [&](Validity v)
  {
    return (v == Validity::Valid && sgn(minimum) <= 0) ||
      (v == Validity::Invalid && sgn(minimum) > 0);
  };
  const bool wrongDecision =
    wrong(c.validity) || wrong(fast.validity) || (fastValid && sgn(minimum) <= 0);
  const bool boundsViolated = mpq_class(c.lowerBound) > minimum ||
    mpq_class(c.upperBound) < minimum || mpq_class(fast.lowerBound) > minimum;
  if ((wrongDecision || boundsViolated) && tally.wrongDecisions + tally.boundsViolated < 5)
  {
    ADD_FAILURE() << std::hexfloat << "validity " << static_cast<int>(c.validity) << ", bounds ["
                  << c.lowerBound << ", " << c.upperBound << "], exact minimum " << minimum.get_d()
                  << ", control points " << p[0].transpose() << " | " << p[1].transpose() << " | "
                  << p[2].transpose() << " | " << p[3].transpose() << " | " << p[4].transpose()
                  << " | " << p[5].transpose();
  }
  tally.wrongDecisions += wrongDecision;
  tally.boundsViolated += boundsViolated;
  tally.valid += c.validity == Validity::Valid;
  tally.invalid += c.validity == Validity::Invalid;
  tally.undecided += c.validity == Validity::Undecided;
  tally.decidedNearLimit += nearLimit && c.validity != Validity::Undecided;
}

} // namespace

TEST(ExactMinimum, KnownMinima)
{
  // The analytic minima of TestTriangleValidity's elements: the fold (minimum -1/3 inside
  // an edge), the valid element with a negative coefficient (79/160), the exactly touching
  // fold (0), a zero corner (0) and a straight element (twice its area, 2 * 30.5).
  EXPECT_EQ(exactMinimum(withEdgePoints(Point2(0.5, 1.0), Point2(2.0, 0.5), Point2(0, 0.5))),
    mpq_class(-1, 3));
  EXPECT_EQ(exactMinimum(withEdgePoints(Point2(0.5, 1.25), Point2(0.75, 1.25), Point2(0, 0.5))),
    mpq_class(79, 160));
  EXPECT_EQ(exactMinimum(withEdgePoints(Point2(0.5, 0.75), Point2(2.0, 0.5), Point2(0, 0.5))), 0);
  EXPECT_EQ(exactMinimum(withEdgePoints(Point2(0, 0.25), Point2(0.5, 0.5), Point2(0, 0.5))), 0);
  EXPECT_EQ(exactMinimum(straightTriangle(Point2(-3, 2), Point2(5, -1), Point2(4, 7))), 61);
  // An interior minimum: f = 1 + 4 ((u - 1/4)^2 + (v - 1/4)^2) written as a form on the
  // simplex has its minimum 1 at (1/4, 1/4, 1/2), found only through the whole face.
  Symmetric3<mpq_class> q;
  const mpq_class a[3] = { mpq_class(3, 4), mpq_class(-1, 4), mpq_class(-1, 4) };
  const mpq_class b[3] = { mpq_class(-1, 4), mpq_class(3, 4), mpq_class(-1, 4) };
  for (int l = 0; l < 3; ++l)
  {
    for (int m = 0; m < 3; ++m)
    {
      q[l][m] = 1 + 4 * (a[l] * a[m] + b[l] * b[m]);
    }
  }
  EXPECT_EQ(minimumOverTriangle(q), 1);
}

// >= 1e5 elements, most within a few ulps of the validity limit: random families curved
// until det J reaches zero (both sides of that limit, then nudged by 1 to 2^10 ulps of one
// coordinate), affine images of exactly touching elements (nudged likewise), and a
// sixteenth of random elements away from the limit; budgets of 1, 21, 101 and the default
// 1000 sub-triangles in turn. No disagreement with the exact minimum is allowed, in the
// decisions or in the bounds.
TEST(CertifyValidityExact, DecisionsAndBoundsNearTheLimit)
{
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 random(20261225);
  std::uniform_int_distribution<int> kind(0, 15);
  const int budgets[] = { 1, 21, 101, bezmesh::SubdivisionOptions().maxSubTriangles };
  Tally tally;
  const auto check = [&](const QuadraticTriangle& p)
  { checkAgainstExactMinimum(p, budgets[tally.elements % 4], tally); };
  while (tally.elements < 100000)
  {
    const int k = kind(random);
    if (k == 0)
    {
      // Away from the limit: curvature from none to strong.
      const CurvingFamily family = randomFamily(random);
      std::uniform_real_distribution<double> s(0.0, 1.5);
      for (int n = 0; n < 8; ++n)
      {
        check(family.at(s(random)));
      }
      continue;
    }
    std::optional<QuadraticTriangle> limit;
    if (k <= 2)
    {
      limit = touchingElement(random, k - 1);
    }
    else
    {
      limit = elementAtTheLimit(randomFamily(random), k % 2 == 0);
    }
    if (!limit)
    {
      continue;
    }
    check(*limit);
    for (int n = 0; n < 7; ++n)
    {
      check(nudged(*limit, random));
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ figures  ] %ld elements (%ld within 64 ulps of det J's scale from the limit, "
              "%ld exactly at it): %ld Valid, %ld Invalid, %ld Undecided (%ld decided within "
              "64 ulps); %ld wrong decisions, %ld bounds not holding; %.2f s\n",
    tally.elements, tally.nearLimit, tally.exactlyZero, tally.valid, tally.invalid, tally.undecided,
    tally.decidedNearLimit, tally.wrongDecisions, tally.boundsViolated, seconds);
  EXPECT_EQ(tally.wrongDecisions, 0);
  EXPECT_EQ(tally.boundsViolated, 0);
  // The sample is what it claims: mostly near the limit, with both decisions represented.
  EXPECT_GT(tally.nearLimit, tally.elements / 2);
  EXPECT_GT(tally.valid, 5000);
  EXPECT_GT(tally.invalid, 10000);
  EXPECT_GT(tally.decidedNearLimit, 10000);
}
