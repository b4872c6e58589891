// SPDX-License-Identifier: BSD-3-Clause
// Point in a curved (quadratic Bezier) triangle, after the paper's section 5.1.1.
//
// p is inside iff the parity of
//   [p inside the straight (logical) triangle of the three corners]
//   + sum over the three edges of [p inside that edge's carrier region]
// is odd. The carrier region of an edge is the region between its curve and its chord
// (see Predicates/CurveSide.h). The straight part is decided by exact orient2d, the
// carrier regions by carrierRegionMembership, so every Inside / Outside answer is exact;
// OnBoundary comes with a witness on the boundary within eps of p.
//
// Points exactly on a chord's line are classified as if moved by an infinitesimal amount
// up (+y), then right (+x), the same move for every edge: the curved triangle's
// membership is constant near p (p is not near a curve, the only real boundary), and the
// moved point lies on no chord line, where the parity formula holds.
#ifndef bezmesh_PointInCurvedTriangle_h
#define bezmesh_PointInCurvedTriangle_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/Point.h"

namespace bezmesh
{

enum class TriangleMembership
{
  Inside,
  Outside,
  OnBoundary // within eps of a boundary curve (a straight edge or a corner included)
};

struct PointInTriangleResult
{
  TriangleMembership membership = TriangleMembership::Outside;
  // When OnBoundary: the edge in VTK order (0: corners 0->1, 1: 1->2, 2: 2->0) and the
  // parameter t0 on it, from its first corner (t0 = 0) to its second (t0 = 1), with
  // |p - C_edge(t0)| = distance < eps. Otherwise edge = -1.
  int edge = -1;
  double t0 = 0.0;
  double distance = 0.0;
};

// Classifies p against the curved triangle with these Bezier control points (VTK
// order: corners 0, 1, 2, then the control points of edges (0,1), (1,2), (2,0)).
// Either orientation of the triangle is accepted.
// Precondition: the curved triangle is valid, i.e. its boundary is a simple closed curve
// (which holds when its Jacobian is positive throughout); for a self-intersecting
// boundary the answer is the parity of the winding, not a meaningful membership.
// Throws InputError if p or a control point is not finite, or eps is not finite and
// above curveSideResolution of each edge (so also for eps <= 0).
PointInTriangleResult pointInCurvedTriangle(
  const QuadraticTriangle& controlPoints, const Point2& p, double eps);

} // namespace bezmesh

#endif
