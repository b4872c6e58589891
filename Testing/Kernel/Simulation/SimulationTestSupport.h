// SPDX-License-Identifier: BSD-3-Clause
// Shared by the simulation's tests: meshes of several objects and a flow that drives objects
// into each other.
#ifndef bezmesh_SimulationTestSupport_h
#define bezmesh_SimulationTestSupport_h

#include "Mesh/CanonicalMesh.h"
#include "Mesh/CurvedMesh.h"
#include "Simulation/VelocityField.h"

#include <cstddef>
#include <vector>

namespace bezmesh
{
namespace test
{

// Objects left of x = 0 move right, those right of it move left, rigidly at speed 1.
class ApproachField : public VelocityField
{
public:
  Point2 velocity(const Point2& x, double) const override
  {
    return Point2(x.x() > 0.0 ? -1.0 : 1.0, 0.0);
  }
  bool isSteady() const override { return true; }
};

// Two meshes as one (b's vertices after a's, b's loops and objects numbered after a's).
inline CurvedMesh sideBySide(const CurvedMesh& a, const CurvedMesh& b)
{
  MeshInput joined = canonicalMeshInput(a);
  const std::size_t first = joined.triangles.size();
  std::vector<int> loops;
  for (int l = 0; l < b.loopCount(); ++l)
  {
    loops.push_back(a.loopCount() + l);
  }
  appendMeshInput(joined, canonicalMeshInput(b), loops);
  for (std::size_t j = first; j < joined.objectIds.size(); ++j)
  {
    joined.objectIds[j] += a.loopCount();
  }
  return CurvedMesh::fromTriangles(joined);
}

} // namespace test
} // namespace bezmesh

#endif
