// SPDX-License-Identifier: BSD-3-Clause
// The unchecked building blocks of a CurvedMesh (Mesh/CurvedMesh.h): adding and removing
// vertices and triangles, raw setters of positions, control points, tags and constraints,
// checkpoints to roll such edits back, and the entry points that refill a mesh in its own
// storage (a copy, a renumbering, meshes side by side).
//
// None of them certifies anything: a mesh edited through a builder may hold triangles
// that are not valid, a broken boundary or a non-Delaunay edge until its author has
// certified or checked it (CurvedMesh::certify, isValid, check). CurvedMesh's own public
// interface keeps the views, the certified operations and the checks, so that code
// holding only a CurvedMesh can break none of its invariants. The builder is for code
// that takes on that responsibility: construction (the triangulator, joining, copying
// and renumbering, the canonical mesh, tests that build meshes by hand) and the
// operations that compose building blocks under a checkpoint and certify the result
// themselves (vertex deletion, knot sliding, advection).
//
// A builder holds a reference to its mesh and nothing else: it is made where it is
// needed (CurvedMeshBuilder(mesh).setVertexPosition(v, p)), and every call is the mesh's
// own implementation (Mesh/CurvedMeshBuild.cxx, CurvedMeshBoundary.cxx,
// CurvedMeshOperations.cxx), so a build through it is the same record for record.
#ifndef bezmesh_CurvedMeshBuilder_h
#define bezmesh_CurvedMeshBuilder_h

#include "Mesh/CurvedMesh.h"

#include <vector>

namespace bezmesh
{

class CurvedMeshBuilder
{
public:
  using Checkpoint = CurvedMesh::Checkpoint;

  explicit CurvedMeshBuilder(CurvedMesh& mesh)
    : Mesh(mesh)
  {
  }

  CurvedMesh& mesh() const { return this->Mesh; }

  // --- Records ----------------------------------------------------------------------------
  VertexId addVertex(const Point2& p) { return this->Mesh.addVertex(p); }
  // Adds the counter-clockwise triangle (a, b, c), creating missing edges (control point at
  // the chord midpoint) and linking neighbours across existing ones. Throws InputError for
  // dead ids, repeated vertices, or an edge already used in the same direction or by two
  // triangles.
  TriangleId addTriangle(VertexId a, VertexId b, VertexId c, int objectId = 0)
  {
    return this->Mesh.addTriangle(a, b, c, objectId);
  }
  // Removes t; edges left without a triangle are removed, the others become boundary
  // edges of the remaining domain; vertices left without a triangle become isolated.
  void removeTriangle(TriangleId t) { this->Mesh.removeTriangle(t); }
  // Removes every triangle around v (in trianglesAround order), leaving v isolated, as
  // removeTriangle would one by one but without its search of the whole mesh for another
  // triangle of v once v's last neighbour around it is gone.
  void removeTrianglesAround(VertexId v) { this->Mesh.removeTrianglesAround(v); }
  // Removes a vertex without incident triangles. Throws InputError otherwise.
  void removeIsolatedVertex(VertexId v) { this->Mesh.removeIsolatedVertex(v); }

  // --- Raw setters ------------------------------------------------------------------------
  void setEdgeControlPoint(EdgeId e, const Point2& p) { this->Mesh.setEdgeControlPoint(e, p); }
  // Moves vertex v to p without any check (advection moves all nodes, then certifies).
  void setVertexPosition(VertexId v, const Point2& p) { this->Mesh.setVertexPosition(v, p); }
  // Tags e as piece tag.piece of curve tag.curve of loop tag.loop, running from start (one
  // of its vertices) to the other; makes it a constraint. Throws InputError if start is
  // not a vertex of e or the tag has loop < 0 or non-finite parameters.
  void setEdgeBoundary(EdgeId e, const EdgeBoundaryTag& tag, VertexId start)
  {
    this->Mesh.setEdgeBoundary(e, tag, start);
  }
  // Removes the tag (the edge stays a constraint if it has one triangle or was marked).
  void clearEdgeBoundary(EdgeId e) { this->Mesh.clearEdgeBoundary(e); }
  void setConstraint(EdgeId e, bool constraint) { this->Mesh.setConstraint(e, constraint); }
  void setVertexBoundary(VertexId v, const VertexBoundaryTag& tag)
  {
    this->Mesh.setVertexBoundary(v, tag);
  }
  void setCorner(VertexId v, bool corner) { this->Mesh.setCorner(v, corner); }
  void setObjectId(TriangleId t, int objectId) { this->Mesh.setObjectId(t, objectId); }

