// Delaunay refinement with curved boundaries (paper sections 5.2.1 and 7), on the logical
// mesh of a triangulation under construction.
//
// Why a working structure of its own, not CurvedMesh: while a mesh is being built every
// interior edge is straight and every boundary edge is one Bezier piece of its B-spline, so
// all decisions (Delaunay flips, encroachment, circumcentres) are made on the logical
// (straight) mesh with exact orient2d / incircle; no de Casteljau split is needed, and a
// failed build leaves nothing half-made behind. The triangulator converts the result once
// into a CurvedMesh (CurvedMesh::fromTriangles) and certifies it there.
//
// LogicalTriangulation: vertices, counter-clockwise triangles with neighbours, and boundary
// segments = Bezier pieces of the boundary B-splines, each with its curve and knot
// interval. Inserting a point: locate by a visibility walk, split the triangle (or edge),
// then Lawson flips with exact incircle that never flip a segment's edge (so the mesh stays
// a constrained Delaunay triangulation). Splitting a segment inserts a knot into its
// B-spline (the curve does not change) and the new knot point as a vertex.
//
// Protective lens of a segment (piece q0, d, q1 with chord q0 q1): the open diametral disk
// of the chord united with the open control triangle (q0, d, q1). The curve lies in its
// control triangle, so a point outside every lens and inside the logical domain is inside
// the curved domain. With the turn bound (maxBoundaryTurn <= pi/4, the angles between the
// chord and the two end tangents) the control triangle lies in the disk: the lens is the
// diametral disk, and Ruppert's encroachment arguments hold as for straight segments.
//
// Refinement (Ruppert): encroached segments (a vertex in the lens), segments turning more
// than maxBoundaryTurn and segments longer than the size bound are split first; then a
// triangle whose smallest logical angle is below minAngle, or whose longest edge exceeds the
// size bound at its centroid, gets its logical circumcentre, unless that point lies beyond
// a segment (seen by a straight walk from the triangle) or in a segment's lens: that
// segment is split instead. Small input angles (section 7): a segment with one end at a
// corner of its loop is split on a concentric shell around the corner (chord length from
// the corner a power of two, the one nearest half the chord), so the pieces around the
// corner get equal secant lengths; a triangle whose small angle lies between two segments,
// or whose shortest edge joins two segments ending at a common corner, is not refined (its
// angle is the input's).
#ifndef bezmesh_Refinement_h
#define bezmesh_Refinement_h

#include "Geometry/BoundaryLoop.h"
#include "Geometry/Point.h"
#include "Status.h"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace bezmesh
{

// Geometry of the refinement, shared with the maintenance of a moving mesh
// (Operations/Maintenance.h).
// Angle in [0, pi] between two vectors.
double angleBetween(const Point2& u, const Point2& v);
// Interior angles at a, b, c.
std::array<double, 3> triangleAngles(const Point2& a, const Point2& b, const Point2& c);
// A test, without atan2, that every angle triangleAngles computes is at least a bound in
// (0, pi/2): true only when each is, by a relative margin (1e-9 on its tangent) far above
// the rounding of atan2 and tan; false decides nothing. For loops over whole meshes, where
// most triangles are far from the bound.
class AngleLowerBound
{
public:
  explicit AngleLowerBound(double angle);
  bool clearlyHolds(const Point2& a, const Point2& b, const Point2& c) const;

private:
  double Slope = 0.0; // tan(angle) (1 + 1e-9); 0: the test never holds
};
// Circumcentre of a non-degenerate triangle (computed relative to a, for accuracy).
Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c);
// p strictly inside the protective lens of the Bezier piece (a, d, b) (see the file
// comment): the open diametral disk of chord ab, or the open control triangle (exact
// orient2d); false for p at an end.
bool encroachesLens(const Point2& a, const Point2& d, const Point2& b, const Point2& p);
// Largest angle between the chord ab and the end tangents of the piece (a, d, b).
double pieceTurn(const Point2& a, const Point2& d, const Point2& b);

