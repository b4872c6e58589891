// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/PointInCurvedTriangle.h"

#include "Geometry/BezierCurve.h"
#include "Predicates/CurveSide.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/TriangleValidity.h"

#include "ExactQuadraticCurve.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace bezmesh;

namespace
{

constexpr int kEdgeStart[3] = { 0, 1, 2 };
constexpr int kEdgeEnd[3] = { 1, 2, 0 };

// Quadratic triangle (VTK order) with each edge's control point moved from the chord
// midpoint along the edge's right normal by bulge[e] times the edge length: outward for
// a counter-clockwise triangle when positive, inward when negative.
QuadraticTriangle bulgedTriangle(const Point2& a, const Point2& b, const Point2& c,
  const std::array<double, 3>& bulge)
{
  QuadraticTriangle q{ a, b, c, Point2::Zero(), Point2::Zero(), Point2::Zero() };
  for (int e = 0; e < 3; ++e)
  {
    const Point2 d = q[kEdgeEnd[e]] - q[kEdgeStart[e]];
    q[3 + e] = 0.5 * (q[kEdgeStart[e]] + q[kEdgeEnd[e]]) + bulge[e] * Point2(d.y(), -d.x());
  }
  return q;
}

// bulgedTriangle with random corners in [-2, 2]^2, counter-clockwise with twice the area
// at least 0.5, and bulges uniform in [-maxBulge, maxBulge].
QuadraticTriangle randomBulgedTriangle(std::mt19937_64& engine, double maxBulge)
{
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::uniform_real_distribution<double> bulge(-maxBulge, maxBulge);
  while (true)
  {
    const Point2 a(coordinate(engine), coordinate(engine));
    const Point2 b(coordinate(engine), coordinate(engine));
    const Point2 c(coordinate(engine), coordinate(engine));
    if (cross(b - a, c - a) >= 0.5)
    {
      return bulgedTriangle(a, b, c, { bulge(engine), bulge(engine), bulge(engine) });
    }
  }
}

// The same triangle traversed the other way (corners 0, 2, 1): clockwise when q is not.
QuadraticTriangle reversed(const QuadraticTriangle& q)
{
  return QuadraticTriangle{ q[0], q[2], q[1], q[5], q[4], q[3] };
}

BezierCurve edgeCurve(const QuadraticTriangle& q, int e)
{
  return BezierCurve(PointList{ q[kEdgeStart[e]], q[3 + e], q[kEdgeEnd[e]] });
}

Point2 edgePoint(const QuadraticTriangle& q, int e, double t)
{
  return edgeCurve(q, e).evaluate(t);
}

// Dense polyline of the boundary (3 x 2000 segments): an independent ground truth. Its
// deviation from the curves is |C''| h^2 / 8 <= 1e-7 here, far below the 1e-3 margin.
struct Polyline
{
  PointList points;

  explicit Polyline(const QuadraticTriangle& q)
  {
    const int samples = 2000;
    for (int e = 0; e < 3; ++e)
    {
      for (int s = 0; s < samples; ++s)
      {
        this->points.push_back(edgePoint(q, e, double(s) / samples));
      }
    }
  }

  double distance(const Point2& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < this->points.size(); ++i)
    {
      const Point2& a = this->points[i];
      const Point2& b = this->points[(i + 1) % this->points.size()];
      const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (a + s * (b - a))).norm());
    }
    return best;
  }

  bool contains(const Point2& p) const
  {
    bool inside = false;
    for (std::size_t i = 0; i < this->points.size(); ++i)
    {
      const Point2& a = this->points[i];
      const Point2& b = this->points[(i + 1) % this->points.size()];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      {
        inside = !inside;
      }
    }
    return inside;
  }
};

struct Tally
{
  int judged = 0;
  int inside = 0;
  int skipped = 0;
  int mismatches = 0;
};

