// SPDX-License-Identifier: BSD-3-Clause
// Fitting a sampled closed outline with a closed quadratic B-spline of N de Boor points,
// and nearest-point projection onto a quadratic B-spline.
//
// Method: parametrise the samples by accumulated chord length (or its square root,
// centripetal), place N + 1 knots over [0, L] (L = the closed polygon's parameter length),
// fit the de Boor points by least squares (QuadraticBSpline::fitControlPoints), then
// optionally correct the parameters: each sample moves to the parameter of its nearest
// point on the current curve (searched on its own piece and the two next to it, so that
// samples keep their order), and the de Boor points are refitted. Each round cannot raise
// the residual at the assigned parameters (projection shortens every residual, the refit
// is optimal for the new parameters). The reported errors are distances from the samples
// to the fitted curve by global nearest-point projection, not residuals at parameters.
#ifndef bezmesh_OutlineFit_h
#define bezmesh_OutlineFit_h

#include "Geometry/Point.h"
#include "Geometry/QuadraticBSpline.h"
#include "Status.h"

#include <optional>
#include <vector>

namespace bezmesh
{

enum class OutlineParametrisation
{
  ChordLength, // parameter step |p_{k+1} - p_k|
  Centripetal  // parameter step |p_{k+1} - p_k|^(1/2)
};

enum class OutlineKnotPlacement
{
  Uniform, // u_j = j L / N
  // u_j at the parameter of fractional sample index j m / N: every piece gets about m / N
  // samples, so no de Boor point goes unseen, and knots follow the sampling density (an
  // outline sampled densely where it bends gets short pieces there).
  Balanced
};

struct OutlineFitOptions
{
  OutlineParametrisation parametrisation = OutlineParametrisation::ChordLength;
  OutlineKnotPlacement knotPlacement = OutlineKnotPlacement::Balanced;
  // Upper bound on parameter-correction rounds (0: plain least squares).
  int maxCorrectionRounds = 10;
  // Rounds stop early once no parameter moves by more than this times L.
  double parameterTolerance = 1e-13;
};

struct OutlineFitResult
{
  std::optional<QuadraticBSpline> spline; // empty unless Status is Ok
  PointList samples;              // the input with consecutive duplicates removed
  std::vector<double> parameters; // final parameter of each sample
  double maxError = 0.0;          // max nearest-point distance, samples to curve
  double rmsError = 0.0;
  int duplicatesRemoved = 0;
  int correctionRounds = 0;       // rounds actually run
  bezmesh::Status status;
};

// Fits a closed outline given as an ordered point list (not repeating the first point at
// the end; if it does, that copy is one of the removed duplicates). Consecutive exact
// duplicates, including last == first, are removed and counted: they carry no
// information and would give zero parameter steps. Throws InputError for N < 3, a NaN or
// infinite point, fewer than N distinct samples left, or bad options. A fit whose samples
// do not determine every de Boor point returns Status Degenerate.
OutlineFitResult fitClosedOutline(
  const PointList& outline, int deBoorCount, const OutlineFitOptions& options = {});

struct CurveProjection
{
  int piece = 0;
  double parameter = 0.0; // spline parameter of the nearest point
  Point2 point = Point2::Zero();
  double distance = 0.0;
};

// Nearest point of one piece (its closed parameter range) to p: the roots of the cubic
// (B(s) - p) . B'(s) in (0, 1), bracketed between the roots of its derivative, and the
// two ends.
CurveProjection projectOntoPiece(const QuadraticBSpline& spline, int piece, const Point2& p);
// Nearest point of the whole spline to p (every piece is searched).
CurveProjection projectOntoSpline(const QuadraticBSpline& spline, const Point2& p);

} // namespace bezmesh

#endif
