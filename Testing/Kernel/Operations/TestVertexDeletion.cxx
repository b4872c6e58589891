// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/VertexDeletion.h"

#include "../Mesh/MeshTestSupport.h"
#include "OperationsTestSupport.h"
#include "Geometry/Constants.h"
#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Mesh/CurvedMesh.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/Triangulate.h"
#include "Predicates/ExactPredicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace bezmesh;
using test::mid;

namespace
{

using TriangleKey = std::array<VertexId, 3>;

TriangleKey sortedKey(TriangleKey v)
{
  std::sort(v.begin(), v.end());
  return v;
}

std::set<TriangleKey> triangleSet(const CurvedMesh& mesh)
{
  std::set<TriangleKey> result;
  for (const TriangleId t : mesh.triangleIds())
  {
    result.insert(sortedKey(mesh.triangle(t).v));
  }
  return result;
}

// Brute force: the triangles of alive vertices whose circumcircle holds no other alive
// vertex. For points in general position (random doubles) this is the Delaunay
// triangulation of the points.
std::set<TriangleKey> bruteForceDelaunay(const CurvedMesh& mesh)
{
  const std::vector<VertexId> ids = mesh.vertexIds();
  std::set<TriangleKey> result;
  const std::size_t n = ids.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      for (std::size_t k = j + 1; k < n; ++k)
      {
        Point2 a = mesh.position(ids[i]);
        Point2 b = mesh.position(ids[j]);
        Point2 c = mesh.position(ids[k]);
        const Sign turn = orient2d(a, b, c);
        if (turn == Sign::Zero)
        {
          continue;
        }
        if (turn == Sign::Negative)
        {
          std::swap(b, c);
        }
        bool empty = true;
        for (std::size_t m = 0; m < n && empty; ++m)
        {
          if (m != i && m != j && m != k &&
            incircle(a, b, c, mesh.position(ids[m])) != Sign::Negative)
          {
            empty = false;
          }
        }
        if (empty)
        {
          result.insert(sortedKey({ { ids[i], ids[j], ids[k] } }));
        }
      }
    }
  }
  return result;
}

void expectValid(const CurvedMesh& mesh)
{
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str();
}

bool sameVertex(const MeshVertex& x, const MeshVertex& y)
{
  auto same = [](double p, double q) { return (std::isnan(p) && std::isnan(q)) || p == q; };
  return x.alive == y.alive && x.position == y.position && x.triangle == y.triangle &&
    x.corner == y.corner && x.boundary.loop == y.boundary.loop &&
    x.boundary.curve == y.boundary.curve && same(x.boundary.parameter, y.boundary.parameter) &&
    x.boundary.endingCurve == y.boundary.endingCurve &&
    same(x.boundary.endingParameter, y.boundary.endingParameter);
}

bool sameEdge(const MeshEdge& x, const MeshEdge& y)
{
  auto same = [](double p, double q) { return (std::isnan(p) && std::isnan(q)) || p == q; };
  return x.alive == y.alive && x.vertices == y.vertices && x.triangles == y.triangles &&
    x.controlPoint == y.controlPoint && x.constraint == y.constraint &&
    x.boundary.loop == y.boundary.loop && x.boundary.curve == y.boundary.curve &&
    x.boundary.piece == y.boundary.piece &&
    same(x.boundary.startParameter, y.boundary.startParameter) &&
    same(x.boundary.endParameter, y.boundary.endParameter);
}

// Every record, alive or dead, by id.
void expectSameRecords(const CurvedMesh& before, const CurvedMesh& after)
{
  ASSERT_EQ(before.vertexIdEnd(), after.vertexIdEnd());
  ASSERT_EQ(before.edgeIdEnd(), after.edgeIdEnd());
  ASSERT_EQ(before.triangleIdEnd(), after.triangleIdEnd());
  for (VertexId v = 0; v < before.vertexIdEnd(); ++v)
  {
    ASSERT_EQ(before.isVertexAlive(v), after.isVertexAlive(v));
    if (before.isVertexAlive(v))
    {
      EXPECT_TRUE(sameVertex(before.vertex(v), after.vertex(v))) << "vertex " << v;
    }
  }
  for (EdgeId e = 0; e < before.edgeIdEnd(); ++e)
  {
    ASSERT_EQ(before.isEdgeAlive(e), after.isEdgeAlive(e));
    if (before.isEdgeAlive(e))
    {
      EXPECT_TRUE(sameEdge(before.edge(e), after.edge(e))) << "edge " << e;
    }
  }
  for (TriangleId t = 0; t < before.triangleIdEnd(); ++t)
  {
    ASSERT_EQ(before.isTriangleAlive(t), after.isTriangleAlive(t));
    if (before.isTriangleAlive(t))
    {
      const MeshTriangle& x = before.triangle(t);
      const MeshTriangle& y = after.triangle(t);
      EXPECT_TRUE(x.v == y.v && x.e == y.e && x.n == y.n && x.objectId == y.objectId)
        << "triangle " << t;
    }
  }
}