// Classifies random points of the triangle's neighbourhood and compares with invert():
// inside iff Newton converged to barycentrics all >= 0. Only points at least 1e-3 from
// the boundary and with barycentrics at least 1e-6 away from 0 are judged; the polyline
// crossing number must agree with invert() on them too (a check of the ground truth).
Tally compareWithInversion(const QuadraticTriangle& q, unsigned seed, int count)
{
  const BezierTriangle<Point2> patch = toBezierTriangle(q);
  const Polyline polyline(q);
  Point2 lo = q[0], hi = q[0];
  for (const Point2& c : q)
  {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Point2 pad = 0.2 * (hi - lo);
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> ux(lo.x() - pad.x(), hi.x() + pad.x());
  std::uniform_real_distribution<double> uy(lo.y() - pad.y(), hi.y() + pad.y());
  Tally tally;
  for (int n = 0; n < count; ++n)
  {
    const Point2 p(ux(engine), uy(engine));
    const InversionResult r = invert(patch, p);
    const double smallest = std::min({ r.coords.u, r.coords.v, r.coords.w });
    if (!r.status.isOk() || std::abs(smallest) < 1e-6 || polyline.distance(p) < 1e-3)
    {
      ++tally.skipped;
      continue;
    }
    const bool truth = smallest > 0.0;
    EXPECT_EQ(truth, polyline.contains(p)) << "ground truths disagree at " << p.transpose();
    const PointInTriangleResult result = pointInCurvedTriangle(q, p, 1e-9);
    const TriangleMembership expected =
      truth ? TriangleMembership::Inside : TriangleMembership::Outside;
    if (result.membership != expected)
    {
      ++tally.mismatches;
      ADD_FAILURE() << "point " << p.transpose() << " expected " << truth;
    }
    ++tally.judged;
    tally.inside += truth ? 1 : 0;
  }
  return tally;
}

// Points L(t) + s (C(t) - L(t)), 0 < s < 1, with L the chord: C(t) - L(t) = 2t(1-t)
// (P1 - M) has a fixed direction, so these fill the carrier region of edge e.
std::vector<Point2> carrierPoints(const QuadraticTriangle& q, int e, unsigned seed, int count)
{
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> param(0.02, 0.98);
  std::uniform_real_distribution<double> depth(0.02, 0.98);
  const Point2& a = q[kEdgeStart[e]];
  const Point2& b = q[kEdgeEnd[e]];
  std::vector<Point2> points;
  for (int n = 0; n < count; ++n)
  {
    const double t = param(engine);
    const Point2 chordPoint = (1 - t) * a + t * b;
    points.push_back(chordPoint + depth(engine) * (edgePoint(q, e, t) - chordPoint));
  }
  return points;
}

const double kEps = 1e-9;

} // namespace

TEST(PointInCurvedTriangle, RejectsBadInput)
{
  const QuadraticTriangle q =
    bulgedTriangle(Point2(0, 0), Point2(2, 0), Point2(0, 2), { 0.1, 0.1, 0.1 });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(nan, 0.5), kEps), InputError);
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, inf), kEps), InputError);
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, 0.5), 0.0), InputError);
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, 0.5), -1e-9), InputError);
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, 0.5), nan), InputError);
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, 0.5), inf), InputError);
  // Below the floating-point resolution of the coordinates (see CurveSide.h).
  EXPECT_THROW(pointInCurvedTriangle(q, Point2(0.5, 0.5), 1e-18), InputError);
  QuadraticTriangle bad = q;
  bad[4].x() = nan;
  EXPECT_THROW(pointInCurvedTriangle(bad, Point2(0.5, 0.5), kEps), InputError);
}

