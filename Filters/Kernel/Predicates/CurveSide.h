// The paper's approximate curve-side test (section 5): decided answers are always
// right, and "on" comes with a witness parameter t0 with |p - C(t0)| < eps.
//
// Side of a curve. Close the curve C with its chord from C(1) back to C(0); the carrier
// region is the set of points this closed path winds around an odd number of times (for
// a quadratic curve, the region between the curve and its chord). A point p is Left of C
// when it is left of the chord line and outside the carrier region, or right of the
// chord line and inside the carrier region; Right otherwise. For a curve that is a
// graph over its chord this is the usual above / below.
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
};

// Decides the side of p with respect to `curve` by de Casteljau subdivision.
// Throws InputError if eps <= 0 or p is not finite.
CurveSideResult curveSide(const BezierCurve& curve, const Point2& p, double eps);

enum class RegionMembership
{
  Inside,
  Outside,
  On // within eps of the curve at t0 (or of the chord, then t0 is -1)
};

struct CarrierRegionResult
{
  RegionMembership membership = RegionMembership::On;
  double t0 = 0.0;
};

// Membership of p in the carrier region of `curve` (see above), decided by ray
// parity with de Casteljau subdivision of the curve and exact orientation tests
// against the chord.
CarrierRegionResult carrierRegionMembership(const BezierCurve& curve, const Point2& p, double eps);

} // namespace bezmesh

#endif
