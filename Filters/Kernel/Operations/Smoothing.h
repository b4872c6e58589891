// SPDX-License-Identifier: BSD-3-Clause
// Control-point smoothing (paper sections 5.2.4 and 6): one interior edge's Bezier control
// point moves at a time, all other points stay fixed.
//
// The control point x of an edge belongs to the one or two curved triangles that share the
// edge (its star); nothing else depends on it, so the operation needs no mesh. In each
// triangle, with the moving point E on edge (C0, C1), the other control points E1 on
// (C1, C2) and E2 on (C2, C0), x is a corner of three control-net sub-triangles:
// (E, E2, C0), (E, C1, E1), (E, E1, E2). Their far sides E2->C0, C1->E1, E1->E2, over the
// star's triangles, close up into the star polygon of x in the control mesh (a hexagon for
// two triangles); its kernel is where all those sub-triangles are counter-clockwise.
//
// Phase 1, untangle (only when some triangle of the star is not certified valid): maximise
// the minimum of the det J Bezier coefficients of the star's triangles and of the incident
// sub-triangles' areas (all > 0 proves validity and puts x in the kernel). Each of these is
// an affine function of x (det J is a cross product of two derivatives that are both affine
// in x, and cross(x, x) = 0), so the minimum is concave: the paper's "no matter where it is
// initially located". The search stops as soon as certifyValidity says Valid for every
// triangle of the star; when no certified point is found that way, a second search drops
// the kernel areas (validity alone is the goal of this phase).
// Phase 2, improve (when valid): maximise the minimum of tau = 4 sqrt(3) A / (l1^2 + l2^2 +
// l3^2) over the incident sub-triangles, x kept in the kernel. {tau(x) >= c} is a disc for
// c > 0, so the minimum over the star is quasi-concave inside the kernel: its maximiser is
// unique, and every point of the segment from the old position to a better one is at least
// as good as the old one, which lets a candidate that fails certification be pulled back
// towards the old position without losing quality. A new position is accepted only when
// every triangle is certified valid, x lies in the kernel (exact orient2d) and the minimum
// tau increased: the star is never left worse.
//
// Both phases are minimax problems, solved in the auxiliary-variable form: maximise z
// subject to z <= q_i(x), with NLopt: LN_COBYLA to untangle, LD_SLSQP to improve (COBYLA
// as its fallback); Smoothing.cxx says why.
#ifndef bezmesh_Smoothing_h
#define bezmesh_Smoothing_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/Point.h"
#include "Mesh/CurvedMesh.h"
#include "Predicates/TriangleValidity.h"
#include "Status.h"

#include <vector>

namespace bezmesh
{

// The curved triangles (Bezier control points, VTK order) that share one edge, and which
// edge it is in each: slot s is edge (s, (s + 1) % 3), control point index 3 + s.
// A well-formed star has one or two triangles, as many slots, slots in 0..2, finite
// points, the same control point in every triangle, and for two triangles the edge
// traversed in opposite directions (as two consistently oriented neighbours have it).
struct ControlPointStar
{
  std::vector<QuadraticTriangle> triangles;
  std::vector<int> slots;

