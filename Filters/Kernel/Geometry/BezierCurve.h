// SPDX-License-Identifier: BSD-3-Clause
// A plane Bezier curve of any degree n >= 1, parametrised on t in [0, 1].
#ifndef bezmesh_BezierCurve_h
#define bezmesh_BezierCurve_h

#include "Geometry/Point.h"

#include <Eigen/Geometry>

#include <utility>

namespace bezmesh
{

class BezierCurve
{
public:
  // Throws InputError for fewer than two control points or a non-finite coordinate.
  explicit BezierCurve(PointList controlPoints);

  int degree() const { return static_cast<int>(this->ControlPoints.size()) - 1; }
  const PointList& controlPoints() const { return this->ControlPoints; }
  const Point2& controlPoint(int i) const { return this->ControlPoints[i]; }
  const Point2& startPoint() const { return this->ControlPoints.front(); }
  const Point2& endPoint() const { return this->ControlPoints.back(); }

  // evaluate, derivativeAt and split throw InputError for a NaN or infinite t.
  // De Casteljau evaluation (stable for any t, also outside [0, 1]).
  Point2 evaluate(double t) const;

  // The hodograph C'(t), a curve of degree n - 1 (for n = 1, a constant curve of one
  // repeated point is returned as a degree-1 curve with equal control points).
  BezierCurve derivative() const;
  Point2 derivativeAt(double t) const;

  // De Casteljau split at t: the pieces on [0, t] and [t, 1].
  std::pair<BezierCurve, BezierCurve> split(double t) const;

  // The same curve written with degree n + 1.
  BezierCurve elevated() const;

  // Axis-aligned box of the control polygon; it contains the whole curve on [0, 1].
  Eigen::AlignedBox2d controlPolygonBounds() const;

  // Length of the control polygon, an upper bound of the arc length.
  double controlPolygonLength() const;

  // Largest distance of an interior control point from the chord: zero iff the curve
  // is a straight segment (up to parametrisation).
  double flatness() const;

private:
  PointList ControlPoints;
};

} // namespace bezmesh

#endif
