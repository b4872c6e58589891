// SPDX-License-Identifier: BSD-3-Clause
// The paper's approximate curve-side test (section 5): decided answers are always
// right, and "on" comes with a witness parameter t0 with |p - C(t0)| < eps.
//
// Side of a curve. Close the curve C with its chord from C(1) back to C(0); the carrier
// region is the set of points this closed path winds around an odd number of times (for
// a quadratic curve, the region between the curve and its chord). A point p is Left of C
// when it is left of the chord line and outside the carrier region, or right of the
// chord line and inside the carrier region; Right otherwise. For a curve that is a
// graph over its chord this is the usual above / below.
//
// Points on the chord line. Crossing the chord flips both the chord side and the carrier
// membership, so the side is continuous there: a point exactly on the chord, or on the
// chord line beyond it, gets the side of the points just left of the chord. (For a
// quadratic: Left when the control point P1 is right of the chord, Right otherwise.)
//
// Closed curves (start == end, no chord line): for a counter-clockwise loop (positive
// enclosed signed area) the carrier region is Left and the rest Right; for a clockwise
// loop, or zero area, the carrier region is Right and the rest Left. For a simple loop
// this is "Left = left of the direction of travel", as for open curves.
//
// Tolerance. eps must be above curveSideResolution(curve), about 256 * n * DBL_EPSILON
// times the largest control-point coordinate: below it, floating-point de Casteljau can
// neither shrink a box around p under eps nor confirm |p - C(t0)| < eps.
#ifndef bezmesh_CurveSide_h
#define bezmesh_CurveSide_h

#include "Geometry/BezierCurve.h"

namespace bezmesh
{

enum class CurveSide
{
  Left,  // "above" in the paper
  Right, // "below"
  On     // within eps of C(t0)
};

struct CurveSideResult
{
  CurveSide side = CurveSide::On;
  double t0 = 0.0;       // meaningful when side == On
  double distance = 0.0; // |p - C(t0)| when side == On
  int depth = 0;         // deepest de Casteljau level visited (diagnostic)
};

// Decides the side of p with respect to `curve` by de Casteljau subdivision.
// Throws InputError if eps is not finite, not above curveSideResolution(curve) (so also
// eps <= 0), or p is not finite. Every On answer satisfies |p - curve.evaluate(t0)| < eps,
// checked on the original curve before returning.
CurveSideResult curveSide(const BezierCurve& curve, const Point2& p, double eps);

enum class RegionMembership
{
  Inside,
  Outside,
  On // within eps of the curve at t0, or exactly on the chord segment; then t0 is -1
     // unless a curve witness within eps was also found
};

struct CarrierRegionResult
{
  RegionMembership membership = RegionMembership::On;
  double t0 = 0.0;
  double distance = 0.0; // |p - C(t0)| when membership == On and t0 >= 0
  int depth = 0;         // deepest de Casteljau level visited (diagnostic)
};

// Smallest usable eps for `curve` (see "Tolerance" above).
double curveSideResolution(const BezierCurve& curve);

// Membership of p in the carrier region of `curve` (see above), decided by ray
// parity with de Casteljau subdivision of the curve and exact orientation tests
// against the chord. Same input rules as curveSide.
CarrierRegionResult carrierRegionMembership(const BezierCurve& curve, const Point2& p, double eps);

} // namespace bezmesh

#endif