  // The shared control point (of triangles[0]). Precondition: a well-formed star.
  Point2 controlPoint() const;
  // Writes p into every triangle of the star. Throws InputError on a malformed star or a
  // non-finite p.
  void setControlPoint(const Point2& p);
};

// Throws InputError naming `where` when the star is malformed (see ControlPointStar).
void requireWellFormedStar(const ControlPointStar& star, const char* where);

struct SmoothingOptions
{
  // Budget of each validity certificate (certifyValidity). maxSubTriangles >= 1.
  SubdivisionOptions validity = SubdivisionOptions{ 1000, 0.0 };
  // Run phase 2 (quality) after the star is valid. When false, a valid star is left alone.
  bool improve = true;
  // Most objective evaluations per NLopt run (each phase runs NLopt at most twice). >= 1.
  int maxEvaluations = 400;
  // Convergence tolerance on the position, relative to the star's size. > 0.
  double positionTolerance = 1e-9;
  // Halvings of the step from the old position when a phase-2 candidate fails the checks.
  // >= 0.
  int maxBacktracks = 30;
  // needsSmoothing: curvature deviation max |det J / (2 A) - 1| above which a triangle is
  // badly curved. > 0.
  double curvatureThreshold = 0.5;
};

enum class SmoothingPhase
{
  Tangled,  // the star could not be made valid (status is not Ok)
  Valid,    // valid at the end (already, or untangled), no better position accepted
  Improved  // phase 2 accepted a position of higher minimum tau
};

struct SmoothingResult
{
  // Ok, or NotConverged when the star could not be untangled (position is then the old one).
  Status status;
  Point2 position = Point2::Zero(); // the control point to use (the old one unless moved)
  bool moved = false;
  SmoothingPhase phase = SmoothingPhase::Tangled;
  bool untangled = false;           // phase 1 ran and reached a certified valid position
  // Minimum tau over the control-net sub-triangles incident to the control point.
  double qualityBefore = 0.0;
  double qualityAfter = 0.0;
  bool validBefore = false;         // every triangle of the star certified valid
  bool validAfter = false;
  bool insideKernelBefore = false;  // every incident sub-triangle counter-clockwise (exact)
  bool insideKernelAfter = false;
  int nloptResult = 0;              // nlopt::result code of the last NLopt run (0: none ran)
  int evaluations = 0;              // objective evaluations, both phases
  int untangleEvaluations = 0;
  int improveEvaluations = 0;
};

// Smooths the star's control point (the star itself is not changed; write
// result.position back with setControlPoint when result.moved). Deterministic.
// Throws InputError on a malformed star or bad options.
SmoothingResult smoothControlPoint(
  const ControlPointStar& star, const SmoothingOptions& options = SmoothingOptions());

// Minimum tau over the control-net sub-triangles incident to the control point.
double starQuality(const ControlPointStar& star);
// Whether every incident sub-triangle is strictly counter-clockwise (exact orient2d): the
// control point lies in the open kernel of its star polygon.
bool insideStarKernel(const ControlPointStar& star);
// Whether every triangle of the star is certified valid.
bool starCertifiedValid(
  const ControlPointStar& star, const SubdivisionOptions& options = SubdivisionOptions());
// Largest certified curvature deviation max |det J / (2 A) - 1| over the star's triangles
// (infinity when a triangle has non-positive area).
double starCurvatureDeviation(const ControlPointStar& star);

// The quality trigger of section 5.2.4: true when some triangle of the star is not
// certified valid or its curvature deviation exceeds options.curvatureThreshold.
bool needsSmoothing(
  const ControlPointStar& star, const SmoothingOptions& options = SmoothingOptions());

// --- Mesh level -------------------------------------------------------------------------
// The star of interior edge e: triangles[0] is the edge's left triangle (it runs through
// the edge as vertices[0] -> vertices[1]), triangles[1] its right one. Throws InputError
// for a dead edge, and for an edge whose control point never moves: an edge with one
// triangle (the domain's boundary) or a tagged boundary edge (its control point is a de
// Boor point of a boundary B-spline, also where triangles lie on both sides).
ControlPointStar edgeStar(const CurvedMesh& mesh, EdgeId e);

// Smooths the control point of interior edge e (see smoothControlPoint), certifying with
// the mesh's own budget (mesh.validityOptions() replaces options.validity), and writes it
// back (moveEdgeControlPoint, which certifies again) only when the result moved. Should
// the mesh refuse, nothing changes and the refusal's status is returned with moved ==
// false and the "after" fields equal to the "before" ones. Throws as edgeStar does.
SmoothingResult smoothEdge(
  CurvedMesh& mesh, EdgeId e, const SmoothingOptions& options = SmoothingOptions());

// The per-triangle part of needsSmoothing: t is not certified valid (with `validity`) or
// its curvature deviation exceeds curvatureThreshold. needsSmoothing(star) is true exactly
// when this is true for some triangle of the star, so a sweep over many stars can decide
// each triangle once.
bool triangleNeedsSmoothing(const QuadraticTriangle& t, const SmoothingOptions& options);

// needsSmoothing for the star of interior edge e (the mesh's validity budget).
bool edgeNeedsSmoothing(
  const CurvedMesh& mesh, EdgeId e, const SmoothingOptions& options = SmoothingOptions());

} // namespace bezmesh

#endif
