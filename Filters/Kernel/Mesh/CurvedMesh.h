// SPDX-License-Identifier: BSD-3-Clause
// A mesh of quadratic Bezier triangles in the plane (paper sections 4.3, 5.1 and 5.2).
//
// Topology: triangle adjacency with separate edge records, as in Shewchuk's Triangle and
// CGAL's triangulation data structure. Each triangle knows its three vertices, its three
// edges and its three neighbours, so a flip and a step of a walk are O(1) and touch two
// triangles only. The paper's cell-tuple structure would also represent self-loops and
// multiple edges between two vertices; a mesh never needs them (every boundary curve has
// at least three pieces), and a half-edge structure would double the records to walk for
// the same answers. Edges are records of their own because an edge carries data shared by
// its two triangles: its Bezier control point, and on the boundary its B-spline tag. An
// edge map from vertex pairs to edges gives edgeBetween in O(1), also while a triangulator
// builds the mesh triangle by triangle.
//
// Ids: VertexId, EdgeId and TriangleId are stable int32 indices; removed records are
// marked dead and their ids reused by later additions (free lists). Ids change only when
// compact() is called, which returns the old -> new maps. Operations that replace a
// triangle by several keep the old id for one of the new ones (documented per operation).
//
// Conventions:
// - Triangle t: vertices v[0], v[1], v[2] counter-clockwise (logical triangle positive by
//   exact orient2d); edges e[i] joins v[i] and v[(i + 1) % 3], so its control point is
//   node 3 + i of the VTK_QUADRATIC_TRIANGLE (Bezier) control points; n[i] is the neighbour
//   across e[i], NoId when e[i] is on the outside of the meshed domain.
// - Edge: vertices[0] -> vertices[1] with triangles[0] on its left (the triangle that runs
//   through it in that direction) and triangles[1] on its right, either NoId on the outside.
//   A tagged boundary edge runs in its curve's direction: vertices[0] is where its piece
//   starts (knot startParameter), vertices[1] where it ends (endParameter).
// - Constraint edges (every edge with a single triangle, every tagged boundary edge, and
//   edges marked by setConstraint) are never flipped.
//
// The three levels of the paper are views: bezierTriangle(t) (six control points, VTK
// order), logicalTriangle(t) (the three corners) and controlNet(t) (four straight
// triangles). The boundary description (Geometry/BoundaryLoop.h) is stored implicitly in
// the tagged edges: boundaryCurve(loop, curve) rebuilds the quadratic B-spline exactly,
// de Boor points = edge control points, knots = the edges' stored parameters.
//
// Invariant: no operation leaves the mesh worse. Every operation that changes geometry
// certifies the triangles it would create (certifyValidity) and refuses, leaving the mesh
// unchanged, when one of them is not certified Valid (Invalid or Undecided). The unchecked
// building blocks (addTriangle, setEdgeControlPoint, checkpoints, refilling a mesh in its
// own storage, ...) are reached only through CurvedMeshBuilder (Mesh/CurvedMeshBuilder.h),
// which construction code uses; isValid() checks everything afterwards.
//
// Misuse (a dead or out-of-range id, NaN coordinates, a parameter outside its range)
// throws InputError; a refusal on well-formed input is reported in the result.
//
// The class is implemented in one file per job: Mesh/CurvedMesh.cxx (records, adjacency,
// views), Mesh/CurvedMeshBuild.cxx (construction, copies, renumbering, side by side, the
// building blocks), Mesh/CurvedMeshBoundary.cxx (boundary tags and curves),
// Mesh/CurvedMeshOperations.cxx (certified operations, checkpoints) and
// Mesh/CurvedMeshCheck.cxx (checks); Mesh/CurvedMeshInternal.h holds their shared helpers.
// Mesh/CurvedMeshBuilder.h is the interface of the building blocks.
#ifndef bezmesh_CurvedMesh_h
#define bezmesh_CurvedMesh_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/BoundaryLoop.h"
#include "Geometry/Point.h"
#include "Geometry/QuadraticBSpline.h"
#include "Mesh/EdgeTable.h"
#include "Mesh/LargePages.h"
#include "Mesh/MeshIds.h"
#include "Parallel.h"
#include "Predicates/TriangleValidity.h"
#include "Status.h"