// A fan of triangles (centre, ring[i], ring[i + 1]) around a vertex 0 at `centre`;
// every edge straight except those listed in `curved` (outer edge i -> its control point).
CurvedMesh fanMesh(const Point2& centre, const PointList& ring,
  const std::vector<std::pair<int, Point2>>& curved = {})
{
  MeshInput input;
  input.vertices.push_back(centre);
  for (const Point2& p : ring)
  {
    input.vertices.push_back(p);
  }
  const int k = static_cast<int>(ring.size());
  for (int i = 0; i < k; ++i)
  {
    const VertexId a = 1 + i;
    const VertexId b = 1 + (i + 1) % k;
    input.triangles.push_back({ { 0, a, b } });
    Point2 outer = mid(input.vertices[a], input.vertices[b]);
    for (const auto& bent : curved)
    {
      if (bent.first == i)
      {
        outer = bent.second;
      }
    }
    input.edgeControlPoints.push_back({ { mid(centre, input.vertices[a]), outer,
      mid(input.vertices[b], centre) } });
  }
  return CurvedMesh::fromTriangles(input);
}

std::vector<VertexId> interiorVertices(const CurvedMesh& mesh)
{
  std::vector<VertexId> result;
  for (const VertexId v : mesh.vertexIds())
  {
    if (!isBoundaryVertex(mesh, v))
    {
      result.push_back(v);
    }
  }
  return result;
}

} // namespace

TEST(VertexDeletion, DegreeThreeVertexKeepsOuterControlPoints)
{
  const PointList ring{ Point2(0, 0), Point2(4, 0), Point2(1, 3) };
  const Point2 bent(2.0, 0.3); // edge (0,0)-(4,0) bent inward
  CurvedMesh mesh = fanMesh(Point2(1.5, 1.0), ring, { { 0, bent } });
  ASSERT_TRUE(mesh.isValid());
  const VertexDeletionResult result = deleteVertex(mesh, 0);
  ASSERT_TRUE(result.done()) << result.status.message();
  EXPECT_EQ(result.degree, 3);
  EXPECT_EQ(result.flips, 0);
  EXPECT_EQ(mesh.vertexCount(), 3);
  EXPECT_EQ(mesh.triangleCount(), 1);
  EXPECT_EQ(mesh.edgeCount(), 3);
  EXPECT_EQ(mesh.controlPoint(mesh.edgeBetween(1, 2)), bent);
  EXPECT_EQ(mesh.controlPoint(mesh.edgeBetween(2, 3)), mid(ring[1], ring[2]));
  const MeshTriangle& t = mesh.triangle(result.triangle);
  EXPECT_EQ(sortedKey(t.v), (TriangleKey{ { 1, 2, 3 } }));
  expectValid(mesh);
}

TEST(VertexDeletion, RandomDelaunayMeshStaysDelaunay)
{
  CurvedMesh mesh = test::bigTriangleMesh();
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::vector<VertexId> inserted;
  while (inserted.size() < 40)
  {
    const VertexId v = test::insertDelaunay(mesh, Point2(coordinate(random), coordinate(random)));
    if (v != NoId)
    {
      inserted.push_back(v);
    }
  }
  ASSERT_EQ(triangleSet(mesh), bruteForceDelaunay(mesh));
  std::shuffle(inserted.begin(), inserted.end(), random);
  for (const VertexId v : inserted)
  {
    const int degree = static_cast<int>(mesh.verticesAround(v).size());
    const VertexDeletionResult result = deleteVertex(mesh, v);
    ASSERT_TRUE(result.done()) << result.status.message();
    EXPECT_EQ(result.degree, degree);
    EXPECT_EQ(result.flips, degree - 3); // each flip makes one ear
    EXPECT_TRUE(result.delaunay);
    EXPECT_FALSE(mesh.isVertexAlive(v));
    EXPECT_EQ(triangleSet(mesh), bruteForceDelaunay(mesh)) << "after deleting " << v;
    expectValid(mesh);
  }
  EXPECT_EQ(mesh.vertexCount(), 3);
  EXPECT_EQ(mesh.triangleCount(), 1);
}

