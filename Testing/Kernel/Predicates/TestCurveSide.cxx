// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/CurveSide.h"

#include "ExactQuadraticCurve.h"

#include <gtest/gtest.h>
#include <gmpxx.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace bezmesh;
using namespace bezmesh::testing_exact;

namespace
{
struct Tally
{
  long checked = 0;
  long on = 0;
  long decided = 0;
  double maxOnDistance = 0.0;
  int deepest = 0;
};

// Checks one answer: On needs a witness within eps, decided answers must match `truth`.
void checkAnswer(const BezierCurve& c, const Point2& p, double eps, const CurveSideResult& r,
  Truth truth, Tally& tally)
{
  ++tally.checked;
  tally.deepest = std::max(tally.deepest, r.depth);
  if (r.side == CurveSide::On)
  {
    ++tally.on;
    ASSERT_GE(r.t0, 0.0);
    ASSERT_LE(r.t0, 1.0);
    const double d = (p - c.evaluate(r.t0)).norm();
    ASSERT_LT(d, eps) << "p=(" << p.x() << "," << p.y() << ") t0=" << r.t0;
    EXPECT_DOUBLE_EQ(r.distance, d);
    tally.maxOnDistance = std::max(tally.maxOnDistance, d / eps);
    return;
  }
  ++tally.decided;
  ASSERT_NE(truth, Truth::OnCurve) << "decided answer for a point on the curve";
  const Truth answer = r.side == CurveSide::Left ? Truth::Left : Truth::Right;
  ASSERT_EQ(answer, truth) << std::hexfloat << "p=(" << p.x() << "," << p.y() << ") eps=" << eps;
}

void report(const char* what, const Tally& t)
{
  std::printf("[ figures  ] %s: %ld points, %ld decided, %ld On, max On distance %.3g eps, "
              "deepest level %d\n",
    what, t.checked, t.decided, t.on, t.maxOnDistance, t.deepest);
}

Point2 leftNormal(const BezierCurve& c, double t)
{
  const Point2 d = c.derivativeAt(t).normalized();
  return Point2(-d.y(), d.x());
}

// Query points of every kind around a curve: far, in and around its box, on or within
// [1e-12, 1e-6] of the curve, at the control points, on and near the chord.
PointList queryPoints(const BezierCurve& c, std::mt19937& rng, int perKind)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> far(-10.0, 10.0);
  PointList q(c.controlPoints());
  Eigen::AlignedBox2d box = c.controlPolygonBounds();
  const Point2 size = box.sizes();
  for (int i = 0; i < perKind; ++i)
  {
    q.emplace_back(far(rng), far(rng));
    q.push_back(box.min() - 0.2 * size + 1.4 * size.cwiseProduct(Point2(unit(rng), unit(rng))));
    const double t = unit(rng);
    q.push_back(c.evaluate(t));
    const double offset = std::pow(10.0, -12.0 + 6.0 * unit(rng)) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    q.push_back(c.evaluate(t) + offset * leftNormal(c, t));
    const Point2 chordPoint = c.startPoint() + unit(rng) * (c.endPoint() - c.startPoint());
    q.push_back(chordPoint);
    q.push_back(chordPoint + offset * Point2(unit(rng) - 0.5, unit(rng) - 0.5));
  }
  return q;
}
}

