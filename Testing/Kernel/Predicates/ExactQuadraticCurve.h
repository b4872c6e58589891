// SPDX-License-Identifier: BSD-3-Clause
// Exact references for curve-side tests (GMP): every double converts exactly to an
// mpq_class, so orientations, a quadratic's side and carrier region, and distances to a
// curve point are decided without rounding. Also the near-limit inputs those tests share.
#ifndef bezmesh_Testing_ExactQuadraticCurve_h
#define bezmesh_Testing_ExactQuadraticCurve_h

#include "Geometry/BezierCurve.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace bezmesh
{
namespace testing_exact
{

// Exact determinant cross(b - a, c - a) of double coordinates.
inline mpq_class exactOrient(const Point2& a, const Point2& b, const Point2& c)
{
  const mpq_class ax(a.x()), ay(a.y()), bx(b.x()), by(b.y()), cx(c.x()), cy(c.y());
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

enum class Truth
{
  Left,
  Right,
  OnCurve // exactly on the curve: only On is an acceptable answer
};

// Exact side for a non-degenerate quadratic. With barycentric coordinates (l0, l1, l2) of p
// in the control triangle, C(t) has l0 = (1-t)^2, l1 = 2t(1-t), l2 = t^2, so the curve's
// parabola is l1^2 = 4 l0 l2, the arc is its part with l1 >= 0, and the region between
// arc and chord (l1 = 0) is {l1 > 0, l1^2 < 4 l0 l2}. With D = det(P0, P1, P2) and
// A_i = D l_i the tests become sign(A1 D) > 0 and A1^2 < 4 A0 A2.
struct QuadraticTruth
{
  Truth side;
  bool inCarrier;
  bool onChord;  // exactly on the closed chord segment
  int chordSide; // sign of orient2d(P0, P2, p): 0 on the chord's line
};

inline QuadraticTruth exactQuadraticTruth(const BezierCurve& c, const Point2& p)
{
  const Point2 &p0 = c.controlPoint(0), &p1 = c.controlPoint(1), &p2 = c.controlPoint(2);
  const mpq_class d = exactOrient(p0, p1, p2);
  const mpq_class a0 = exactOrient(p, p1, p2);
  const mpq_class a1 = exactOrient(p0, p, p2);
  const mpq_class a2 = exactOrient(p0, p1, p);
  const mpq_class conic = a1 * a1 - 4 * a0 * a2;
  const int towardP1 = sgn(a1) * sgn(d); // sign of l1
  QuadraticTruth truth;
  truth.inCarrier = towardP1 > 0 && conic < 0;
  const int chord = sgn(exactOrient(p0, p2, p));
  truth.chordSide = chord;
  truth.onChord = chord == 0 && std::min(p0.x(), p2.x()) <= p.x() &&
    p.x() <= std::max(p0.x(), p2.x()) && std::min(p0.y(), p2.y()) <= p.y() &&
    p.y() <= std::max(p0.y(), p2.y());
  if (conic == 0 && towardP1 >= 0)
  {
    truth.side = Truth::OnCurve;
  }
  else if (truth.onChord)
  {
    // Points on the chord take the side of their left neighbours: outside the carrier
    // (Left) when the curve bulges to the right of the chord, inside (Right) otherwise.
    truth.side = sgn(exactOrient(p0, p2, p1)) < 0 ? Truth::Left : Truth::Right;
  }
  else
  {
    const bool left = chord >= 0; // the chord line beyond the chord counts as left
    truth.side = (left != truth.inCarrier) ? Truth::Left : Truth::Right;
  }
  return truth;
}

// |p - C(t)| < eps exactly, C(t) by de Casteljau in rational arithmetic.
inline bool exactlyWithin(const BezierCurve& c, double t, const Point2& p, double eps)
{
  const mpq_class s(t);
  std::vector<mpq_class> x, y;
  for (const Point2& q : c.controlPoints())
  {
    x.emplace_back(q.x());
    y.emplace_back(q.y());
  }
  for (std::size_t level = x.size() - 1; level > 0; --level)
  {
    for (std::size_t i = 0; i < level; ++i)
    {
      x[i] = (1 - s) * x[i] + s * x[i + 1];
      y[i] = (1 - s) * y[i] + s * y[i + 1];
    }
  }
  const mpq_class dx = mpq_class(p.x()) - x[0];
  const mpq_class dy = mpq_class(p.y()) - y[0];
  const mpq_class e(eps);
  return dx * dx + dy * dy < e * e;
}

// x moved by `ulps` units in its last place (the unit of x's binade).
inline double nudgeUlps(double x, double ulps)
{
  return x + ulps * (std::nextafter(x, std::numeric_limits<double>::infinity()) - x);
}

// +-2^k for a random k in [0, maxPower].
template <typename Engine>
double randomUlps(Engine& rng, int maxPower)
{
  std::uniform_int_distribution<int> power(0, maxPower);
  std::uniform_int_distribution<int> sign(0, 1);
  return std::ldexp(sign(rng) ? 1.0 : -1.0, power(rng));
}

// A parameter where the quadratic's x (axis 0) or y (axis 1) is extreme, where the curve
// touches the bounding boxes of its pieces; t if there is none inside (0, 1).
inline double extremeParameter(const BezierCurve& c, int axis, double t)
{
  const double a = c.controlPoint(0)[axis], b = c.controlPoint(1)[axis],
               d = c.controlPoint(2)[axis];
  const double curvature = a - 2.0 * b + d;
  const double extreme = curvature != 0.0 ? (a - b) / curvature : -1.0;
  return extreme > 0.0 && extreme < 1.0 ? extreme : t;
}

} // namespace testing_exact
} // namespace bezmesh

#endif
