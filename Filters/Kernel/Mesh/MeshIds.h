// Record ids shared by the kernel's triangulations: dense indices into their record
// arrays, NoId for none.
#ifndef bezmesh_MeshIds_h
#define bezmesh_MeshIds_h

#include <cstdint>

namespace bezmesh
{

using VertexId = std::int32_t;
using EdgeId = std::int32_t;
using TriangleId = std::int32_t;
// A boundary segment of a triangulation under construction (Mesh/LogicalTriangulation.h).
using SegmentId = std::int32_t;
constexpr std::int32_t NoId = -1;

} // namespace bezmesh

#endif
