// SPDX-License-Identifier: BSD-3-Clause
// Mesh maintenance between the steps of a simulation (paper sections 5.2, 6, 7 and 8), on
// the CurvedMesh itself: the mesh is repaired where the flow spoiled it, never rebuilt.
//
// maintainMesh runs, in this order:
// 1. Flips (5.2.2): Lawson flips of the logical mesh until every flippable edge is locally
//    Delaunay (exact incircle). Each flip is the curved flip of CurvedMesh::flipEdge (the
//    logical edge and the four control-net edges), certified: first with the new edge
//    straight, then keeping the old control point, and when both are refused, once more
//    straight after the quad's curved interior sides were straightened (each move
//    certified; a side that cannot be straightened alone is tried again after the other
//    sides of the triangle across it); flips still refused are counted and left.
// 2. Smoothing (5.2.4, 6): every interior edge whose star is badly curved
//    (edgeNeedsSmoothing: max |det J / (2 A) - 1| above the threshold) gets its control
//    point smoothed (smoothEdge: NLopt minimax, patch-local, certified); when a triangle
//    of the star is still near inversion (certified det J below 5% of its straight value)
//    the edge is straightened instead, if that is certified (counted in straightenings).
// 3. Refinement (5.2.1, 7), Ruppert style on the logical mesh (the loop of
//    Operations/DelaunayRefinement.h, which the triangulator runs too), with the curved
//    elements split by de Casteljau:
//    Before them, a boundary vertex whose shorter piece is below 1/16 of its longer one
//    (the flow brought it next to another) loses its knot (within boundaryTolerance / 2)
//    when the merged piece would not be split again, as coarsening's candidates below.
//    a. a boundary piece is split by knot insertion at the middle of its knot interval
//       (the curve does not change; its marker becomes the new vertex) when the last
//       advection's refit residual per distance travelled there is above
//       boundaryTolerance (refitResiduals; once per 8 times above it, at most
//       maxTrackingHalvings times), when it turns more than maxBoundaryTurn, is longer
//       than the size bound, or is encroached: the vertex opposite it lies in its
//       protective lens (the diametral disk of its chord, or its control triangle);
//    b. a triangle whose smallest logical angle is below minAngle, or whose longest edge
//       is above the size bound, gets its logical circumcentre, unless that point lies
//       beyond a boundary piece (a straight walk from the triangle meets the piece first)
//       or in a piece's lens: that piece is split instead. The circumcentre is located in
//       the curved mesh (Mesh/PointLocation.h) and inserted by insertAtCoordinates (on an
//       interior edge: splitEdgeAtPoint); Lawson flips seeded by the new triangles follow.
//       A point nearer than half the triangle's shortest edge to a vertex of its host or
//       the host's neighbours is not inserted (the mesh is not Delaunay there, and the
//       new triangles would be thinner). When the circumcentre is refused, the points
//       halfway and a quarter of the way from the triangle's centroid to it are tried
//       (inside its circumcircle, so that they destroy it too), and last a boundary piece
//       of the triangle is split. A triangle with an angle above 90 degrees whose long
//       edge cannot be flipped (its circumcentre lies beyond that edge) loses its apex
//       instead, when that is an interior vertex.
//       Small input angles (section 7): a triangle whose small angle lies between two
//       boundary pieces meeting at a corner gets secant-length snapping, once per corner
//       and call (Operations/KnotSliding.h: the far knot of the longer piece slides along
//       its de Boor leg until both secants are equal), and is otherwise left alone
//       (counted in skippedInputAngle); at a vertex that is not a corner, the longer of
//       the two pieces is split instead.
//    A triangle for which all of these are refused is counted, and not tried again in
//    this call.
// Every operation certifies the triangles it creates and is refused otherwise, so the mesh
// stays valid; the budgets end the loops with BudgetExhausted (the mesh is then valid, the
// quality bound perhaps not reached).
//
// coarsenMesh: function-based coarsening (Operations/Coarsening.h), then maintainMesh to
// restore the angle bound. Its boundary candidates are the vertices whose removal leaves a
// piece that step 3 would not split again: chord at most half the size bound, turn at most
// half maxBoundaryTurn, and, given the last advection's refitResiduals, both pieces with a
// residual per displacement below boundaryTolerance / 16 (a removal doubles the piece; its
// residuals grow about 8 times). Each removal deviates from the old curve by at most
// boundaryTolerance / 2 (removals at one place add up over a run; the tracking's errors do
// not). With a size bound, vertices are spaced at most maxSize / 2 apart: a mesh at its
// bound (edges up to maxSize) loses only vertices nearer than that to a kept one, where it
// is denser than the bound needs, and not vertices that refinement would put back in the
// same call.
//
// Fields: when `fields` is given, every operation carries the point fields through by
// interpolation in the old curved elements (Operations/FieldTransfer.h).
#ifndef bezmesh_Maintenance_h
#define bezmesh_Maintenance_h

#include "Mesh/CurvedMesh.h"
#include "Operations/Coarsening.h"
#include "Operations/Smoothing.h"
#include "Status.h"

#include <array>
#include <vector>

