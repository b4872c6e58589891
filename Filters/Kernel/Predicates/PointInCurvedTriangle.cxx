// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/PointInCurvedTriangle.h"

#include "Geometry/BezierCurve.h"
#include "Predicates/CurveSide.h"
#include "Predicates/ExactPredicates.h"

#include <cmath>
#include <string>

namespace bezmesh
{
namespace
{

constexpr int kEdgeStart[3] = { 0, 1, 2 };
constexpr int kEdgeEnd[3] = { 1, 2, 0 };

BezierCurve edgeCurve(const QuadraticTriangle& c, int e)
{
  return BezierCurve(PointList{ c[kEdgeStart[e]], c[3 + e], c[kEdgeEnd[e]] });
}

Sign signOf(double x)
{
  return x > 0.0 ? Sign::Positive : (x < 0.0 ? Sign::Negative : Sign::Zero);
}

// Side of p + d1 (0, 1) + d2 (1, 0), 0 < d2 << d1 infinitesimal, against the chord line of
// edge e: one perturbation shared by all edges, so on a chord line the answer is that of
// a generic nearby point. orient2d(a, b, p') = orient2d(a, b, p) + d1 (bx - ax) - d2 (by - ay).
Sign perturbedChordSide(const QuadraticTriangle& c, int e, const Point2& p)
{
  const Point2& a = c[kEdgeStart[e]];
  const Point2& b = c[kEdgeEnd[e]];
  const Sign s = orient2d(a, b, p);
  if (s != Sign::Zero)
  {
    return s;
  }
  // The differences' signs are exact (Sterbenz aside, the sign of a - b rounds correctly).
  const Sign along = signOf(b.x() - a.x());
  if (along != Sign::Zero)
  {
    return along;
  }
  const Sign across = signOf(a.y() - b.y());
  return across != Sign::Zero ? across : Sign::Positive; // a == b: a degenerate edge
}

struct EdgeVerdict
{
  bool on = false;        // within eps of the curve
  bool inCarrier = false; // when not on: membership of the perturbed p in the carrier region
  double t0 = 0.0;
  double distance = 0.0;
};

// Exactly on the closed chord segment of edge e. The rounded dot product can misjudge
// only points within rounding of a corner, which are on the curve (within eps) anyway.
bool onChordSegment(const QuadraticTriangle& c, int e, const Point2& p)
{
  const Point2& a = c[kEdgeStart[e]];
  const Point2& b = c[kEdgeEnd[e]];
  return orient2d(a, b, p) == Sign::Zero && (p - a).dot(p - b) <= 0.0;
}

EdgeVerdict classifyAgainstEdge(const QuadraticTriangle& c, int e, const Point2& p, double eps)
{
  const BezierCurve curve = edgeCurve(c, e);
  EdgeVerdict verdict;
  if (!onChordSegment(c, e, p))
  {
    // Off the chord segment p is on no boundary of the carrier region (unless near the
    // curve), so the perturbation changes nothing and the exact membership stands.
    const CarrierRegionResult r = carrierRegionMembership(curve, p, eps);
    if (r.membership != RegionMembership::On)
    {
      verdict.inCarrier = r.membership == RegionMembership::Inside;
      return verdict;
    }
    if (r.t0 >= 0.0)
    {
      verdict.on = true;
      verdict.t0 = r.t0;
      verdict.distance = r.distance;
      return verdict;
    }
    // On only because of the chord, which is no boundary of the curved triangle.
  }
  // Across the chord segment (away from the curve) both "left of chord" and "in carrier"
  // flip, so the side of the curve, Left = (left of chord) xor (in carrier region), is the
  // same for p and for the perturbed point; the latter's membership follows.
  const CurveSideResult s = curveSide(curve, p, eps);
  if (s.side == CurveSide::On)
  {
    verdict.on = true;
    verdict.t0 = s.t0;
    verdict.distance = s.distance;
    return verdict;
  }
  const bool leftOfChord = perturbedChordSide(c, e, p) == Sign::Positive;
  verdict.inCarrier = leftOfChord != (s.side == CurveSide::Left);
  return verdict;
}

// p (perturbed as above) inside the straight triangle of the corners. A triangle with
// collinear corners is empty.
bool insideStraightTriangle(const QuadraticTriangle& c, const Point2& p)
{
  const Sign orientation = orient2d(c[0], c[1], c[2]);
  if (orientation == Sign::Zero)
  {
    return false;
  }
  for (int e = 0; e < 3; ++e)
  {
    if (perturbedChordSide(c, e, p) != orientation)
    {
      return false;
    }
  }
  return true;
}

} // namespace

PointInTriangleResult pointInCurvedTriangle(
  const QuadraticTriangle& controlPoints, const Point2& p, double eps)
{
  const char* where = "pointInCurvedTriangle";
  if (!isFinite(p))
  {
    throw InputError(std::string(where) + ": the query point has a NaN or infinite coordinate");
  }
  if (!(std::isfinite(eps) && eps > 0.0))
  {
    throw InputError(std::string(where) + ": eps must be finite and > 0, got " + std::to_string(eps));
  }
  requireFinite(PointList(controlPoints.begin(), controlPoints.end()), where);

  PointInTriangleResult result;
  bool parity = insideStraightTriangle(controlPoints, p);
  for (int e = 0; e < 3; ++e)
  {
    const EdgeVerdict verdict = classifyAgainstEdge(controlPoints, e, p, eps);
    if (verdict.on)
    {
      // Report the closest witness when p is near several edges (at a corner).
      if (result.membership != TriangleMembership::OnBoundary || verdict.distance < result.distance)
      {
        result.membership = TriangleMembership::OnBoundary;
        result.edge = e;
        result.t0 = verdict.t0;
        result.distance = verdict.distance;
      }
      continue;
    }
    parity = parity != verdict.inCarrier;
  }
  if (result.membership != TriangleMembership::OnBoundary)
  {
    result.membership = parity ? TriangleMembership::Inside : TriangleMembership::Outside;
  }
  return result;
}

} // namespace bezmesh
