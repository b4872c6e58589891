// What MeshSimulation holds between steps, counted by a global operator new (live heap
// bytes, as the allocator holds them): a binary of its own, so that the other tests
// allocate as usual.
#include "Simulation/Simulation.h"

#include "../Operations/OperationsTestSupport.h"
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
std::atomic<long long> liveBytes{ 0 };

void* countedAllocation(std::size_t size)
{
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p)
  {
    throw std::bad_alloc();
  }
  liveBytes += static_cast<long long>(malloc_usable_size(p));
  return p;
}

void countedRelease(void* p) noexcept
{
  if (p)
  {
    liveBytes -= static_cast<long long>(malloc_usable_size(p));
    std::free(p);
  }
}
} // namespace

void* operator new(std::size_t size)
{
  return countedAllocation(size);
}
void* operator new[](std::size_t size)
{
  return countedAllocation(size);
}
void operator delete(void* p) noexcept
{
  countedRelease(p);
}
void operator delete[](void* p) noexcept
{
  countedRelease(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  countedRelease(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  countedRelease(p);
}

namespace bezmesh
{
namespace
{
// The live bytes of a copy of the mesh.
long long bytesOf(const CurvedMesh& mesh)
{
  const long long before = liveBytes.load();
  const CurvedMesh copy = mesh;
  return liveBytes.load() - before;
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
  ASSERT_GT(mesh, 100000); // about 2500 triangles
  const long long held = liveBytes.load();
  simulation.releaseStepMemory();
  const long long released = held - liveBytes.load();
  EXPECT_GT(released, 2 * mesh);
  simulation.releaseStepMemory(); // nothing left to release
  EXPECT_EQ(liveBytes.load(), held - released);
  ASSERT_TRUE(simulation.advance(shear).status.isOk());
  EXPECT_GT(liveBytes.load() - (held - released), 2 * mesh);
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
  const long long held = liveBytes.load();
  simulation.releaseStepMemory();
  EXPECT_GT(held - liveBytes.load(), mesh);
}

} // namespace
} // namespace bezmesh
