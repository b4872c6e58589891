// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/PointLocation.h"

#include "MeshTestSupport.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/PointInCurvedTriangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace bezmesh;

namespace
{

constexpr double kEps = 1e-10; // ground truth and location agree on this boundary band

// Ground truth by brute force: the triangles whose curved region holds p.
struct Truth
{
  std::vector<TriangleId> inside;
  std::vector<TriangleId> onBoundary;
};

Truth groundTruth(const CurvedMesh& mesh, const Point2& p)
{
  Truth truth;
  for (const TriangleId t : mesh.triangleIds())
  {
    const PointInTriangleResult r = pointInCurvedTriangle(mesh.bezierTriangle(t), p, kEps);
    if (r.membership == TriangleMembership::Inside)
    {
      truth.inside.push_back(t);
    }
    else if (r.membership == TriangleMembership::OnBoundary)
    {
      truth.onBoundary.push_back(t);
    }
  }
  return truth;
}

bool inLogical(const CurvedMesh& mesh, TriangleId t, const Point2& p)
{
  const auto c = mesh.logicalTriangle(t);
  return orient2d(c[0], c[1], p) != Sign::Negative && orient2d(c[1], c[2], p) != Sign::Negative &&
    orient2d(c[2], c[0], p) != Sign::Negative;
}

struct Tally
{
  int points = 0;
  int inside = 0;
  int outside = 0;
  int boundary = 0;
  int carrier = 0; // the curved triangle differs from the logical one there
  int bruteForce = 0;
  long steps = 0;
};

// Checks locate against the ground truth at p; returns what it saw.
void checkPoint(const CurvedMesh& mesh, const Point2& p, TriangleId hint, Tally& tally)
{
  LocationOptions options;
  options.eps = kEps;
  const LocationResult result = locate(mesh, p, hint, options);
  const Truth truth = groundTruth(mesh, p);
  ++tally.points;
  tally.steps += result.steps;
  tally.bruteForce += result.usedBruteForce ? 1 : 0;
  if (!truth.inside.empty())
  {
    // Valid curved triangles do not overlap: exactly one holds an interior point.
    ASSERT_EQ(truth.inside.size(), 1u);
    ++tally.inside;
    ASSERT_EQ(result.status, LocationStatus::Found) << p.transpose();
    EXPECT_EQ(result.triangle, truth.inside[0]) << p.transpose();
    EXPECT_FALSE(result.onBoundary);
    tally.carrier += inLogical(mesh, truth.inside[0], p) ? 0 : 1;
    // invert gives coordinates of p itself (residual at rounding level for size ~ 10).
    const Point2 back =
      toBezierTriangle(mesh.bezierTriangle(result.triangle)).evaluate(result.coords);
    EXPECT_LT((back - p).norm(), 1e-12);
  }
  else if (!truth.onBoundary.empty())
  {
    ++tally.boundary;
    ASSERT_EQ(result.status, LocationStatus::Found) << p.transpose();
    EXPECT_TRUE(result.onBoundary);
    EXPECT_NE(std::find(truth.onBoundary.begin(), truth.onBoundary.end(), result.triangle),
      truth.onBoundary.end());
  }
  else
  {
    ++tally.outside;
    EXPECT_EQ(result.status, LocationStatus::Outside) << p.transpose();
    EXPECT_EQ(result.triangle, NoId);
  }
}

CurvedMesh randomDelaunay(int points, unsigned seed, double range)
{
  CurvedMesh mesh = test::bigTriangleMesh();
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-range, range);
  for (int i = 0; i < points; ++i)
  {
    test::insertDelaunay(mesh, Point2(coordinate(random), coordinate(random)));
  }
  return mesh;
}

