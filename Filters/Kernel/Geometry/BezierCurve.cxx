// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BezierCurve.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace bezmesh
{
namespace
{
void requireFiniteParameter(double t, const char* where)
{
  if (!std::isfinite(t))
  {
    throw InputError(std::string(where) + ": parameter t is NaN or infinite");
  }
}

// Runs de Casteljau's recurrence until `levels` levels are done; the working array then
// holds the last n + 1 - levels intermediate points.
void deCasteljauLevels(PointList& work, double t, int levels)
{
  const double s = 1.0 - t;
  const int n = static_cast<int>(work.size()) - 1;
  for (int level = 1; level <= levels; ++level)
  {
    for (int i = 0; i <= n - level; ++i)
    {
      work[i] = s * work[i] + t * work[i + 1];
    }
  }
}
}

BezierCurve::BezierCurve(PointList controlPoints)
  : ControlPoints(std::move(controlPoints))
{
  if (this->ControlPoints.size() < 2)
  {
    throw InputError("BezierCurve: needs at least two control points, got " +
      std::to_string(this->ControlPoints.size()));
  }
  requireFinite(this->ControlPoints, "BezierCurve");
}

Point2 BezierCurve::evaluate(double t) const
{
  requireFiniteParameter(t, "BezierCurve::evaluate");
  PointList work = this->ControlPoints;
  deCasteljauLevels(work, t, this->degree());
  return work[0];
}

BezierCurve BezierCurve::derivative() const
{
  const int n = this->degree();
  PointList hodograph;
  hodograph.reserve(std::max(n, 2));
  for (int i = 0; i < n; ++i)
  {
    hodograph.push_back(n * (this->ControlPoints[i + 1] - this->ControlPoints[i]));
  }
  if (n == 1)
  {
    // A constant is kept as a degree-1 curve so that every curve has two points.
    hodograph.push_back(hodograph.front());
  }
  return BezierCurve(std::move(hodograph));
}

Point2 BezierCurve::derivativeAt(double t) const
{
  requireFiniteParameter(t, "BezierCurve::derivativeAt");
  // After n - 1 de Casteljau levels the last two points span the tangent: C'(t) = n (b1 - b0).
  const int n = this->degree();
  PointList work = this->ControlPoints;
  deCasteljauLevels(work, t, n - 1);
  return n * (work[1] - work[0]);
}

std::pair<BezierCurve, BezierCurve> BezierCurve::split(double t) const
{
  requireFiniteParameter(t, "BezierCurve::split");
  const int n = this->degree();
  const double s = 1.0 - t;
  PointList work = this->ControlPoints;
  PointList left(n + 1), right(n + 1);
  left[0] = work[0];
  right[n] = work[n];
  for (int level = 1; level <= n; ++level)
  {
    for (int i = 0; i <= n - level; ++i)
    {
      work[i] = s * work[i] + t * work[i + 1];
    }
    left[level] = work[0];
    right[n - level] = work[n - level];
  }
  return { BezierCurve(std::move(left)), BezierCurve(std::move(right)) };
}

BezierCurve BezierCurve::elevated() const
{
  const int n = this->degree();
  const PointList& p = this->ControlPoints;
  PointList q(n + 2);
  q[0] = p[0];
  q[n + 1] = p[n];
  for (int i = 1; i <= n; ++i)
  {
    const double a = static_cast<double>(i) / (n + 1);
    q[i] = a * p[i - 1] + (1.0 - a) * p[i];
  }
  return BezierCurve(std::move(q));
}

Eigen::AlignedBox2d BezierCurve::controlPolygonBounds() const
{
  Eigen::AlignedBox2d box;
  for (const Point2& p : this->ControlPoints)
  {
    box.extend(p);
  }
  return box;
}

double BezierCurve::controlPolygonLength() const
{
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < this->ControlPoints.size(); ++i)
  {
    length += (this->ControlPoints[i + 1] - this->ControlPoints[i]).norm();
  }
  return length;
}

double BezierCurve::flatness() const
{
  // Distance from the chord line (not segment): collinear control points always give a
  // straight curve, even when some lie beyond the chord. A closed chord (start == end)
  // has no line, so the distance from the start point is used.
  const Point2& a = this->startPoint();
  const Point2 chord = this->endPoint() - a;
  const double chordLength = chord.norm();
  double largest = 0.0;
  for (std::size_t i = 1; i + 1 < this->ControlPoints.size(); ++i)
  {
    const Point2 v = this->ControlPoints[i] - a;
    const double d = chordLength > 0.0 ? std::abs(cross(chord, v)) / chordLength : v.norm();
    largest = std::max(largest, d);
  }
  return largest;
}

} // namespace bezmesh
