// SPDX-License-Identifier: BSD-3-Clause
// What MeshSimulation holds between steps, counted by CountedHeap's operator new (live
// heap bytes, as the allocator holds them): a binary of its own, so that the other tests
// allocate as usual.
#include "Simulation/Simulation.h"

#include "../CountedHeap.h"
#include "../Operations/OperationsTestSupport.h"
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

namespace bezmesh
{
namespace
{
// The live bytes of a copy of the mesh.
long long bytesOf(const CurvedMesh& mesh)
{
  const long long before = heap::liveBytes();
  const CurvedMesh copy = mesh;
  return heap::liveBytes() - before;
}

SimulationSettings shearSettings(const ParallelFor& parallelFor)
{
  SimulationSettings settings;
  settings.dt = 0.1;
  settings.parallelFor = parallelFor;
  return settings;
}

// A simulation of one object keeps two working meshes and the batch of advected points
// (3.5-4 times its mesh in all, Simulation.h): released, at least two meshes' worth goes,
// and the next step takes it again.
TEST(SimulationMemory, ReleaseGivesBackTheWorkingMeshesOfOneObject)
{
  const Boundary disc{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 24) } } };
  MeshSimulation simulation(test::meshOf(disc, 0.05), shearSettings(ParallelFor()));
  const ShearField shear(0.2);
  for (int s = 0; s < 2; ++s)
  {
    ASSERT_TRUE(simulation.advance(shear).status.isOk());
  }
  const long long mesh = bytesOf(simulation.mesh());
  ASSERT_GT(mesh, 1000000); // thousands of triangles
  const long long held = heap::liveBytes();
  simulation.releaseStepMemory();
  const long long released = held - heap::liveBytes();
  EXPECT_GT(released, 2 * mesh);
  simulation.releaseStepMemory(); // nothing left to release
  EXPECT_EQ(heap::liveBytes(), held - released);
  ASSERT_TRUE(simulation.advance(shear).status.isOk());
  EXPECT_GT(heap::liveBytes() - (held - released), 2 * mesh);
}

// Of several objects, a simulation keeps each object's mesh (and its curves' refits):
// released, at least the mesh's worth goes.
TEST(SimulationMemory, ReleaseGivesBackTheKeptObjects)
{
  Boundary discs;
  for (int k = 0; k < 4; ++k)
  {
    discs.push_back(BoundaryLoop{ { circleSpline(Point2(0.0, 3.0 * k), 1.0, 24) } });
  }
  MeshSimulation simulation(test::meshOf(discs, 0.1), shearSettings(threadedFor(2)));
  const ShearField shear(0.2);
  for (int s = 0; s < 2; ++s)
  {
    ASSERT_TRUE(simulation.advance(shear).status.isOk());
  }
  const long long mesh = bytesOf(simulation.mesh());
  const long long held = heap::liveBytes();
  simulation.releaseStepMemory();
  EXPECT_GT(held - heap::liveBytes(), mesh);
}

} // namespace
} // namespace bezmesh
