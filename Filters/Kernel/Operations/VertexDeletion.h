// SPDX-License-Identifier: BSD-3-Clause
// Vertex deletion in the curved mesh (paper 5.2.3, after Devillers, "On deletion in
// Delaunay triangulation", IJCGA 12, 2002).
//
// The star of an interior vertex v is emptied by flips: while v has more than three
// neighbours, an ear (v_{i-1}, v_i, v_{i+1}) of the link polygon is made a triangle by
// flipping the spoke (v, v_i). The ear chosen is a Delaunay ear: convex, its circumcircle
// holds no other link vertex (exact incircle; a cocircular vertex does not disqualify it),
// and the quadrilateral (v, v_{i-1}, v_i, v_{i+1}) is strictly convex so the flip exists
// (exact orient2d). Devillers shows that when the star is Delaunay such an ear exists
// (the ear of least power of v); the triangles it creates are triangles of the Delaunay
// triangulation of the link, so in a Delaunay mesh the hole ends up Delaunay-triangulated.
// When v is down to three neighbours a, b, c, its three triangles are removed and the
// triangle (a, b, c) added; the outer edges keep their control points, boundary tags and
// constraint flags (their edge ids may change: removeTriangle deletes an edge left without
// triangles, addTriangle recreates it).
//
// Every flip goes through CurvedMesh::flipEdge, which certifies the two triangles it creates
// (first with options.policy, then the other policy); the final triangle is certified
// with the mesh's validity options. A flip refused by the certificate makes the next
// Delaunay ear be tried; when no Delaunay ear can be flipped (a non-Delaunay star, or
// curved refusals) any flippable ear is used (result.delaunay is then false). When no ear
// can be flipped at all (v exactly on a diagonal of a degenerate link, e.g. collinear
// boundary vertices; or every flip refused), the rest of the link polygon is triangulated
// by ear clipping (Delaunay ears first, each triangle certified with the link edges'
// control points and straight diagonals) and the star replaced at once. When that fails, or
// a triangle of the hole is not certified valid, the deletion is refused.
// After a non-Delaunay ear, certified Lawson flips seeded by the hole's edges follow (in a
// constrained mesh, next to boundary edges, a Delaunay ear of the whole link may not be
// flippable although the constrained Delaunay triangulation of the hole exists).
//
// With options.minAngle > 0, the deletion is refused as well when a triangle filling the
// hole (the ears and the last triangle, before the Lawson flips) has a logical angle below
// min(minAngle, the smallest logical angle of v's star). When every ear was a Delaunay ear,
// the hole holds the Delaunay triangulation of the link polygon, which has the largest
// smallest angle of all its triangulations, and its outer edges stay Delaunay: no flip can
// repair it, only an insertion, which would undo the deletion. After a non-Delaunay ear
// the test is the same, before the flips that might have repaired it (a deletion is then
// skipped rather than left to chance).
//
// Rollback: a refusal after the first flip rolls the mesh back from a checkpoint of v's
// star and its neighbours (CurvedMesh::checkpointStar), so a refused deletion leaves the
// mesh exactly as it was (every record and id) at a cost of the star's size.
//
// Boundary vertices (tagged on a loop, or on an edge with a single triangle) are not
// deleted here: removing one is a knot removal, which changes the boundary curve
// (removeBoundaryVertex, Operations/BoundaryDeletion.h). Vertices with an incident
// constraint edge are refused as well (the spoke could not be flipped).
#ifndef bezmesh_VertexDeletion_h
#define bezmesh_VertexDeletion_h

#include "Mesh/CurvedMesh.h"
#include "Status.h"

#include <vector>

namespace bezmesh
{

enum class DeletionRefusal
{
  None,           // deleted
  BoundaryVertex, // on the domain's boundary or tagged on a loop: knot removal unsupported
  ConstraintEdge, // an incident edge is a constraint
  Blocked,        // no ear of the link could be flipped (not convex, or refused curved flips)
  InvalidElement, // the last triangle (a, b, c) is not certified valid
  AngleBound      // a triangle of the hole would have an angle below the bound (see above)
};
const char* deletionRefusalName(DeletionRefusal refusal);

struct VertexDeletionOptions
{
  // Control point of each new diagonal; when the certificate refuses the flip, the other
  // policy is tried.
  FlipPolicy policy = FlipPolicy::Straighten;
  // Radians: refuse a deletion whose hole would hold an angle below min(minAngle, the
  // smallest angle of v's star) (see above). 0: no angle test. Finite, in [0, pi / 3].
  double minAngle = 0.0;
};

struct VertexDeletionResult
{
  // Ok when deleted; InvalidInput for a boundary vertex, Degenerate for the other
  // refusals (the mesh is then unchanged).
  Status status;
  DeletionRefusal refusal = DeletionRefusal::None;
  bool done() const { return this->refusal == DeletionRefusal::None; }
  int degree = 0;          // neighbours of v before the deletion
  int flips = 0;           // ears made by flips (degree - 3 when done)
  int refusedFlips = 0;    // flips refused by the certificate along the way
  bool delaunay = true;    // every ear was a Delaunay ear of the link
  // When not, Lawson flips (CurvedMesh::restoreDelaunay, certified) seeded by the hole's
  // edges restore the Delaunay property there; their count.
  int delaunayFlips = 0;
  // No ear could be flipped with more than three neighbours left: the rest of the hole was
  // filled by ear clipping instead.
  bool clipped = false;
  TriangleId triangle = NoId; // the last triangle (a, b, c)
};

// Deletes v. Throws InputError for a dead or out-of-range id, or a minAngle outside
// [0, pi / 3].
VertexDeletionResult deleteVertex(
  CurvedMesh& mesh, VertexId v, const VertexDeletionOptions& options = VertexDeletionOptions());

// The smallest logical angle of the given triangles (pi for none).
double smallestLogicalAngle(const CurvedMesh& mesh, const std::vector<TriangleId>& triangles);

// True when v is on the boundary of the meshed domain or tagged on a boundary loop.
bool isBoundaryVertex(const CurvedMesh& mesh, VertexId v);

} // namespace bezmesh

#endif
