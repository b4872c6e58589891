// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/CurveSide.h"

#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

namespace bezmesh
{
namespace
{
// Deepest de Casteljau level; with eps above curveSideResolution() boxes that hold p are
// smaller than eps long before this level.
constexpr int MaxSubdivisionDepth = 60;

// Directions of the ray cast from p. Each is a quarter turn of +x, so moving the
// coordinates into the ray's frame is exact and keeps every orient2d sign.
enum class RayAxis
{
  PlusX,
  PlusY,
  MinusX,
  MinusY
};

// Coordinates in the frame whose +x axis is `axis`.
Point2 toRayFrame(const Point2& q, RayAxis axis)
{
  switch (axis)
  {
    case RayAxis::PlusY:
      return Point2(q.y(), -q.x());
    case RayAxis::MinusX:
      return Point2(-q.x(), -q.y());
    case RayAxis::MinusY:
      return Point2(-q.y(), q.x());
    case RayAxis::PlusX:
    default:
      return q;
  }
}

std::string shortNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", x);
  return text;
}

void requireUsableInput(const BezierCurve& curve, const Point2& p, double eps, const char* where)
{
  if (!isFinite(p))
  {
    throw InputError(std::string(where) + ": the query point has a NaN or infinite coordinate");
  }
  if (!(std::isfinite(eps) && eps > 0.0))
  {
    throw InputError(std::string(where) + ": eps must be finite and > 0, got " + shortNumber(eps));
  }
  const double resolution = curveSideResolution(curve);
  if (eps <= resolution)
  {
    throw InputError(std::string(where) + ": eps " + shortNumber(eps) +
      " is not above the floating-point resolution " + shortNumber(resolution) +
      " of the curve's coordinates");
  }
}

bool isClosed(const BezierCurve& curve)
{
  return curve.startPoint() == curve.endPoint();
}

// Exactly on the closed chord segment (orient2d zero and inside its box).
bool isOnChord(const BezierCurve& curve, const Point2& p)
{
  const Point2& a = curve.startPoint();
  const Point2& b = curve.endPoint();
  return orient2d(a, b, p) == Sign::Zero && std::min(a.x(), b.x()) <= p.x() &&
    p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
    p.y() <= std::max(a.y(), b.y());
}

// Counts, mod 2, crossings of the ray {p + s r, s > 0} with the curve (and optionally
// its chord), subdividing the curve by de Casteljau wherever p lies in the bounding box
// of a piece's control polygon. Half-open rule: a point is "above" the ray line iff its
// ray-frame y is strictly greater than p's. The pieces share their end control points
// exactly, so curve, pieces and chord are one consistent closed path.
class RayParityWalk
{
public:
  RayParityWalk(const BezierCurve& curve, const Point2& p, double eps, RayAxis axis)
    : Curve(curve)
    , Query(p)
    , LocalQuery(toRayFrame(p, axis))
    , Eps(eps)
    , Axis(axis)
  {
    double scale = 0.0;
    for (const Point2& q : curve.controlPoints())
    {
      scale = std::max(scale, q.cwiseAbs().maxCoeff());
    }
    // Each halving moves a computed control point at most n * DBL_EPSILON / 2 * scale
    // from the exact one (sums of two coordinates, then exact halving); doubled for margin.
    this->RoundingPerLevel = curve.degree() * DBL_EPSILON * scale;
    // Error of evaluate() and of the distance itself.
    scale = std::max(scale, p.cwiseAbs().maxCoeff());
    this->DistanceSlack = 4.0 * (curve.degree() + 1) * DBL_EPSILON * scale;
  }

  // Returns true when a witness t0 with |p - C(t0)| < eps was found.
  bool run(bool withChord)
  {
    PointList local;
    local.reserve(this->Curve.controlPoints().size());
    for (const Point2& q : this->Curve.controlPoints())
    {
      local.push_back(toRayFrame(q, this->Axis));
    }
    if (withChord)
    {
      this->addSegmentCrossing(local.back(), local.front());
    }
    return this->walk(local, 0.0, 1.0, 0);
  }

