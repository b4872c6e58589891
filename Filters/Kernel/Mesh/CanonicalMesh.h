// SPDX-License-Identifier: BSD-3-Clause
// The canonical form of a CurvedMesh: the mesh as a written frame gives it back.
//
// Maintenance iterates over ids, so two meshes with the same triangles but different ids,
// edge directions or vertex order make different (equally valid) steps. A simulation that
// restarts from a frame (vtkBezmeshConversion::MeshFromGrid of GridFromMesh's grid) gets
// the mesh CurvedMesh::fromTriangles builds, whose numbering differs from a compacted mesh
// in general (edge ids follow the triangles, edge directions the first triangle that uses
// them). canonicalMesh rebuilds any mesh that way, so that a run which canonicalizes its
// mesh after every step continues identically from any frame it wrote.
//
// canonicalMesh(mesh) is CurvedMesh::fromTriangles of:
// - vertices: the alive vertices that are corners of an alive triangle, in ascending id
//   order (isolated vertices are dropped, as a grid's cells do not reach them), with their
//   positions, corner flags and boundary tags (a tag with loop < 0 becomes the default
//   interior tag, as the grid stores only the loop for interior points);
// - triangles: the alive triangles in ascending id order, each with its vertices in its
//   own order, its edges' control points and its object id.
// This is exactly what MeshFromGrid(GridFromMesh(mesh)) builds (tested in Testing/Cxx:
// TestBezmeshConversion), and canonicalMesh is idempotent: canonicalMesh(canonicalMesh(m))
// equals canonicalMesh(m) record for record, bit for bit. The validity options of `mesh`
// are kept (a grid does not carry them). Marks made by setConstraint on interior edges
// are not kept (a grid does not carry them either).
//
// maps, when given, receives the old -> new ids (NoId for dead records and dropped
// vertices), e.g. for NodeFields::remap.
#ifndef bezmesh_CanonicalMesh_h
#define bezmesh_CanonicalMesh_h

#include "Mesh/CurvedMesh.h"

#include <string>
#include <vector>

namespace bezmesh
{

// See the file comment. The records are renumbered directly
// (CurvedMeshBuilder::renumberFrom), not looked up again as fromTriangles does. Throws
// InputError for a mesh whose records do not fit together; never for a mesh for which
// isValid() holds.
CurvedMesh canonicalMesh(const CurvedMesh& mesh, CompactionMaps* maps = nullptr);
// canonicalMesh into `into`, whose storage is reused (`into` must not be `mesh`).
void canonicalMeshInto(const CurvedMesh& mesh, CurvedMesh& into, CompactionMaps* maps = nullptr);

// The canonical form of the same triangles numbered along a space-filling curve: the
// triangles in Morton order of their centroids (Geometry/MortonOrder.h), the vertices in
// the order those triangles first reach them; fromTriangles of that input, so canonical
// too (canonicalMesh leaves it unchanged). Local operations scatter a mesh's numbering
// (coarsening refills holes from the free lists); this puts neighbours near in memory
// again. maps as for canonicalMesh.
CurvedMesh spatiallyOrderedMesh(const CurvedMesh& mesh, CompactionMaps* maps = nullptr);

// The MeshInput that canonicalMesh hands to fromTriangles (vertex i of the input is the
// i-th vertex kept, triangle j the j-th alive triangle).
MeshInput canonicalMeshInput(const CurvedMesh& mesh);
// The MeshInput of some of mesh's records, taken as canonicalMeshInput takes them (a tag
// with loop < 0 reset): `vertices` in that order, then `triangles` in that order, their
// corners numbered by index (index[v] is the input number of listed vertex v; the other
// entries are not read).
MeshInput meshInputOf(const CurvedMesh& mesh, const std::vector<VertexId>& vertices,
  const std::vector<TriangleId>& triangles, const std::vector<VertexId>& index);

// Appends `part` to `joined`: its vertices after joined's (its triangles renumbered to
// match), boundary loop l of part becoming loop loops.at(l); positions, control points,
// corner flags and object ids are kept. Meshes side by side, as one input.
void appendMeshInput(MeshInput& joined, const MeshInput& part, const std::vector<int>& loops);

// True when a and b have the same records bit for bit: the same id ranges, alive flags,
// positions, control points, adjacency, boundary tags (NaN parameters compare by their
// bits), corner and constraint flags and object ids. Otherwise false, and the first
// difference is described in *difference when given. Free lists and the validity options
// are not compared.
bool identicalRecords(const CurvedMesh& a, const CurvedMesh& b, std::string* difference = nullptr);

} // namespace bezmesh

#endif
