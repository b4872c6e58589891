// SPDX-License-Identifier: BSD-3-Clause
// Knot sliding on the mesh's boundary curves and secant-length snapping at corners (paper
// section 7, Figure 14).
//
// A boundary vertex that is an interior knot of its curve (Geometry/QuadraticBSpline.h:
// piece i runs from knot point q_i to q_{i+1}, q_i on the de Boor leg d_{mid(i)-1}
// d_{mid(i)}) can move along that leg by changing its knot u_i alone: the de Boor points
// (the tagged edges' control points) stay, q_{i-1}, q_i and q_{i+1} slide along their own
// legs, and the curve stays C1, with a small local change of shape. slideBoundaryKnot does
// this on the mesh: it rebuilds the curve (CurvedMesh::boundaryCurve), slides the knot
// (QuadraticBSpline::slideKnot), puts the three vertices on the new knot points and updates
// the knots in the vertex and edge tags.
//
// Secant-length snapping: corner lopping (Operations/Refinement.h) makes the triangle at a
// small input angle isosceles, with equal secants (chords) of the two boundary pieces at
// the corner. The flow spoils that. snapCornerSecants restores it by knot sliding instead
// of refining at every step: the knot at the far end of the longer piece slides until its
// chord from the corner is as long as the shorter one. When no point of its leg lies at
// that distance from the corner (or that knot is itself a corner), nothing changes and the
// result is Degenerate: the caller falls back to refinement, as the paper says.
//
// Like every mesh operation, both certify every triangle they change (exact orient2d of
// the logical triangle, certifyValidity of the curved one, with the mesh's validity
// options) and refuse otherwise, leaving the mesh bit for bit unchanged. With
// restoreDelaunay (the default), Lawson flips seeded by the edges around the moved vertices
// follow, so the logical mesh stays Delaunay (each flip certified by the mesh).
//
// Point fields (Operations/FieldTransfer.h) are not carried: the moved vertices and flips
// are not reported to a NodeFields. Callers with fields turn restoreDelaunay off and
// transfer the change themselves (transferMeshChange).
#ifndef bezmesh_KnotSliding_h
#define bezmesh_KnotSliding_h

#include "Geometry/Point.h"
#include "Mesh/CurvedMesh.h"
#include "Status.h"

#include <array>

namespace bezmesh
{

struct KnotSlideOptions
{
  // After a done slide: Lawson flips seeded by the edges around the moved vertices.
  bool restoreDelaunay = true;
};

struct KnotSlideResult
{
  // Ok when done (or nothing to do); Degenerate / BudgetExhausted with a message when
  // refused, the mesh then unchanged.
  Status status;
  Refusal refusal = Refusal::None;
  bool done() const { return this->refusal == Refusal::None; }
  bool slid = false; // a knot moved (false also for snapCornerSecants with equal secants)

  // The slid knot: the vertex, its curve and its index in that curve's knots.
  VertexId vertex = NoId;
  int loop = -1;
  int curve = -1;
  int knot = -1;
  double oldParameter = 0.0;
  double newParameter = 0.0;
  // The vertices at knots knot-1, knot, knot+1 (NoId for the fixed ends of an open
  // curve) and how far each moved.
  std::array<VertexId, 3> moved{ { NoId, NoId, NoId } };
  std::array<double, 3> displacement{ { 0.0, 0.0, 0.0 } };
  double maxDisplacement = 0.0;
  int triangleCount = 0; // triangles certified
  int flips = 0;         // restoreDelaunay's

  // snapCornerSecants only: the secants |x - corner| and |y - corner| of the two pieces
  // at the corner before and after (x on the curve starting at the corner, y on the one
  // ending there).
  std::array<double, 2> secantsBefore{ { 0.0, 0.0 } };
  std::array<double, 2> secantsAfter{ { 0.0, 0.0 } };
};

// Slides the knot of boundary vertex v to newParameter (see the file comment). v must be
// an interior knot of its curve: for an open curve not its first or last knot (those are
// corners), for a closed curve any knot, including the seam, whose knot is the vertex tag's
// `parameter` (u_0; the last knot u_n = u_0 + period moves with it). newParameter must lie
// strictly between the neighbouring knots (for the seam of a closed curve: between
// u_{n-1} - period and u_1). Throws InputError for a dead or interior vertex, a corner or
// curve end, a tag that does not match its curve, or a non-finite or out-of-range
// parameter. Refused (mesh unchanged): a changed triangle not certified valid, or not
// counter-clockwise; Degenerate when rounding leaves the knot on a neighbour.
KnotSlideResult slideBoundaryKnot(CurvedMesh& mesh, VertexId v, double newParameter,
  const KnotSlideOptions& options = KnotSlideOptions());

// Secant-length snapping at a corner (see the file comment): with x the far vertex of the
// piece starting at the corner and y that of the piece ending there, the knot of the
// farther of x and y slides (slideBoundaryKnot) so that its distance from the corner equals
// the other's. Equal secants already: Ok and nothing done (slid false). Degenerate (mesh
// unchanged, caller refines): that vertex is a corner too, or no point of its de Boor leg
// strictly inside it lies at that distance from the corner. Refusals as in
// slideBoundaryKnot. Throws InputError unless `corner` is an alive corner vertex.
KnotSlideResult snapCornerSecants(CurvedMesh& mesh, VertexId corner,
  const KnotSlideOptions& options = KnotSlideOptions());

// The hook for the maintenance pass: snapCornerSecants at every corner with an incident
// triangle whose logical angle at the corner is below minAngle (radians) and whose two
// secants differ by more than 1% of the longer one. Returns how many knots slid; corners
// where snapping is refused or impossible are left to refinement. Throws InputError unless
// 0 < minAngle < pi.
int snapSkinnyCorners(CurvedMesh& mesh, double minAngle,
  const KnotSlideOptions& options = KnotSlideOptions());

// The relative difference |a - b| / max(a, b) above which snapSkinnyCorners snaps.
constexpr double SecantSnapTolerance = 0.01;

} // namespace bezmesh

#endif
