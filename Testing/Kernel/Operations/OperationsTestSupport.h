// Meshes shared by the operations tests.
#ifndef bezmesh_OperationsTestSupport_h
#define bezmesh_OperationsTestSupport_h

#include "Geometry/Shapes.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Triangulate.h"

#include <gtest/gtest.h>

#include <utility>

namespace bezmesh
{
namespace test
{

// The unit circle (controlPoints de Boor points) triangulated with the size bound.
inline CurvedMesh circleMesh(double maxSize, int controlPoints)
{
  BoundaryLoop loop;
  loop.curves.push_back(bezmesh::circleSpline(Point2::Zero(), 1.0, controlPoints));
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(Boundary{ loop }, settings);
  EXPECT_TRUE(result.status.isOk()) << result.status.message();
  return std::move(result.mesh);
}

} // namespace test
} // namespace bezmesh

#endif
