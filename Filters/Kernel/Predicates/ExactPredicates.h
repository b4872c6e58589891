// Exact orientation and in-circle predicates on double coordinates.
//
// Shewchuk's adaptive-precision method ("Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", 1997): a floating-point filter answers most
// calls; only near-degenerate inputs pay for exact expansion arithmetic. The sign is
// always the sign of the exact real determinant of the given doubles.
// Precondition: finite coordinates (the result is unspecified for NaN or infinity).
#ifndef bezmesh_ExactPredicates_h
#define bezmesh_ExactPredicates_h

#include "Geometry/Point.h"

namespace bezmesh
{

enum class Sign
{
  Negative = -1,
  Zero = 0,
  Positive = 1
};

// Positive when a, b, c turn counter-clockwise, Negative when clockwise, Zero when collinear.
Sign orient2d(const Point2& a, const Point2& b, const Point2& c);

// Positive when d lies inside the circle through a, b, c (given counter-clockwise),
// Negative outside, Zero on it. For clockwise a, b, c the sign is reversed.
Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

} // namespace bezmesh

#endif
