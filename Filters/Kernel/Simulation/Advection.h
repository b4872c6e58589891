// SPDX-License-Identifier: BSD-3-Clause
// One advection step of a CurvedMesh in a VelocityField (paper section 8), never inverting
// an element.
//
// advect(mesh, field, t, dt) moves the mesh in place from time t to t + dt:
// (a) Interior nodes. Every vertex that is not on a tagged boundary curve (and the corners,
//     where open curves meet) is moved by the integrator (RK4 by default, Dormand-Prince
//     5(4) optional). Every edge that is not a tagged boundary piece is moved through its
//     mid-edge Lagrange node M = (a + b)/4 + c/2 (c its Bezier control point): M is
//     advected, and the control point is recovered from the moved nodes,
//     c' = 2 M' - (a' + b')/2.
// (b) Boundary curves, tracked by markers (Geometry/BoundaryMarkers.h). Each tagged curve
//     (loop, curve) has one marker in the middle of every knot interval (the boundary
//     edge's mid-edge node) and, when open, one at each end; the markers are advected like
//     the interior nodes, and the de Boor points are refitted with the SAME knots so that
//     the curve interpolates them (QuadraticBSpline::fitControlPoints on as many samples
//     as de Boor points: a square, well-posed system), so the curve stays one C1 quadratic
//     B-spline. The next step's markers are then exactly this step's advected points: the
//     curve never inherits a fit error from an earlier step, and its error is the
//     interpolation error of its current markers plus the integrator's. The knots and
//     parameters rarely change from one refit to the next: AdvectionCache keeps each
//     curve's factorisation (within a call, and between the calls of a caller that passes
//     its own).
//     The boundary vertices become the refitted curve's knot points, and the boundary
//     edges' control points its de Boor points. Open curves end at corners: the corner is
//     advected as a point, a marker, and is the end de Boor point (d_0 = q_0 of a clamped
//     spline), so chained curves keep meeting exactly at their corners.
//     An affine flow map (translation, rotation, and what RK4 makes of a linear field) maps
//     a spline to the spline of the mapped de Boor points, so the refit is exact for it.
//     The refit is checked at two check points a piece (local s = 1/4 and 3/4, halfway
//     between markers and knots, Geometry/BoundaryMarkers.h): their exact images, advected
//     with the markers, against the refitted curve. That residual is what this step added
//     to the curve's error there; the result reports it per piece, divided by how far the
//     curve's fastest check point moved (PieceResidual: the maintenance splits the pieces
//     whose residual per distance travelled is above its tolerance), and its largest
//     value relative to the curve's size.
// (c) Certification. Every triangle of the moved mesh is certified (certifyValidity with the
//     mesh's validity options) and its logical triangle must stay counter-clockwise (exact
//     orient2d, a mesh invariant). If one fails (Invalid, Undecided or clockwise) the
//     move is not accepted: sub-stepping finds, by bisection of the remaining interval (as
//     Mmg does), the largest fraction of it for which the move from the last valid mesh is
//     valid (maxBisections halvings), takes subStepBackoff times it, calls
//     options.betweenSubSteps (if set: the caller's maintenance, e.g. flips and smoothing;
//     it must leave the mesh valid), and continues with the rest of the step from there.
//
// Errors. dt <= 0 or non-finite, non-finite t, bad options: InputError (mesh untouched).
// On well-formed input advect never throws; the result's status says what happened:
//   - a NaN/infinite velocity or a point outside the field's domain: InvalidInput with the
//     field's message (sampleError), fieldStatus set;
//   - a sub-step shorter than minFraction * dt would be needed: Degenerate;
//   - more than maxSubSteps sub-steps: BudgetExhausted;
//   - the least squares refit is rank deficient: Degenerate.
// In every failure the mesh is left exactly (bit for bit) as the last valid state: the
// input mesh if no sub-step was accepted, else the mesh after the last accepted sub-step
// (and its hook call), at time result.timeReached.
#ifndef bezmesh_Advection_h
#define bezmesh_Advection_h

#include "Mesh/CurvedMesh.h"
#include "Operations/Maintenance.h"
#include "Simulation/Integrators.h"
#include "Simulation/VelocityField.h"
#include "Status.h"

#include <functional>
#include <optional>
#include <vector>

