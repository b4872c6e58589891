// SPDX-License-Identifier: BSD-3-Clause
// Plane quadratic B-splines, closed (periodic) or open (clamped), with non-uniform knots
// (paper sections 4.2 and 7).
//
// Convention shared with the mesh: the spline is a chain of quadratic Bezier pieces, one
// per knot interval; piece i runs from knot u_i to knot u_{i+1}, and its Bezier control
// points are (q_i, d_mid(i), q_{i+1}): the knot points q_i = C(u_i) are the mesh vertices
// and the middle control point is a de Boor point. With h_i = u_{i+1} - u_i,
//
//   q_i = (h_i d_{mid(i)-1} + h_{i-1} d_{mid(i)}) / (h_{i-1} + h_i),
//
// so q_i lies on the de Boor leg d_{mid(i)-1} d_{mid(i)}, at fraction
// h_{i-1} / (h_{i-1} + h_i) from its start. (This is de Boor's algorithm at t = u_i: on
// [u_i, u_{i+1}] the active points are d_{mid-1}, d_mid, d_{mid+1}; the first level of
// the triangle at t = u_i gives q_i and the second level leaves it unchanged.)
//
// Closed loop: n >= 3 de Boor points d_0..d_{n-1}, n pieces, n + 1 strictly increasing
//   knots u_0 < u_1 < ... < u_n; the period is T = u_n - u_0 and the knot sequence is
//   extended periodically (u_{j+n} = u_j + T). mid(i) = i: piece i has middle point d_i,
//   q_i lies on the leg d_{i-1} d_i (indices mod n), q_n = q_0.
// Open spline: n >= 3 de Boor points, n - 2 pieces, n - 1 strictly increasing knots
//   u_0 < ... < u_{n-2}; the full clamped knot vector is (u_0, u_0, u_0, u_1, ...,
//   u_{n-3}, u_{n-2}, u_{n-2}, u_{n-2}) (end knots of multiplicity 3, so q_0 = d_0 and the
//   last knot point is d_{n-1}). mid(i) = i + 1.
//
// Knots must be strictly increasing in both cases: a zero-length interval would be a
// zero-length mesh edge, and a double interior knot a corner, which the mesh represents by
// ending one spline and starting another at the corner instead.
#ifndef bezmesh_QuadraticBSpline_h
#define bezmesh_QuadraticBSpline_h

