#include "Operations/Coarsening.h"

#include "../Mesh/MeshTestSupport.h"
#include "OperationsTestSupport.h"

#include "Geometry/Shapes.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Triangulate.h"
#include "Operations/VertexDeletion.h"
#include "Predicates/TriangleValidity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

using namespace bezmesh;

namespace
{

double minAngle(const CurvedMesh& mesh)
{
  double result = 10.0;
  for (const TriangleId t : mesh.triangleIds())
  {
    result = std::min(result, logicalMinAngle(mesh.bezierTriangle(t)));
  }
  return result;
}

int interiorCount(const CurvedMesh& mesh)
{
  int count = 0;
  for (const VertexId v : mesh.vertexIds())
  {
    count += isBoundaryVertex(mesh, v) ? 0 : 1;
  }
  return count;
}

} // namespace

TEST(Coarsening, RefinedCircleBackToCoarse)
{
  CurvedMesh mesh = test::circleMesh(0.05, 16);
  const CurvedMesh original = mesh;
  const int interiorBefore = interiorCount(mesh);
  ASSERT_GT(interiorBefore, 500);
  const auto start = std::chrono::steady_clock::now();
  const CoarseningResult result = coarsen(mesh);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  const int interiorAfter = interiorCount(mesh);
  std::printf("coarsen: %d -> %d vertices (%d -> %d interior), removed %d, refused %d, "
              "selected %d, %.3f s; min logical angle %.3f -> %.3f rad\n",
    result.verticesBefore, result.verticesAfter, interiorBefore, interiorAfter, result.removed,
    result.refused, result.selected, seconds, minAngle(original), minAngle(mesh));
  EXPECT_EQ(result.verticesBefore, original.vertexCount());
  EXPECT_EQ(result.verticesAfter, mesh.vertexCount());
  EXPECT_EQ(result.verticesBefore - result.removed, result.verticesAfter);
  EXPECT_EQ(result.removed + result.refused + result.selected, result.verticesBefore);
  EXPECT_LE(2 * interiorAfter, interiorBefore); // at least 2x fewer interior vertices
  EXPECT_EQ(result.boundaryVertices, original.vertexCount() - interiorBefore);
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str(); // every triangle certified, Delaunay
  test::expectSameCurves(original, mesh);
  EXPECT_NEAR(mesh.totalArea(), original.totalArea(), 1e-12); // the domain is unchanged
}

TEST(Coarsening, SmallSpacingKeepsEverything)
{
  CurvedMesh mesh = test::circleMesh(0.2, 12);
  const int before = mesh.vertexCount();
  CoarseningOptions options;
  // Balls of radius 1e-6: far smaller than any edge, so none meet.
  options.spacing = [](const Point2&) { return 2e-6; };
  const CoarseningResult result = coarsen(mesh, options);
  EXPECT_EQ(result.removed, 0);
  EXPECT_EQ(result.refused, 0);
  EXPECT_EQ(result.selected, before);
  EXPECT_EQ(mesh.vertexCount(), before);
}

TEST(Coarsening, HugeSpacingLeavesOnlyTheBoundary)
{
  CurvedMesh mesh = test::circleMesh(0.2, 12);
  const CurvedMesh original = mesh;
  CoarseningOptions options;
  options.spacing = [](const Point2&) { return 100.0; }; // every ball meets the boundary's
  const CoarseningResult result = coarsen(mesh, options);
  EXPECT_EQ(result.selected, result.boundaryVertices);
  EXPECT_EQ(result.removed + result.refused, interiorCount(original));
  EXPECT_EQ(interiorCount(mesh), result.refused);
  EXPECT_TRUE(mesh.isValid());
  test::expectSameCurves(original, mesh);
}

TEST(Coarsening, Budget)
{
  CurvedMesh mesh = test::circleMesh(0.1, 12);
  CoarseningOptions options;
  options.maxDeletions = 5;
  const CoarseningResult result = coarsen(mesh, options);
  EXPECT_EQ(result.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(result.removed + result.refused, 5);
  EXPECT_TRUE(mesh.isValid());
}

TEST(Coarsening, BadInput)
{
  CurvedMesh mesh = test::circleMesh(0.2, 12);
  const int before = mesh.vertexCount();
  CoarseningOptions options;
  options.spacingScale = 0.0;
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.spacingScale = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.spacingScale = 1.0;
  options.grading = -0.5;
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.grading = std::numeric_limits<double>::infinity();
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.grading = 0.5;
  options.maxDeletions = -1;
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.maxDeletions = 10;
  options.spacing = [](const Point2&) { return std::numeric_limits<double>::quiet_NaN(); };
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.spacing = [](const Point2&) { return -1.0; };
  EXPECT_THROW(coarsen(mesh, options), InputError);
  EXPECT_EQ(mesh.vertexCount(), before); // nothing deleted before the checks
  // An empty mesh: nothing to do.
  CurvedMesh empty;
  const CoarseningResult none = coarsen(empty);
  EXPECT_TRUE(none.status.isOk());
  EXPECT_EQ(none.verticesBefore, 0);
  EXPECT_EQ(none.verticesAfter, 0);
}

TEST(Coarsening, DefaultSpacingOfAFan)
{
  // Vertex 0 at the origin, four neighbours at distance 1 on the domain's boundary: the
  // mean edge length is 1 and the nearest boundary vertex is at distance 1.
  MeshInput input;
  input.vertices = { Point2(0, 0), Point2(1, 0), Point2(0, 1), Point2(-1, 0), Point2(0, -1) };
  for (int i = 0; i < 4; ++i)
  {
    const VertexId a = 1 + i;
    const VertexId b = 1 + (i + 1) % 4;
    input.triangles.push_back({ { 0, a, b } });
    const Point2& pa = input.vertices[a];
    const Point2& pb = input.vertices[b];
    input.edgeControlPoints.push_back({ { 0.5 * pa, 0.5 * (pa + pb), 0.5 * pb } });
  }
  const CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  EXPECT_EQ(defaultSpacing(mesh, 0), 1.0);
  EXPECT_EQ(defaultSpacing(mesh, 0, 3.0), 3.0);
  // A boundary vertex: its mean edge length, (1 + sqrt 2 + sqrt 2) / 3 ... edges to 0, 2, 4.
  EXPECT_DOUBLE_EQ(defaultSpacing(mesh, 1), (1.0 + 2.0 * std::sqrt(2.0)) / 3.0);
}
