// SPDX-License-Identifier: BSD-3-Clause
// Tests of Predicates/TriangleValidity.h: det J coefficients against dense sampling,
// certified validity (valid, invalid, decided only by subdivision, undecided), the
// location of the minimum, curvature ratio bounds, tau and the logical min angle.
#include "Predicates/TriangleValidity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
using bezmesh::Barycentric;
using bezmesh::BezierTriangle;
using bezmesh::InputError;
using bezmesh::Point2;
using bezmesh::QuadraticTriangle;
using bezmesh::Validity;

const double kPi = 3.14159265358979323846;

// det J straight from the power form B = P0 u^2 + P1 v^2 + P2 w^2 + 2 P3 uv + 2 P4 vw
// + 2 P5 wu, differentiated term by term with w = 1 - u - v: independent of the A/B
// factorisation used by the code.
double directDetJ(const QuadraticTriangle& p, const Barycentric& b)
{
  const double u = b.u, v = b.v, w = b.w;
  const Point2 du = 2.0 * (p[0] * u - p[2] * w + p[3] * v - p[4] * v + p[5] * (w - u));
  const Point2 dv = 2.0 * (p[1] * v - p[2] * w + p[3] * u + p[4] * (w - v) - p[5] * u);
  return bezmesh::cross(du, dv);
}

// Magnitude of the terms that directDetJ sums, for relative tolerances.
double detJScale(const QuadraticTriangle& p)
{
  double largest = 0.0;
  for (const Point2& a : p)
  {
    for (const Point2& b : p)
    {
      largest = std::max(largest, (a - b).norm());
    }
  }
  return 16.0 * largest * largest;
}

// The points (i/N, j/N, 1 - i/N - j/N) of the reference triangle.
std::vector<Barycentric> grid(int n)
{
  std::vector<Barycentric> points;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n - i; ++j)
    {
      const double u = static_cast<double>(i) / n;
      const double v = static_cast<double>(j) / n;
      points.push_back(Barycentric{ u, v, static_cast<double>(n - i - j) / n });
    }
  }
  return points;
}

struct SampledMinimum
{
  double value = std::numeric_limits<double>::infinity();
  Barycentric where;
};

SampledMinimum sampleMinimum(const QuadraticTriangle& p, int n)
{
  SampledMinimum best;
  for (const Barycentric& b : grid(n))
  {
    const double value = directDetJ(p, b);
    if (value < best.value)
    {
      best.value = value;
      best.where = b;
    }
  }
  return best;
}

double distance(const Barycentric& a, const Barycentric& b)
{
  return std::sqrt((a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v) + (a.w - b.w) * (a.w - b.w));
}

QuadraticTriangle straightTriangle(const Point2& a, const Point2& b, const Point2& c)
{
  return { a, b, c, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a) };
}

QuadraticTriangle randomElement(std::mt19937& random, double bend)
{
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_real_distribution<double> offset(-bend, bend);
  const Point2 a(coordinate(random), coordinate(random));
  const Point2 b(coordinate(random), coordinate(random));
  const Point2 c(coordinate(random), coordinate(random));
  QuadraticTriangle p = straightTriangle(a, b, c);
  for (int e = 3; e < 6; ++e)
  {
    p[e] += Point2(offset(random), offset(random));
  }
  return p;
}

// Right isoceles reference-like triangle with edge control points moved; all numbers are
// dyadic, so every coefficient below is computed exactly.
QuadraticTriangle withEdgePoints(const Point2& p3, const Point2& p4, const Point2& p5)
{
  return { Point2(0, 0), Point2(1, 0), Point2(0, 1), p3, p4, p5 };
}

// Edge (0,1)'s control point pulled inward above corner 2's height, edge (1,2)'s following:
// the d110 coefficient is -1/8, yet det J >= 79/160 everywhere, reached at (0.55, 0.45, 0).
QuadraticTriangle validWithNegativeCoefficient()
{
  return withEdgePoints(Point2(0.5, 1.25), Point2(0.75, 1.25), Point2(0, 0.5));
}

// Edge (0,1)'s control point pulled up to (0.5, t), edge (1,2)'s pushed out to (2, 0.5).
// Along edge (0,1), det J = u^2 + 2 (1 - 4t) uv + (4t + 1) v^2: for t = 1 it is
// 12u^2 - 16u + 5 (with v = 1 - u), negative between u = 1/2 and 5/6, with minimum -1/3
// at u = 2/3, while all three corners stay positive (a fold). For t = 3/4 it is
// (u - 2v)^2: minimum exactly 0 at (2/3, 1/3, 0), an interior edge point.
QuadraticTriangle foldFamily(double t)
{
  return withEdgePoints(Point2(0.5, t), Point2(2.0, 0.5), Point2(0, 0.5));
}