#include <array>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace bezmesh
{

// The largest loop id a mesh accepts. Tables per loop (a mesh's curves, the statistics of
// its objects) are indexed by loop id, so an id sizes them; loops are numbered from 0 (a
// process of a parallel run holds some of them), and an id past this is refused as input.
constexpr int MaxLoopId = (1 << 20) - 1;

// Where a vertex sits on the boundary. Interior vertices have loop == -1.
// curve/parameter: the curve of `loop` that contains the vertex, or starts at it, and the
// vertex's knot there. At the end of a curve (a corner, or the seam of a closed curve,
// where u_n = u_0 + period), endingCurve/endingParameter name the curve that ends here and
// its last knot; elsewhere endingCurve == -1.
struct VertexBoundaryTag
{
  int loop = -1;
  int curve = -1;
  double parameter = std::numeric_limits<double>::quiet_NaN();
  int endingCurve = -1;
  double endingParameter = std::numeric_limits<double>::quiet_NaN();

  bool isBoundary() const { return this->loop >= 0; }
};

// One Bezier piece of a boundary B-spline. Untagged boundary edges have loop == -1.
struct EdgeBoundaryTag
{
  int loop = -1;
  int curve = -1;  // index in the loop's curves
  int piece = -1;  // index of the piece in its curve, in curve order
  double startParameter = std::numeric_limits<double>::quiet_NaN(); // knot at vertices[0]
  double endParameter = std::numeric_limits<double>::quiet_NaN();   // knot at vertices[1]

  bool isTagged() const { return this->loop >= 0; }
};

struct MeshVertex
{
  Point2 position = Point2::Zero();
  TriangleId triangle = NoId; // one incident triangle; NoId for an isolated vertex
  VertexBoundaryTag boundary;
  bool corner = false; // where two open curves of a loop meet
  bool alive = false;
};

struct MeshEdge
{
  std::array<VertexId, 2> vertices{ { NoId, NoId } };
  std::array<TriangleId, 2> triangles{ { NoId, NoId } }; // left, right of vertices[0] -> [1]
  Point2 controlPoint = Point2::Zero();
  EdgeBoundaryTag boundary;
  bool constraint = false; // set for boundary edges and by setConstraint
  bool alive = false;
};

struct MeshTriangle
{
  std::array<VertexId, 3> v{ { NoId, NoId, NoId } };
  std::array<EdgeId, 3> e{ { NoId, NoId, NoId } };
  std::array<TriangleId, 3> n{ { NoId, NoId, NoId } };
  int objectId = 0;
  bool alive = false;
};

// Input of CurvedMesh::fromTriangles.
struct MeshInput
{
  PointList vertices;
  std::vector<std::array<VertexId, 3>> triangles; // counter-clockwise
  // Per triangle, the Bezier control points of its edges (v0,v1), (v1,v2), (v2,v0), i.e.
  // VTK nodes 3, 4, 5. A shared edge must get the same point from both triangles.
  std::vector<std::array<Point2, 3>> edgeControlPoints;
  // Optional (empty, or one per vertex): boundary tags and corner flags.
  std::vector<VertexBoundaryTag> vertexBoundary;
  std::vector<char> corners;
  // Optional (empty, or one per triangle).
  std::vector<int> objectIds;
};

// Why an operation did not happen (the mesh is then unchanged).
enum class Refusal
{
  None,             // done
  Constraint,       // a boundary or constraint edge may not be flipped
  NotConvex,        // the logical quadrilateral of a flip is not strictly convex
  InvalidElement,   // a triangle to be created is certified Invalid
  UndecidedElement, // a triangle to be created could not be certified within the budget
  OnEdge,           // insertInTriangle: the point lies on an edge or vertex of t
  Outside,          // insertInTriangle: the point is not in the curved triangle
  NotConverged,     // insertInTriangle: the inversion B(xi) = p failed
  Degenerate        // splitEdge: the split point or knot coincides with an end after rounding
};
const char* refusalName(Refusal refusal);

enum class FlipPolicy
{
  KeepControlPoint, // the old edge's control point becomes the new edge's (paper 5.2.2)
  Straighten        // the new edge's control point is its chord's midpoint
};

struct FlipResult
{
  Status status; // Ok when done; Degenerate with a message when refused
  Refusal refusal = Refusal::None;
  bool done() const { return this->refusal == Refusal::None; }
  // After a flip of edge e (id kept) joining the two opposite vertices: the two
  // triangles (ids kept), triangles[0] is the one left of the new edge's vertices[0] -> [1].
  EdgeId edge = NoId;
  std::array<TriangleId, 2> triangles{ { NoId, NoId } };
};

struct InsertResult
{
  Status status;
  Refusal refusal = Refusal::None;
  bool done() const { return this->refusal == Refusal::None; }
  VertexId vertex = NoId;
  Point2 position = Point2::Zero(); // B(coords), the new vertex (p up to inversion residual)
  Barycentric coords;               // of the point in the old triangle
  // The three new triangles (p, v1, v2), (v0, p, v2), (v0, v1, p) of the old one (v0, v1,
  // v2); triangles[0] keeps the old id.
  std::array<TriangleId, 3> triangles{ { NoId, NoId, NoId } };
};

struct SplitEdgeResult
{
  Status status;
  Refusal refusal = Refusal::None;
  bool done() const { return this->refusal == Refusal::None; }
  VertexId vertex = NoId;
  // halves[0] joins the old vertices[0] to the new vertex (keeps the old id), halves[1]
  // the new vertex to the old vertices[1]. For a boundary edge both keep its direction.
  std::array<EdgeId, 2> halves{ { NoId, NoId } };
  // Up to four triangles around the new vertex (NoId where the edge had no triangle);
  // [0], [1] come from the left triangle, [2], [3] from the right; [0] and [2] keep the
  // old ids.
  std::array<TriangleId, 4> triangles{ { NoId, NoId, NoId, NoId } };
};

struct MoveResult
{
  Status status;
  Refusal refusal = Refusal::None;
  bool done() const { return this->refusal == Refusal::None; }
};

struct DelaunayOptions
{
  // Edges to start from; empty means every edge of the mesh.
  std::vector<EdgeId> seeds;
  // Most flips before the loop stops (BudgetExhausted). Must be >= 0.
  int maxFlips = 1000000;
  FlipPolicy policy = FlipPolicy::Straighten;
};

struct DelaunayResult
{
  Status status; // Ok, or BudgetExhausted when maxFlips was reached
  int flips = 0;
  int skippedInvalid = 0;   // failing edges whose flip would create a non-valid element
  int skippedNotConvex = 0; // failing edges whose quad is not strictly convex (degenerate)
};

struct MeshCheckOptions
{
  bool checkTopology = true;
  bool checkValidity = true;  // certifyValidity of every triangle
  bool checkBoundary = true;  // tagged edges form valid C1 B-splines
  bool checkDelaunay = true;  // logical Delaunay wherever a flip is allowed
  // Relative tolerance (times the curve's control-polygon extent) for the C1 condition
  // and the knot points of rebuilt curves.
  double boundaryTolerance = 1e-10;
};

struct MeshCheckReport
{
  bool valid = true;
  int topologyErrors = 0;
  int invalidTriangles = 0;   // certified Invalid
  int undecidedTriangles = 0; // not certified within the budget
  int boundaryErrors = 0;
  int nonDelaunayEdges = 0;   // failing incircle although a flip would be allowed
  // The smallest det J lower bound of the certificates the validity check computed
  // (infinity when it certified no triangle).
  double minJacobianLowerBound = std::numeric_limits<double>::infinity();
  std::vector<std::string> messages; // the first failures found (at most 50)
};

// Old -> new ids after compact(); NoId for dead records.
struct CompactionMaps
{
  std::vector<VertexId> vertices;
  std::vector<EdgeId> edges;
  std::vector<TriangleId> triangles;
};

class CurvedMesh
{
public:
  CurvedMesh() = default;

  // Builds a mesh from triangles with one control point per triangle edge (see MeshInput).
  // Adjacency comes from an edge map; edges with one triangle are boundary edges, and
  // constraints. Boundary edges between two vertices tagged on the same loop get their
  // edge tags (curve, piece, knots, direction) from the vertex tags, pieces numbered along
  // each curve; others are untagged (loop = -1). Throws InputError: mismatched sizes, ids
  // out of range, repeated vertices in a triangle, non-finite coordinates, an edge used by
  // more than two triangles or twice in the same direction (inconsistent orientation), a
  // clockwise or flat logical triangle, shared control points that differ, or vertex tags
  // from which a boundary edge's piece cannot be determined.
  static CurvedMesh fromTriangles(const MeshInput& input);
  // Meshes side by side as one, their records copied with ids offset (the vertices,
  // edges and triangles of parts[0], then of parts[1], ...) and loop l of parts[p]
  // becoming loop loops[p][l]; the validity options of parts[0]. For parts as
  // fromTriangles builds them (canonicalMesh's, say) with their loops renumbered apart,
  // this is fromTriangles of their inputs joined in order (appendMeshInput), record for
  // record, at the cost of a copy. Throws InputError for a part with dead records, sizes
  // that differ, or a loop that loops[p] does not map.
  static CurvedMesh sideBySide(
    const std::vector<const CurvedMesh*>& parts, const std::vector<std::vector<int>>& loops);
  // --- Counts, ids, records ------------------------------------------------------------
  int vertexCount() const { return this->AliveVertices; }
  int edgeCount() const { return this->AliveEdges; }
  int triangleCount() const { return this->AliveTriangles; }
  // Ids lie in [0, end); some may be dead.
  std::int32_t vertexIdEnd() const { return static_cast<std::int32_t>(this->Vertices.size()); }
  std::int32_t edgeIdEnd() const { return static_cast<std::int32_t>(this->Edges.size()); }
  std::int32_t triangleIdEnd() const { return static_cast<std::int32_t>(this->Triangles.size()); }
  bool isVertexAlive(VertexId v) const;
  bool isEdgeAlive(EdgeId e) const;
  bool isTriangleAlive(TriangleId t) const;
  // Alive ids, ascending.
  std::vector<VertexId> vertexIds() const;
  std::vector<EdgeId> edgeIds() const;
  std::vector<TriangleId> triangleIds() const;

  // Records; throw InputError for a dead or out-of-range id.
  const MeshVertex& vertex(VertexId v) const;
  const MeshEdge& edge(EdgeId e) const;
  const MeshTriangle& triangle(TriangleId t) const;
  const Point2& position(VertexId v) const { return this->vertex(v).position; }
  const Point2& controlPoint(EdgeId e) const { return this->edge(e).controlPoint; }

  // --- Adjacency ------------------------------------------------------------------------
  // The edge joining a and b (either order), NoId if none. O(1).
  EdgeId edgeBetween(VertexId a, VertexId b) const;
  // Slot i with triangle(t).e[i] == e, or -1.
  int edgeSlot(TriangleId t, EdgeId e) const;
  // Slot i with triangle(t).v[i] == v, or -1.
  int vertexSlot(TriangleId t, VertexId v) const;
  // The vertex of t opposite its edge slot i: v[(i + 2) % 3].
  VertexId oppositeVertex(TriangleId t, int slot) const;
  // Triangles around v, counter-clockwise; for a vertex on the domain's boundary the fan
  // starts at the triangle after the outside. Requires a manifold star (one fan).
  std::vector<TriangleId> trianglesAround(VertexId v) const;
  // Neighbouring vertices and edges in the same order (for a boundary vertex one more
  // vertex/edge than triangles).
  std::vector<VertexId> verticesAround(VertexId v) const;
  std::vector<EdgeId> edgesAround(VertexId v) const;
  // One triangle: a boundary of the domain. Constraint: never flipped.
  bool isBoundaryEdge(EdgeId e) const;
  bool isConstraint(EdgeId e) const;

  // --- The paper's three levels ---------------------------------------------------------
  // Six Bezier control points, VTK order (corners v0, v1, v2, then e0, e1, e2).
  QuadraticTriangle bezierTriangle(TriangleId t) const;
  // The same as VTK_QUADRATIC_TRIANGLE nodes (mid-edge nodes on the curves).
  QuadraticTriangle lagrangeNodes(TriangleId t) const;
  std::array<Point2, 3> logicalTriangle(TriangleId t) const;
  // (P0, P3, P5), (P3, P1, P4), (P5, P4, P2), (P3, P4, P5), each counter-clockwise for a
  // valid element.
  std::array<std::array<Point2, 3>, 4> controlNet(TriangleId t) const;
  // The edge as a quadratic Bezier curve from vertices[0] to vertices[1].
  BezierCurve edgeCurve(EdgeId e) const;
  ValidityCertificate certify(TriangleId t) const;
  // certify(t).validity == Valid, without building the certificate (isCertifiedValid of
  // Predicates/TriangleValidity.h).
  bool isCertifiedValid(TriangleId t) const;
  // certify(t)'s validity and lowerBound, decided the same way (certifiedLowerBound).
  ValidityBound certifiedLowerBound(TriangleId t) const;
  double area(TriangleId t) const; // of the curved triangle (signedArea)
  double totalArea() const;

  // --- Boundary -------------------------------------------------------------------------
  // Loops are numbered 0..loopCount()-1 by their tags; curveCount(loop) = 1 + the highest
  // curve index tagged on that loop.
  int loopCount() const;
  int curveCount(int loop) const;
  // Tagged edges of one curve in curve order (ascending piece). Throws InputError if none.
  std::vector<EdgeId> boundaryEdges(int loop, int curve) const;
  // The same found by walking along the curve from its edges at v, one vertex star per
  // piece instead of a pass over the mesh: the whole curve whenever its tags form one
  // chain (as check() requires). Throws InputError if no edge at v is tagged with the curve.
  std::vector<EdgeId> boundaryEdgesThrough(VertexId v, int loop, int curve) const;
  // Rebuilt exactly from the edges: closed when the curve ends where it starts at a
  // vertex that is not a corner, open otherwise. Throws InputError if the tags do not form
  // a chain (gaps, repeated pieces) or give fewer than 3 de Boor points.
  QuadraticBSpline boundaryCurve(int loop, int curve) const;
  // The same from the curve's edges as boundaryEdges gives them (no pass over the mesh).
  QuadraticBSpline boundaryCurve(int loop, int curve, const std::vector<EdgeId>& edges) const;
  // boundaryEdges of every curve at once, edges[loop][curve] (empty for a curve index no
  // edge is tagged with), in one pass over the edges: boundaryEdges is a pass per call, so
  // a loop over all curves with it costs curves x edges.
  using CurveEdges = std::vector<std::vector<std::vector<EdgeId>>>;
  CurveEdges allBoundaryEdges() const;
  BoundaryLoop boundaryLoop(int loop) const;
  Boundary boundary() const;

  // --- Operations (each certifies what it creates and refuses otherwise) ----------------
  // The curved flip (5.2.2) of interior edge e: the quad (a, b, c, d) with e = (a, c)
  // becomes triangles (a, b, d) and (b, c, d) (logical edge and the four control-net edges
  // flipped). Refused for constraint edges, a quad that is not strictly convex, and
  // new triangles that are not certified valid.
  FlipResult flipEdge(EdgeId e, FlipPolicy policy = FlipPolicy::KeepControlPoint);
  // The same decision without changing the mesh (result.edge/triangles unset).
  FlipResult canFlip(EdgeId e, FlipPolicy policy = FlipPolicy::KeepControlPoint) const;

  // Splits curved triangle t at the point p (inside it, off its edges) by de Casteljau:
  // the geometry is unchanged exactly; the new interior edges get the split's control
  // points. Throws InputError if p is not finite.
  InsertResult insertInTriangle(TriangleId t, const Point2& p);
  // The same at given barycentric coordinates (all > 0, summing to 1 up to rounding).
  InsertResult insertAtCoordinates(TriangleId t, const Barycentric& coords);

  // Splits edge e at its curve parameter s in (0, 1), from vertices[0], by de Casteljau:
  // the halves get the split's control points and each adjacent triangle is split in two
  // at that point (geometry unchanged). For a tagged boundary edge this is knot insertion
  // at u = startParameter + s (endParameter - startParameter): the B-spline does not
  // change; the new vertex gets that knot and the edge's loop and curve, and the curve's
  // later pieces are renumbered. Throws InputError unless 0 < s < 1.
  SplitEdgeResult splitEdge(EdgeId e, double s);
  // splitEdge at the point of the edge's curve nearest p (Newton from the chord's
  // projection). When the edge is straight and p lies exactly on its chord (exact
  // orient2d), the new vertex is p itself, bit for bit, so lattice and collinear points
  // stay exact. Throws InputError if p is not finite; refused (Degenerate) when the nearest
  // point is an end of the edge.
  SplitEdgeResult splitEdgeAtPoint(EdgeId e, const Point2& p);

  // Moves a control point, refused (mesh unchanged) if an adjacent triangle would not be
  // certified valid. A tagged boundary edge's control point is a de Boor point: moving it
  // changes the curve (and breaks C1 at its ends); callers move boundary vertices with it.
  MoveResult moveEdgeControlPoint(EdgeId e, const Point2& p);
  // Moves a vertex, refused if an incident triangle would not be certified valid.
  MoveResult moveVertex(VertexId v, const Point2& p);

  // Logical Delaunay test of e: true for constraint edges, else the exact incircle of one
  // triangle's corners against the opposite vertex of the other is not positive.
  bool isLocallyDelaunay(EdgeId e) const;
  // Lawson flips of interior non-constraint edges that fail isLocallyDelaunay, starting from
  // options.seeds (or all edges) and following the edges of every flipped quad; flips that
  // would create an element not certified valid are skipped and counted.
  DelaunayResult restoreDelaunay(const DelaunayOptions& options = DelaunayOptions());

  // --- Renumbering -----------------------------------------------------------------------
  // Renumbers ids densely (alive records in ascending old-id order).
  CompactionMaps compact();

  // The records a checkpoint saves (CurvedMeshBuilder::checkpoint, rollBack).
  struct SavedRecords
  {
    std::vector<std::pair<VertexId, MeshVertex>> vertices;
    std::vector<std::pair<EdgeId, MeshEdge>> edges;
    std::vector<std::pair<TriangleId, MeshTriangle>> triangles;
  };
  struct Checkpoint
  {
    SavedRecords records;
    std::array<std::size_t, 3> ends{};      // vertex, edge, triangle id ends
    std::array<std::size_t, 3> freeSizes{}; // the free lists' sizes
    std::array<int, 3> alive{};
  };

  // Budget of certifyValidity for every certification the mesh makes.
  void setValidityOptions(const SubdivisionOptions& options);
  const SubdivisionOptions& validityOptions() const { return this->ValidityOptions; }

  // --- Checks ---------------------------------------------------------------------------
  // CGAL style: true when every invariant of options holds; when verbose, what failed is
  // printed to *out (std::cerr when out is null).
  bool isValid(bool verbose = false, std::ostream* out = nullptr) const;
  MeshCheckReport check(const MeshCheckOptions& options = MeshCheckOptions()) const;

private:
  // The unchecked building blocks and the memory-reuse entry points, documented and used
  // through CurvedMeshBuilder (Mesh/CurvedMeshBuilder.h).
  friend class CurvedMeshBuilder;
  static void sideBySide(const std::vector<const CurvedMesh*>& parts,
    const std::vector<std::vector<int>>& loops, CurvedMesh& into,
    const ParallelFor& parallelFor = ParallelFor());
  void copyFrom(const CurvedMesh& other);
  void renumberInto(const std::vector<VertexId>& vertices, const std::vector<TriangleId>& triangles,
    CurvedMesh& into, CompactionMaps& maps) const;
  VertexId addVertex(const Point2& p);
  TriangleId addTriangle(VertexId a, VertexId b, VertexId c, int objectId = 0);
  void removeTriangle(TriangleId t);
  void removeTrianglesAround(VertexId v);
  void removeIsolatedVertex(VertexId v);
  Checkpoint checkpoint(const std::vector<VertexId>& vertices, const std::vector<EdgeId>& edges,
    const std::vector<TriangleId>& triangles);
  void rollBack(const Checkpoint& point);
  Checkpoint checkpointStar(VertexId v, const std::vector<VertexId>& moreVertices = {},
    const std::vector<EdgeId>& moreEdges = {});
  void setEdgeControlPoint(EdgeId e, const Point2& p);
  void setVertexPosition(VertexId v, const Point2& p);
  void setEdgeBoundary(EdgeId e, const EdgeBoundaryTag& tag, VertexId start);
  void clearEdgeBoundary(EdgeId e);
  void setConstraint(EdgeId e, bool constraint);
  void setVertexBoundary(VertexId v, const VertexBoundaryTag& tag);
  void setCorner(VertexId v, bool corner);
  void setObjectId(TriangleId t, int objectId);

  EdgeId newEdge(VertexId a, VertexId b, const Point2& controlPoint);
  void deleteEdge(EdgeId e);
  TriangleId newTriangle();
  void linkTriangle(TriangleId t, const std::array<VertexId, 3>& v, int objectId);
  void tagEdgesFromVertexTags(const char* where);
  void clearFreeLists();
  void clearKeepingStorage();
  void fillSideBySide(const std::vector<const CurvedMesh*>& parts,
    const std::vector<std::vector<int>>& loops, const ParallelFor& parallelFor);
  void copyPartInto(const CurvedMesh& part, const std::vector<int>& loops,
    const std::array<std::size_t, 3>& offsets, std::size_t p);
  void renumberRecords(const std::vector<VertexId>& vertices,
    const std::vector<TriangleId>& triangles, CurvedMesh& into, CompactionMaps& maps) const;
  void removeTriangleKnowing(TriangleId t, VertexId leaving);
  void restoreRecords(const SavedRecords& saved);
  void dropEdgeKey(EdgeId e); // erases e's lookup key when e is alive
  void sortByPiece(std::vector<EdgeId>& edges) const;
  void setEdgeSide(EdgeId e, VertexId from, TriangleId t);
  void renumberPiecesFrom(EdgeId e);
  SplitEdgeResult splitEdgeImpl(EdgeId e, double s, const Point2* exact);
  FlipResult decideFlip(EdgeId e, FlipPolicy policy, QuadraticTriangle* first,
    QuadraticTriangle* second) const;
  InsertResult insertAtCoordinatesImpl(
    TriangleId t, const Barycentric& coords, const Point2* exact);
  void checkTopology(MeshCheckReport& report) const;
  void checkBoundary(double tolerance, MeshCheckReport& report) const;
  Refusal certifyAll(const std::vector<QuadraticTriangle>& triangles, std::string& why) const;
  static std::uint64_t edgeKey(VertexId a, VertexId b);

  RecordVector<MeshVertex> Vertices;
  RecordVector<MeshEdge> Edges;
  RecordVector<MeshTriangle> Triangles;
  std::vector<VertexId> FreeVertices;
  std::vector<EdgeId> FreeEdges;
  std::vector<TriangleId> FreeTriangles;
  // The smallest sizes the free lists had since the last checkpoint (rollBack's proviso).
  std::array<std::size_t, 3> FreeLowWater{};
  EdgeTable EdgeMap;
  int AliveVertices = 0;
  int AliveEdges = 0;
  int AliveTriangles = 0;
  SubdivisionOptions ValidityOptions;
};

} // namespace bezmesh

#endif