TEST(PointInCurvedTriangle, StraightTriangleIsDecidedExactly)
{
  // Midpoint control points: the carrier regions are empty and the answer is the exact
  // straight-triangle membership, also a hair away from the edges.
  const QuadraticTriangle q = bulgedTriangle(Point2(0, 0), Point2(1, 0), Point2(0, 1), { 0, 0, 0 });
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.25, 0.25), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.75, 0.75), kEps).membership,
    TriangleMembership::Outside);
  // 1e-8 from the hypotenuse, well beyond eps = 1e-9 (hence decided) but tiny.
  const double off = 1e-8 / std::sqrt(2.0);
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.3 - off, 0.7 - off), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.3 + off, 0.7 + off), kEps).membership,
    TriangleMembership::Outside);
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.5, -1e-8), kEps).membership,
    TriangleMembership::Outside);
  EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.5, 1e-8), kEps).membership,
    TriangleMembership::Inside);

  // On a straight edge: OnBoundary with the edge and a witness within eps.
  const PointInTriangleResult onEdge = pointInCurvedTriangle(q, Point2(0.25, 0), kEps);
  EXPECT_EQ(onEdge.membership, TriangleMembership::OnBoundary);
  EXPECT_EQ(onEdge.edge, 0);
  EXPECT_LT((edgePoint(q, 0, onEdge.t0) - Point2(0.25, 0)).norm(), kEps);
  EXPECT_NEAR(onEdge.t0, 0.25, 1e-8); // |C'| = 1 on this edge: |dt| <= eps / |C'|
  const PointInTriangleResult onHypotenuse = pointInCurvedTriangle(q, Point2(0.5, 0.5), kEps);
  EXPECT_EQ(onHypotenuse.membership, TriangleMembership::OnBoundary);
  EXPECT_EQ(onHypotenuse.edge, 1);
  EXPECT_NEAR(onHypotenuse.t0, 0.5, 1e-8);

  // Random points against exact orient2d.
  std::mt19937_64 engine(21);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  int count = 0;
  for (int n = 0; n < 3000; ++n)
  {
    const Point2 p(u(engine), u(engine));
    const PointInTriangleResult r = pointInCurvedTriangle(q, p, kEps);
    const bool inside = orient2d(q[0], q[1], p) == Sign::Positive &&
      orient2d(q[1], q[2], p) == Sign::Positive && orient2d(q[2], q[0], p) == Sign::Positive;
    ASSERT_NE(r.membership, TriangleMembership::OnBoundary); // random points: never that close
    EXPECT_EQ(r.membership == TriangleMembership::Inside, inside) << p.transpose();
    count += inside ? 1 : 0;
  }
  EXPECT_GT(count, 300); // the sample really covers the inside (area 1/2 of 4: ~375)
}

TEST(PointInCurvedTriangle, CornersAndPointsOnCurvesAreOnBoundary)
{
  const QuadraticTriangle q =
    bulgedTriangle(Point2(0, 0), Point2(2, 0.25), Point2(0.5, 1.75), { 0.15, -0.1, 0.2 });
  for (int corner = 0; corner < 3; ++corner)
  {
    const PointInTriangleResult r = pointInCurvedTriangle(q, q[corner], kEps);
    EXPECT_EQ(r.membership, TriangleMembership::OnBoundary);
    // The corner is the start of edge `corner` and the end of the previous one.
    EXPECT_TRUE((r.edge == corner && r.t0 < 1e-8) || (r.edge == (corner + 2) % 3 && r.t0 > 1 - 1e-8))
      << "corner " << corner << " edge " << r.edge << " t0 " << r.t0;
  }
  std::mt19937_64 engine(22);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 300; ++n)
  {
    const int e = n % 3;
    const double t = u(engine);
    const Point2 p = edgePoint(q, e, t);
    const PointInTriangleResult r = pointInCurvedTriangle(q, p, kEps);
    ASSERT_EQ(r.membership, TriangleMembership::OnBoundary);
    // The witness lies within eps of p on the reported edge (checked independently).
    EXPECT_LT((edgePoint(q, r.edge, r.t0) - p).norm(), kEps);
    EXPECT_LT(r.distance, kEps);
  }
}

TEST(PointInCurvedTriangle, CarrierRegionsAreExact)
{
  // Outward bulges: the carrier regions are part of the curved triangle; inward: not.
  const Point2 a(0, 0), b(2, 0.25), c(0.5, 1.75);
  int checked = 0;
  for (double sign : { 1.0, -1.0 })
  {
    const QuadraticTriangle q = bulgedTriangle(a, b, c, { sign * 0.15, sign * 0.12, sign * 0.1 });
    for (const QuadraticTriangle& t : { q, reversed(q) })
    {
      for (int e = 0; e < 3; ++e)
      {
        for (const Point2& p : carrierPoints(t, e, 30 + e, 500))
        {
          const PointInTriangleResult r = pointInCurvedTriangle(t, p, kEps);
          EXPECT_EQ(r.membership,
            sign > 0 ? TriangleMembership::Inside : TriangleMembership::Outside)
            << "edge " << e << " point " << p.transpose();
          ++checked;
        }
      }
    }
  }
  std::printf("carrier-region points checked: %d\n", checked);
}