// ---------------------------------------------------------------------------------------
// The det J polynomial

TEST(JacobianDeterminant, MatchesDenseSamplingOnRandomElements)
{
  std::mt19937 random(20031);
  const std::vector<Barycentric> points = grid(20); // 231 points
  for (int trial = 0; trial < 50; ++trial)
  {
    const QuadraticTriangle p = randomElement(random, 0.6);
    const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
    const BezierTriangle<Point2> map = bezmesh::toBezierTriangle(p);
    ASSERT_EQ(detJ.degree(), 2);
    // Both sides sum a dozen products of terms bounded by detJScale: rounding is a few
    // ulps of that scale, far below 1e-12 of it.
    const double tolerance = 1e-12 * detJScale(p);
    for (const Barycentric& b : points)
    {
      const double value = detJ.evaluate(b);
      EXPECT_NEAR(value, directDetJ(p, b), tolerance);
      EXPECT_NEAR(value, bezmesh::cross(map.derivativeU(b), map.derivativeV(b)), tolerance);
    }
  }
}

TEST(JacobianDeterminant, CoefficientsInLexicographicOrder)
{
  // Hand-computed C_lm for validWithNegativeCoefficient(): d200 = C11 = 1,
  // d020 = C22 = 5/4, d002 = C33 = 3/2, d110 = -1/8, d011 = 1/8, d101 = 5/4.
  const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(validWithNegativeCoefficient());
  EXPECT_EQ(detJ.at(2, 0), 1.0);
  EXPECT_EQ(detJ.at(0, 2), 1.25);
  EXPECT_EQ(detJ.at(0, 0), 1.5);
  EXPECT_EQ(detJ.at(1, 1), -0.125);
  EXPECT_EQ(detJ.at(0, 1), 0.125);
  EXPECT_EQ(detJ.at(1, 0), 1.25);
}

TEST(JacobianDeterminant, StraightTrianglesHaveAllCoefficientsTwiceTheArea)
{
  // Integer corners: midpoints and all products are exact, so equality is exact.
  const std::vector<std::array<Point2, 3>> triangles = {
    { Point2(0, 0), Point2(1, 0), Point2(0, 1) },
    { Point2(-3, 2), Point2(5, -1), Point2(4, 7) },
    { Point2(0, 0), Point2(0, 1), Point2(1, 0) }, // clockwise: negative area
    { Point2(10, 10), Point2(13, 10), Point2(11, 12) },
  };
  for (const auto& t : triangles)
  {
    const double twiceArea = bezmesh::cross(t[1] - t[0], t[2] - t[0]);
    const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(straightTriangle(t[0], t[1], t[2]));
    for (double c : detJ.controlPoints())
    {
      EXPECT_EQ(c, twiceArea);
    }
  }
}

TEST(JacobianDeterminant, IntegratesToTheSignedArea)
{
  // The integral of det J over the reference triangle is the curved area; a degree-2
  // polynomial integrates to (1/2) * mean of its coefficients = sum / 12.
  std::mt19937 random(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    const QuadraticTriangle p = randomElement(random, 0.4);
    const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
    double sum = 0.0;
    for (double c : detJ.controlPoints())
    {
      sum += c;
    }
    EXPECT_NEAR(sum / 12.0, bezmesh::signedArea(p), 1e-13 * detJScale(p));
  }
}

TEST(CoefficientBounds, ContainAllSampledValuesAndCornersAreAttained)
{
  std::mt19937 random(11);
  for (int trial = 0; trial < 20; ++trial)
  {
    const QuadraticTriangle p = randomElement(random, 0.6);
    const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
    const bezmesh::CoefficientBounds bounds = bezmesh::coefficientBounds(detJ);
    const double slack = 1e-12 * detJScale(p);
    for (const Barycentric& b : grid(30))
    {
      const double value = directDetJ(p, b);
      EXPECT_GE(value, bounds.lower - slack);
      EXPECT_LE(value, bounds.upper + slack);
    }
    EXPECT_NEAR(directDetJ(p, Barycentric{ 1, 0, 0 }), detJ.at(2, 0), slack);
    EXPECT_NEAR(directDetJ(p, Barycentric{ 0, 1, 0 }), detJ.at(0, 2), slack);
    EXPECT_NEAR(directDetJ(p, Barycentric{ 0, 0, 1 }), detJ.at(0, 0), slack);
  }
}

// ---------------------------------------------------------------------------------------
// Certified validity

