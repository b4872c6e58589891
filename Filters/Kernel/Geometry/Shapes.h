// SPDX-License-Identifier: BSD-3-Clause
// Built-in boundary shapes as quadratic B-spline loops (circle, ellipse, the Evans-Fung
// red-blood-cell cross-section, rectangle), copies of a loop in a row or grid, and the
// validation of a whole boundary (checkBoundary) that every consumer runs before meshing.
//
// All loops are counter-clockwise. Lengths are in the caller's unit; the Evans-Fung
// constants are in micrometres.
#ifndef bezmesh_Shapes_h
#define bezmesh_Shapes_h

#include "Geometry/BoundaryLoop.h"
#include "Geometry/OutlineFit.h"
#include "Geometry/Point.h"
#include "Geometry/QuadraticBSpline.h"
#include "Status.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace bezmesh
{

// Scale about the origin, then rotate (radians, counter-clockwise) about the origin, then
// move the origin to centre. Shapes are built around the origin and then placed.
struct Placement
{
  Point2 centre = Point2::Zero();
  double rotation = 0.0;
  double scale = 1.0;
};

// A copy of the loop with every de Boor point mapped (knots kept). An affine map of the
// de Boor points is the same map of the curve, and the same input point always maps to
// the same output point, so corners shared by chained curves stay bit-identical. The
// identity placement returns the loop unchanged, bit for bit. Throws InputError for a
// non-finite placement or a scale <= 0.
BoundaryLoop placeLoop(const BoundaryLoop& loop, const Placement& placement);

// Circle: N de Boor points on a regular N-gon of radius rho = 4 R / (1 + c)^2,
// c = cos(pi / N), uniform knots (period N). The radius of the curve runs between rho c
// (at the knot points) and rho (1 + c^2) / 2 (mid-piece), and this rho makes the two
// errors equal: max |radius - R| = R ((1 - c) / (1 + c))^2 ~ R pi^4 / (16 N^4).
// Throws InputError for N < 3, radius <= 0 or non-finite input.
QuadraticBSpline circleSpline(const Point2& centre, double radius, int controlPoints);
// The bound above, R ((1 - c) / (1 + c))^2.
double circleMaxRadialError(double radius, int controlPoints);

// Ellipse with semi-axes a (along the rotated x axis) and b: the affine image of the unit
// circle spline above, so its implicit error |(x/a)^2 + (y/b)^2|^(1/2) - 1 is at most
// ((1 - c) / (1 + c))^2 and its distance to the true ellipse at most max(a, b) times that.
QuadraticBSpline ellipseSpline(
  const Point2& centre, double semiAxisA, double semiAxisB, double rotation, int controlPoints);

// Evans-Fung red-blood-cell cross-section: the thickness at distance r from the axis is
// T(r) = sqrt(1 - (r/R0)^2) (C0 + C2 (r/R0)^2 + C4 (r/R0)^4), the surfaces at y = +-T/2.
struct EvansFung
{
  double R0 = 3.91;
  double C0 = 0.81;
  double C2 = 7.83;
  double C4 = -4.39;

  double thickness(double r) const;
  // The outline as one smooth closed curve, counter-clockwise from (R0, 0):
  // x = R0 cos(phi), y = sin(phi) (C0 + C2 cos^2 phi + C4 cos^4 phi) / 2. At the rim
  // (phi = 0, pi) the speed is |C0 + C2 + C4| / 2, never zero, so uniform phi resolves it.
  Point2 outlinePoint(double phi) const;
};

// Where the fitted outline samples lie, and so (with the fit's default balanced knots,
// which follow the samples) the knots.
enum class RedBloodCellKnots
{
  // Samples uniform in phi from the rim at (R0, 0): the knots fall on samples at
  // phi = 2 pi j / N.
  UniformInPhi,
  // Knots that give every piece about the same error, so that fewer control points meet
  // an error (the cell within 1e-3 of its diameter: 18 instead of 22; within 1e-4: 34
  // instead of 45; an even N does better than its odd neighbours). Samples start uniform
  // in arc length; each of equalErrorRounds rounds then multiplies the sample density
  // along each piece by (its error / the geometric mean of the pieces' errors)^(1/3) (a
  // quadratic fit's error grows with the cube of its piece length), averaged over the
  // outline's four mirror images. The fit with the smallest maxError is kept: the cost is
  // equalErrorRounds + 1 fits.
  EqualError
};

struct RedBloodCellOptions
{
  EvansFung shape;
  int controlPoints = 24;
  // Outline points fitted, spread as `knots` says, from the rim at (R0, 0). With a whole
  // number per control point the balanced knots fall on samples, so for even N the fit
  // inherits the outline's symmetry about both axes (for EqualError up to rounding).
  int samplesPerControlPoint = 96;
  RedBloodCellKnots knots = RedBloodCellKnots::UniformInPhi;
  int equalErrorRounds = 10; // EqualError only; in [0, 1000]
  Placement placement;  // applied after the fit
  OutlineFitOptions fit;
};

struct RedBloodCellFit
{
  std::optional<QuadraticBSpline> spline; // empty unless Status is Ok
  // Max distance between the fitted curve and the true outline, in the placed curve's
  // units: the larger of the fit's sample-to-curve distance and the curve-to-outline
  // distance at 16 points per piece (nearest outline point: search on a polyline of 8192
  // outline points refined by golden-section search on phi).
  double maxError = 0.0;
  bezmesh::Status status;
};

// Fits the sampled outline with fitClosedOutline. Throws InputError for bad options
// (N < 3, samplesPerControlPoint < 1, equalErrorRounds outside [0, 1000], a bad placement
// or non-finite constants).
RedBloodCellFit redBloodCell(const RedBloodCellOptions& options = {});

// The segment a -> b as an open straight spline of `pieces` pieces: de Boor points a,
// a + (j - 1/2)/k (b - a) (j = 1..k), b and knots 0..k, so C(t) = a + t/k (b - a) and its
// knot points split it evenly; along an axis the constant coordinate is exact. Throws
// InputError for pieces < 1 or a non-finite end (coincident ends are the caller's check).
QuadraticBSpline straightSpline(const Point2& a, const Point2& b, int pieces);

// Rectangle [lowerLeft, upperRight] as 4 open straight splines, counter-clockwise from
// the lower-left corner (bottom, right, top, left). A side of k pieces has k + 2 de Boor
// points A, A + (j - 1/2)/k (B - A) (j = 1..k), B and knots 0..k, so C(t) = A + t/k (B - A)
// exactly; its knot points split it evenly. Consecutive sides share their corner bit for
// bit. Throws InputError for pieces < 1 or an empty or non-finite box.
BoundaryLoop rectangleLoop(
  const Point2& lowerLeft, const Point2& upperRight, int piecesAlongX, int piecesAlongY);

// Copies of a loop on a grid: copy (i, j) (column i < columns, row j < rows, numbered
// k = j columns + i) is the loop rotated by k rotationPerCopy about `pivot`, then moved by
// (i spacing.x, j spacing.y). Throws InputError for counts < 1 or non-finite settings.
struct CopyLayout
{
  int columns = 1;
  int rows = 1;
  Point2 spacing = Point2(1.0, 1.0);
  double rotationPerCopy = 0.0;
  Point2 pivot = Point2::Zero();
};
Boundary copyLoop(const BoundaryLoop& loop, const CopyLayout& layout);

// Signed area enclosed by a loop (closed or chained), exact for quadratic pieces.
double loopSignedArea(const BoundaryLoop& loop);

// Validates a boundary before meshing. Ok, or InvalidInput with a message naming the loop
// and curve for: no loops, an empty loop, a closed spline that is not alone in its loop,
// a chain whose curves do not meet end to start bit for bit, consecutive coincident de
// Boor points or knot points (zero-length pieces), a self-intersecting loop, two loops that
// cross or touch, or a loop of (near) zero area (|A| <= 1e-12 diameter^2). An undecided
// intersection search also fails (Status BudgetExhausted). Resolution as in
// findCurveIntersection, relative to each tested pair's control polygons.
Status checkBoundary(const Boundary& boundary, double relativeResolution = 1e-10);

// checkBoundary's two halves, for callers that hold the loops apart (a simulation checks
// each object's loops on its own thread, then the pairs): the checks of one loop alone,
// naming it loop `index`; and two loops that cross or touch. checkBoundary is every loop
// in order, then the pairs, and its first failure.
Status checkBoundaryLoop(
  const BoundaryLoop& loop, std::size_t index, double relativeResolution = 1e-10);
Status checkLoopsApart(const Boundary& boundary, double relativeResolution = 1e-10);

// The box of each loop's de Boor points, which holds its curves (each lies in the convex
// hull of its de Boor points).
std::vector<Eigen::AlignedBox2d> controlBoxes(const Boundary& boundary);

// The pairs (l, k), l < k, of boxes that meet (touching counts), in lexicographic order: the
// pairs of loops that checkLoopsApart tests.
std::vector<std::pair<std::size_t, std::size_t>> pairsOfMeetingBoxes(
  const std::vector<Eigen::AlignedBox2d>& boxes);

// checkLoopsApart for loops given by their control boxes (boxes[l] is loop l's), and by
// loop(l) for the loops whose boxes meet: a caller holding its loops apart (a simulation's
// objects) computes the boxes where the loops are and joins nothing. Loop l is named as
// in checkLoopsApart.
Status checkLoopsApart(const std::vector<Eigen::AlignedBox2d>& boxes,
  const std::function<const BoundaryLoop&(std::size_t)>& loop, double relativeResolution = 1e-10);

} // namespace bezmesh

#endif