// Deleting every interior vertex in random order. A straight domain (rectangle) can end
// with its boundary vertices only. A C1 curved boundary cannot: an ear made of two
// consecutive boundary pieces has control points c, b, c' collinear at its tip b (C1), so
// det J = 0 there and the certificate refuses it; every boundary vertex keeps an interior
// edge, and the deletions that would remove the last one are refused, the mesh unchanged.
void deleteAllInterior(CurvedMesh& mesh, unsigned seed, int& removed, int& refused)
{
  std::vector<VertexId> interior = interiorVertices(mesh);
  std::mt19937 random(seed);
  std::shuffle(interior.begin(), interior.end(), random);
  removed = 0;
  refused = 0;
  for (const VertexId v : interior)
  {
    const CurvedMesh before = mesh;
    const VertexDeletionResult result = deleteVertex(mesh, v);
    if (result.done())
    {
      ++removed;
      EXPECT_FALSE(mesh.isVertexAlive(v));
    }
    else
    {
      ++refused;
      EXPECT_NE(result.refusal, DeletionRefusal::BoundaryVertex);
      expectSameRecords(before, mesh);
    }
    expectValid(mesh);
  }
}

TEST(VertexDeletion, EveryInteriorVertexOfARectangleMesh)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.15;
  TriangulationResult triangulated =
    triangulate(Boundary{ rectangleLoop(Point2(0, 0), Point2(1, 1), 4, 4) }, settings);
  ASSERT_TRUE(triangulated.status.isOk()) << triangulated.status.message();
  CurvedMesh& mesh = triangulated.mesh;
  expectValid(mesh);
  const CurvedMesh original = mesh;
  const int interior = static_cast<int>(interiorVertices(mesh).size());
  const int boundaryCount = mesh.vertexCount() - interior;
  ASSERT_GT(interior, 20);
  int removed = 0;
  int refused = 0;
  deleteAllInterior(mesh, 3, removed, refused);
  EXPECT_EQ(removed, interior);
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(mesh.vertexCount(), boundaryCount);
  for (const VertexId v : mesh.vertexIds())
  {
    EXPECT_TRUE(mesh.vertex(v).boundary.isBoundary());
  }
  // A triangulation of a polygon with n vertices has n - 2 triangles.
  EXPECT_EQ(mesh.triangleCount(), boundaryCount - 2);
  test::expectSameCurves(original, mesh);
  EXPECT_NEAR(mesh.totalArea(), 1.0, 1e-14);
}

TEST(VertexDeletion, EveryInteriorVertexOfACircleMesh)
{
  CurvedMesh mesh = test::circleMesh(0.2, 16);
  const CurvedMesh original = mesh;
  const int interior = static_cast<int>(interiorVertices(mesh).size());
  const int boundaryCount = mesh.vertexCount() - interior;
  ASSERT_GT(interior, 40);
  int removed = 0;
  int refused = 0;
  deleteAllInterior(mesh, 7, removed, refused);
  std::printf("circle: %d interior vertices, %d removed, %d refused, %d boundary\n", interior,
    removed, refused, boundaryCount);
  EXPECT_EQ(removed + refused, interior);
  EXPECT_GT(removed, refused); // most go
  EXPECT_EQ(mesh.vertexCount(), boundaryCount + refused);
  test::expectSameCurves(original, mesh);
  // Deletion keeps the curved domain: the boundary edges and their control points stay.
  EXPECT_NEAR(mesh.totalArea(), original.totalArea(), 1e-12);
}