TEST(CertifyValidity, StraightTriangleIsValidWithoutSubdivision)
{
  const QuadraticTriangle p = straightTriangle(Point2(-3, 2), Point2(5, -1), Point2(4, 7));
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
  EXPECT_EQ(c.validity, Validity::Valid);
  EXPECT_TRUE(c.status.isOk());
  EXPECT_EQ(c.subdivisions, 0);
  EXPECT_EQ(c.subTrianglesExamined, 1);
  // det J is twice the area, 61, computed exactly (integer data); the certified bounds are
  // that value less and plus the rounding margin of the root.
  EXPECT_GT(c.roundingMargin, 0.0);
  EXPECT_LT(c.roundingMargin, 1e-12);
  EXPECT_EQ(c.lowerBound, 2.0 * 30.5 - c.roundingMargin);
  EXPECT_EQ(c.upperBound, 2.0 * 30.5 + c.roundingMargin);
}

TEST(CertifyValidity, MildlyCurvedElementsAreValid)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> offset(-0.08, 0.08);
  for (int trial = 0; trial < 30; ++trial)
  {
    QuadraticTriangle p = straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0.4, 0.9));
    for (int e = 3; e < 6; ++e)
    {
      p[e] += Point2(offset(random), offset(random));
    }
    const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
    const SampledMinimum sampled = sampleMinimum(p, 40);
    EXPECT_EQ(c.validity, Validity::Valid);
    EXPECT_GT(c.lowerBound, 0.0);
    EXPECT_LE(c.lowerBound, sampled.value); // a lower bound of the true min <= any sample
  }
}

TEST(CertifyValidity, ControlPointAcrossTheOppositeSideIsInvalid)
{
  // Edge (0,1)'s control point pushed across the hypotenuse x + y = 1.
  const QuadraticTriangle p = withEdgePoints(Point2(0.6, 0.7), Point2(0.5, 0.5), Point2(0, 0.5));
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
  EXPECT_EQ(c.validity, Validity::Invalid);
  EXPECT_TRUE(c.status.isOk());
  EXPECT_LE(directDetJ(p, c.minimumCoords), 0.0);
  EXPECT_LE(c.lowerBound, c.upperBound);
  const Point2 expected = bezmesh::toBezierTriangle(p).evaluate(c.minimumCoords);
  EXPECT_NEAR((c.minimumPoint - expected).norm(), 0.0, 1e-15);
}

TEST(CertifyValidity, FoldWithPositiveCornersIsInvalidWithAWitness)
{
  const QuadraticTriangle p = foldFamily(1.0);
  const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
  ASSERT_GT(detJ.at(2, 0), 0.0); // the three corners alone would not show it
  ASSERT_GT(detJ.at(0, 2), 0.0);
  ASSERT_GT(detJ.at(0, 0), 0.0);
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
  EXPECT_EQ(c.validity, Validity::Invalid);
  EXPECT_GE(c.subdivisions, 1);
  EXPECT_LT(directDetJ(p, c.minimumCoords), 0.0);
  EXPECT_LE(c.lowerBound, -1.0 / 3.0); // the true minimum is -1/3
  EXPECT_LT(c.upperBound, 0.0);
}

TEST(CertifyValidity, ClockwiseAndDegenerateElementsAreInvalid)
{
  const QuadraticTriangle clockwise =
    straightTriangle(Point2(0, 0), Point2(0, 1), Point2(1, 0));
  EXPECT_EQ(bezmesh::certifyValidity(clockwise).validity, Validity::Invalid);

  const QuadraticTriangle collinear = { Point2(0, 0), Point2(2, 2), Point2(1, 1), Point2(3, 3),
    Point2(-1, -1), Point2(0.5, 0.5) };
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(collinear);
  EXPECT_EQ(c.validity, Validity::Invalid);
  EXPECT_EQ(c.upperBound, 0.0);
  const BezierTriangle<double> zero = bezmesh::jacobianDeterminant(collinear);
  for (double coefficient : zero.controlPoints())
  {
    EXPECT_EQ(coefficient, 0.0); // det J == 0 identically
  }

  QuadraticTriangle point;
  point.fill(Point2(1.5, -2.0));
  EXPECT_EQ(bezmesh::certifyValidity(point).validity, Validity::Invalid);
}

TEST(CertifyValidity, NegativeCoefficientButPositiveMinimumIsValidBySubdivision)
{
  const QuadraticTriangle p = validWithNegativeCoefficient();
  const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
  // The plain test (all coefficients > 0) fails on this element...
  EXPECT_LT(bezmesh::coefficientBounds(detJ).lower, 0.0);
  // ...although det J is positive everywhere (dense sampling: 79/160 = 0.49375).
  const SampledMinimum sampled = sampleMinimum(p, 200);
  EXPECT_NEAR(sampled.value, 79.0 / 160.0, 1e-12);
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
  EXPECT_EQ(c.validity, Validity::Valid);
  EXPECT_GE(c.subdivisions, 1);
  EXPECT_GT(c.lowerBound, 0.0);
  EXPECT_LE(c.lowerBound, 79.0 / 160.0);
  EXPECT_GE(c.upperBound, 79.0 / 160.0 - 1e-15);
}

