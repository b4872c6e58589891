// SPDX-License-Identifier: BSD-3-Clause
// Validity and curvature quality of quadratic Bezier triangles (paper sections 5.1.2,
// 5.2.4 and 6).
//
// The map B(u, v) of a quadratic triangle, w = 1 - u - v, has the Jacobian determinant
// det J = cross(dB/du, dB/dv), a scalar Bezier triangle of degree 2. With the control
// points P0..P5 in VTK order, that is b200 = P0, b020 = P1, b002 = P2, b110 = P3,
// b011 = P4, b101 = P5 (paper Figure 7):
//   dB/du = A1 u + A2 v + A3 w,   A1 = 2 (P0 - P5), A2 = 2 (P3 - P4), A3 = 2 (P5 - P2)
//   dB/dv = B1 u + B2 v + B3 w,   B1 = 2 (P3 - P5), B2 = 2 (P1 - P4), B3 = 2 (P4 - P2)
// and, with C_lm = cross(A_l, B_m), det J = sum_lm C_lm lambda_l lambda_m, whose Bezier
// coefficients are
//   d200 = C11, d020 = C22, d002 = C33                 (corners: attained values)
//   d110 = (C12 + C21) / 2, d011 = (C23 + C32) / 2, d101 = (C13 + C31) / 2   (edges).
// The corner value C11 is 8 times the signed area of the control-net corner triangle
// (P0, P3, P5); likewise (P3, P1, P4) for C22 and (P5, P4, P2) for C33.
//
// Conventions: the reference triangle {u, v >= 0, u + v <= 1} has area 1/2, so a straight
// triangle has det J = 2 * its signed area everywhere. A valid element is counter-clockwise:
// det J > 0 on the whole closed element (corners and edges included).
#ifndef bezmesh_TriangleValidity_h
#define bezmesh_TriangleValidity_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/Point.h"
#include "Status.h"