TEST(PointInCurvedTriangle, PointsExactlyOnAChordLine)
{
  // Edge 0 runs along y = 0 from (0,0) to (2,0); dyadic points (x, 0) are exactly on it.
  for (double bulge : { 0.25, -0.125 })
  {
    const QuadraticTriangle q{ Point2(0, 0), Point2(2, 0), Point2(0.5, 2), Point2(1, -bulge * 2),
      Point2(1.25, 1), Point2(0.25, 1) };
    const TriangleMembership expected =
      bulge > 0 ? TriangleMembership::Inside : TriangleMembership::Outside;
    for (double x : { 0.125, 0.5, 1.0, 1.5, 1.875 })
    {
      EXPECT_EQ(pointInCurvedTriangle(q, Point2(x, 0), kEps).membership, expected) << x;
      // Same for the reversed (clockwise) triangle, where this chord is edge 2 reversed.
      EXPECT_EQ(pointInCurvedTriangle(reversed(q), Point2(x, 0), kEps).membership, expected) << x;
    }
    // A hair off the chord on either side: the chord is no boundary, same answer (the
    // carrier test is exact there, no eps involved).
    for (double y : { 1e-30, -1e-30, 1e-12, -1e-12 })
    {
      EXPECT_EQ(pointInCurvedTriangle(q, Point2(1, y), kEps).membership, expected) << y;
    }
    // On the chord's line beyond the chord: outside either way.
    EXPECT_EQ(pointInCurvedTriangle(q, Point2(-1, 0), kEps).membership, TriangleMembership::Outside);
    EXPECT_EQ(pointInCurvedTriangle(q, Point2(3, 0), kEps).membership, TriangleMembership::Outside);
    // Exactly on the other two chords' lines beyond their corners (y = 4x past corner 2,
    // and the line of edge 1 past corner 1).
    EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.625, 2.5), kEps).membership,
      TriangleMembership::Outside);
    EXPECT_EQ(pointInCurvedTriangle(q, Point2(2.75, -1), kEps).membership,
      TriangleMembership::Outside);
    // Exactly on the (straight) edge 2: on the boundary.
    EXPECT_EQ(pointInCurvedTriangle(q, Point2(0.375, 1.5), kEps).membership,
      TriangleMembership::OnBoundary);
  }
}

TEST(PointInCurvedTriangle, AgreesWithInversionOnBulgingTriangles)
{
  const Point2 a(0, 0), b(2, 0.25), c(0.5, 1.75);
  const std::array<std::array<double, 3>, 4> bulges = { { { 0.15, 0.12, 0.1 },
    { -0.12, -0.1, -0.08 }, { 0.18, -0.1, 0.05 }, { -0.05, 0.2, -0.12 } } };
  Tally total;
  unsigned seed = 40;
  for (const auto& bulge : bulges)
  {
    const QuadraticTriangle q = bulgedTriangle(a, b, c, bulge);
    for (const QuadraticTriangle& t : { q, reversed(q) })
    {
      const Tally tally = compareWithInversion(t, seed++, 1000);
      total.judged += tally.judged;
      total.inside += tally.inside;
      total.skipped += tally.skipped;
      total.mismatches += tally.mismatches;
    }
  }
  EXPECT_EQ(total.mismatches, 0);
  EXPECT_GT(total.inside, 1000); // both answers are well represented
  EXPECT_GT(total.judged - total.inside, 1000);
  std::printf("bulging triangles: %d points judged (%d inside), %d skipped near the boundary "
              "or unconverged, %d mismatches\n",
    total.judged, total.inside, total.skipped, total.mismatches);
}

TEST(PointInCurvedTriangle, AgreesWithInversionOnRandomValidTriangles)
{
  std::mt19937_64 engine(50);
  Tally total;
  int triangles = 0;
  while (triangles < 20)
  {
    const QuadraticTriangle q = randomBulgedTriangle(engine, 0.2);
    // Keep clearly valid triangles: Jacobian positive on a fine grid.
    const BezierTriangle<Point2> patch = toBezierTriangle(q);
    bool valid = true;
    for (int i = 0; i <= 20 && valid; ++i)
    {
      for (int j = 0; j <= 20 - i && valid; ++j)
      {
        const Barycentric x{ i / 20.0, j / 20.0, 1.0 - i / 20.0 - j / 20.0 };
        valid = cross(patch.derivativeU(x), patch.derivativeV(x)) > 0.05;
      }
    }
    if (!valid)
    {
      continue;
    }
    ++triangles;
    const Tally tally = compareWithInversion(q, 60 + triangles, 200);
    total.judged += tally.judged;
    total.inside += tally.inside;
    total.skipped += tally.skipped;
    total.mismatches += tally.mismatches;
  }
  EXPECT_EQ(total.mismatches, 0);
  std::printf("random triangles: %d points judged (%d inside), %d skipped, %d mismatches\n",
    total.judged, total.inside, total.skipped, total.mismatches);
}