TEST(CertifyValidity, MinimumExactlyZeroAtACornerIsInvalid)
{
  // Edge (0,1) leaves corner 0 along edge (2,0) (both tangents point up the y axis): det J
  // is 0 at corner 0 and positive elsewhere, all coefficients >= 0.
  const QuadraticTriangle p = withEdgePoints(Point2(0, 0.25), Point2(0.5, 0.5), Point2(0, 0.5));
  const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
  EXPECT_EQ(bezmesh::coefficientBounds(detJ).lower, 0.0);
  EXPECT_EQ(detJ.at(2, 0), 0.0);
  EXPECT_GE(sampleMinimum(p, 50).value, 0.0);
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p);
  EXPECT_EQ(c.validity, Validity::Invalid);
  EXPECT_EQ(c.upperBound, 0.0);                 // the exact corner value
  EXPECT_EQ(c.lowerBound, -c.roundingMargin);  // the computed 0 less its margin
  EXPECT_EQ(c.minimumCoords.u, 1.0);
  EXPECT_EQ(c.subdivisions, 0);
  EXPECT_EQ(c.minimumPoint, Point2(0, 0));
}

TEST(CertifyValidity, LocatesTheMinimumLikeDenseSampling)
{
  bezmesh::SubdivisionOptions options;
  options.maxSubTriangles = 20000;
  options.relativeTolerance = 1e-10;
  // Minima known analytically: 79/160 at (0.55, 0.45, 0), and -1/3 at (2/3, 1/3, 0).
  struct Case
  {
    QuadraticTriangle element;
    double minimum;
    Barycentric where;
    Validity validity;
  };
  const Case cases[] = {
    { validWithNegativeCoefficient(), 79.0 / 160.0, { 0.55, 0.45, 0.0 }, Validity::Valid },
    { foldFamily(1.0), -1.0 / 3.0, { 2.0 / 3.0, 1.0 / 3.0, 0.0 }, Validity::Invalid },
  };
  for (const Case& k : cases)
  {
    const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(k.element, options);
    EXPECT_EQ(c.validity, k.validity);
    const double scale = bezmesh::coefficientBounds(bezmesh::jacobianDeterminant(k.element)).upper;
    // The bounds bracket the minimum and are within the tolerance of each other.
    EXPECT_LE(c.lowerBound, k.minimum + 1e-14);
    EXPECT_GE(c.upperBound, k.minimum - 1e-14);
    EXPECT_LE(c.upperBound - c.lowerBound, options.relativeTolerance * scale);
    // det J grows quadratically away from the argmin (second derivative >= 1 here), so a
    // value within 1e-9 of the minimum is within ~1e-4 of the argmin.
    EXPECT_LT(distance(c.minimumCoords, k.where), 1e-3);
    const SampledMinimum sampled = sampleMinimum(k.element, 300);
    EXPECT_LT(distance(c.minimumCoords, sampled.where), 2.0 / 300.0);
    // The grid holds the exact argmin, so the sampled value is the minimum itself.
    EXPECT_NEAR(c.upperBound, sampled.value, options.relativeTolerance * scale);
  }
}

TEST(CertifyValidity, ExactlyZeroEdgeMinimumStaysUndecided)
{
  // det J = (u - 2v)^2 along edge (0,1): minimum exactly 0 at a non-dyadic point, so no
  // finite subdivision decides the sign.
  const QuadraticTriangle p = foldFamily(0.75);
  bezmesh::SubdivisionOptions options;
  options.maxSubTriangles = 400;
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p, options);
  EXPECT_EQ(c.validity, Validity::Undecided);
  EXPECT_EQ(c.status.code(), bezmesh::StatusCode::BudgetExhausted);
  EXPECT_LE(c.subTrianglesExamined, options.maxSubTriangles);
  EXPECT_GT(c.subTrianglesExamined, options.maxSubTriangles - 4);
  EXPECT_LE(c.lowerBound, 0.0);
  EXPECT_GE(c.upperBound, 0.0);
  EXPECT_LT(c.upperBound - c.lowerBound, 0.1); // subdivision did narrow the bracket
}