namespace bezmesh
{

// det J of the quadratic triangle with these Bezier control points (VTK order), as a
// degree-2 scalar Bezier triangle in BezierTriangle's lexicographic order (see above).
// Throws InputError on NaN or infinite coordinates, and when a coefficient of det J
// overflows (coordinate differences beyond about 1e154).
BezierTriangle<double> jacobianDeterminant(const QuadraticTriangle& controlPoints);

// Convex-hull bounds: min and max coefficient of a scalar Bezier triangle bound its values
// on the whole reference triangle.
struct CoefficientBounds
{
  double lower = 0.0;
  double upper = 0.0;
};
CoefficientBounds coefficientBounds(const BezierTriangle<double>& f);

struct SubdivisionOptions
{
  // Most sub-triangles whose coefficients are examined: the element counts as one and
  // every midpoint subdivision adds four. Must be >= 1.
  int maxSubTriangles = 1000;
  // 0: stop as soon as the question is decided. > 0: also keep refining until
  // upper - lower <= relativeTolerance * (max |coefficient| of the root polynomial),
  // which locates the extremum. Must be finite and >= 0.
  double relativeTolerance = 0.0;
};

// Bounds on the minimum of a scalar Bezier triangle over the reference triangle, by
// worst-first midpoint subdivision: lower = smallest coefficient of any unrefined
// sub-triangle, upper = smallest attained value found (sub-triangle corners and centroids),
// reached at coords. status is Ok when upper - lower <= tolerance (with tolerance 0 that
// means the minimum was found exactly, at a sub-triangle corner), BudgetExhausted otherwise;
// the bounds hold in both cases, up to the rounding of the subdivision (a few ulps of the
// largest coefficient per level: no allowance is made for it, unlike certifyValidity).
// Throws InputError on non-finite coefficients or bad options.
struct ExtremumBounds
{
  Status status;
  double lower = 0.0;
  double upper = 0.0;
  Barycentric coords;
  int subdivisions = 0;
  int subTrianglesExamined = 0;
};
ExtremumBounds boundMinimum(const BezierTriangle<double>& f, const SubdivisionOptions& options);
// The same for the maximum: lower is an attained value (at coords), upper a bound.
ExtremumBounds boundMaximum(const BezierTriangle<double>& f, const SubdivisionOptions& options);

enum class Validity
{
  Valid,    // det J > 0 on the whole element, proved
  Invalid,  // det J <= 0 somewhere, with a witness (minimumCoords)
  Undecided // the budget ran out with lowerBound <= 0 < upperBound
};

struct ValidityCertificate
{
  Validity validity = Validity::Undecided;
  // Ok when decided (even if the budget ran out before relativeTolerance was reached:
  // compare upperBound - lowerBound), BudgetExhausted when Undecided.
  Status status;
  // Certified bounds on m = min of the exact det J over the element (exact for the given
  // double control points): lowerBound <= m <= upperBound. lowerBound is the smallest over
  // the unrefined sub-triangles of their lowest computed coefficient less the rounding
  // margin of their depth; upperBound is the lowest computed value found, at (or, for a
  // centroid, within rounding of) minimumCoords, plus its margin, and at most 0 when a
  // corner's exact orientation is not positive (minimumCoords is then that corner unless a
  // lower value was found). Valid iff lowerBound > 0 and Invalid iff upperBound <= 0.
  double lowerBound = 0.0;
  double upperBound = 0.0;
  Barycentric minimumCoords;
  Point2 minimumPoint = Point2::Zero(); // B(minimumCoords), in the plane
  int subdivisions = 0;
  int subTrianglesExamined = 0;
  // The margin of the deepest sub-triangle examined: (12 + 2 depth) DBL_EPSILON S, with
  // S = max |A_l| |B_m| (see the header's factors), plus an underflow allowance.
  double roundingMargin = 0.0;
};

// Certifies the validity of a quadratic triangle (Bezier control points, VTK order).
// Valid when the certified lower bound is positive; Invalid when a corner's exact
// orientation (orient2d of its control-net corner triangle) is not positive, or the
// certified upper bound is not positive; Undecided when the budget runs out first (as it
// does, unless a corner decides, when the minimum is within the rounding margin of zero).
// With relativeTolerance > 0 the search also refines until the certified bounds are within
// the tolerance, which then has to exceed twice the rounding margin (a few 1e-15 relative).
// A degenerate element (all points collinear) has det J == 0 and is Invalid.
// Throws InputError on NaN or infinite coordinates, an overflowing det J (see
// jacobianDeterminant) or bad options.
ValidityCertificate certifyValidity(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options = SubdivisionOptions());
// certifyValidity(controlPoints, options).validity == Validity::Valid, for callers that need
// only the decision: an element whose own det J coefficients prove it (the common case)
// is decided without building the subdivision search or the certificate.
bool isCertifiedValid(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options = SubdivisionOptions());

// certifyValidity's validity and (certified) lowerBound, bit for bit, without the rest of
// the certificate, for callers that need the smallest bound over a mesh: decided like
// isCertifiedValid.
struct ValidityBound
{
  Validity validity = Validity::Undecided;
  double lowerBound = 0.0;
};
ValidityBound certifiedLowerBound(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options = SubdivisionOptions());

// Curvature quality (section 5.2.4): q(xi) = det J(xi) / (2 A), A the signed area of the
// curved triangle, so that a straight triangle has q == 1 everywhere. Its mean over the
// element is exactly 1, hence min q <= 1 <= max q; the quality is the deviation from 1.
struct CurvatureQuality
{
  // Degenerate when A <= 0 (the ratios are then NaN); BudgetExhausted when the bounds
  // below did not tighten to the tolerance (they still hold, only wider).
  Status status;
  double area = 0.0;
  double minRatioLower = 0.0; // min q lies in [minRatioLower, minRatioUpper]
  double minRatioUpper = 0.0;
  double maxRatioLower = 0.0; // max q lies in [maxRatioLower, maxRatioUpper]
  double maxRatioUpper = 0.0;
  double deviation = 0.0;     // certified max |q - 1| <= deviation
};
CurvatureQuality curvatureQuality(const QuadraticTriangle& controlPoints,
  const SubdivisionOptions& options = SubdivisionOptions{ 1000, 1e-9 });
// curvatureQuality(controlPoints, options).deviation > threshold, found with the same
// searches stopped as soon as their bounds decide it (the minimum's first: when it already
// exceeds, the maximum is not searched). The same answer but where rounding leaves the
// deviation within a few ulps of the threshold.
bool curvatureDeviationExceeds(const QuadraticTriangle& controlPoints, double threshold,
  const SubdivisionOptions& options = SubdivisionOptions{ 1000, 1e-9 });

// tau = 4 sqrt(3) A / (l1^2 + l2^2 + l3^2) of the straight triangle (a, b, c) (section 6):
// 1 for equilateral, in (0, 1] when counter-clockwise, negative when clockwise, 0 when
// flat (also when all three points coincide). Throws InputError on non-finite input.
double tauQuality(const Point2& a, const Point2& b, const Point2& c);
// tau of the logical triangle (corners P0, P1, P2).
double logicalTau(const QuadraticTriangle& controlPoints);
// Minimum tau of the four control-net triangles (P0,P3,P5), (P3,P1,P4), (P5,P4,P2), (P3,P4,P5).
double controlNetTau(const QuadraticTriangle& controlPoints);
// Smallest interior angle (radians) of the logical triangle; 0 when it is flat or has
// coincident corners.
double logicalMinAngle(const QuadraticTriangle& controlPoints);

} // namespace bezmesh

#endif
