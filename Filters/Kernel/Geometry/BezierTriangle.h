// SPDX-License-Identifier: BSD-3-Clause
// Bezier triangles of any degree n >= 1 over barycentric coordinates (u, v, w),
// u + v + w = 1, with values of type T: double (a scalar polynomial, such as a
// Jacobian determinant) or Point2 (a curved triangle in the plane).
//
// Control point b_{ijk}, i + j + k = n, weighs B_{ijk} = n!/(i!j!k!) u^i v^j w^k; corner 0
// is b_{n00} (u = 1), corner 1 is b_{0n0} (v = 1), corner 2 is b_{00n} (w = 1).
// Storage is lexicographic by (i descending, j descending): see index().
//
// Degree 2 is what the mesh uses; QuadraticTriangle below holds its six points in VTK's
// VTK_QUADRATIC_TRIANGLE order, as nodes or as control points.
#ifndef bezmesh_BezierTriangle_h
#define bezmesh_BezierTriangle_h

#include "Geometry/Point.h"
#include "Status.h"

#include <array>
#include <vector>

namespace bezmesh
{

struct Barycentric
{
  double u = 0.0;
  double v = 0.0;
  double w = 0.0;
};

template <typename T>
class BezierTriangle
{
public:
  // Throws InputError if points.size() != (n + 1)(n + 2) / 2, degree < 1, or a control
  // point is NaN or infinite.
  BezierTriangle(int degree, std::vector<T> points);

  int degree() const { return this->Degree; }
  const std::vector<T>& controlPoints() const { return this->Points; }

  // Position of b_{ijk} (k = n - i - j) in controlPoints(): with a = n - i,
  // a (a + 1) / 2 + (a - j). Precondition (unchecked, it is on hot paths): i, j >= 0,
  // i + j <= degree.
  static int index(int degree, int i, int j);
  static int pointCount(int degree) { return (degree + 1) * (degree + 2) / 2; }
  const T& at(int i, int j) const { return this->Points[index(this->Degree, i, j)]; }

  // De Casteljau evaluation (closed Bernstein form for degree 2). The three coordinates
  // are used as given (homogeneous form); callers pass u + v + w = 1.
  T evaluate(const Barycentric& b) const;
  // evaluate's closed form for degree 2, on six coefficients in controlPoints() order.
  static T evaluateQuadratic(const T* p, const Barycentric& b);

  // Partial derivatives along (u - w) and (v - w), that is d/du and d/dv with w = 1 - u - v:
  // d/du = n sum (b_{i+1,j,k} - b_{i,j,k+1}) B^{n-1}_{ijk}, likewise d/dv with j + 1.
  T derivativeU(const Barycentric& b) const;
  T derivativeV(const Barycentric& b) const;

  // Value and both derivatives from one de Casteljau pass (what Newton needs).
  void evaluateWithDerivatives(const Barycentric& b, T& value, T& du, T& dv) const;

  // The three triangles (p, c1, c2), (c0, p, c2), (c0, c1, p) obtained by splitting at the
  // interior point p = evaluate(b) by de Casteljau; together they are exactly this patch:
  // local barycentrics (a0, a1, a2) of sub-triangle 0 map to a0 b + (0, a1, a2) here, and
  // likewise for the others. Their control points are the intermediate de Casteljau points.
  std::array<BezierTriangle, 3> splitAt(const Barycentric& b) const;

  // Midpoint subdivision into four, all with the parent's orientation (m_ab is the
  // parameter midpoint of edge ab):
  //   [0] (c0, m01, m20), [1] (m01, c1, m12), [2] (m20, m12, c2),
  //   [3] (m12, m20, m01): the middle one; its corner s is opposite the parent's corner s
  //       (the parameter map is a half-turn scaled by 1/2, which keeps orientation).
  std::array<BezierTriangle, 4> subdivideFour() const;

  // The patch restricted to the sub-triangle whose corners have barycentrics a, b, c in
  // this one, written as a triangle of the same degree (control points by blossoming).
  BezierTriangle restrictedTo(const Barycentric& a, const Barycentric& b,
    const Barycentric& c) const;

  // The same patch written with degree n + 1.
  BezierTriangle elevated() const;

private:
  int Degree;
  std::vector<T> Points;
};

// Six points in VTK_QUADRATIC_TRIANGLE order: corners 0, 1, 2, then edges (0,1), (1,2), (2,0).
using QuadraticTriangle = std::array<Point2, 6>;

// Mid-edge Lagrange node M lies on the curve: M = (P0 + 2 P1 + P2) / 4, so the Bezier
// control point is P1 = 2 M - (P0 + P2) / 2.
QuadraticTriangle bezierFromLagrange(const QuadraticTriangle& nodes);
QuadraticTriangle lagrangeFromBezier(const QuadraticTriangle& controlPoints);

BezierTriangle<Point2> toBezierTriangle(const QuadraticTriangle& controlPoints);
QuadraticTriangle toQuadraticTriangle(const BezierTriangle<Point2>& triangle);

// Signed area of the curved triangle with these Bezier control points, exact in the
// sense of a closed formula (no quadrature): the straight triangle's area plus, per
// edge, 2/3 of the signed area of the triangle (start, control point, end).
double signedArea(const QuadraticTriangle& controlPoints);

struct InversionResult
{
  Status status;      // NotConverged when Newton failed; the other fields are then the last iterate
  Barycentric coords; // B(coords) = p, possibly outside the reference triangle
  int iterations = 0;    // Newton steps, summed over all starts tried
  double residual = 0.0; // |B(coords) - p|
};

// Solves B(xi) = p by damped Newton (steps halved until |B - p| decreases) with the
// Jacobian [derivativeU, derivativeV], from the centroid and, when that fails, from points
// near the corners and at the edge midpoints. The polynomial may fold over outside the
// reference triangle, so p can have other preimages there: a root inside the reference
// triangle (up to 1e-9) is preferred, and the first root outside is returned only when no
// start finds one inside. Converged when a full Newton step is below
// `tolerance` (in parameter space, where the reference triangle has unit legs) or the
// residual is at rounding level. Status: Ok; NotConverged (coords = the iterate with the
// smallest residual; also when every start meets a singular Jacobian); Degenerate when
// all control points are collinear (the Jacobian vanishes identically). Coordinates are
// always finite. Throws InputError if p is not finite, tolerance <= 0 or maxIterations < 1.
InversionResult invert(const BezierTriangle<Point2>& triangle, const Point2& p,
  double tolerance = 1e-12, int maxIterations = 50);

} // namespace bezmesh

#include "Geometry/BezierTriangle.txx"

#endif
