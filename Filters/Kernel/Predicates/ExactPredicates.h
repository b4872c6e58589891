// SPDX-License-Identifier: BSD-3-Clause
// Exact orientation and in-circle predicates on double coordinates.
//
// Shewchuk's adaptive-precision method ("Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", 1997): a floating-point filter answers most
// calls; only near-degenerate inputs pay for exact expansion arithmetic. The sign is
// always the sign of the exact real determinant of the given doubles.
//
// Preconditions:
// - Finite coordinates. For NaN or infinity the call returns some Sign, unspecified.
// - Magnitudes that keep every intermediate product free of overflow and underflow:
//     orient2d: |x| <= 2^500 and x an integer multiple of 2^-450 (zero and every double
//               of magnitude >= 2^-398 qualify);
//     incircle: |x| <= 2^250 and x an integer multiple of 2^-220 (zero and every double
//               of magnitude >= 2^-168 qualify).
//   Outside this range (e.g. subnormal coordinates) the sign may be wrong.
// - IEEE-754 double arithmetic, round to nearest; the implementation must not be compiled
//   with -ffast-math (it refuses to) or with x87 extended precision.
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