namespace bezmesh
{

class NodeFields;

struct MaintenanceSettings
{
  // Smallest logical angle wanted (radians), the paper's 0.45. In (0, 0.6]; see
  // Refinement.h's maxTerminatingMinAngle.
  double minAngle = 0.45;
  // Longest logical edge allowed; 0 means no size bound. >= 0.
  double maxSize = 0.0;
  // Largest angle between a boundary piece's chord and its end tangents (radians), as in
  // the triangulator. In (0, pi/4].
  double maxBoundaryTurn = 0.25;
  // The boundary tolerance. It bounds what tracking adds to the boundary's error, per
  // distance travelled (step 3a splits a piece whose last refit residual is above it
  // times the distance its check points moved), and every boundary change of coarsenMesh,
  // relative to each curve's size (curveSize: the diagonal of its de Boor points' box:
  // the largest deviation of a knot removal). 0: no splits for tracking, and coarsening
  // keeps every boundary vertex. Finite and >= 0.
  double boundaryTolerance = 1e-6;
  bool flip = true;   // step 1
  bool smooth = true; // step 2
  bool refine = true; // step 3
  SmoothingOptions smoothing;
  // Budgets of one call: flips (step 1 and the flips after insertions) and inserted
  // vertices (circumcentres and boundary splits). >= 0.
  long maxFlips = 1000000;
  long maxInsertions = 100000;
  // Used by coarsenMesh.
  CoarseningOptions coarsening;
};

// The refit residual of one boundary piece in one advection (Simulation/Advection.h): the
// largest distance of its check points' exact images from the refitted curve, divided by
// the largest distance a check point of its curve moved (a ratio of lengths; 0 when the
// residual is rounding). A curve whose pieces keep it below tol over a motion gains at
// most tol times the distance its fastest point travelled. (The curve's, not the piece's
// own distance: near a stagnation point a piece barely moves, and its ratio would be
// that of a rounding-level residual to nothing.)
// The maintenance reuses the ids of what it removes, so a residual names its piece by its
// edge and that edge's two vertices in the advected mesh: it applies to an edge of the
// maintained mesh only while that edge is a boundary piece with the same two vertices.
struct PieceResidual
{
  EdgeId edge = NoId; // in the advected mesh (the ids of the mesh moved from)
  double residualPerDisplacement = 0.0;
  std::array<VertexId, 2> ends{ { NoId, NoId } }; // edge's vertices there
};
// The residual for edge e of mesh: the entry of refitResiduals (ascending edge ids) that
// names e with e's vertices, when e is a tagged boundary piece.
const PieceResidual* findPieceResidual(
  const std::vector<PieceResidual>& refitResiduals, const CurvedMesh& mesh, EdgeId e);

struct MaintenanceReport
{
  // Ok, or BudgetExhausted (mesh valid, bound perhaps not reached everywhere).
  Status status;
  long flips = 0;
  long refusedFlips = 0;     // non-Delaunay edges whose curved flip was not certified
  long smoothings = 0;       // control points moved
  long circumcentres = 0;    // vertices inserted inside the domain
  long boundarySplits = 0;   // knot insertions
  long refusedInsertions = 0; // skinny or large triangles left: no certified insertion found
  long skippedInputAngle = 0;
  long knotSlides = 0;       // secant-length snaps at corners (knot sliding)
  long straightenings = 0;   // quads straightened so that a refused flip could be retried,
                             // and edges straightened near inversion (step 2)
  long deletions = 0;        // interior and boundary vertices removed (coarsenMesh)
  long boundaryDeletions = 0;
  // Deletions coarsenMesh skipped: they would have left an angle below minAngle.
  long skippedDeletions = 0;
  long fieldNodesInterpolated = 0; // field values recomputed by interpolation

  // Adds the counts of other (status: the first failure wins).
  void add(const MaintenanceReport& other);
};

// Throws InputError for settings out of range.
void validateMaintenanceSettings(const MaintenanceSettings& settings);

// Flips, smoothing and refinement; see the file comment. refitResiduals: the last
// advection's (ascending edge ids of this mesh), for step 3a's tracking splits; none
// without them.
MaintenanceReport maintainMesh(CurvedMesh& mesh, const MaintenanceSettings& settings,
  NodeFields* fields = nullptr, const std::vector<PieceResidual>* refitResiduals = nullptr);

// Flips and smoothing only: the light repair between the sub-steps of one advection.
MaintenanceReport flipAndSmooth(
  CurvedMesh& mesh, const MaintenanceSettings& settings, NodeFields* fields = nullptr);

// Most halvings of one piece for tracking in one maintenance call.
constexpr int maxTrackingHalvings = 3;

// The coarsening options coarsenMesh uses: settings.coarsening, with maxSpacing =
// maxSize / 2 when there is a size bound and maxSpacing is not set (0), the boundary
// candidates above (boundaryTolerance 0 when settings.boundaryTolerance is 0) and
// boundaryDeletion.maxDeviation = settings.boundaryTolerance / 2.
CoarseningOptions coarseningWithinSizeBound(const MaintenanceSettings& settings,
  const std::vector<PieceResidual>* refitResiduals = nullptr);

// Coarsening (with coarseningWithinSizeBound's options), then maintainMesh.
// refitResiduals: the last advection's, as for maintainMesh (the ids of this mesh).
MaintenanceReport coarsenMesh(CurvedMesh& mesh, const MaintenanceSettings& settings,
  NodeFields* fields = nullptr, const std::vector<PieceResidual>* refitResiduals = nullptr);

// Smallest logical angle over the mesh (radians); 0 for an empty mesh.
double smallestLogicalAngle(const CurvedMesh& mesh);

} // namespace bezmesh

#endif