// Curves interior edges at random: each control point is moved off its chord's midpoint by
// up to `amount` times the edge length, where the mesh accepts the move (stays valid).
int curveInteriorEdges(CurvedMesh& mesh, double amount, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-amount, amount);
  int moved = 0;
  for (const EdgeId e : mesh.edgeIds())
  {
    if (mesh.isBoundaryEdge(e))
    {
      continue;
    }
    const MeshEdge& edge = mesh.edge(e);
    const Point2 a = mesh.position(edge.vertices[0]);
    const Point2 b = mesh.position(edge.vertices[1]);
    const Point2 normal(b.y() - a.y(), a.x() - b.x());
    moved += mesh.moveEdgeControlPoint(e, test::mid(a, b) + offset(random) * normal).done();
  }
  return moved;
}

} // namespace

TEST(PointLocation, StraightMeshRandomPoints)
{
  const CurvedMesh mesh = randomDelaunay(60, 5, 10.0);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> coordinate(-12.0, 12.0);
  Tally tally;
  TriangleId hint = NoId;
  for (int i = 0; i < 2000; ++i)
  {
    const Point2 p(coordinate(random), coordinate(random));
    checkPoint(mesh, p, hint, tally);
    // The walk alone ends in a logical triangle containing p (closed).
    const WalkResult walk = walkLogical(mesh, p, hint);
    ASSERT_EQ(walk.status, LocationStatus::Found);
    EXPECT_TRUE(inLogical(mesh, walk.triangle, p));
    hint = walk.triangle;
  }
  EXPECT_EQ(tally.inside, 2000);
  EXPECT_EQ(tally.bruteForce, 0);
  std::printf("[ figures  ] straight mesh, %d triangles: %d points, mean walk %.1f steps\n",
    mesh.triangleCount(), tally.points, double(tally.steps) / tally.points);
}

TEST(PointLocation, CurvedMeshCarrierRegions)
{
  // The annulus: outer edges bulge out of the logical domain, inner edges into it (their
  // carrier regions belong to the hole); interior edges curved at random on top.
  test::Annulus annulus = test::annulus(12, 4.0, 2.0);
  CurvedMesh mesh = CurvedMesh::fromTriangles(annulus.input);
  mesh.restoreDelaunay();
  for (int k = 0; k < 3; ++k)
  {
    ASSERT_TRUE(mesh.splitEdge(mesh.boundaryEdges(0, 0)[k], 0.5).done());
  }
  mesh.restoreDelaunay();
  const int curved = curveInteriorEdges(mesh, 0.2, 4);
  EXPECT_GT(curved, 10);
  ASSERT_TRUE(mesh.check(MeshCheckOptions{ true, true, true, false, 1e-10 }).valid);

  std::mt19937 random(21);
  std::uniform_real_distribution<double> coordinate(-4.3, 4.3);
  Tally tally;
  TriangleId hint = NoId;
  for (int i = 0; i < 4000; ++i)
  {
    const Point2 p(coordinate(random), coordinate(random));
    checkPoint(mesh, p, hint, tally);
    hint = static_cast<TriangleId>(i % mesh.triangleCount());
  }
  // Points just beside the curved edges, on both sides: where logical and curved differ.
  for (const EdgeId e : mesh.edgeIds())
  {
    const BezierCurve curve = mesh.edgeCurve(e);
    for (const double t : { 0.25, 0.5, 0.7 })
    {
      const Point2 c = curve.evaluate(t);
      const Point2 d = curve.derivativeAt(t);
      const Point2 normal = Point2(-d.y(), d.x()).normalized();
      for (const double side : { -1e-3, 1e-3, -1e-6, 1e-6 })
      {
        checkPoint(mesh, c + side * normal, NoId, tally);
      }
      // On the curve itself (within rounding): on a boundary.
      checkPoint(mesh, c, NoId, tally);
    }
  }
  // At the vertices.
  for (const VertexId v : mesh.vertexIds())
  {
    checkPoint(mesh, mesh.position(v), NoId, tally);
  }
  EXPECT_GT(tally.carrier, 100);
  EXPECT_GT(tally.outside, 1000);
  EXPECT_GT(tally.boundary, 100);
  std::printf("[ figures  ] curved annulus, %d triangles (%d curved interior edges): %d points, "
              "%d inside (%d in carrier regions), %d on boundaries, %d outside, %d brute-force "
              "fallbacks, mean walk %.1f steps\n",
    mesh.triangleCount(), curved, tally.points, tally.inside, tally.carrier, tally.boundary,
    tally.outside, tally.bruteForce, double(tally.steps) / tally.points);
}

