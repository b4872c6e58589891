// SPDX-License-Identifier: BSD-3-Clause
// Record ids shared by the kernel's triangulations: dense indices into their record
// arrays, NoId for none.
#ifndef bezmesh_MeshIds_h
#define bezmesh_MeshIds_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bezmesh
{

using VertexId = std::int32_t;
using EdgeId = std::int32_t;
using TriangleId = std::int32_t;
// A boundary segment of a triangulation under construction (Mesh/LogicalTriangulation.h).
using SegmentId = std::int32_t;
constexpr std::int32_t NoId = -1;

// The ids of `ids` that are not NoId, in order: the triangles an edge has, or those an
// operation's result names.
template <std::size_t N>
std::vector<TriangleId> aliveOnly(const std::array<TriangleId, N>& ids)
{
  std::vector<TriangleId> alive;
  for (const TriangleId t : ids)
  {
    if (t != NoId)
    {
      alive.push_back(t);
    }
  }
  return alive;
}

} // namespace bezmesh

#endif
