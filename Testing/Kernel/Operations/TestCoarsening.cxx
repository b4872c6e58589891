// SPDX-License-Identifier: BSD-3-Clause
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
#include <vector>

using namespace bezmesh;

namespace
{

// Largest distance from the samples of `curve` (16 per piece) to a dense polyline of
// `reference` (200 points per piece). The polyline is within h^2 |C''| / 8 ~ 1e-9 of the
// reference curve (pieces of length ~0.035 on the unit circle), far below the figures
// measured.
double distanceToCurve(const QuadraticBSpline& curve, const QuadraticBSpline& reference)
{
  PointList dense;
  for (int i = 0; i < reference.pieceCount(); ++i)
  {
    const auto [t0, t1] = reference.pieceRange(i);
    for (int k = 0; k < 200; ++k)
    {
      dense.push_back(reference.evaluate(t0 + (t1 - t0) * k / 200.0));
    }
  }
  dense.push_back(dense.front());
  double result = 0.0;
  for (int i = 0; i < curve.pieceCount(); ++i)
  {
    const auto [t0, t1] = curve.pieceRange(i);
    for (int k = 0; k < 16; ++k)
    {
      const Point2 p = curve.evaluate(t0 + (t1 - t0) * k / 16.0);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j + 1 < dense.size(); ++j)
      {
        const Point2 d = dense[j + 1] - dense[j];
        const double f = std::clamp((p - dense[j]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (dense[j] + f * d - p).squaredNorm());
      }
      result = std::max(result, std::sqrt(best));
    }
  }
  return result;
}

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
  CoarseningOptions options;
  options.boundaryTolerance = 0.0; // every boundary vertex kept: the curves are unchanged
  const auto start = std::chrono::steady_clock::now();
  const CoarseningResult result = coarsen(mesh, options);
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
  EXPECT_EQ(result.boundaryCandidates, 0);
  EXPECT_EQ(result.boundaryRemoved + result.boundaryRefused, 0);
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str(); // every triangle certified, Delaunay
  test::expectSameCurves(original, mesh);
  EXPECT_NEAR(mesh.totalArea(), original.totalArea(), 1e-12); // the domain is unchanged
}

// The selection, found with grids, is the paper's greedy packing done by brute force:
// balls of radius f / 2 (f = defaultSpacing) in the order kept boundary vertices,
// boundary candidates, interior ones, each by radius, each kept unless it meets a kept
// ball. A disc with a hole of about 2e4 vertices, graded and not.
TEST(Coarsening, SelectionIsTheGreedyPackingByBruteForce)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.02;
  TriangulationResult triangulated =
    triangulate(test::circleWithHole(0.2, 16, Point2(0.3, 0.2)), settings);
  ASSERT_TRUE(triangulated.status.isOk()) << triangulated.status.message();
  const CurvedMesh& original = triangulated.mesh;
  ASSERT_GT(original.vertexCount(), 15000);
  for (const double grading : { 0.5, 0.0 })
  {
    CoarseningOptions options;
    options.grading = grading;
    const std::vector<VertexId> candidates = boundaryCandidates(original, options.boundaryTolerance);
    struct Ball
    {
      VertexId v;
      int kind;
      double radius;
    };
    std::vector<Point2> boundary;
    for (const VertexId v : original.vertexIds())
    {
      if (isBoundaryVertex(original, v))
      {
        boundary.push_back(original.position(v));
      }
    }
    std::vector<Ball> balls;
    for (const VertexId v : original.vertexIds())
    {
      const bool onBoundary = isBoundaryVertex(original, v);
      const int kind = !onBoundary ? 2
        : (std::binary_search(candidates.begin(), candidates.end(), v) ? 1 : 0);
      // f = max(mean edge length, grading x distance to the nearest boundary vertex).
      const std::vector<VertexId> around = original.verticesAround(v);
      double f = 0.0;
      for (const VertexId w : around)
      {
        f += (original.position(w) - original.position(v)).norm();
      }
      f /= static_cast<double>(around.size());
      if (!onBoundary)
      {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Point2& q : boundary)
        {
          nearest = std::min(nearest, (q - original.position(v)).squaredNorm());
        }
        f = std::max(f, grading * std::sqrt(nearest));
      }
      balls.push_back({ v, kind, 0.5 * f });
    }
    std::stable_sort(balls.begin(), balls.end(), [](const Ball& x, const Ball& y)
      { return x.kind != y.kind ? x.kind < y.kind : x.radius < y.radius; });
    std::vector<Ball> kept;
    std::vector<VertexId> doomed;
    for (const Ball& ball : balls)
    {
      bool meets = false;
      for (std::size_t k = 0; k < kept.size() && !meets && ball.kind != 0; ++k)
      {
        const double reach = ball.radius + kept[k].radius;
        meets = (original.position(ball.v) - original.position(kept[k].v)).squaredNorm() < reach * reach;
      }
      if (meets)
      {
        doomed.push_back(ball.v);
      }
      else
      {
        kept.push_back(ball);
      }
    }
    CurvedMesh mesh = original;
    const CoarseningResult result = coarsen(mesh, options);
    ASSERT_TRUE(result.status.isOk());
    EXPECT_EQ(result.selected, static_cast<int>(kept.size())) << "grading " << grading;
    EXPECT_EQ(result.removed + result.refused, static_cast<int>(doomed.size()));
    int doomedAndAlive = 0;
    for (const VertexId v : doomed)
    {
      doomedAndAlive += mesh.isVertexAlive(v) ? 1 : 0;
    }
    EXPECT_EQ(doomedAndAlive, result.refused); // every other doomed vertex went
    std::printf("greedy packing, grading %.1f: %d vertices, %zu kept, %zu doomed\n", grading,
      original.vertexCount(), kept.size(), doomed.size());
  }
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
  options.boundaryTolerance = 0.0;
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
  options.boundaryTolerance = -1e-3;
  EXPECT_THROW(coarsen(mesh, options), InputError);
  options.boundaryTolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(coarsen(mesh, options), InputError);
  EXPECT_THROW(boundaryCandidates(mesh, -1.0), InputError);
  options.boundaryTolerance = 1e-3;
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

