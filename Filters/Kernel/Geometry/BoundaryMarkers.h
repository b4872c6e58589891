// SPDX-License-Identifier: BSD-3-Clause
// Boundary tracking by markers: the points of a boundary B-spline that the flow carries
// exactly, and the check points of a refit.
//
// A moving boundary refitted to samples of its own last fit keeps every step's fit error:
// the errors add up with the number of steps. Here the curve is instead the interpolant of
// persistent Lagrangian markers, one in the middle of every knot interval (local parameter
// s = 1/2, the point (q_i + 2 d_mid(i) + q_{i+1}) / 4, which is also the mid-edge Lagrange
// node of the boundary edge) and, on an open curve, its two ends (the corners). Their number
// equals the de Boor points', and quadratic spline interpolation at the interval midpoints
// is well posed for any strictly increasing knots: each row of the square system has its
// largest weight on its own de Boor point, (1 + f_{i+1} - f_i) / 2 above the sum of the
// others (f_i the fraction of q_i on its leg). So a curve refitted to its advected markers
// passes through them, and the next step's markers are those same advected points: the
// markers move with the flow map alone, and the curve's error at any time is the
// interpolation error of the current markers plus the integrator's error, whatever the
// number of steps. An affine flow map keeps the curve exactly (it maps the spline to the
// spline of the mapped de Boor points, which interpolates the mapped markers).
//
// What a refit adds to the error is measured at check points halfway between the markers
// and the knots (local s = 1/4 and 3/4): their exact images under the step's flow map,
// advected with the markers, against the refitted curve (Simulation/Advection.h). Where
// that residual, per distance travelled, is above the boundary tolerance, the maintenance
// splits the piece in the middle: its marker becomes the new vertex and two markers are
// taken on the curve at a quarter of the spacing, so that the next residuals there are
// about 8 times smaller (third order).
#ifndef bezmesh_BoundaryMarkers_h
#define bezmesh_BoundaryMarkers_h

#include "Geometry/QuadraticBSpline.h"

#include <vector>

namespace bezmesh
{

// The markers' parameters, in curve order: the middle of every knot interval, and for an
// open curve its first parameter before them and its last after them (as many as the
// spline has de Boor points).
std::vector<double> markerParameters(const QuadraticBSpline& spline);

// Check points: where a refit is compared with the exact image of the curve it replaces,
// local parameters s = 1/4 and 3/4 of every piece, halfway between the markers and the
// knots (pieceCount() * checkPointsPerPiece of them, piece by piece).
constexpr int checkPointsPerPiece = 2;
std::vector<double> checkParameters(const QuadraticBSpline& spline);

// The diagonal of the bounding box of the spline's de Boor points: the size that boundary
// tolerances are relative to.
double curveSize(const QuadraticBSpline& spline);

} // namespace bezmesh

#endif