TEST(CertifyValidity, BudgetExhaustionBracketsTheSampledMinimum)
{
  // Slightly above the exactly-zero case: a small positive minimum.
  const QuadraticTriangle p = foldFamily(0.749);
  // 96 is a multiple of 3 * 2^5: the grid holds every corner and centroid of the
  // sub-triangles a budget of 21 can reach, so the attained upper bound is a grid value.
  const SampledMinimum sampled = sampleMinimum(p, 96);
  ASSERT_GT(sampled.value, 0.0);
  ASSERT_LT(sampled.value, 0.02);
  bezmesh::SubdivisionOptions small;
  small.maxSubTriangles = 21;
  const bezmesh::ValidityCertificate c = bezmesh::certifyValidity(p, small);
  EXPECT_EQ(c.validity, Validity::Undecided);
  EXPECT_EQ(c.status.code(), bezmesh::StatusCode::BudgetExhausted);
  EXPECT_EQ(c.subdivisions, 5);
  EXPECT_LE(c.lowerBound, 0.0);
  EXPECT_LE(c.lowerBound, sampled.value);
  EXPECT_GE(c.upperBound, sampled.value - 1e-15);
  // With the default budget the same element is certified.
  const bezmesh::ValidityCertificate decided = bezmesh::certifyValidity(p);
  EXPECT_EQ(decided.validity, Validity::Valid);
  EXPECT_GT(decided.lowerBound, 0.0);
  EXPECT_LE(decided.lowerBound, sampled.value);
}

// The fast decision agrees with the certificate on every kind of element: random ones
// from barely to strongly curved (valid, invalid and near the limit), the fold family
// through its zero, the known cases, and a huge one whose det J overflows; and
// certifiedLowerBound gives the certificate's validity and lower bound, bit for bit.
TEST(CertifyValidity, IsCertifiedValidIsTheCertificatesDecision)
{
  std::mt19937 random(7);
  std::vector<QuadraticTriangle> elements;
  for (const double curvature : { 0.0, 0.05, 0.3, 0.6, 1.0, 1.5 })
  {
    for (int trial = 0; trial < 400; ++trial)
    {
      elements.push_back(randomElement(random, curvature));
    }
  }
  for (double t = 0.5; t <= 1.2; t += 0.01)
  {
    elements.push_back(foldFamily(t));
  }
  elements.push_back(validWithNegativeCoefficient());
  elements.push_back(straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0, 1)));
  elements.push_back(straightTriangle(Point2(0, 0), Point2(0, 1), Point2(1, 0)));
  elements.push_back(straightTriangle(Point2(0, 0), Point2(1e200, 0), Point2(0, 1e200)));
  int valid = 0;
  int other = 0;
  for (const QuadraticTriangle& p : elements)
  {
    // Budgets from none to the default; with a tolerance (the certificate then locates
    // the minimum), the decision is certifyValidity's too.
    for (const bezmesh::SubdivisionOptions options :
      { bezmesh::SubdivisionOptions{ 1, 0.0 }, bezmesh::SubdivisionOptions{ 5, 0.0 },
        bezmesh::SubdivisionOptions{ 1000, 0.0 }, bezmesh::SubdivisionOptions{ 1000, 1e-3 } })
    {
      bool certified = false;
      bezmesh::ValidityCertificate certificate;
      try
      {
        certificate = bezmesh::certifyValidity(p, options);
        certified = certificate.validity == Validity::Valid;
      }
      catch (const InputError&) // det J overflows: the fast decision must not say Valid
      {
        EXPECT_THROW(bezmesh::isCertifiedValid(p, options), InputError);
        EXPECT_THROW(bezmesh::certifiedLowerBound(p, options), InputError);
        continue;
      }
      ASSERT_EQ(bezmesh::isCertifiedValid(p, options), certified);
      const bezmesh::ValidityBound bound = bezmesh::certifiedLowerBound(p, options);
      ASSERT_EQ(bound.validity, certificate.validity);
      ASSERT_EQ(bound.lowerBound, certificate.lowerBound);
      ++(certified ? valid : other);
    }
  }
  EXPECT_GT(valid, 1000); // both answers well represented
  EXPECT_GT(other, 1000);
  QuadraticTriangle nan = straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0, 1));
  nan[4].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bezmesh::isCertifiedValid(nan), InputError);
  EXPECT_THROW(bezmesh::certifiedLowerBound(nan), InputError);
}