  bool odd() const { return this->Odd; }
  double witness() const { return this->T0; }
  double witnessDistance() const { return this->Distance; }
  int deepestLevel() const { return this->DeepestLevel; }

private:
  bool above(const Point2& q) const { return q.y() > this->LocalQuery.y(); }

  // Exact crossing of a straight edge with the ray (p is known not to be on it).
  void addSegmentCrossing(const Point2& a, const Point2& b)
  {
    if (this->above(a) == this->above(b))
    {
      return;
    }
    const Point2& low = this->above(a) ? b : a;
    const Point2& high = this->above(a) ? a : b;
    // The edge passes right of p iff p is left of the upward edge.
    if (orient2d(low, high, this->LocalQuery) == Sign::Positive)
    {
      this->Odd = !this->Odd;
    }
  }

  bool walk(const PointList& q, double a, double b, int depth)
  {
    this->DeepestLevel = std::max(this->DeepestLevel, depth);
    Point2 lo = q.front(), hi = q.front();
    for (const Point2& c : q)
    {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    // Grow the box by the rounding so far: off the grown box, p is off the exact piece.
    const double margin = (depth + 1) * this->RoundingPerLevel;
    lo.array() -= margin;
    hi.array() += margin;
    const Point2& p = this->LocalQuery;
    const bool holdsQuery = lo.x() <= p.x() && p.x() <= hi.x() && lo.y() <= p.y() && p.y() <= hi.y();
    if (!holdsQuery)
    {
      // Off the box, the piece is wholly left of p (no crossing), or its crossings with
      // the ray line are all on the ray (then only its end states matter), or it does
      // not reach the ray line at all (equal end states).
      if (hi.x() >= p.x() && this->above(q.front()) != this->above(q.back()))
      {
        this->Odd = !this->Odd;
      }
      return false;
    }
    if ((hi - lo).norm() < this->Eps && this->tryWitness(a, b))
    {
      return true;
    }
    if (depth >= MaxSubdivisionDepth)
    {
      // Not reached for eps above curveSideResolution(); the piece is then below the
      // coordinate resolution and is counted as its straight end-to-end segment.
      this->addSegmentCrossing(q.front(), q.back());
      return false;
    }
    PointList left, right;
    halve(q, left, right);
    const double m = 0.5 * (a + b);
    return this->walk(left, a, m, depth + 1) || this->walk(right, m, b, depth + 1);
  }

  // The piece's box holds p and is smaller than eps; confirm on the original curve.
  bool tryWitness(double a, double b)
  {
    const double candidates[3] = { 0.5 * (a + b), a, b };
    bool found = false;
    for (double t : candidates)
    {
      const double d = (this->Query - this->Curve.evaluate(t)).norm();
      if (d + this->DistanceSlack < this->Eps && (!found || d < this->Distance))
      {
        found = true;
        this->T0 = t;
        this->Distance = d;
      }
    }
    return found;
  }

  static void halve(const PointList& q, PointList& left, PointList& right)
  {
    const int n = static_cast<int>(q.size()) - 1;
    PointList work = q;
    left.resize(n + 1);
    right.resize(n + 1);
    left[0] = work[0];
    right[n] = work[n];
    for (int level = 1; level <= n; ++level)
    {
      for (int i = 0; i <= n - level; ++i)
      {
        work[i] = 0.5 * (work[i] + work[i + 1]);
      }
      left[level] = work[0];
      right[n - level] = work[n - level];
    }
  }

  const BezierCurve& Curve;
  Point2 Query;
  Point2 LocalQuery;
  double Eps;
  RayAxis Axis;
  double RoundingPerLevel = 0.0;
  double DistanceSlack = 0.0;
  bool Odd = false;
  double T0 = 0.0;
  double Distance = 0.0;
  int DeepestLevel = 0;
};

// For p on the chord: the axis pointing most to the left of the chord, so the ray leaves
// the chord at once into its left side (see carrierRegionMembership in the header).
RayAxis axisLeftOfChord(const BezierCurve& curve)
{
  const Point2 d = curve.endPoint() - curve.startPoint();
  // Dot products of the left normal (-d.y, d.x) with +x, +y, -x, -y.
  const double dots[4] = { -d.y(), d.x(), d.y(), -d.x() };
  const int best = static_cast<int>(std::max_element(dots, dots + 4) - dots);
  return static_cast<RayAxis>(best);
}

double binomial(int n, int k)
{
  double value = 1.0;
  for (int i = 1; i <= k; ++i)
  {
    value = value * (n - k + i) / i;
  }
  return value;
}

// Signed area enclosed by a closed curve, (1/2) * integral of cross(C, C'), written in
// Bernstein products: B_i^n B_j^(n-1) = C(n,i) C(n-1,j) / C(2n-1,i+j) B_(i+j)^(2n-1).
double closedCurveArea(const BezierCurve& curve)
{
  const int n = curve.degree();
  const PointList& p = curve.controlPoints();
  double area = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double weight =
        binomial(n, i) * binomial(n - 1, j) / (binomial(2 * n - 1, i + j) * 2.0 * n);
      area += weight * n * cross(p[i] - p[0], p[j + 1] - p[j]);
    }
  }
  return 0.5 * area;
}
}