TEST(VertexDeletion, CocircularLinkTerminates)
{
  // Twelve integer points on the circle of radius 5: every ear is cocircular with the rest.
  const PointList ring{ Point2(5, 0), Point2(4, 3), Point2(3, 4), Point2(0, 5), Point2(-3, 4),
    Point2(-4, 3), Point2(-5, 0), Point2(-4, -3), Point2(-3, -4), Point2(0, -5), Point2(3, -4),
    Point2(4, -3) };
  CurvedMesh mesh = fanMesh(Point2(0, 0), ring);
  const VertexDeletionResult result = deleteVertex(mesh, 0);
  ASSERT_TRUE(result.done()) << result.status.message();
  EXPECT_EQ(result.flips, 9);
  EXPECT_TRUE(result.delaunay);
  EXPECT_EQ(mesh.triangleCount(), 10);
  EXPECT_EQ(mesh.vertexCount(), 12);
  expectValid(mesh);
}

TEST(VertexDeletion, VertexOnADiagonalIsClipped)
{
  // v lies exactly on the segment from x = (1, 2) to the flat link vertex (1, 0): no spoke
  // can be flipped (every quadrilateral is flat or reflex), the hole is clipped instead.
  const PointList ring{ Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(1, 2) };
  CurvedMesh mesh = fanMesh(Point2(1, 1), ring);
  const VertexDeletionResult result = deleteVertex(mesh, 0);
  ASSERT_TRUE(result.done()) << result.status.message();
  EXPECT_TRUE(result.clipped);
  EXPECT_EQ(result.flips, 0);
  EXPECT_EQ(triangleSet(mesh), (std::set<TriangleKey>{ { { 1, 2, 4 } }, { { 2, 3, 4 } } }));
  expectValid(mesh);
}

TEST(VertexDeletion, CurvedRefusalLeavesMeshUnchanged)
{
  // Link A, B, C, D around v; the outer edge AB is bent towards v beyond both diagonals, so
  // every triangle that would contain AB after a flip (ears at A and B, and the last
  // triangle) crosses a straight diagonal: det J < 0 at a corner.
  const PointList ring{ Point2(1, 0), Point2(0, 1), Point2(-1.1, 0), Point2(0, -1.2) };
  CurvedMesh mesh = fanMesh(Point2(-0.3, -0.3), ring, { { 0, Point2(-0.05, -0.05) } });
  MeshCheckOptions noDelaunay;
  noDelaunay.checkDelaunay = false;
  ASSERT_TRUE(mesh.check(noDelaunay).valid); // the star itself is valid
  const CurvedMesh before = mesh;
  const VertexDeletionResult result = deleteVertex(mesh, 0);
  EXPECT_FALSE(result.done());
  EXPECT_TRUE(result.refusal == DeletionRefusal::Blocked ||
    result.refusal == DeletionRefusal::InvalidElement)
    << deletionRefusalName(result.refusal);
  EXPECT_EQ(result.status.code(), StatusCode::Degenerate);
  EXPECT_FALSE(result.status.message().empty());
  expectSameRecords(before, mesh);
  // The same star with AB straight is deleted: the refusal comes from the curved edge.
  CurvedMesh straight = fanMesh(Point2(-0.3, -0.3), ring);
  EXPECT_TRUE(deleteVertex(straight, 0).done());
}

TEST(VertexDeletion, BadInput)
{
  CurvedMesh mesh = fanMesh(Point2(0.2, 0.1), { Point2(1, 0), Point2(0, 1), Point2(-1, 0),
                                                Point2(0, -1) });
  EXPECT_THROW(deleteVertex(mesh, -1), InputError);
  EXPECT_THROW(deleteVertex(mesh, 99), InputError);
  // A vertex of the domain's boundary is refused, the mesh unchanged.
  const CurvedMesh before = mesh;
  const VertexDeletionResult boundary = deleteVertex(mesh, 1);
  EXPECT_EQ(boundary.refusal, DeletionRefusal::BoundaryVertex);
  EXPECT_EQ(boundary.status.code(), StatusCode::InvalidInput);
  expectSameRecords(before, mesh);
  // A constraint spoke cannot be flipped.
  CurvedMeshBuilder(mesh).setConstraint(mesh.edgeBetween(0, 1), true);
  const VertexDeletionResult constrained = deleteVertex(mesh, 0);
  EXPECT_EQ(constrained.refusal, DeletionRefusal::ConstraintEdge);
  CurvedMeshBuilder(mesh).setConstraint(mesh.edgeBetween(0, 1), false);
  ASSERT_TRUE(deleteVertex(mesh, 0).done());
  EXPECT_THROW(deleteVertex(mesh, 0), InputError); // now dead
  // Tagged boundary vertices of a triangulated circle are refused.
  CurvedMesh circle = test::circleMesh(0.0, 8);
  const CurvedMesh circleBefore = circle;
  VertexId tagged = NoId;
  for (const VertexId v : circle.vertexIds())
  {
    if (circle.vertex(v).boundary.isBoundary())
    {
      tagged = v;
      break;
    }
  }
  ASSERT_NE(tagged, NoId);
  const VertexDeletionResult knot = deleteVertex(circle, tagged);
  EXPECT_EQ(knot.refusal, DeletionRefusal::BoundaryVertex);
  expectSameRecords(circleBefore, circle);
}