TEST(CertifyValidity, RejectsBadInput)
{
  QuadraticTriangle p = straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0, 1));
  bezmesh::SubdivisionOptions noBudget;
  noBudget.maxSubTriangles = 0;
  EXPECT_THROW(bezmesh::certifyValidity(p, noBudget), InputError);
  bezmesh::SubdivisionOptions negativeTolerance;
  negativeTolerance.relativeTolerance = -1.0;
  EXPECT_THROW(bezmesh::certifyValidity(p, negativeTolerance), InputError);
  bezmesh::SubdivisionOptions nanTolerance;
  nanTolerance.relativeTolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bezmesh::certifyValidity(p, nanTolerance), InputError);

  p[4].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bezmesh::jacobianDeterminant(p), InputError);
  EXPECT_THROW(bezmesh::certifyValidity(p), InputError);
  EXPECT_THROW(bezmesh::curvatureQuality(p), InputError);
  EXPECT_THROW(bezmesh::controlNetTau(p), InputError);
  p[4].x() = 0.5;
  p[0].y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(bezmesh::certifyValidity(p), InputError);
  EXPECT_THROW(bezmesh::logicalTau(p), InputError);
  EXPECT_THROW(bezmesh::logicalMinAngle(p), InputError);
  EXPECT_THROW(bezmesh::tauQuality(p[0], p[1], p[2]), InputError);

  EXPECT_THROW(bezmesh::boundMinimum(BezierTriangle<double>(1, { 1.0, 2.0, 3.0 }), noBudget),
    InputError);
}

// ---------------------------------------------------------------------------------------
// Bounds on the extrema of a scalar Bezier triangle

TEST(BoundExtrema, BracketDenseSamplingWithinTheTolerance)
{
  std::mt19937 random(99);
  bezmesh::SubdivisionOptions options;
  options.maxSubTriangles = 20000;
  options.relativeTolerance = 1e-8;
  for (int trial = 0; trial < 10; ++trial)
  {
    const QuadraticTriangle p = randomElement(random, 0.6);
    const BezierTriangle<double> detJ = bezmesh::jacobianDeterminant(p);
    const bezmesh::ExtremumBounds low = bezmesh::boundMinimum(detJ, options);
    const bezmesh::ExtremumBounds high = bezmesh::boundMaximum(detJ, options);
    EXPECT_TRUE(low.status.isOk());
    EXPECT_TRUE(high.status.isOk());
    double sampledMin = std::numeric_limits<double>::infinity();
    double sampledMax = -sampledMin;
    for (const Barycentric& b : grid(60))
    {
      sampledMin = std::min(sampledMin, directDetJ(p, b));
      sampledMax = std::max(sampledMax, directDetJ(p, b));
    }
    const double scale = std::max(std::abs(bezmesh::coefficientBounds(detJ).lower),
      std::abs(bezmesh::coefficientBounds(detJ).upper));
    const double slack = 1e-12 * detJScale(p);
    EXPECT_LE(low.lower, sampledMin + slack);
    EXPECT_GE(high.upper, sampledMax - slack);
    EXPECT_LE(low.upper - low.lower, options.relativeTolerance * scale);
    EXPECT_LE(high.upper - high.lower, options.relativeTolerance * scale);
    // The dense grid (spacing 1/60) is off the true extrema by at most a few % of scale.
    EXPECT_NEAR(low.upper, sampledMin, 0.02 * scale);
    EXPECT_NEAR(high.lower, sampledMax, 0.02 * scale);
    EXPECT_NEAR(detJ.evaluate(low.coords), low.upper, slack);
    EXPECT_NEAR(detJ.evaluate(high.coords), high.lower, slack);
  }
}

TEST(BoundExtrema, LocatesAnInteriorMinimum)
{
  // f = 1 + (u - u0)^2 + (v - v0)^2, homogenised with u + v + w = 1 into
  // sum Q_lm lambda_l lambda_m, Q = 1 1^T + a a^T + b b^T, whose Bezier coefficients are
  // d_ll = Q_ll and d_lm = Q_lm. Its minimum 1 is at the interior point (u0, v0), which
  // the search reaches through middle sub-triangles too (asymmetric points, so that a
  // wrong corner bookkeeping in any child would move the reported location).
  const double minima[][2] = { { 0.3, 0.2 }, { 0.1, 0.15 }, { 0.6, 0.2 } };
  for (const auto& m : minima)
  {
    const double u0 = m[0], v0 = m[1];
    const double a[3] = { 1 - u0, -u0, -u0 };
    const double b[3] = { -v0, 1 - v0, -v0 };
    const auto Q = [&](int l, int k) { return 1.0 + a[l] * a[k] + b[l] * b[k]; };
    std::vector<double> d(6);
    d[BezierTriangle<double>::index(2, 2, 0)] = Q(0, 0);
    d[BezierTriangle<double>::index(2, 0, 2)] = Q(1, 1);
    d[BezierTriangle<double>::index(2, 0, 0)] = Q(2, 2);
    d[BezierTriangle<double>::index(2, 1, 1)] = Q(0, 1);
    d[BezierTriangle<double>::index(2, 0, 1)] = Q(1, 2);
    d[BezierTriangle<double>::index(2, 1, 0)] = Q(0, 2);
    const BezierTriangle<double> f(2, d);
    ASSERT_NEAR(f.evaluate(Barycentric{ u0, v0, 1 - u0 - v0 }), 1.0, 1e-15);
    bezmesh::SubdivisionOptions options;
    options.maxSubTriangles = 20000;
    options.relativeTolerance = 1e-12;
    const bezmesh::ExtremumBounds low = bezmesh::boundMinimum(f, options);
    EXPECT_TRUE(low.status.isOk());
    EXPECT_LE(low.lower, 1.0);
    EXPECT_GE(low.upper, 1.0 - 1e-15);
    // f - 1 = |xi - xi0|^2 in the (u, v) plane: a gap of ~2e-12 means a distance ~1.5e-6.
    EXPECT_NEAR(low.coords.u, u0, 1e-5);
    EXPECT_NEAR(low.coords.v, v0, 1e-5);
    EXPECT_NEAR(low.coords.u + low.coords.v + low.coords.w, 1.0, 1e-15);
  }
}

