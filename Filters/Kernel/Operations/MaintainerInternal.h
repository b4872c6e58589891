// SPDX-License-Identifier: BSD-3-Clause
// The maintenance pass of Operations/Maintenance.h, one class whose methods live in two
// sources by job: Operations/Maintenance.cxx (flips, smoothing and the entry points) and
// Operations/MaintenanceRefinement.cxx (refinement: boundary pieces, circumcentres,
// knots). Private to them: no other file includes this header.
#ifndef bezmesh_MaintainerInternal_h
#define bezmesh_MaintainerInternal_h

#include "Geometry/TriangleGeometry.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/DelaunayRefinement.h"
#include "Operations/FieldTransfer.h"
#include "Operations/Maintenance.h"

#include <array>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace maintenance
{

// Carries point fields through one local operation: the triangles it replaces are captured
// before, the nodes it creates or moves are interpolated in them after. Every operation
// that changes the mesh hands it the triangles it changed, so it also records them for
// the smoothing after refinement.
class FieldCarrier
{
public:
  FieldCarrier(const CurvedMesh& mesh, NodeFields* fields, MaintenanceReport& report)
    : Mesh(mesh)
    , Fields(fields)
    , Report(report)
  {
  }

  void capture(const std::vector<TriangleId>& before)
  {
    if (this->Fields)
    {
      this->Patch = captureFieldPatch(this->Mesh, *this->Fields, before);
    }
  }

  // From now on, transfer appends its triangles to *changed (none when nullptr).
  void recordChangesInto(std::vector<TriangleId>* changed) { this->Changed = changed; }

  void transfer(const std::vector<TriangleId>& after)
  {
    if (this->Changed)
    {
      this->Changed->insert(this->Changed->end(), after.begin(), after.end());
    }
    if (this->Fields && this->Patch)
    {
      const FieldTransferReport moved =
        transferFieldPatch(this->Mesh, *this->Fields, *this->Patch, after);
      this->Report.fieldNodesInterpolated += moved.nodesInterpolated + moved.nodesExtrapolated;
      this->Patch.reset();
    }
  }

private:
  const CurvedMesh& Mesh;
  NodeFields* Fields;
  MaintenanceReport& Report;
  std::optional<FieldPatch> Patch;
  std::vector<TriangleId>* Changed = nullptr;
};

// The most one knot removal may change the curve, relative to its size, for a boundary
// tolerance tol: half of it. The markers keep the tracking's errors from adding up from
// step to step, but removals at one place add up over the coarsenings and thinnings of a
// run; a smaller share keeps more knots, and more triangles along the boundary.
constexpr double removalDeviation(double tolerance)
{
  return tolerance / 2.0;
}

// A boundary vertex at a knot of one curve, not a corner: knot removal may take it.
bool isRemovableKnot(const MeshVertex& vertex);

// The rule coarsening and the per-step thinning share for removing boundary vertex v's
// knot: the merged piece stays well inside the splits' bounds (half the size bound, half
// the turn bound) and, with refitResiduals, both pieces' residuals are below the tracking
// tolerance divided by mergedResidualGrowth.
bool knotRemovalLeavesPieceUnsplit(const CurvedMesh& mesh, VertexId v, double sizeBound,
  double maxBoundaryTurn, double tolerance, const std::vector<PieceResidual>* refitResiduals);

// One maintenance pass over a mesh; the steps of the file comment of Maintenance.h.
class Maintainer
{
public:
  Maintainer(CurvedMesh& mesh, const MaintenanceSettings& settings, NodeFields* fields,
    const std::vector<PieceResidual>* refitResiduals = nullptr);

  MaintenanceReport Report;

  // Lawson flips from the seeds (every edge when empty); flipped triangles go to touched.
  void flipToDelaunay(std::vector<EdgeId> seeds, std::vector<TriangleId>* touched);

  // Smoothing of every edge whose star needs it, deciding each triangle once (it is in
  // three stars) and again only after a smoothing moved one of its control points.
  void smoothCurvedStars();

  // smoothCurvedStars again after refinement, visiting only the edges a whole pass could
  // smooth, in the same (ascending) order: the edges of the triangles refinement changed
  // (every operation hands them to the carrier) or the first pass did not find fine, then
  // those of triangles a smoothing here changes. A triangle the first pass found fine and
  // nothing changed since is still fine, so the result is the whole pass's.
  void smoothStarsChangedByRefinement();

  // Ruppert refinement on the logical mesh; see Maintenance.h, step 3.
  void refine();

  // Knot insertion where the last advection's refit residual per distance travelled is
  // above the tolerance; see Maintenance.h, step 3a.
  void splitForTracking();

  void refineUntilDone();

  // --- The curved mesh's side of refineDelaunay (Operations/DelaunayRefinement.h) ---------
  using Piece = EdgeId;

  bool keepGoing() const { return this->Report.status.isOk(); }

  std::optional<EdgeId> nextPiece();

  // A piece too short to split loses a knot instead (removeKnotOf).
  void refinePiece(EdgeId e);

  std::optional<TriangleId> nextTriangle();

  // Skinny or large, not given up in this call, and not dealt with otherwise: a small
  // angle between two boundary pieces (handledAsInputAngle) or a cap whose apex goes
  // (removedCapApex).
  bool needsCircumcentre(TriangleId t);

  Point2 circumcentre(TriangleId t) const;

  RefinementWalk<EdgeId> walkTowards(TriangleId t, const Point2& c) const;

  std::vector<EdgeId> encroachedPieces(TriangleId host, const Point2& c) const;

  void splitInstead(TriangleId t, const std::vector<EdgeId>& pieces);

  void noPlaceFor(TriangleId t) { this->giveUp(t); }

  // The circumcentre, else points towards it (insertTowards), else the paper's fallback: a
  // boundary piece of the triangle is split.
  void insertCircumcentre(TriangleId t, TriangleId host, const Point2& c);

  bool changedTopology() const;

private:
  enum Need : char
  {
    Unknown,
    No,
    Yes
  };

  bool triangleNeeds(TriangleId t);

  // Smooths e's control point when a triangle of its star needs it; true when it moved.
  bool smoothIfNeeded(EdgeId e);

  // Moves e's control point to its chord's midpoint, certified by the mesh; true when it
  // moved (the caller carries the fields).
  bool straightenEdge(EdgeId e);

  // Some triangle of the star has a certified det J lower bound below nearInversion times
  // its straight value (twice its logical area).
  bool nearlyInverted(const std::array<TriangleId, 2>& star) const;

  CurvedMesh& Mesh;
  const MaintenanceSettings& Settings;
  const std::vector<PieceResidual>* RefitResiduals;
  FieldCarrier Carrier;
  // Each triangle's last smoothing decision (with the mesh's validity options), and the
  // triangles refinement changed.
  SmoothingOptions NeedOptions;
  std::vector<char> Need;
  std::vector<TriangleId> Changed;
  std::deque<EdgeId> Pieces;
  std::deque<TriangleId> Triangles;
  std::set<std::array<VertexId, 3>> GivenUpTriangles;
  std::set<std::pair<VertexId, VertexId>> GivenUpPieces;
  std::set<VertexId> SnappedCorners;
  std::set<VertexId> Inserted; // by this call
  std::vector<Point2> Avoided; // where this call deleted a cap's apex it had inserted
  double ShortestPiece;
  int KnotRemovalsLeft = 0;
  double LocationEps;
  AngleLowerBound MinAngle;

  void exhausted(const std::string& what);

  // Edges whose control point is not the maintenance's to move: the domain's boundary,
  // and the boundary B-splines' de Boor points.
  bool hasFixedControlPoint(EdgeId e) const;

  // The curved flip, with the new edge straight first, then with the old control point;
  // when both are refused, the quad's curved interior sides are straightened (each move
  // certified) and the straight flip tried once more: a skinny triangle whose flip the
  // curvature forbids would otherwise stay, and keep attracting insertions.
  FlipResult flip(EdgeId e);

  // Moves the control points of the quad's interior sides to their chords' midpoints
  // (each move certified by the mesh); true when one moved. A side whose move is refused
  // (the triangle across it would not be certified) is tried again once the free sides of
  // that triangle are straightened: the flow bends chains of neighbouring interior edges
  // alike, and one of them alone cannot be straightened. The fields are carried.
  bool straightenSides(EdgeId e, const std::vector<TriangleId>& quad);

  double sizeBound() const;

  // The vertex opposite the piece lies in its lens. At a corner, the pieces of the two
  // curves encroach on each other whenever the input angle is small; splitting them for
  // it would never end (Ruppert's small-angle problem), so a boundary vertex opposite a
  // piece that ends at a corner does not count: secant snapping handles the corner.
  bool pieceEncroached(EdgeId e) const;

  bool pieceNeedsSplit(EdgeId e) const;

  bool insertionBudgetLeft();

  // Flips after a new vertex, then everything around it is looked at again.
  void afterNewVertex(VertexId v, const std::vector<TriangleId>& created);

  // Flips seeded by the edges of the changed triangles, then those triangles, the flipped
  // ones and `around` (and their boundary pieces) are looked at again.
  void afterChange(const std::vector<TriangleId>& changed, std::vector<TriangleId> around);

  // A boundary vertex whose shorter piece is below crowdedFraction of its longer one crowds
  // the curve (a converging flow brings boundary vertices together); its knot is removed
  // within the boundary tolerance when the merged piece would not be split again
  // (mergedPieceStaysUnsplit, as coarsening's candidates), at every maintenance, so that
  // no cluster of boundary vertices starts a refinement cascade between two coarsenings.
  void thinCrowdedKnots();

  // A piece shorter than the floor against cascades is not split.
  bool tooShortToSplit(EdgeId e) const;

  // A piece too short to split: its ends crowd, and one of its knots is removed instead
  // (knot removal within the boundary tolerance, Operations/BoundaryDeletion.h), at most
  // once per boundary piece the call started with. True when one was removed; the
  // triangles around are flipped and looked at again.
  bool removeKnotOf(EdgeId piece);

  // Removes v's knot from its curve (knot removal within removalDeviation of the boundary
  // tolerance, Operations/BoundaryDeletion.h) when isRemovableKnot; true when removed,
  // the triangles around repaired as removeAndRepair does.
  bool removeBoundaryKnot(VertexId v);

  // Removes v by `remove` (true when it did), the fields carried from v's star to the
  // triangles around its old neighbours, which are then flipped and looked at again.
  template <typename Remove>
  bool removeAndRepair(VertexId v, const Remove& remove);

  // Knot insertion at the middle of the piece's knot interval; the two halves when done.
  std::optional<std::array<EdgeId, 2>> splitPiece(EdgeId e);

  // The triangle stays below the bound in this call (counted as a refused insertion).
  void giveUp(TriangleId t);

  void requeue(TriangleId t);

  // A tagged boundary edge of t (its longest), or NoId.
  EdgeId boundaryPieceOf(TriangleId t) const;

  // When the circumcentre c of t cannot be inserted (a new element would not be certified,
  // typically where c falls near a curved edge of its host): points between t's centroid
  // and c, nearer t, inside t's circumcircle (the disc is convex), so that their insertion
  // and the flips after it destroy t too. True when one was inserted.
  bool insertTowards(TriangleId t, const Point2& c, double clearance);

  // A cap (an angle above capAngle) whose long edge Lawson's flips could not flip (the
  // curved flip was refused): no insertion removes it while that edge stays, so its apex is
  // deleted instead (deleteVertex, certified), when it is an interior vertex. An apex this
  // call inserted is deleted at most once there: no point is inserted again at its place
  // (insertAt), else insertion and deletion could take turns. True when deleted;
  // the triangles around are flipped and looked at again.
  bool removedCapApex(TriangleId t, const std::array<double, 3>& angles);

  // A skinny angle between two boundary pieces: the input's at a corner (left alone), else
  // a sharp bend of the curve, where the longer piece is split.
  bool handledAsInputAngle(TriangleId t, int apex);

  // Secant-length snapping (section 7) at a corner, once per call: equal secants make the
  // triangle at the corner isosceles, the best its input angle allows.
  bool snapCorner(VertexId corner);

  // Splits the piece for t (or, when too short, removes one of its knots) and visits t
  // again; gives t up when the piece is not a boundary piece or cannot be split.
  void splitPieceFor(TriangleId t, EdgeId piece);

  // Straight walk on the logical mesh from t's centroid to c: the triangle containing c,
  // or (blocking set, NoId returned) the first constraint edge in the way.
  TriangleId walkTowards(TriangleId t, const Point2& c, EdgeId& blocking) const;

  // A boundary piece on the border of c's Delaunay cavity whose lens holds c.
  EdgeId encroachedPieceAround(TriangleId host, const Point2& c) const;

  // No vertex of t or of its neighbours is nearer than `clearance` to c.
  bool clearOfVertices(const Point2& c, TriangleId t, double clearance) const;

  // Inserts c (a circumcentre, or insertTowards' point) in the curved mesh, located from
  // hint; false when refused, and when c lies nearer than `clearance` to a vertex of the
  // triangle it falls in or of that triangle's neighbours (clearOfVertices). In a Delaunay
  // mesh a circumcentre is at least its circumradius from every vertex; nearer, the mesh is
  // not Delaunay there (refused flips), and the new vertex would make triangles thinner
  // than the one it was meant to remove. straighten: when the split of the host is refused
  // (c in a bulge of a curved edge, where a sub-triangle's corners turn clockwise), the
  // host's interior edges are straightened (each move certified) and the insertion tried
  // once more.
  bool insertAt(const Point2& c, TriangleId hint, double clearance, bool straighten = true);
};

} // namespace maintenance
} // namespace bezmesh

#endif