TEST(CurveSide, SmallExamples)
{
  // Parabola below its chord from (0,0) to (2,0), so right of the chord; vertex (1,-1).
  const BezierCurve c({ Point2(0, 0), Point2(1, -2), Point2(2, 0) });
  EXPECT_EQ(curveSide(c, Point2(1, 1), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(1, -0.5), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(1, -1.5), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(c, Point2(1, -2), 1e-9).side, CurveSide::Right); // the control point
  EXPECT_EQ(curveSide(c, Point2(1, 0), 1e-9).side, CurveSide::Left);   // on the chord
  EXPECT_EQ(curveSide(c, Point2(5, 0), 1e-9).side, CurveSide::Left);   // chord line, beyond
  EXPECT_EQ(carrierRegionMembership(c, Point2(1, -0.5), 1e-9).membership, RegionMembership::Inside);
  EXPECT_EQ(carrierRegionMembership(c, Point2(1, -1.5), 1e-9).membership, RegionMembership::Outside);
  const CarrierRegionResult onChord = carrierRegionMembership(c, Point2(0.5, 0), 1e-9);
  EXPECT_EQ(onChord.membership, RegionMembership::On);
  EXPECT_EQ(onChord.t0, -1.0);
  const CurveSideResult vertex = curveSide(c, Point2(1, -1), 1e-9);
  EXPECT_EQ(vertex.side, CurveSide::On);
  EXPECT_NEAR(vertex.t0, 0.5, 1e-9); // |C(t) - C(1/2)| >= 2 |t - 1/2| for this curve
  // Just inside / outside the vertex by 1e-7 with eps 1e-9: decided.
  EXPECT_EQ(curveSide(c, Point2(1, -1 + 1e-7), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(1, -1 - 1e-7), 1e-9).side, CurveSide::Right);
  // Rays through the end points, along the chord, and tangent at the vertex (half-open rule).
  EXPECT_EQ(curveSide(c, Point2(-1, 0), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(-1, -1), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(c, Point2(0, -1), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(c, Point2(-1, -0.5), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(carrierRegionMembership(c, Point2(-1, 0), 1e-9).membership, RegionMembership::Outside);
  EXPECT_EQ(carrierRegionMembership(c, Point2(-1, -1), 1e-9).membership, RegionMembership::Outside);
  const BezierCurve up({ Point2(0, 0), Point2(1, 2), Point2(2, 0) });
  EXPECT_EQ(carrierRegionMembership(up, Point2(-1, 0), 1e-9).membership, RegionMembership::Outside);
  EXPECT_EQ(curveSide(up, Point2(-1, 0), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(up, Point2(-1, 1), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(up, Point2(0.5, 1e-300), 1e-9).side, CurveSide::Right);
  // The reversed curve swaps Left and Right.
  const BezierCurve reversed({ Point2(2, 0), Point2(1, -2), Point2(0, 0) });
  EXPECT_EQ(curveSide(reversed, Point2(1, 1), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(reversed, Point2(1, -1.5), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(reversed, Point2(1, 0), 1e-9).side, CurveSide::Right);
}

TEST(CurveSide, QuadraticGuaranteeAgainstExactTruth)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double epsValues[] = { 1e-3, 1e-6, 1e-9, 1e-11 };
  Tally tally;
  Tally membershipTally;
  for (int curveIndex = 0; curveIndex < 60; ++curveIndex)
  {
    const BezierCurve c({ Point2(u(rng), u(rng)), Point2(u(rng), u(rng)), Point2(u(rng), u(rng)) });
    const PointList points = queryPoints(c, rng, 25);
    for (const Point2& p : points)
    {
      const QuadraticTruth truth = exactQuadraticTruth(c, p);
      for (double eps : epsValues)
      {
        checkAnswer(c, p, eps, curveSide(c, p, eps), truth.side, tally);
        ASSERT_FALSE(HasFatalFailure());
        const CarrierRegionResult m = carrierRegionMembership(c, p, eps);
        ++membershipTally.checked;
        membershipTally.deepest = std::max(membershipTally.deepest, m.depth);
        if (m.membership == RegionMembership::On)
        {
          ++membershipTally.on;
          if (m.t0 == -1.0)
          {
            ASSERT_TRUE(truth.onChord);
          }
          else
          {
            const double d = (p - c.evaluate(m.t0)).norm();
            ASSERT_LT(d, eps);
            membershipTally.maxOnDistance = std::max(membershipTally.maxOnDistance, d / eps);
          }
        }
        else
        {
          ++membershipTally.decided;
          ASSERT_NE(truth.side, Truth::OnCurve);
          ASSERT_FALSE(truth.onChord);
          ASSERT_EQ(m.membership == RegionMembership::Inside, truth.inCarrier);
        }
      }
    }
  }
  report("quadratic curveSide", tally);
  report("quadratic carrierRegionMembership", membershipTally);
  EXPECT_GT(tally.decided, 0);
  EXPECT_GT(tally.on, 0);
}

// Points where curveSide's answer changes, within a few ulps: rounded curve points moved by
// 1 to 2^16 ulps (from on the curve to just beyond eps of it), points 1/4 to 4 eps from
// the curve along its normal, chord points and end and control points moved by 1 to 64
// ulps, the curve's extreme points in x and y (where it touches its pieces' boxes, whose
// rounding the walk allows for) moved by 1 to 1024 ulps across the extreme; eps from just
// above the resolution to 1e-9 of the coordinates; curves at scales 2^-30, 1 and 2^30.
// Every decided answer is checked against the exact side and carrier membership, every On
// witness against the exact distance (no tolerance anywhere).
TEST(CurveSide, QuadraticNearLimitAgainstExactTruth)
{
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 4);
  long queries = 0, decided = 0, on = 0, wrong = 0;
  const auto fail = [&](const char* what, const Point2& p, double eps) {
    if (++wrong <= 5)
    {
      ADD_FAILURE() << what << std::hexfloat << " p=(" << p.x() << "," << p.y() << ") eps=" << eps;
    }
  };
  while (queries < 100000)
  {
    const double scale = std::ldexp(1.0, 30 * (pick(rng) % 3 - 1));
    const BezierCurve c({ scale * Point2(u(rng), u(rng)), scale * Point2(u(rng), u(rng)),
      scale * Point2(u(rng), u(rng)) });
    if (sgn(exactOrient(c.controlPoint(0), c.controlPoint(1), c.controlPoint(2))) == 0)
    {
      continue;
    }
    const double resolution = curveSideResolution(c);
    const double epsValues[] = { 1.01 * resolution, 4.0 * resolution, 64.0 * resolution,
      1e-12 * scale, 1e-9 * scale };
    for (int i = 0; i < 40; ++i)
    {
      const double t = unit(rng);
      Point2 p;
      switch (i % 5)
      {
        case 0:
          p = c.evaluate(t);
          p = Point2(nudgeUlps(p.x(), randomUlps(rng, 16)), nudgeUlps(p.y(), randomUlps(rng, 16)));
          break;
        case 1:
          p = c.evaluate(t) +
            (0.25 + 3.75 * unit(rng)) * epsValues[pick(rng)] * randomUlps(rng, 0) * leftNormal(c, t);
          break;
        case 2:
          p = c.startPoint() + t * (c.endPoint() - c.startPoint());
          p = Point2(nudgeUlps(p.x(), randomUlps(rng, 6)), p.y());
          break;
        case 3:
        {
          const int axis = pick(rng) % 2;
          p = c.evaluate(extremeParameter(c, axis, t));
          p[axis] = nudgeUlps(p[axis], randomUlps(rng, 10));
          break;
        }
        default:
          p = c.controlPoint(pick(rng) % 3);
          p = Point2(nudgeUlps(p.x(), randomUlps(rng, 6)), nudgeUlps(p.y(), randomUlps(rng, 6)));
          break;
      }
      const QuadraticTruth truth = exactQuadraticTruth(c, p);
      for (const double eps : epsValues)
      {
        if (!(eps > resolution))
        {
          continue;
        }
        ++queries;
        const CurveSideResult side = curveSide(c, p, eps);
        if (side.side == CurveSide::On)
        {
          ++on;
          if (!(side.t0 >= 0.0 && side.t0 <= 1.0 && exactlyWithin(c, side.t0, p, eps)))
          {
            fail("curveSide: On without a witness within eps", p, eps);
          }
        }
        else
        {
          ++decided;
          const Truth answer = side.side == CurveSide::Left ? Truth::Left : Truth::Right;
          if (answer != truth.side)
          {
            fail("curveSide: wrong side", p, eps);
          }
        }
        const CarrierRegionResult m = carrierRegionMembership(c, p, eps);
        if (m.membership == RegionMembership::On)
        {
          if (m.t0 == -1.0 ? !truth.onChord : !exactlyWithin(c, m.t0, p, eps))
          {
            fail("carrierRegionMembership: On without a witness", p, eps);
          }
        }
        else if (truth.side == Truth::OnCurve || truth.onChord ||
          (m.membership == RegionMembership::Inside) != truth.inCarrier)
        {
          fail("carrierRegionMembership: wrong membership", p, eps);
        }
      }
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ figures  ] quadratic near the limit: %ld queries (each with curveSide and "
              "carrierRegionMembership), %ld decided, %ld On, %ld disagreements with exact "
              "arithmetic; %.2f s\n",
    queries, decided, on, wrong, seconds);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(decided, queries / 4);
  EXPECT_GT(on, queries / 10);
}

TEST(CurveSide, ExactChordPointsOfQuadratics)
{
  // Dyadic chords, so chord points are exactly representable: p on the chord takes the
  // side of the points just left of the chord.
  const BezierCurve right({ Point2(0, 0), Point2(3, -1), Point2(4, 2) }); // P1 right of chord
  const BezierCurve left({ Point2(0, 0), Point2(1, 3), Point2(4, 2) });   // P1 left of chord
  for (int k = 1; k < 8; ++k)
  {
    const Point2 p = (k / 8.0) * Point2(4, 2);
    EXPECT_EQ(exactQuadraticTruth(right, p).onChord, true);
    EXPECT_EQ(curveSide(right, p, 1e-9).side, CurveSide::Left);
    EXPECT_EQ(curveSide(left, p, 1e-9).side, CurveSide::Right);
    // Beyond the chord on its line.
    const Point2 beyond = (1.0 + k / 8.0) * Point2(4, 2);
    EXPECT_EQ(curveSide(right, beyond, 1e-9).side, CurveSide::Left);
    EXPECT_EQ(curveSide(left, beyond, 1e-9).side, CurveSide::Left);
  }
  // Axis-aligned chords in all four directions exercise every ray axis.
  const Point2 ends[4] = { Point2(4, 0), Point2(0, 4), Point2(-4, 0), Point2(0, -4) };
  for (const Point2& e : ends)
  {
    const Point2 bulgeRight = 0.5 * e + Point2(e.y(), -e.x()); // right of the chord
    const BezierCurve c({ Point2(0, 0), bulgeRight, e });
    EXPECT_EQ(curveSide(c, 0.25 * e, 1e-9).side, CurveSide::Left);
    EXPECT_EQ(curveSide(c, 0.5 * e + 0.1 * Point2(e.y(), -e.x()), 1e-9).side, CurveSide::Left);
    EXPECT_EQ(curveSide(c, 0.5 * e + 0.9 * Point2(e.y(), -e.x()), 1e-9).side, CurveSide::Right);
  }
}

TEST(CurveSide, CubicGuaranteeAgainstSampledTruth)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int samples = 4096;
  const double epsValues[] = { 1e-4, 1e-9 };
  Tally tally;
  long unjudged = 0;
  for (int curveIndex = 0; curveIndex < 25; ++curveIndex)
  {
    const BezierCurve c({ Point2(u(rng), u(rng)), Point2(u(rng), u(rng)), Point2(u(rng), u(rng)),
      Point2(u(rng), u(rng)) });
    PointList polyline;
    for (int k = 0; k <= samples; ++k)
    {
      polyline.push_back(c.evaluate(static_cast<double>(k) / samples));
    }
    // Linear interpolation between samples is within h^2/8 max|C''| of the curve, with
    // |C''| <= 6 max |second differences of control points|.
    double second = 0.0;
    for (int i = 0; i + 2 <= 3; ++i)
    {
      second = std::max(second, (c.controlPoint(i + 2) - 2.0 * c.controlPoint(i + 1) + c.controlPoint(i)).norm());
    }
    const double h = 1.0 / samples;
    const double margin = h * h / 8.0 * 6.0 * second + 1e-12;
    const PointList points = queryPoints(c, rng, 40);
    for (const Point2& p : points)
    {
      // The closed polyline (samples + chord) has the curve's parity for every p farther
      // than `margin` from it (moving each sample segment onto the curve never sweeps p).
      double distance = std::numeric_limits<double>::infinity();
      bool odd = false;
      const auto crossing = [&](const Point2& a, const Point2& b)
      {
        const Point2 ab = b - a;
        const double s = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        distance = std::min(distance, (p - (a + s * ab)).norm());
        if ((a.y() > p.y()) != (b.y() > p.y()))
        {
          const Point2& low = a.y() > p.y() ? b : a;
          const Point2& high = a.y() > p.y() ? a : b;
          if (exactOrient(low, high, p) > 0)
          {
            odd = !odd;
          }
        }
      };
      for (int k = 0; k < samples; ++k)
      {
        crossing(polyline[k], polyline[k + 1]);
      }
      const double curveDistance = distance;
      crossing(c.endPoint(), c.startPoint());
      const int chord = sgn(exactOrient(c.startPoint(), c.endPoint(), p));
      for (double eps : epsValues)
      {
        const CurveSideResult r = curveSide(c, p, eps);
        if (r.side != CurveSide::On && (curveDistance <= margin || chord == 0))
        {
          ++unjudged;
          continue;
        }
        const Truth truth = ((chord > 0) != odd) ? Truth::Left : Truth::Right;
        checkAnswer(c, p, eps, r, truth, tally);
        ASSERT_FALSE(HasFatalFailure());
      }
    }
  }
  report("cubic curveSide (sampled truth)", tally);
  std::printf("[ figures  ] cubic: %ld decided answers within the sampling margin not judged\n", unjudged);
  EXPECT_GT(tally.decided, 0);
  EXPECT_GT(tally.on, 0);
}

TEST(CurveSide, CubicGraphsNearPoints)
{
  // Graphs over x: p = C(t) + delta * leftNormal(t) is above the graph (Left) for delta > 0
  // and below (Right) for delta < 0, to first order in delta; |delta| <= 1e-7 makes the
  // second-order term (delta^2 |C''| / |C'|) negligible against delta.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally tally;
  long exactOn = 0;
  for (int curveIndex = 0; curveIndex < 40; ++curveIndex)
  {
    const double x1 = 0.05 + 0.4 * unit(rng), x2 = x1 + 0.05 + 0.4 * unit(rng);
    const BezierCurve c({ Point2(0, u(rng)), Point2(x1, 2 * u(rng)), Point2(x2, 2 * u(rng)), Point2(1, u(rng)) });
    for (int i = 0; i < 100; ++i)
    {
      const double t = 0.01 + 0.98 * unit(rng);
      const double delta = std::pow(10.0, -10.0 + 3.0 * unit(rng)) * (i % 2 == 0 ? 1.0 : -1.0);
      const Point2 p = c.evaluate(t) + delta * leftNormal(c, t);
      for (double eps : { 1e-11, 1e-7 })
      {
        checkAnswer(c, p, eps, curveSide(c, p, eps), delta > 0 ? Truth::Left : Truth::Right, tally);
        ASSERT_FALSE(HasFatalFailure());
      }
      // A point computed on the curve is within rounding of it: always On, even for
      // eps just above the resolution.
      const Point2 on = c.evaluate(t);
      const double tiny = 1.01 * curveSideResolution(c);
      const CurveSideResult r = curveSide(c, on, tiny);
      ASSERT_EQ(r.side, CurveSide::On) << "t=" << t;
      ASSERT_LT((on - c.evaluate(r.t0)).norm(), tiny);
      ++exactOn;
    }
  }
  report("cubic graphs, points within 1e-10..1e-7", tally);
  std::printf("[ figures  ] cubic graphs: %ld curve points at eps = 1.01 * resolution all On\n", exactOn);
  EXPECT_GT(tally.decided, 0);
}

TEST(CurveSide, StraightAndDegreeOneCurves)
{
  // Degree 1: the carrier region is empty, so the side is the chord side.
  const BezierCurve segment({ Point2(0, 0), Point2(2, 1) });
  EXPECT_EQ(curveSide(segment, Point2(0, 1), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(segment, Point2(1, 0), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(segment, Point2(1e-300, 1), 1e-9).side, CurveSide::Left);
  const CurveSideResult mid = curveSide(segment, Point2(1, 0.5), 1e-9);
  EXPECT_EQ(mid.side, CurveSide::On);
  EXPECT_NEAR(mid.t0, 0.5, 1e-9);
  EXPECT_EQ(curveSide(segment, Point2(4, 2), 1e-9).side, CurveSide::Left); // beyond the end
  // Points 1e-12 off the segment with a smaller tolerance: decided by the exact chord test.
  // (Distance 2e-12 / sqrt(5) ~ 9e-13 > eps = 2e-13, which is above the resolution 1.1e-13.)
  EXPECT_EQ(curveSide(segment, Point2(1, 0.5 + 1e-12), 2e-13).side, CurveSide::Left);
  EXPECT_EQ(curveSide(segment, Point2(1, 0.5 - 1e-12), 2e-13).side, CurveSide::Right);

  // Degree 2 with the control point on the chord: a straight curve, empty carrier region.
  const BezierCurve straight({ Point2(0, 0), Point2(1, 0.5), Point2(2, 1) });
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i)
  {
    const Point2 p(u(rng), u(rng));
    const CurveSideResult r = curveSide(straight, p, 1e-6);
    const int chord = sgn(exactOrient(straight.startPoint(), straight.endPoint(), p));
    if (r.side == CurveSide::On)
    {
      ASSERT_LT((p - straight.evaluate(r.t0)).norm(), 1e-6);
    }
    else
    {
      ASSERT_EQ(r.side, chord >= 0 ? CurveSide::Left : CurveSide::Right);
    }
    EXPECT_NE(carrierRegionMembership(straight, p, 1e-6).membership, RegionMembership::Inside);
  }
  // A straight quadratic that overshoots its chord: x(t) = 6t - 5t^2 covers [0, 1.8]
  // (maximum at t = 0.6) and comes back to 1, so it passes x = 1.25 twice.
  const BezierCurve overshoot({ Point2(0, 0), Point2(3, 0), Point2(1, 0) });
  EXPECT_EQ(curveSide(overshoot, Point2(1.25, 0), 1e-9).side, CurveSide::On);
  EXPECT_EQ(curveSide(overshoot, Point2(1.75, 0), 1e-9).side, CurveSide::On);
  EXPECT_EQ(curveSide(overshoot, Point2(1.25, 1e-6), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(overshoot, Point2(1.25, -1e-6), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(overshoot, Point2(1.8 + 1e-6, 0), 1e-9).side, CurveSide::Left); // line, beyond
  EXPECT_EQ(curveSide(overshoot, Point2(0.5, 0), 1e-9).side, CurveSide::On);
}

TEST(CurveSide, ClosedCurves)
{
  // Counter-clockwise cubic loop from and back to the origin: inside is Left.
  const BezierCurve ccw({ Point2(0, 0), Point2(4, 0), Point2(4, 4), Point2(0, 0) });
  EXPECT_EQ(carrierRegionMembership(ccw, Point2(2, 1), 1e-9).membership, RegionMembership::Inside);
  EXPECT_EQ(curveSide(ccw, Point2(2, 1), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(ccw, Point2(-1, 1), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(ccw, Point2(0, 0), 1e-9).side, CurveSide::On);
  const BezierCurve cw({ Point2(0, 0), Point2(4, 4), Point2(4, 0), Point2(0, 0) });
  EXPECT_EQ(curveSide(cw, Point2(2, 1), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(cw, Point2(-1, 1), 1e-9).side, CurveSide::Left);
  // A curve that is a single point.
  const BezierCurve dot({ Point2(1, 1), Point2(1, 1) });
  EXPECT_EQ(curveSide(dot, Point2(1, 1), 1e-9).side, CurveSide::On);
  EXPECT_EQ(curveSide(dot, Point2(2, 1), 1e-9).side, CurveSide::Left);
}

TEST(CurveSide, BadInputThrows)
{
  const BezierCurve c({ Point2(0, 0), Point2(1, 1), Point2(2, 0) });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(curveSide(c, Point2(1, 0), 0.0), InputError);
  EXPECT_THROW(curveSide(c, Point2(1, 0), -1e-3), InputError);
  EXPECT_THROW(curveSide(c, Point2(1, 0), nan), InputError);
  EXPECT_THROW(curveSide(c, Point2(1, 0), inf), InputError);
  EXPECT_THROW(curveSide(c, Point2(nan, 0), 1e-6), InputError);
  EXPECT_THROW(curveSide(c, Point2(0, inf), 1e-6), InputError);
  EXPECT_THROW(carrierRegionMembership(c, Point2(nan, 0), 1e-6), InputError);
  EXPECT_THROW(carrierRegionMembership(c, Point2(1, 0), 0.0), InputError);
  // Below the floating-point resolution of the coordinates no answer could be certified.
  EXPECT_THROW(curveSide(c, Point2(1, 0), 0.5 * curveSideResolution(c)), InputError);
  EXPECT_NO_THROW(curveSide(c, Point2(1, 0), 2.0 * curveSideResolution(c)));
}