TEST(PointInCurvedTriangle, DegenerateInputGivesAnAnswerNotACrash)
{
  // Collinear corners, straight edges: an empty region (the precondition is violated, but
  // the call must still return).
  const QuadraticTriangle flat{ Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(0.5, 0),
    Point2(1.5, 0), Point2(1, 0) };
  EXPECT_EQ(pointInCurvedTriangle(flat, Point2(0.5, 1), kEps).membership,
    TriangleMembership::Outside);
  EXPECT_EQ(pointInCurvedTriangle(flat, Point2(0.75, 0), kEps).membership,
    TriangleMembership::OnBoundary);
  // Collinear corners, bulging edges: a valid region between edge 2 (back along the line,
  // bulging up) and edges 0 and 1 (bulging down); the line itself is no boundary, so its
  // points inside are decided by the shared perturbation.
  const QuadraticTriangle lens{ Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(0.5, -0.5),
    Point2(1.5, -0.5), Point2(1, 1) };
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(0.5, 0), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(1, 0.25), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(0.5, -0.125), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(1.5, 0), kEps).membership,
    TriangleMembership::Inside);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(1, -0.125), kEps).membership,
    TriangleMembership::Outside); // below corner 1, where the two dips meet
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(-0.5, 0), kEps).membership,
    TriangleMembership::Outside);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(1, 0), kEps).membership,
    TriangleMembership::OnBoundary);
  EXPECT_EQ(pointInCurvedTriangle(lens, Point2(1, 0.75), kEps).membership,
    TriangleMembership::Outside);
  // All six points coincide.
  const QuadraticTriangle point{ Point2(1, 1), Point2(1, 1), Point2(1, 1), Point2(1, 1),
    Point2(1, 1), Point2(1, 1) };
  EXPECT_EQ(pointInCurvedTriangle(point, Point2(2, 2), kEps).membership,
    TriangleMembership::Outside);
  EXPECT_EQ(pointInCurvedTriangle(point, Point2(1, 1), kEps).membership,
    TriangleMembership::OnBoundary);
}

namespace
{
// p moved by ulpsX and ulpsY units in the last place of its coordinates.
Point2 nudgedUlps(const Point2& p, double ulpsX, double ulpsY)
{
  return Point2(bezmesh::testing_exact::nudgeUlps(p.x(), ulpsX),
    bezmesh::testing_exact::nudgeUlps(p.y(), ulpsY));
}

enum class ExactMembership
{
  Inside,
  Outside,
  OnCurve,    // only OnBoundary is right
  OnChordLine // on a chord's line and no curve: the perturbation rule decides, not judged
};

// The parity formula of the header in exact arithmetic, for points on no chord line.
ExactMembership exactMembership(const QuadraticTriangle& q, const Point2& p)
{
  using bezmesh::testing_exact::exactOrient;
  using bezmesh::testing_exact::exactQuadraticTruth;
  using bezmesh::testing_exact::Truth;
  const int orientation = sgn(exactOrient(q[0], q[1], q[2]));
  bool inside = orientation != 0;
  bool onChordLine = false;
  for (int e = 0; e < 3; ++e)
  {
    const bezmesh::testing_exact::QuadraticTruth truth = exactQuadraticTruth(edgeCurve(q, e), p);
    if (truth.side == Truth::OnCurve)
    {
      return ExactMembership::OnCurve;
    }
    onChordLine = onChordLine || truth.chordSide == 0;
    inside = inside && truth.chordSide == orientation;
  }
  if (onChordLine)
  {
    return ExactMembership::OnChordLine;
  }
  for (int e = 0; e < 3; ++e)
  {
    inside = inside != exactQuadraticTruth(edgeCurve(q, e), p).inCarrier;
  }
  return inside ? ExactMembership::Inside : ExactMembership::Outside;
}
} // namespace