TEST(PointLocation, DegenerateWalksOnLattice)
{
  // Lattice points: walks run along collinear edges and through vertices.
  CurvedMesh mesh = test::bigTriangleMesh();
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i)
      test::insertDelaunay(mesh, Point2(i, j));
  ASSERT_TRUE(mesh.isValid());
  Tally tally;
  for (int j = -8; j <= 8; ++j)
  {
    for (int i = -8; i <= 8; ++i)
    {
      // Vertices, edge midpoints and cell centres of the lattice, from far hints.
      const Point2 p(0.5 * i, 0.5 * j);
      checkPoint(mesh, p, 0, tally);
      const WalkResult walk = walkLogical(mesh, p, 0);
      ASSERT_EQ(walk.status, LocationStatus::Found);
      EXPECT_TRUE(inLogical(mesh, walk.triangle, p));
    }
  }
  EXPECT_EQ(tally.bruteForce, 0);
  EXPECT_GT(tally.boundary, 200);
}

TEST(PointLocation, BudgetAndFallback)
{
  const CurvedMesh mesh = randomDelaunay(40, 8, 10.0);
  LocationOptions options;
  options.maxSteps = 1;
  const Point2 far(9.0, -9.0);
  // Start at the triangle farthest from p: one step does not get there.
  TriangleId start = 0;
  double distance = 0.0;
  for (const TriangleId t : mesh.triangleIds())
  {
    const auto c = mesh.logicalTriangle(t);
    const double d = ((c[0] + c[1] + c[2]) / 3.0 - far).norm();
    if (d > distance && (c[0].cwiseAbs().maxCoeff() < 20.0))
    {
      distance = d;
      start = t;
    }
  }
  const WalkResult walk = walkLogical(mesh, far, start, options);
  EXPECT_EQ(walk.status, LocationStatus::Failed);
  const LocationResult result = locate(mesh, far, start, options);
  ASSERT_EQ(result.status, LocationStatus::Found);
  EXPECT_TRUE(result.usedBruteForce);
  EXPECT_TRUE(inLogical(mesh, result.triangle, far));
  options.bruteForceFallback = false;
  EXPECT_EQ(locate(mesh, far, start, options).status, LocationStatus::Outside);
}

TEST(PointLocation, BadInput)
{
  const CurvedMesh mesh = randomDelaunay(10, 2, 10.0);
  EXPECT_THROW(locate(mesh, Point2(std::nan(""), 0.0)), InputError);
  EXPECT_THROW(locate(mesh, Point2(std::numeric_limits<double>::infinity(), 0.0)), InputError);
  LocationOptions options;
  options.maxSteps = -1;
  EXPECT_THROW(locate(mesh, Point2(0, 0), NoId, options), InputError);
  options.maxSteps = 0;
  options.eps = -1.0;
  EXPECT_THROW(locate(mesh, Point2(0, 0), NoId, options), InputError);
  EXPECT_THROW(walkLogical(CurvedMesh(), Point2(0, 0)), InputError);
  // Outside the whole mesh; a dead or out-of-range hint is replaced.
  const LocationResult outside = locate(mesh, Point2(500, 500), 12345);
  EXPECT_EQ(outside.status, LocationStatus::Outside);
  EXPECT_TRUE(outside.usedBruteForce);
  EXPECT_EQ(locate(mesh, Point2(0.1, 0.2), -7).status, LocationStatus::Found);
}
