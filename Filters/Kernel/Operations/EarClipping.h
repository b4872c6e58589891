// SPDX-License-Identifier: BSD-3-Clause
// Ear clipping of a simple polygon of mesh vertices: the triangulation vertex deletion and
// boundary-vertex deletion fill a removed star with.
#ifndef bezmesh_EarClipping_h
#define bezmesh_EarClipping_h

#include "Mesh/CurvedMesh.h"

#include <array>
#include <vector>

namespace bezmesh
{

// Triangulates the simple polygon `polygon` (counter-clockwise, by the vertices' positions)
// by clipping ears, appending its triangles (counter-clockwise) to `out`. An ear is a
// strictly convex tip whose closed triangle holds no other polygon vertex (exact orient2d);
// a Delaunay ear (no polygon vertex strictly inside its circumcircle, exact incircle) is
// taken first, else the first ear in polygon order. False, with `out` holding the ears
// clipped so far, when the polygon has no ear left. allDelaunay, when given, receives
// whether every ear taken was Delaunay.
bool clipEars(const CurvedMesh& mesh, std::vector<VertexId> polygon,
  std::vector<std::array<VertexId, 3>>& out, bool* allDelaunay = nullptr);

} // namespace bezmesh

#endif
