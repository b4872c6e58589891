// SPDX-License-Identifier: BSD-3-Clause
// The straight (logical) triangulation of a mesh under construction, with the boundary's
// Bezier pieces as constrained segments (paper sections 5.2.1 and 7).
//
// Why a working structure of its own, not CurvedMesh: while a mesh is being built every
// interior edge is straight and every boundary edge is one Bezier piece of its B-spline, so
// all decisions (Delaunay flips, encroachment, circumcentres) are made on the logical
// (straight) mesh with exact orient2d / incircle; no de Casteljau split is needed, and a
// failed build leaves nothing half-made behind. The triangulator refines it
// (Operations/Refinement.h), converts the result once into a CurvedMesh
// (CurvedMesh::fromTriangles) and certifies it there.
//
// Vertices, counter-clockwise triangles with neighbours, and boundary segments = Bezier
// pieces of the boundary B-splines, each with its curve and knot interval. The slots follow
// CurvedMesh's convention: side i of a triangle joins v[i] and v[nextSlot(i)]
// (Geometry/Constants.h). Inserting a point: locate by a visibility walk, split the
// triangle (or edge), then Lawson flips (Mesh/LawsonFlips.h) with exact incircle that never
// flip a segment's edge, so the mesh stays a constrained Delaunay triangulation. Splitting a
// segment inserts a knot into its B-spline (the curve does not change) and the new knot
// point as a vertex; a segment with one end at a corner of its loop is split on a
// concentric shell around the corner (chord length from the corner a power of two, the one
// nearest half the chord), so the pieces around the corner get equal secant lengths.
//
// Each segment's protective lens is Predicates/ProtectiveLens.h's.
#ifndef bezmesh_LogicalTriangulation_h
#define bezmesh_LogicalTriangulation_h

#include "Geometry/BoundaryLoop.h"
#include "Geometry/Point.h"
#include "Mesh/MeshIds.h"

#include <array>
#include <cstdint>
#include <vector>

namespace bezmesh
{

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
  // Side i joins v[i] and v[nextSlot(i)]; n[i] is the triangle across it (NoId: none),
  // segment[i] the segment on it (NoId: none).
  struct Triangle
  {
    std::array<VertexId, 3> v{ { NoId, NoId, NoId } };
    std::array<TriangleId, 3> n{ { NoId, NoId, NoId } };
    std::array<SegmentId, 3> segment{ { NoId, NoId, NoId } };
    bool alive = true;
    int objectId = -1;
  };
  // One Bezier piece of curve `curve` of loop `loop`, knots t0 (at vertex a) to t1 (at b).
  struct Segment
  {
    VertexId a = NoId;
    VertexId b = NoId;
    int loop = -1;
    int curve = -1;
    double t0 = 0.0;
    double t1 = 0.0;
    bool alive = true;
  };
  // A side of a triangle: {triangle, side slot}.
  using Side = std::array<std::int32_t, 2>;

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
    TriangleId triangle = NoId;
    int slot = -1; // the side for OnEdge and Outside, the corner for OnVertex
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
  // The vertices where open curve `curve` of loop `loop` starts and ends (NoId when closed).
  const std::array<VertexId, 2>& curveEnds(int loop, int curve) const
  {
    return this->CurveEnds[loop][curve];
  }

  // Control point (de Boor point) of a segment's piece.
  Point2 segmentControlPoint(SegmentId s) const;
  // Strictly inside the segment's lens; false for its ends.
  bool encroaches(SegmentId s, const Point2& p) const;
  // Largest angle between the chord and the end tangents.
  double segmentTurn(SegmentId s) const;

  // Visibility walk from `start` (any alive triangle when it is not one).
  Located locate(const Point2& p, TriangleId start) const;
  // Straight walk from the centroid of `from` towards p: the triangle containing p, or the
  // segment whose edge the walk would cross (segmentHit), or NoId both when it fails.
  Located walkTowards(TriangleId from, const Point2& p, SegmentId& segmentHit) const;

  // Triangles whose records an insertion or a split changed (with repeats).
  struct Touched
  {
    std::vector<TriangleId> triangles;
  };
  // Inserts p, located from start (Lawson flips respecting segments). NoId: p coincides with
  // a vertex, lies on a segment or outside, or the walk failed.
  VertexId insertPoint(const Point2& p, TriangleId start, Touched* touched);
  // Splits segment s (knot insertion at its midpoint, or on a corner's shell); returns the
  // new vertex, NoId if it could not be inserted (nothing changed then). Throws InputError
  // for a dead or unknown segment.
  VertexId splitSegment(SegmentId s);

  // Marks the segment on its edge when the edge exists (the edge is then never flipped).
  void markSegment(SegmentId s);

  // Flood fill across non-segment edges from the enclosing triangle: nesting depth and
  // innermost loop of every triangle. Triangles not meshed under the rule are removed with
  // the enclosing triangle's corners; meshed ones get objectId = their innermost loop.
  // allEnclosed false: meshed when inside an odd number of loops; true: every bounded region.
  void classifyRegions(bool allEnclosed);

  // The triangles around v, counter-clockwise (from one side of an open fan).
  std::vector<TriangleId> trianglesAround(VertexId v) const;
  // The segments on the sides of the triangles around v and of their neighbours.
  std::vector<SegmentId> segmentsNear(VertexId v) const;
  // The side joining a and b, {NoId, -1} if they are not joined.
  Side findEdge(VertexId a, VertexId b) const;
  // The triangles around the segment's edge and their neighbours (the segment's edge must
  // exist): a Delaunay neighbourhood holds any vertex in the segment's lens.
  std::vector<TriangleId> trianglesNearSegment(SegmentId s) const;

private:
  VertexId addVertex(const Point2& p);
  TriangleId newTriangle(VertexId a, VertexId b, VertexId c);
  void setNeighbour(TriangleId t, int side, TriangleId across, SegmentId segment);
  void relink(TriangleId outer, TriangleId from, TriangleId to);
  void refreshVertexTriangles(TriangleId t);
  VertexId insertIntoEdge(TriangleId t, int side, const Point2& p, Touched* touched);
  void legalise(TriangleId t, int side, Touched* touched);
  void flip(TriangleId t, int side);
  void setSegmentMark(SegmentId s, SegmentId mark);
  void removeSliverOutsideCurve(VertexId a, VertexId b, VertexId v);
  double splitParameter(const Segment& seg) const;

  Boundary Curves;
  std::vector<Vertex> Vertices;
  std::vector<Triangle> Triangles;
  std::vector<Segment> Segments;
  std::vector<TriangleId> VertexTriangle;
  // Per loop and curve: the vertices where an open curve starts and ends (NoId when closed).
  std::vector<std::vector<std::array<VertexId, 2>>> CurveEnds;
  TriangleId LastTriangle = 0;
  mutable std::uint32_t WalkSeed = 12345u;
};

} // namespace bezmesh

#endif
