// SPDX-License-Identifier: BSD-3-Clause
// Floating-point geometry of straight (logical) triangles and of the chord of a quadratic
// Bezier piece, shared by the triangulator's refinement and the maintenance of a moving
// mesh. The exact tests these decisions meet live in Predicates/.
#ifndef bezmesh_TriangleGeometry_h
#define bezmesh_TriangleGeometry_h

#include "Geometry/Point.h"

#include <array>

namespace bezmesh
{

// Angle in [0, pi] between two vectors.
double angleBetween(const Point2& u, const Point2& v);
// Interior angles at a, b, c.
std::array<double, 3> triangleAngles(const Point2& a, const Point2& b, const Point2& c);
// The smallest of them.
double smallestAngle(const Point2& a, const Point2& b, const Point2& c);
// A test, without atan2, that every angle triangleAngles computes is at least a bound in
// (0, pi/2): true only when each is, by a relative margin (1e-9 on its tangent) far above
// the rounding of atan2 and tan; false decides nothing. For loops over whole meshes, where
// most triangles are far from the bound.
class AngleLowerBound
{
public:
  explicit AngleLowerBound(double angle);
  bool clearlyHolds(const Point2& a, const Point2& b, const Point2& c) const;

private:
  double Slope = 0.0; // tan(angle) (1 + 1e-9); 0: the test never holds
};
// Circumcentre of a non-degenerate triangle (computed relative to a, for accuracy).
Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c);
// Largest angle between the chord ab and the end tangents of the piece (a, d, b).
double pieceTurn(const Point2& a, const Point2& d, const Point2& b);

} // namespace bezmesh

#endif