struct RefinementSettings
{
  // Smallest logical angle (radians) wanted. Must be in (0, maxTerminatingMinAngle].
  double minAngle = 0.45;
  // Longest logical edge allowed (0: no bound). sizing, when set, overrides it: the bound at
  // a triangle's centroid (or a segment's chord midpoint); it must return a finite value,
  // <= 0 meaning no bound there.
  double maxSize = 0.0;
  std::function<double(const Point2&)> sizing;
  // Largest angle (radians) between a boundary piece's chord and its end tangents; pieces
  // turning more are split, so curved edges stay flat relative to their triangles.
  // Must be in (0, pi/4].
  double maxBoundaryTurn = 0.25;
  // Budgets: vertices inserted (circumcentres and segment splits together) and refinement
  // iterations. Hitting one ends the loop with BudgetExhausted; the mesh stays consistent.
  // An iteration visits one queued triangle or segment: every triangle of the starting
  // triangulation, and the about 8 that each insertion changes, so iterations get 10 per
  // insertion (equal budgets stopped a grid of 25000 cells, 1e6 triangles and 275000
  // insertions, at its first 1e6 visits). setInsertionBudget sets both.
  static constexpr long IterationsPerInsertion = 10;
  long maxInsertions = 1000000;
  long maxIterations = IterationsPerInsertion * 1000000;

  // maxInsertions = insertions, maxIterations IterationsPerInsertion times it (at most the
  // largest long).
  void setInsertionBudget(long insertions);
};

// Above about 34 degrees Ruppert-type refinement is not known to terminate.
constexpr double maxTerminatingMinAngle = 0.6;

struct RefinementReport
{
  Status status;
  long circumcentres = 0;   // vertices inserted inside the domain
  long boundarySplits = 0;  // knot insertions
  long iterations = 0;
  // Triangles left below the angle bound at the end because their small angle is the
  // input's (see inputAngleTriangles).
  long skippedInputAngle = 0;
  bool budgetHit = false;
};

class LogicalTriangulation
{
public:
  struct Vertex
  {
    Point2 position = Point2::Zero();
    bool boundary = false;
    bool corner = false;
    bool auxiliary = false; // a corner of the enclosing triangle
  };
  // Edge i joins v[(i + 1) % 3] and v[(i + 2) % 3] (it is opposite v[i]); n[i] is the
  // triangle across it (-1: none), segment[i] the segment on it (-1: none).
  struct Triangle
  {
    std::array<int, 3> v{ { -1, -1, -1 } };
    std::array<int, 3> n{ { -1, -1, -1 } };
    std::array<int, 3> segment{ { -1, -1, -1 } };
    bool alive = true;
    int objectId = -1;
  };
  // One Bezier piece of curve `curve` of loop `loop`, knots t0 (at vertex a) to t1 (at b).
  struct Segment
  {
    int a = -1;
    int b = -1;
    int loop = -1;
    int curve = -1;
    double t0 = 0.0;
    double t1 = 0.0;
    bool alive = true;
  };

  // The Delaunay triangulation of every knot point of the boundary inside an enclosing
  // triangle, with the pieces as (not yet recovered) segments. Precondition: the boundary
  // passed the triangulator's input checks (closed chains, distinct knot points).
  explicit LogicalTriangulation(Boundary boundary);

  const Boundary& boundary() const { return this->Curves; }
  const std::vector<Vertex>& vertices() const { return this->Vertices; }
  const std::vector<Triangle>& triangles() const { return this->Triangles; }
  const std::vector<Segment>& segments() const { return this->Segments; }
  int aliveTriangleCount() const;

  // Control point (de Boor point) of a segment's piece.
  Point2 segmentControlPoint(int s) const;
  // Strictly inside the segment's lens (see the header comment); false for its ends.
  bool encroaches(int s, const Point2& p) const;
  // Largest angle between the chord and the end tangents.
  double segmentTurn(int s) const;