namespace bezmesh
{
namespace
{
// deleteVertex's rollback: every spoke of an interior vertex flipped that can be, then
// rolled back to the star's checkpoint, gives the mesh again record for record.
TEST(VertexDeletion, StarCheckpointUndoesSpokeFlips)
{
  CurvedMesh mesh = test::circleMesh(0.3, 12);
  const CurvedMesh before = mesh;
  int flipped = 0;
  for (const VertexId v : before.vertexIds())
  {
    if (before.vertex(v).boundary.isBoundary() || before.verticesAround(v).size() < 5)
    {
      continue;
    }
    const CurvedMesh::Checkpoint saved = CurvedMeshBuilder(mesh).checkpointStar(v);
    for (const EdgeId spoke : mesh.edgesAround(v))
    {
      flipped += mesh.flipEdge(spoke, FlipPolicy::Straighten).done() ? 1 : 0;
    }
    CurvedMeshBuilder(mesh).rollBack(saved);
    std::string why;
    ASSERT_TRUE(identicalRecords(before, mesh, &why)) << "vertex " << v << ": " << why;
  }
  EXPECT_GT(flipped, 10); // the test flipped something
}
} // namespace
} // namespace bezmesh

// The angle test: every triangulation of a regular hexagon has an angle of pi / 6, so
// deleting its centre (a star of equilateral triangles) leaves pi / 6, up to rounding.
// Below a minAngle of 0.55 the deletion is refused and the mesh left as it was; at 0.5 it
// is done. With the centre off to one side the star's own smallest angle (0.409) is the
// floor, so the same minAngle lets the deletion through.
TEST(VertexDeletion, DeletionBelowTheAngleFloorIsRefused)
{
  PointList ring;
  for (int k = 0; k < 6; ++k)
  {
    ring.push_back(Point2(std::cos(k * Pi / 3.0), std::sin(k * Pi / 3.0)));
  }
  VertexDeletionOptions strict;
  strict.minAngle = 0.55;
  CurvedMesh centred = fanMesh(Point2(0, 0), ring);
  const CurvedMesh before = centred;
  const VertexDeletionResult refused = deleteVertex(centred, 0, strict);
  EXPECT_EQ(refused.refusal, DeletionRefusal::AngleBound) << deletionRefusalName(refused.refusal);
  EXPECT_EQ(refused.status.code(), StatusCode::Degenerate);
  EXPECT_NE(refused.status.message().find("0.52"), std::string::npos)
    << refused.status.message(); // the angle the hole would have had
  expectSameRecords(before, centred);

  VertexDeletionOptions loose;
  loose.minAngle = 0.5;
  const VertexDeletionResult done = deleteVertex(centred, 0, loose);
  ASSERT_TRUE(done.done()) << done.status.message();
  EXPECT_NEAR(smallestLogicalAngle(centred, centred.triangleIds()), Pi / 6.0, 1e-12);
  expectValid(centred);

  CurvedMesh offCentre = fanMesh(Point2(0.6, 0), ring);
  EXPECT_NEAR(smallestLogicalAngle(offCentre, offCentre.triangleIds()), 0.4086378551, 1e-9);
  EXPECT_TRUE(deleteVertex(offCentre, 0, strict).done());

  VertexDeletionOptions bad;
  bad.minAngle = 1.1; // above pi / 3
  EXPECT_THROW(deleteVertex(offCentre, 1, bad), InputError);
  bad.minAngle = -0.1;
  EXPECT_THROW(deleteVertex(offCentre, 1, bad), InputError);
}