#include "Geometry/BezierCurve.h"
#include "Geometry/Point.h"
#include "Predicates/ExactPredicates.h"
#include "Status.h"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace bezmesh
{

class QuadraticBSpline;

// The three basis functions that are non-zero at a parameter: the curve there is
// sum_k Weights[k] * deBoorPoint(Indices[k]); the weights are >= 0 and sum to one.
struct BSplineBasis
{
  int piece = 0;
  std::array<int, 3> indices{ { 0, 0, 0 } };
  std::array<double, 3> weights{ { 0.0, 0.0, 0.0 } };
};

struct ControlPointFit;

// Where the loop meets itself. Found is meaningful only when Status is Ok; a search that
// runs out of its subdivision budget reports BudgetExhausted. PieceA == PieceB means that
// piece folds back over itself (collinear control points with the middle one outside).
struct SelfIntersection
{
  bool found = false;
  int pieceA = -1;
  int pieceB = -1;
  Point2 location = Point2::Zero();
  bezmesh::Status status;
};

// Where two splines meet (findCurveIntersection): pieceA of the first, pieceB of the
// second. Found is meaningful only when Status is Ok.
struct CurveIntersection
{
  bool found = false;
  int pieceA = -1;
  int pieceB = -1;
  Point2 location = Point2::Zero();
  bezmesh::Status status;
};

// Outcome of sliding a knot so that its knot point reaches a target on its de Boor leg.
struct KnotSlide
{
  bezmesh::Status status;
  double fraction = 0.0;       // of the projected target along the leg
  double distanceToLeg = 0.0;  // of the target from the leg's line
};

class QuadraticBSpline
{
public:
  // Throws InputError: fewer than 3 points, wrong knot count (n + 1 closed, n - 1 open),
  // knots not strictly increasing, or a NaN/infinite coordinate or knot.
  QuadraticBSpline(PointList deBoorPoints, std::vector<double> knots, bool closed);

  // Uniform knots 0, 1, 2, ...
  static QuadraticBSpline uniformClosed(PointList deBoorPoints);
  static QuadraticBSpline uniformOpen(PointList deBoorPoints);

  bool isClosed() const { return this->Closed; }
  const PointList& deBoorPoints() const { return this->Points; }
  const Point2& deBoorPoint(int i) const { return this->Points[i]; }
  int deBoorPointCount() const { return static_cast<int>(this->Points.size()); }
  // The breakpoints u_0..u_m (m = pieceCount()).
  const std::vector<double>& knots() const { return this->Knots; }
  double knot(int i) const { return this->Knots[i]; }
  double firstParameter() const { return this->Knots.front(); }
  double lastParameter() const { return this->Knots.back(); }

  int pieceCount() const { return static_cast<int>(this->Knots.size()) - 1; }
  // Index of the de Boor point that is the middle control point of piece i.
  int middlePointIndex(int piece) const { return this->Closed ? piece : piece + 1; }
  // [u_i, u_{i+1}]. Precondition (unchecked): 0 <= piece < pieceCount().
  std::pair<double, double> pieceRange(int piece) const
  {
    return { this->Knots[piece], this->Knots[piece + 1] };
  }
  // Piece i as a quadratic Bezier curve, local parameter s = (t - u_i) / h_i.
  BezierCurve bezierPiece(int piece) const;
  // Piece containing t (t is wrapped into the period first when closed; an open spline
  // extends its end pieces beyond [u_0, u_m]). At a knot, the piece that starts there.
  int pieceAt(double t) const;

  // q_i = C(u_i), i in [0, pieceCount()] (i = pieceCount() repeats q_0 when closed).
  Point2 knotPoint(int i) const;
  // The mesh vertices: n points for a closed loop, n - 1 for an open spline.
  PointList knotPoints() const;

  // De Boor's algorithm (periodic wrap when closed). Non-finite t throws InputError.
  Point2 evaluate(double t) const;
  Point2 derivative(double t) const;
  // The polynomial of one piece, also outside its range (one-sided values at knots).
  Point2 evaluateOnPiece(int piece, double t) const;
  Point2 derivativeOnPiece(int piece, double t) const;
  BSplineBasis basis(double t) const;

  // Boehm's algorithm: inserts t (wrapped when closed) as a new knot without changing the
  // curve; one more de Boor point and piece. Returns the index of the new knot. Throws
  // InputError if t is not finite, equals an existing knot, or lies outside [u_0, u_m]
  // of an open spline.
  int insertKnot(double t);

  // Least squares fit of new de Boor points to samples at given parameters, knots and
  // closedness kept (the refit of an advected boundary): the normal equations of the
  // banded design matrix (three non-zeros a row), by sparse Cholesky (LDLT). A basis
  // function with too few samples shows as a (near) zero pivot: Status Degenerate, the
  // spline returned unchanged. Throws InputError on mismatched sizes, non-finite values,
  // or parameters outside an open spline's range. ControlPointFitter keeps the
  // factorisation for more samples at the same parameters.
  ControlPointFit fitControlPoints(
    const PointList& samples, const std::vector<double>& parameters) const;

  // Knot sliding (section 7, Figure 14): knot i moves, de Boor points stay. q_i slides along
  // its leg to fraction (u_i - u_{i-1}) / (u_{i+1} - u_{i-1}); q_{i-1} and q_{i+1} slide
  // along their own legs, and the curve stays C1. Closed: 0 <= i < n (moving u_0 shifts u_n
  // with it, the period is kept); open: 0 < i < m. Throws InputError for another index, a
  // non-finite value, or one not strictly between the neighbouring knots.
  void slideKnot(int i, double newKnot);
  // Where q_i sits on its leg: q_i = (1 - f) legStart + f legEnd.
  double knotFraction(int i) const;
  std::pair<Point2, Point2> knotLeg(int i) const;
  // Throws InputError unless 0 < fraction < 1 (and the knot it gives is strictly between
  // its neighbours after rounding).
  void slideKnotToFraction(int i, double fraction);
  // Slides knot i so that q_i becomes the projection of target on its leg. If that
  // projection is not strictly inside the leg (or the leg has zero length) nothing changes
  // and Status is Degenerate: the caller falls back to refinement.
  KnotSlide slideKnotToward(int i, const Point2& target);

  // Douglas-Peucker on the de Boor polygon: indices of the points to keep, ascending.
  std::vector<int> simplifiedControlPolygon(double tolerance) const;

  // Exact-predicate intersection search between pieces (see the .cxx for the method).
  // Curves closer than relativeResolution times the control polygon's diameter may be
  // reported as meeting; farther apart, never.
  SelfIntersection findSelfIntersection(double relativeResolution = 1e-10) const;
  // The same search over the folds of pieces firstPiece..lastPiece and the pairs with at
  // least one of them (indices wrap around a closed curve; clamped to the curve's pieces
  // when open): for a curve changed only there, whose other pieces were known not to meet,
  // the answer of the whole search at a cost linear in the pieces. Throws InputError for
  // firstPiece > lastPiece.
  SelfIntersection findSelfIntersection(
    double relativeResolution, int firstPiece, int lastPiece) const;
  // Found, or undecided (budget exhausted): callers treat both as not simple.
  bool isSelfIntersecting() const;

  // Area enclosed by a closed loop, positive when counter-clockwise. Exact for quadratic
  // pieces: each contributes cross(q_i, q_{i+1}) / 2 (its chord fan) plus 2/3 of its signed
  // control triangle. Throws InputError for an open spline.
  double signedArea() const;
  Sign orientation() const;

private:
  // h_j = u_{j+1} - u_j, periodic when closed, 0 beyond the clamped ends when open.
  double intervalLength(int j) const;
  int pointIndex(int j) const;
  double wrap(double t) const;
  void deBoorLevels(int piece, double t, Point2& q0, Point2& q1) const;
  void requireSlidableKnot(int i, const char* where) const;

  bool Closed = true;
  PointList Points;
  std::vector<double> Knots;
};

struct ControlPointFit
{
  QuadraticBSpline spline;
  double maxResidual = 0.0;  // max |C(t_k) - p_k| over the samples
  double rmsResidual = 0.0;
  bezmesh::Status status;
};

// fitControlPoints at fixed parameters, for any samples: the design matrix and the
// factorised normal equations depend only on the knots, the closedness and the
// parameters, so they are built once. Advection refits every boundary curve at every
// sub-step, mostly with the knots and parameters of the last refit (AdvectionCache keeps a
// fitter per curve): the factorisation was half of the refit's time.
class ControlPointFitter
{
public:
  // Throws InputError for fewer parameters than de Boor points, non-finite ones, or ones
  // outside an open spline's range.
  ControlPointFitter(const QuadraticBSpline& frame, const std::vector<double>& parameters);
  // Whether this is the fitter of frame's knots and closedness at these parameters (bit
  // for bit).
  bool fits(const QuadraticBSpline& frame, const std::vector<double>& parameters) const;
  // frame.fitControlPoints(samples, parameters), bit for bit (a singular fit returns the
  // frame the fitter was built from). Throws InputError for a sample count other than
  // the parameters' or a non-finite sample.
  ControlPointFit fit(const PointList& samples) const;

private:
  struct Factorization;
  QuadraticBSpline Frame;
  std::vector<double> Parameters;
  std::shared_ptr<const Factorization> Normal; // shared by copies; null when singular
  Status Singular;
};

// Whether two splines meet or touch, by the subdivision search of findSelfIntersection
// with r = relativeResolution times the diameter of both control polygons: found whenever
// they share a point (crossing or touching), never when they are farther apart than 4 r
// (leaves lie within r of their chords, and chords within 2 r count as meeting).
// Chained: where a ends exactly (bit for bit) where b starts, or b where a starts, that
// point is a corner of a chain of open splines, not a meeting; the pieces there must meet
// only at that point. Status BudgetExhausted when undecided (callers treat it as meeting).
// Throws InputError for a non-finite or non-positive resolution.
CurveIntersection findCurveIntersection(const QuadraticBSpline& a, const QuadraticBSpline& b,
  bool chained = false, double relativeResolution = 1e-10);

// Douglas-Peucker: indices of the points to keep so that every dropped point lies within
// tolerance of the segment joining the kept points around it. Open: both ends are kept.
// Closed: the two points farthest apart (lowest indices on ties) are kept and each of the
// two chains between them is simplified; a polygon of collinear points keeps only those
// two. Throws InputError for a negative or non-finite tolerance or a non-finite point.
std::vector<int> douglasPeucker(const PointList& points, double tolerance, bool closed);

} // namespace bezmesh

#endif