  // Conforming recovery: splits segments whose chord is not an edge, whose lens holds a
  // vertex, or that turn more than the settings allow, until none does; then marks them
  // (the size bound is left to refine()). BudgetExhausted when the insertion budget runs out.
  Status recoverBoundary(const RefinementSettings& settings, long& insertions, long& splits);

  // Flood fill across non-segment edges from the enclosing triangle: nesting depth and
  // innermost loop of every triangle. Triangles not meshed under the rule are removed with
  // the enclosing triangle's corners; meshed ones get objectId = their innermost loop.
  // allEnclosed false: meshed when inside an odd number of loops; true: every bounded region.
  void classifyRegions(bool allEnclosed);

  // Ruppert refinement of the meshed triangles (after classifyRegions).
  RefinementReport refine(const RefinementSettings& settings);

  // Alive triangles below settings.minAngle that refinement leaves alone because the small
  // angle is the input's: it lies between two segments (at a small corner of a loop), or
  // it faces the shortest edge of a lopped corner's triangle (two curves ending at the
  // corner). A triangle over the size bound is not counted (refinement splits it).
  long inputAngleTriangles(const RefinementSettings& settings) const;

  // Splits segment s (knot insertion at its midpoint, or on a corner's shell); returns the
  // new vertex, -1 if it could not be inserted.
  int splitSegment(int s);

  // Edge slot of (a, b) in a triangle: {triangle, slot}, {-1, -1} if not an edge.
  std::array<int, 2> findEdge(int a, int b) const;

private:
  struct Touched
  {
    std::vector<int> triangles;
  };
  enum class Location
  {
    InTriangle,
    OnEdge,
    OnVertex,
    Outside,
    Failed
  };
  struct Located
  {
    Location where = Location::Failed;
    int triangle = -1;
    int slot = -1; // edge slot for OnEdge, vertex slot for OnVertex
  };

  int addVertex(const Point2& p);
  int newTriangle(int a, int b, int c);
  void setNeighbour(int t, int slot, int u, int segment);
  void refreshVertexTriangles(int t);
  Located locate(const Point2& p, int start) const;
  // Straight walk from the centroid of `from` towards p: the triangle containing p, or the
  // segment whose edge the walk would cross (segmentHit), or -1 both when it fails.
  Located walkTowards(int from, const Point2& p, int& segmentHit) const;
  // Inserts p (Lawson flips respecting segments). -1: coincides with a vertex or failed.
  int insertPoint(const Point2& p, int start, Touched* touched);
  int insertIntoEdge(int t, int slot, const Point2& p, Touched* touched);
  void legalise(int t, int slot, Touched* touched);
  void flip(int t, int slot);
  void markSegment(int s);
  void unmarkSegment(int s);
  bool segmentNeedsSplit(int s, const RefinementSettings& settings, bool checkSize) const;
  void removeSliverOutsideCurve(int a, int b, int v);
  std::vector<int> segmentsNear(int v) const;
  std::vector<int> trianglesAround(int v) const;
  double splitParameter(const Segment& seg) const;
  double sizeBound(const RefinementSettings& settings, const Point2& p) const;
  bool isBad(int t, const RefinementSettings& settings, bool& inputAngle) const;
  std::vector<int> cavitySegments(int t, const Point2& p) const;
  int splitAndQueue(int s, std::deque<int>& segmentQueue, Touched* touched, long& splits);

  Boundary Curves;
  std::vector<Vertex> Vertices;
  std::vector<Triangle> Triangles;
  std::vector<Segment> Segments;
  std::vector<int> VertexTriangle;
  // Per loop and curve: the vertices where an open curve starts and ends (-1 when closed).
  std::vector<std::vector<std::array<int, 2>>> CurveEnds;
  int LastTriangle = 0;
  mutable std::uint32_t WalkSeed = 12345u;
};

} // namespace bezmesh

#endif