// Points where the answer changes, within a few ulps: rounded points of the edges moved by
// 1 to 2^16 ulps, points 1/4 to 4 eps from an edge along its normal, corners moved by 1 to
// 256 ulps, rounded chord points moved by 0 to 64 ulps (next to a chord's line), the edges'
// extreme points in x and y moved by 1 to 1024 ulps across the extreme, and random points;
// on random certified-valid triangles of both orientations, with eps from just above the
// resolution to 1e-9. Every Inside / Outside answer is checked against the exact parity
// formula, every OnBoundary witness against the exact distance.
TEST(PointInCurvedTriangle, NearLimitAgainstExactTruth)
{
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 engine(70);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 2);
  long queries = 0, decided = 0, onBoundary = 0, unjudged = 0, wrong = 0;
  while (queries < 100000)
  {
    QuadraticTriangle q = randomBulgedTriangle(engine, 0.25);
    if (bezmesh::certifyValidity(q).validity != bezmesh::Validity::Valid)
    {
      continue;
    }
    if (pick(engine) == 0)
    {
      q = reversed(q);
    }
    double resolution = 0.0;
    for (int e = 0; e < 3; ++e)
    {
      resolution = std::max(resolution, bezmesh::curveSideResolution(edgeCurve(q, e)));
    }
    const double epsValues[] = { 1.01 * resolution, 64.0 * resolution, 1e-9 };
    for (int i = 0; i < 60; ++i)
    {
      const int e = pick(engine);
      const double t = unit(engine);
      Point2 p;
      switch (i % 6)
      {
        case 0:
          p = nudgedUlps(edgePoint(q, e, t), bezmesh::testing_exact::randomUlps(engine, 16), bezmesh::testing_exact::randomUlps(engine, 16));
          break;
        case 1:
        {
          const Point2 d = edgeCurve(q, e).derivativeAt(t).normalized();
          p = edgePoint(q, e, t) +
            (0.25 + 3.75 * unit(engine)) * epsValues[pick(engine)] * bezmesh::testing_exact::randomUlps(engine, 0) *
              Point2(-d.y(), d.x());
          break;
        }
        case 2:
          p = nudgedUlps(q[e], bezmesh::testing_exact::randomUlps(engine, 8), bezmesh::testing_exact::randomUlps(engine, 8));
          break;
        case 3:
          p = q[kEdgeStart[e]] + t * (q[kEdgeEnd[e]] - q[kEdgeStart[e]]);
          p = nudgedUlps(p, pick(engine) == 0 ? 0.0 : bezmesh::testing_exact::randomUlps(engine, 6), 0.0);
          break;
        case 4:
        {
          // Where the edge's x or y is extreme (it touches its pieces' boxes there), moved
          // across the extreme.
          const int axis = pick(engine) % 2;
          p = edgePoint(q, e, bezmesh::testing_exact::extremeParameter(edgeCurve(q, e), axis, t));
          p = axis == 0 ? nudgedUlps(p, bezmesh::testing_exact::randomUlps(engine, 10), 0.0)
                        : nudgedUlps(p, 0.0, bezmesh::testing_exact::randomUlps(engine, 10));
          break;
        }
        default:
          p = Point2(coordinate(engine), coordinate(engine));
          break;
      }
      const ExactMembership truth = exactMembership(q, p);
      for (const double eps : epsValues)
      {
        ++queries;
        const PointInTriangleResult r = pointInCurvedTriangle(q, p, eps);
        bool right = true;
        if (r.membership == TriangleMembership::OnBoundary)
        {
          ++onBoundary;
          right = r.edge >= 0 && r.edge < 3 && r.t0 >= 0.0 && r.t0 <= 1.0 &&
            bezmesh::testing_exact::exactlyWithin(edgeCurve(q, r.edge), r.t0, p, eps);
        }
        else if (truth == ExactMembership::OnChordLine)
        {
          ++unjudged;
        }
        else
        {
          ++decided;
          right = truth != ExactMembership::OnCurve &&
            (r.membership == TriangleMembership::Inside) == (truth == ExactMembership::Inside);
        }
        if (!right && ++wrong <= 5)
        {
          ADD_FAILURE() << std::hexfloat << "p=(" << p.x() << "," << p.y() << ") eps=" << eps
                        << " answer " << static_cast<int>(r.membership) << " truth "
                        << static_cast<int>(truth);
        }
      }
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ figures  ] curved triangles near the limit: %ld queries, %ld decided, %ld "
              "OnBoundary, %ld decided on a chord's line (not judged), %ld disagreements with "
              "exact arithmetic; %.2f s\n",
    queries, decided, onBoundary, unjudged, wrong, seconds);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(decided, queries / 4);
  EXPECT_GT(onBoundary, queries / 10);
}