  // What an edge carries besides its triangles: its direction, control point, boundary
  // tag and constraint flag. An edit that removes the triangles on both sides of an edge
  // and adds new ones gets a new edge record between the same vertices, with the chord
  // midpoint as its control point; restoreEdge gives it back what saveEdge saved.
  struct EdgeData
  {
    VertexId from = NoId;
    VertexId to = NoId;
    Point2 controlPoint = Point2::Zero();
    EdgeBoundaryTag tag;
    bool constraint = false;
  };
  // The data of the edge joining a and b; throws InputError if there is none.
  EdgeData saveEdge(VertexId a, VertexId b) const;
  // Gives the edge now joining saved.from and saved.to the saved data (a tag running from
  // saved.from); throws InputError if there is none.
  void restoreEdge(const EdgeData& saved);

  // --- Checkpoints ------------------------------------------------------------------------
  // A rollback point for an edit that changes the given records (and any it creates):
  // rollBack restores them, record for record, with the free lists, the counts and the
  // edge lookup, provided nothing else changed and the edit took no more records from the
  // free lists than it gave back to them before (removals first); it throws
  // std::logic_error when that proviso was broken.
  Checkpoint checkpoint(const std::vector<VertexId>& vertices, const std::vector<EdgeId>& edges,
    const std::vector<TriangleId>& triangles)
  {
    return this->Mesh.checkpoint(vertices, edges, triangles);
  }
  void rollBack(const Checkpoint& point) { this->Mesh.rollBack(point); }
  // The checkpoint of what flips of v's spokes, or removing v's star and filling the
  // hole, can change: the triangles around v and their neighbours, the edges of these,
  // the vertices of the triangles around v, and the given further records (the curve a
  // boundary vertex's removal retags, say).
  Checkpoint checkpointStar(VertexId v, const std::vector<VertexId>& moreVertices = {},
    const std::vector<EdgeId>& moreEdges = {})
  {
    return this->Mesh.checkpointStar(v, moreVertices, moreEdges);
  }

  // --- Refilling the mesh in its own storage ------------------------------------------------
  // The mesh becomes a copy of other, in its own storage when it is large enough; an array
  // too small is first given room for 1/8 more records than other's, so that a copy
  // refined a little keeps its arrays (a simulation overwrites the memory of its last
  // step's meshes). An exception (out of memory) leaves the mesh empty.
  void copyFrom(const CurvedMesh& other) { this->Mesh.copyFrom(other); }
  // The mesh becomes fromTriangles of source's records taken in a given order, its storage
  // reused (so a mesh renumbered every step touches no fresh memory). The input is
  // `triangles` (alive ids of source, each once) in that order, each with its vertices in
  // its own order, its edges' control points and its object id, over `vertices` (every
  // vertex of those triangles, each once, and no other) in that order, with their
  // positions, corner flags and boundary tags (a tag with loop < 0 reset to the default).
  // The records come out as fromTriangles builds them, without its edge lookups or checks
  // of the input; the validity options are source's. maps receives the old -> new ids
  // (NoId for the records left out). Throws InputError for orders that are not such lists
  // and for records that do not fit together (a triangle's edge dead or not joining its
  // vertices, an edge used twice in one direction, two edges between the same vertices);
  // the mesh is then left empty. Throws std::logic_error when source is the mesh itself.
  void renumberFrom(const CurvedMesh& source, const std::vector<VertexId>& vertices,
    const std::vector<TriangleId>& triangles, CompactionMaps& maps)
  {
    source.renumberInto(vertices, triangles, this->Mesh, maps);
  }
  // The mesh becomes CurvedMesh::sideBySide(parts, loops), its storage reused (it must not
  // be one of the parts: std::logic_error), the parts copied on `parallelFor` when one is
  // given (the result does not depend on it); on InputError the mesh is left empty.
  void sideBySideFrom(const std::vector<const CurvedMesh*>& parts,
    const std::vector<std::vector<int>>& loops, const ParallelFor& parallelFor = ParallelFor())
  {
    CurvedMesh::sideBySide(parts, loops, this->Mesh, parallelFor);
  }

private:
  CurvedMesh& Mesh;
};

} // namespace bezmesh

#endif