// ---------------------------------------------------------------------------------------
// Qualities

TEST(CurvatureQuality, StraightTriangleRatioIsExactlyOne)
{
  const bezmesh::CurvatureQuality q =
    bezmesh::curvatureQuality(straightTriangle(Point2(-3, 2), Point2(5, -1), Point2(4, 7)));
  EXPECT_TRUE(q.status.isOk());
  EXPECT_EQ(q.area, 30.5);
  EXPECT_EQ(q.minRatioLower, 1.0);
  EXPECT_EQ(q.minRatioUpper, 1.0);
  EXPECT_EQ(q.maxRatioLower, 1.0);
  EXPECT_EQ(q.maxRatioUpper, 1.0);
  EXPECT_EQ(q.deviation, 0.0);

  // Non-representable coordinates: 1 up to rounding of det J and of the area.
  const bezmesh::CurvatureQuality r =
    bezmesh::curvatureQuality(straightTriangle(Point2(0.1, 0.2), Point2(1.3, -0.7), Point2(0.9, 1.1)));
  EXPECT_NEAR(r.minRatioLower, 1.0, 1e-14);
  EXPECT_NEAR(r.maxRatioUpper, 1.0, 1e-14);
  EXPECT_LT(r.deviation, 1e-14);
}

TEST(CurvatureQuality, BracketsTheSampledRatioOfACurvedElement)
{
  const QuadraticTriangle p = validWithNegativeCoefficient();
  const bezmesh::CurvatureQuality q = bezmesh::curvatureQuality(p);
  EXPECT_TRUE(q.status.isOk());
  EXPECT_NEAR(q.area, bezmesh::signedArea(p), 0.0);
  double sampledMin = std::numeric_limits<double>::infinity();
  double sampledMax = -sampledMin;
  for (const Barycentric& b : grid(100))
  {
    const double ratio = directDetJ(p, b) / (2.0 * q.area);
    sampledMin = std::min(sampledMin, ratio);
    sampledMax = std::max(sampledMax, ratio);
  }
  // q has mean 1, so its min is below 1 and its max above.
  EXPECT_LT(q.minRatioUpper, 1.0);
  EXPECT_GT(q.maxRatioLower, 1.0);
  EXPECT_LE(q.minRatioLower, sampledMin + 1e-14);
  EXPECT_GE(q.maxRatioUpper, sampledMax - 1e-14);
  // min det J = 79/160 is known exactly.
  EXPECT_NEAR(q.minRatioLower, 79.0 / 160.0 / (2.0 * q.area), 1e-8);
  EXPECT_NEAR(q.deviation, std::max(1.0 - q.minRatioLower, q.maxRatioUpper - 1.0), 0.0);
  EXPECT_GT(q.deviation, 0.1);
}

// The early-stopped searches give curvatureQuality's answer for thresholds on both sides
// of the deviations of random elements, straight to strongly curved, and clockwise ones.
TEST(CurvatureQuality, DeviationExceedsIsTheQualitysAnswer)
{
  std::mt19937 random(11);
  int above = 0;
  int below = 0;
  for (const double bend : { 0.0, 0.02, 0.1, 0.3, 0.6 })
  {
    for (int trial = 0; trial < 200; ++trial)
    {
      const QuadraticTriangle p = randomElement(random, bend);
      for (const bezmesh::SubdivisionOptions options :
        { bezmesh::SubdivisionOptions{ 1000, 1e-6 }, bezmesh::SubdivisionOptions{ 9, 1e-9 } })
      {
        const double deviation = bezmesh::curvatureQuality(p, options).deviation;
        for (const double threshold : { 0.0, 0.01, 0.1, 0.25, 0.5, 1.0, 3.0 })
        {
          const bool exceeds = deviation > threshold;
          ASSERT_EQ(bezmesh::curvatureDeviationExceeds(p, threshold, options), exceeds)
            << "deviation " << deviation << ", threshold " << threshold;
          ++(exceeds ? above : below);
        }
      }
    }
  }
  EXPECT_GT(above, 1000);
  EXPECT_GT(below, 1000);
  const QuadraticTriangle clockwise =
    straightTriangle(Point2(0, 0), Point2(0, 1), Point2(1, 0));
  EXPECT_TRUE(bezmesh::curvatureDeviationExceeds(clockwise, 1e300));
}