namespace bezmesh
{

enum class AdvectionIntegrator
{
  RK4,     // one classical RK4 step per (sub-)step, the paper's choice
  Adaptive // Dormand-Prince 5(4) with options.adaptive tolerances, per point
};

struct AdvectionOptions
{
  AdvectionIntegrator integrator = AdvectionIntegrator::RK4;
  AdaptiveOptions adaptive;
  // Accepted sub-steps allowed in one call (>= 1; one means no sub-stepping).
  int maxSubSteps = 64;
  // Halvings of the remaining interval when looking for the largest valid fraction (>= 1):
  // the fraction found is within 2^-maxBisections of the largest one (of the remainder).
  int maxBisections = 12;
  // The partial sub-step taken is subStepBackoff times the largest valid fraction found
  // (when that shorter move is valid too, else the largest): the largest one leaves an
  // element at the brink of inversion, from which the next sub-step could not start.
  // 1 takes the largest fraction, as Mmg does (which relies on maintenance in between).
  double subStepBackoff = 0.5;
  // A sub-step shorter than minFraction * dt fails the call (0 < minFraction <= 1).
  double minFraction = 1e-6;
  // Called on the mesh after every accepted partial sub-step (not after the last one),
  // with the time reached. Empty: nothing is done between sub-steps.
  std::function<void(CurvedMesh&, double time)> betweenSubSteps;
};

struct AdvectionResult
{
  Status status;
  SampleStatus fieldStatus = SampleStatus::Ok; // the field failure behind status, if any
  double timeReached = 0.0;      // t + dt when Ok; else the time of the last valid state
  int subSteps = 0;              // accepted moves (1 when the whole dt was valid at once)
  int attempts = 0;              // moves tried (accepted, rejected and bisection trials)
  double smallestFraction = 1.0; // shortest accepted sub-step / dt
  // The largest check-point residual of an accepted move's refitted curves, each relative
  // to its curve's size (curveSize).
  double maxRefitResidual = 0.0;
  // Per boundary piece, the largest over the accepted moves, ascending edge ids.
  std::vector<PieceResidual> pieceResiduals;
};

// Moves mesh from t to t + dt in field; see the file comment.
AdvectionResult advect(CurvedMesh& mesh, const VelocityField& field, double t, double dt,
  const AdvectionOptions& options = AdvectionOptions());

// The same from `from` into `to`, which ends as `mesh` above would (on failure, the last
// valid sub-step's mesh, `from` itself when there is none); `from` is left as it is. The
// first sub-step reads `from` directly: a caller that must keep the mesh before the step
// (a simulation that keeps its state when a step fails) needs no copy of it.
// `to` may be `from`.
AdvectionResult advect(const CurvedMesh& from, CurvedMesh& to, const VelocityField& field,
  double t, double dt, const AdvectionOptions& options = AdvectionOptions());

// What advect keeps from one advection of a moving mesh to the next:
// - the refit factorisations of its boundary curves (ControlPointFitter): a curve refitted
//   at the knots and sample parameters of its last refit reuses its factorisation, with
//   the same result bit for bit;
// - the memory of its batch of points (at 1e6 triangles, tens of MB, which fresh pages
//   would fault in again every step).
// Any mesh may be advected with any cache (a curve whose knots changed gets a new
// fitter); one object is used by one thread at a time.
class AdvectionCache
{
public:
  // The fitter of the index-th curve (in advection's order: loop by loop, curve by curve)
  // for its spline and sample parameters.
  const ControlPointFitter& fitterFor(
    std::size_t index, const QuadraticBSpline& spline, const std::vector<double>& parameters);
  // The points of a sub-step, and their advected positions (contents stale between uses).
  PointList& points() { return this->Points; }
  PointList& positions() { return this->Positions; }
  // Gives that memory back (the fitters stay).
  void releasePoints();

private:
  std::vector<std::optional<ControlPointFitter>> Fitters;
  PointList Points;
  PointList Positions;
};

// advect(from, to, ...) with the caller's cache, kept between its steps.
AdvectionResult advect(const CurvedMesh& from, CurvedMesh& to, const VelocityField& field,
  double t, double dt, const AdvectionOptions& options, AdvectionCache& cache);

} // namespace bezmesh

#endif