double curveSideResolution(const BezierCurve& curve)
{
  double scale = 0.0;
  for (const Point2& q : curve.controlPoints())
  {
    scale = std::max(scale, q.cwiseAbs().maxCoeff());
  }
  return 256.0 * curve.degree() * DBL_EPSILON * scale;
}

CarrierRegionResult carrierRegionMembership(const BezierCurve& curve, const Point2& p, double eps)
{
  requireUsableInput(curve, p, eps, "carrierRegionMembership");
  CarrierRegionResult result;
  if (!isClosed(curve) && isOnChord(curve, p))
  {
    // On the region's straight boundary; prefer a witness on the curve when there is one.
    RayParityWalk walk(curve, p, eps, axisLeftOfChord(curve));
    const bool found = walk.run(false);
    result.membership = RegionMembership::On;
    result.t0 = found ? walk.witness() : -1.0;
    result.distance = found ? walk.witnessDistance() : 0.0;
    result.depth = walk.deepestLevel();
    return result;
  }
  RayParityWalk walk(curve, p, eps, RayAxis::PlusX);
  const bool found = walk.run(true);
  result.depth = walk.deepestLevel();
  if (found)
  {
    result.membership = RegionMembership::On;
    result.t0 = walk.witness();
    result.distance = walk.witnessDistance();
    return result;
  }
  result.membership = walk.odd() ? RegionMembership::Inside : RegionMembership::Outside;
  return result;
}

CurveSideResult curveSide(const BezierCurve& curve, const Point2& p, double eps)
{
  requireUsableInput(curve, p, eps, "curveSide");
  CurveSideResult result;
  const bool closed = isClosed(curve);
  const bool onChord = !closed && isOnChord(curve, p);
  // On the chord, the membership of a point just left of the chord, found by a ray that
  // leaves into the chord's left side and so never meets the chord.
  RayParityWalk walk(curve, p, eps, onChord ? axisLeftOfChord(curve) : RayAxis::PlusX);
  const bool found = walk.run(!onChord);
  result.depth = walk.deepestLevel();
  if (found)
  {
    result.side = CurveSide::On;
    result.t0 = walk.witness();
    result.distance = walk.witnessDistance();
    return result;
  }
  const bool inside = walk.odd();
  Sign chordSide = onChord ? Sign::Positive : orient2d(curve.startPoint(), curve.endPoint(), p);
  if (closed)
  {
    // A counter-clockwise loop has its inside on its left.
    const double area = closedCurveArea(curve);
    chordSide = area > 0.0 ? Sign::Negative : Sign::Positive;
  }
  else if (chordSide == Sign::Zero)
  {
    // On the chord line beyond the chord: moving p slightly left changes no membership.
    chordSide = Sign::Positive;
  }
  const bool leftOfChord = chordSide == Sign::Positive;
  result.side = (leftOfChord != inside) ? CurveSide::Left : CurveSide::Right;
  return result;
}

} // namespace bezmesh
