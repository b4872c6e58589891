// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the CurvedMesh sources (Mesh/CurvedMesh*.cxx), which implement the one
// class of Mesh/CurvedMesh.h by job. Private to them: no other file includes this header.
#ifndef bezmesh_CurvedMeshInternal_h
#define bezmesh_CurvedMeshInternal_h

#include "Geometry/Constants.h"
#include "Mesh/CurvedMesh.h"

#include <cmath>
#include <cstddef>
#include <string>

namespace bezmesh
{
namespace detail
{

inline Point2 midpoint(const Point2& a, const Point2& b)
{
  return 0.5 * (a + b);
}

// A vertex's boundary tag is usable: a loop id past MaxLoopId, a negative curve or a
// non-finite knot throws InputError.
inline void requireTag(const VertexBoundaryTag& tag, std::size_t v)
{
  if (!tag.isBoundary())
  {
    return;
  }
  if (tag.loop > MaxLoopId)
  {
    throw InputError("CurvedMesh::fromTriangles: vertex " + std::to_string(v) +
      " has loop id " + std::to_string(tag.loop) + " (at most " + std::to_string(MaxLoopId) +
      ")");
  }
  if (tag.curve < 0 || !std::isfinite(tag.parameter) ||
    (tag.endingCurve >= 0 && !std::isfinite(tag.endingParameter)))
  {
    throw InputError("CurvedMesh::fromTriangles: vertex " + std::to_string(v) +
      " has a boundary tag with a negative curve or a non-finite parameter");
  }
}

} // namespace detail
} // namespace bezmesh

#endif