// The default coarsens the boundary too (paper 5.2.5): Douglas-Peucker on the de Boor
// polygon picks the candidates, the ball selection and removeBoundaryVertex do the rest.
TEST(Coarsening, RefinedCircleCoarsensItsBoundary)
{
  CurvedMesh mesh = test::circleMesh(0.05, 16);
  const CurvedMesh original = mesh;
  const QuadraticBSpline before = original.boundaryCurve(0, 0);
  const CoarseningResult result = coarsen(mesh);
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  const QuadraticBSpline after = mesh.boundaryCurve(0, 0);
  const double distance = distanceToCurve(after, before);
  const double areaChange = mesh.totalArea() - original.totalArea();
  std::printf("boundary: %d -> %d vertices (%d candidates, %d removed, %d refused), "
              "largest removal deviation %.3g (relative), distance to the old curve %.3g, "
              "area change %.3g\n",
    before.pieceCount(), after.pieceCount(), result.boundaryCandidates, result.boundaryRemoved,
    result.boundaryRefused, result.maxDeviation, distance, areaChange);
  EXPECT_EQ(after.pieceCount(), before.pieceCount() - result.boundaryRemoved);
  EXPECT_GE(4 * result.boundaryRemoved, before.pieceCount()); // at least a quarter go
  EXPECT_LE(result.boundaryRemoved + result.boundaryRefused, result.boundaryCandidates);
  EXPECT_LE(result.maxDeviation, CoarseningOptions().boundaryDeletion.maxDeviation);
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str(); // certified, Delaunay, one C1 curve
  EXPECT_TRUE(after.isClosed());
  // The domain changes only between the two curves: |dA| <= perimeter * distance (the
  // band between them, to first order; the perimeter is 2 pi up to 1e-4).
  EXPECT_LE(std::abs(areaChange), 2.0 * std::acos(-1.0) * distance * 1.01);
  // Each removal moves the curve by at most maxDeviation times its size (2.83 here) on its
  // own span; the final curve stays within that of the original.
  EXPECT_LE(distance, 1e-3 * 2.0 * std::sqrt(2.0));
}

// Straight sides: every inner de Boor point lies on the chord, so Douglas-Peucker drops
// them all and every boundary vertex but the four corners is a candidate.
TEST(Coarsening, BoundaryCandidatesOfARectangle)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.3;
  TriangulationResult triangulated =
    triangulate(Boundary{ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 2) }, settings);
  ASSERT_TRUE(triangulated.status.isOk()) << triangulated.status.message();
  CurvedMesh& mesh = triangulated.mesh;
  const int boundary = mesh.vertexCount() - interiorCount(mesh);
  const std::vector<VertexId> candidates = boundaryCandidates(mesh, 1e-3);
  EXPECT_EQ(static_cast<int>(candidates.size()), boundary - 4);
  for (const VertexId v : candidates)
  {
    EXPECT_FALSE(mesh.vertex(v).corner);
  }
  EXPECT_TRUE(boundaryCandidates(mesh, 0.0).empty());
  // Coarsened, the sides stay straight (removals are exact) and the area is 2.
  const CoarseningResult result = coarsen(mesh);
  EXPECT_GT(result.boundaryRemoved, 0);
  EXPECT_TRUE(mesh.isValid());
  EXPECT_NEAR(mesh.totalArea(), 2.0, 1e-12);
}

// The hook replaces the built-in removal: called once per vertex selected for removal;
// calling removeVertex from it gives the built-in result.
TEST(Coarsening, RemovalHook)
{
  CurvedMesh builtIn = test::circleMesh(0.1, 12);
  CurvedMesh hooked = builtIn;
  CoarseningOptions options;
  options.boundaryTolerance = 1e-2; // a coarse boundary: some candidates on 12 pieces
  const CoarseningResult expected = coarsen(builtIn, options);
  int calls = 0;
  options.remove = [&calls, &options](CurvedMesh& mesh, VertexId v)
  {
    ++calls;
    return removeVertex(mesh, v, options).done();
  };
  const CoarseningResult result = coarsen(hooked, options);
  EXPECT_EQ(calls, expected.removed + expected.refused);
  EXPECT_EQ(result.removed, expected.removed);
  EXPECT_EQ(result.boundaryRemoved, expected.boundaryRemoved);
  EXPECT_EQ(hooked.vertexCount(), builtIn.vertexCount());
  EXPECT_GT(result.boundaryRemoved, 0);
  test::expectSameCurves(builtIn, hooked);
  // A hook that refuses everything: nothing changes, every selection counted as refused.
  CurvedMesh untouched = test::circleMesh(0.1, 12);
  const int count = untouched.vertexCount();
  options.remove = [](CurvedMesh&, VertexId) { return false; };
  const CoarseningResult none = coarsen(untouched, options);
  EXPECT_EQ(none.removed, 0);
  EXPECT_EQ(none.refused, expected.removed + expected.refused);
  EXPECT_EQ(none.boundaryRefused, expected.boundaryRemoved + expected.boundaryRefused);
  EXPECT_EQ(untouched.vertexCount(), count);
}