TEST(CurvatureQuality, NonPositiveAreaIsDegenerate)
{
  const bezmesh::CurvatureQuality q =
    bezmesh::curvatureQuality(straightTriangle(Point2(0, 0), Point2(0, 1), Point2(1, 0)));
  EXPECT_EQ(q.status.code(), bezmesh::StatusCode::Degenerate);
  EXPECT_TRUE(std::isnan(q.minRatioLower));
  EXPECT_TRUE(std::isinf(q.deviation));
}

TEST(Tau, KnownTriangles)
{
  const double s3 = std::sqrt(3.0);
  // Rounding of sqrt(3) and of a handful of operations: a few ulps.
  EXPECT_NEAR(bezmesh::tauQuality(Point2(0, 0), Point2(1, 0), Point2(0.5, s3 / 2)), 1.0, 1e-15);
  EXPECT_NEAR(bezmesh::tauQuality(Point2(2, 1), Point2(3, 1), Point2(2.5, 1 + s3 / 2)), 1.0, 1e-15);
  // Right isoceles with legs 1: 4 sqrt(3) (1/2) / (1 + 1 + 2) = sqrt(3) / 2.
  EXPECT_NEAR(bezmesh::tauQuality(Point2(0, 0), Point2(1, 0), Point2(0, 1)), s3 / 2, 1e-15);
  EXPECT_NEAR(bezmesh::tauQuality(Point2(0, 0), Point2(0, 1), Point2(1, 0)), -s3 / 2, 1e-15);
  EXPECT_EQ(bezmesh::tauQuality(Point2(0, 0), Point2(1, 1), Point2(3, 3)), 0.0);
  EXPECT_EQ(bezmesh::tauQuality(Point2(1, 1), Point2(1, 1), Point2(1, 1)), 0.0);
}

TEST(Tau, LogicalAndControlNet)
{
  const QuadraticTriangle straight = straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0, 1));
  EXPECT_NEAR(bezmesh::logicalTau(straight), std::sqrt(3.0) / 2, 1e-15);
  // The four control-net triangles of a straight element are similar to it.
  EXPECT_NEAR(bezmesh::controlNetTau(straight), std::sqrt(3.0) / 2, 1e-15);
  // Edge (0,1)'s control point moved onto P4 = (0.5, 0.5): the control triangle
  // (P3, P1, P4) collapses, so the control-net tau is 0; pushed further across the
  // hypotenuse that triangle turns clockwise (negative), while the logical tau is unchanged.
  const QuadraticTriangle flat = withEdgePoints(Point2(0.5, 0.5), Point2(0.5, 0.5), Point2(0, 0.5));
  EXPECT_EQ(bezmesh::controlNetTau(flat), 0.0);
  const QuadraticTriangle folded = withEdgePoints(Point2(0.6, 0.7), Point2(0.5, 0.5), Point2(0, 0.5));
  EXPECT_LT(bezmesh::controlNetTau(folded), 0.0);
  EXPECT_NEAR(bezmesh::logicalTau(folded), std::sqrt(3.0) / 2, 1e-15);
}

TEST(LogicalMinAngle, KnownTriangles)
{
  const double s3 = std::sqrt(3.0);
  EXPECT_NEAR(bezmesh::logicalMinAngle(straightTriangle(Point2(0, 0), Point2(s3, 0), Point2(0, 1))),
    kPi / 6, 1e-15);
  EXPECT_NEAR(bezmesh::logicalMinAngle(straightTriangle(Point2(0, 0), Point2(1, 0), Point2(0.5, s3 / 2))),
    kPi / 3, 1e-15);
  EXPECT_NEAR(bezmesh::logicalMinAngle(straightTriangle(Point2(0, 0), Point2(0, 1), Point2(1, 0))),
    kPi / 4, 1e-15); // orientation does not matter
  EXPECT_EQ(bezmesh::logicalMinAngle(straightTriangle(Point2(0, 0), Point2(1, 1), Point2(2, 2))), 0.0);
  EXPECT_EQ(bezmesh::logicalMinAngle(straightTriangle(Point2(0, 0), Point2(0, 0), Point2(2, 2))), 0.0);
}

} // namespace
