// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/CurvedMesh.h"

#include "MeshTestSupport.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Predicates/ExactPredicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <sstream>

using namespace bezmesh;
using test::mid;

namespace
{

// The unit square split along (0, 2); the diagonal's control point is moved along the
// chord by `shift` (the curve stays on the chord, the parametrisation changes).
MeshInput squareInput(double shift = 0.0)
{
  MeshInput input;
  input.vertices = { Point2(0, 0), Point2(1, 0), Point2(1, 1), Point2(0, 1) };
  input.triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  const Point2 diagonal = Point2(0.5, 0.5) + shift * Point2(1, 1);
  input.edgeControlPoints = { { { mid(input.vertices[0], input.vertices[1]),
                                mid(input.vertices[1], input.vertices[2]), diagonal } },
    { { diagonal, mid(input.vertices[2], input.vertices[3]),
      mid(input.vertices[3], input.vertices[0]) } } };
  return input;
}

std::set<std::array<VertexId, 3>> triangleSet(const CurvedMesh& mesh)
{
  std::set<std::array<VertexId, 3>> result;
  for (const TriangleId t : mesh.triangleIds())
  {
    std::array<VertexId, 3> v = mesh.triangle(t).v;
    std::sort(v.begin(), v.end());
    result.insert(v);
  }
  return result;
}

void expectValid(const CurvedMesh& mesh)
{
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str();
}

// Parameter of a new triangle's corner in the old triangle: old corners are unit vectors,
// the new vertex has `split`.
Barycentric parentCoords(const std::array<VertexId, 3>& oldVertices, VertexId corner,
  VertexId newVertex, const Barycentric& split)
{
  if (corner == newVertex)
  {
    return split;
  }
  Barycentric b;
  b.u = corner == oldVertices[0] ? 1.0 : 0.0;
  b.v = corner == oldVertices[1] ? 1.0 : 0.0;
  b.w = corner == oldVertices[2] ? 1.0 : 0.0;
  return b;
}

// A de Casteljau split restricts the patch to a sub-triangle of parameter space, an affine
// map; so every new triangle at local coordinates l equals the old one at
// sum_i l_i * (parameter of corner i). Compares both on a grid of samples; returns the
// largest difference.
double geometryChange(const QuadraticTriangle& oldControl,
  const std::array<VertexId, 3>& oldVertices, const CurvedMesh& mesh,
  const std::vector<TriangleId>& created, VertexId newVertex, const Barycentric& split)
{
  const BezierTriangle<Point2> before = toBezierTriangle(oldControl);
  double worst = 0.0;
  const int n = 12;
  for (const TriangleId t : created)
  {
    const BezierTriangle<Point2> after = toBezierTriangle(mesh.bezierTriangle(t));
    std::array<Barycentric, 3> corner;
    for (int k = 0; k < 3; ++k)
    {
      corner[k] = parentCoords(oldVertices, mesh.triangle(t).v[k], newVertex, split);
    }
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        const double l0 = double(i) / n;
        const double l1 = double(j) / n;
        const double l2 = 1.0 - l0 - l1;
        Barycentric parent;
        parent.u = l0 * corner[0].u + l1 * corner[1].u + l2 * corner[2].u;
        parent.v = l0 * corner[0].v + l1 * corner[1].v + l2 * corner[2].v;
        parent.w = l0 * corner[0].w + l1 * corner[1].w + l2 * corner[2].w;
        Barycentric local;
        local.u = l0;
        local.v = l1;
        local.w = l2;
        worst = std::max(worst, (after.evaluate(local) - before.evaluate(parent)).norm());
      }
    }
  }
  return worst;
}

// Is (a, b, c) a Delaunay triangle of the points: no point strictly inside its circle.
bool emptyCircle(const PointList& points, int a, int b, int c)
{
  if (orient2d(points[a], points[b], points[c]) == Sign::Zero)
  {
    return false;
  }
  const bool ccw = orient2d(points[a], points[b], points[c]) == Sign::Positive;
  for (int d = 0; d < static_cast<int>(points.size()); ++d)
  {
    if (d == a || d == b || d == c)
    {
      continue;
    }
    const Sign s = ccw ? incircle(points[a], points[b], points[c], points[d])
                       : incircle(points[a], points[c], points[b], points[d]);
    if (s != Sign::Negative)
    {
      return false; // inside, or on it (not general position: the test needs it)
    }
  }
  return true;
}

} // namespace

TEST(CurvedMesh, TwoTrianglesAdjacency)
{
  const CurvedMesh mesh = CurvedMesh::fromTriangles(squareInput());
  EXPECT_EQ(mesh.vertexCount(), 4);
  EXPECT_EQ(mesh.edgeCount(), 5);
  EXPECT_EQ(mesh.triangleCount(), 2);
  expectValid(mesh);
  const EdgeId diagonal = mesh.edgeBetween(0, 2);
  ASSERT_NE(diagonal, NoId);
  EXPECT_EQ(mesh.edgeBetween(2, 0), diagonal);
  EXPECT_EQ(mesh.edgeBetween(1, 3), NoId);
  EXPECT_FALSE(mesh.isBoundaryEdge(diagonal));
  EXPECT_FALSE(mesh.isConstraint(diagonal));
  EXPECT_TRUE(mesh.isConstraint(mesh.edgeBetween(0, 1)));
  // Edge i of a triangle joins v[i] and v[i + 1], and its neighbour is across it.
  const MeshTriangle& t0 = mesh.triangle(0);
  EXPECT_EQ(t0.e[2], diagonal);
  EXPECT_EQ(t0.n[2], 1);
  EXPECT_EQ(t0.n[0], NoId);
  EXPECT_EQ(mesh.triangle(1).n[0], 0);
  EXPECT_EQ(mesh.oppositeVertex(0, 2), 1);
  // Around vertex 0 (on the boundary): the fan starts after the outside.
  EXPECT_EQ(mesh.trianglesAround(0), (std::vector<TriangleId>{ 0, 1 }));
  EXPECT_EQ(mesh.verticesAround(0), (std::vector<VertexId>{ 1, 2, 3 }));
  EXPECT_EQ(mesh.trianglesAround(1), (std::vector<TriangleId>{ 0 }));
  // Views: VTK order, control net.
  const QuadraticTriangle q = mesh.bezierTriangle(0);
  EXPECT_EQ(q[0], Point2(0, 0));
  EXPECT_EQ(q[3], Point2(0.5, 0));
  EXPECT_EQ(q[5], Point2(0.5, 0.5));
  const auto net = mesh.controlNet(0);
  EXPECT_EQ(net[3][0], q[3]);
  EXPECT_EQ(net[3][1], q[4]);
  EXPECT_EQ(net[3][2], q[5]);
  EXPECT_DOUBLE_EQ(mesh.totalArea(), 1.0);
  const QuadraticTriangle nodes = mesh.lagrangeNodes(0);
  EXPECT_EQ(nodes[4], Point2(1.0, 0.5));
}

TEST(CurvedMesh, FlipIsItsOwnInverse)
{
  // A curved diagonal (control point off the chord's midpoint, bulging toward vertex 1).
  MeshInput input = squareInput();
  const Point2 bulged(0.6, 0.4);
  input.edgeControlPoints[0][2] = bulged;
  input.edgeControlPoints[1][0] = bulged;
  CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  const EdgeId e = mesh.edgeBetween(0, 2);
  const auto before = triangleSet(mesh);
  const double area = mesh.totalArea();

  const FlipResult first = mesh.flipEdge(e, FlipPolicy::KeepControlPoint);
  ASSERT_TRUE(first.done()) << first.status.message();
  EXPECT_EQ(first.edge, e);
  EXPECT_EQ(mesh.edgeBetween(0, 2), NoId);
  EXPECT_EQ(mesh.edgeBetween(1, 3), e);
  EXPECT_EQ(mesh.controlPoint(e), bulged);
  EXPECT_EQ(triangleSet(mesh),
    (std::set<std::array<VertexId, 3>>{ { { 0, 1, 3 } }, { { 1, 2, 3 } } }));
  // The boundary edges did not move: the domain's area is that of the old curved edges.
  EXPECT_NEAR(mesh.totalArea(), area, 1e-15);
  mesh.setValidityOptions(SubdivisionOptions{ 2000, 0.0 });
  std::ostringstream out;
  EXPECT_TRUE(mesh.check(MeshCheckOptions{ true, true, true, false, 1e-10 }).valid);

  const FlipResult second = mesh.flipEdge(e, FlipPolicy::KeepControlPoint);
  ASSERT_TRUE(second.done()) << second.status.message();
  EXPECT_EQ(triangleSet(mesh), before);
  EXPECT_EQ(mesh.controlPoint(mesh.edgeBetween(0, 2)), bulged);
  for (const TriangleId t : mesh.triangleIds())
  {
    // Same control points as before, triangle by triangle (the VTK view included).
    const MeshTriangle& tri = mesh.triangle(t);
    const QuadraticTriangle q = mesh.bezierTriangle(t);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_EQ(q[i], input.vertices[tri.v[i]]);
    }
  }
  expectValid(mesh);

  // Straighten puts the new control point at the new chord's midpoint.
  const FlipResult third = mesh.flipEdge(e, FlipPolicy::Straighten);
  ASSERT_TRUE(third.done());
  EXPECT_EQ(mesh.controlPoint(e), Point2(0.5, 0.5));
}

TEST(CurvedMesh, FlipsRefused)
{
  CurvedMesh mesh = CurvedMesh::fromTriangles(squareInput());
  const FlipResult boundary = mesh.flipEdge(mesh.edgeBetween(0, 1));
  EXPECT_EQ(boundary.refusal, Refusal::Constraint);
  EXPECT_FALSE(boundary.status.isOk());
  // A marked constraint inside is not flipped either.
  const EdgeId diagonal = mesh.edgeBetween(0, 2);
  CurvedMeshBuilder(mesh).setConstraint(diagonal, true);
  EXPECT_EQ(mesh.flipEdge(diagonal).refusal, Refusal::Constraint);
  CurvedMeshBuilder(mesh).setConstraint(diagonal, false);
  EXPECT_TRUE(mesh.canFlip(diagonal).done());

  // Non-convex: with vertex 1 at (2, 1.5) the quad (0, 1, 2, 3) is reflex at vertex 2, so
  // (1, 2, 3) would be clockwise.
  MeshInput reflex = squareInput();
  reflex.vertices[1] = Point2(2.0, 1.5);
  reflex.edgeControlPoints[0][0] = mid(reflex.vertices[0], reflex.vertices[1]);
  reflex.edgeControlPoints[0][1] = mid(reflex.vertices[1], reflex.vertices[2]);
  CurvedMesh concave = CurvedMesh::fromTriangles(reflex);
  EXPECT_EQ(concave.flipEdge(concave.edgeBetween(0, 2)).refusal, Refusal::NotConvex);
  // Flat at vertex 2 ((2, 1), (1, 1), (0, 1) collinear) is refused the same way.
  MeshInput flat = squareInput();
  flat.vertices[1] = Point2(2.0, 1.0);
  flat.edgeControlPoints[0][0] = mid(flat.vertices[0], flat.vertices[1]);
  flat.edgeControlPoints[0][1] = mid(flat.vertices[1], flat.vertices[2]);
  CurvedMesh degenerate = CurvedMesh::fromTriangles(flat);
  EXPECT_EQ(degenerate.flipEdge(degenerate.edgeBetween(0, 2)).refusal, Refusal::NotConvex);

  // Valid before, invalid after: the side (1, 2) bulges far inward (control point
  // (0.55, 0.15)); it stays clear of the diagonal (0, 2) but crosses the other one, (1, 3),
  // so triangle (1, 2, 3) would fold, whatever the new control point.
  MeshInput inward = squareInput();
  inward.edgeControlPoints[0][1] = Point2(0.55, 0.15);
  CurvedMesh third = CurvedMesh::fromTriangles(inward);
  expectValid(third);
  const EdgeId e = third.edgeBetween(0, 2);
  const auto unchanged = triangleSet(third);
  for (const FlipPolicy policy : { FlipPolicy::KeepControlPoint, FlipPolicy::Straighten })
  {
    const FlipResult invalid = third.flipEdge(e, policy);
    EXPECT_EQ(invalid.refusal, Refusal::InvalidElement) << refusalName(invalid.refusal);
    EXPECT_EQ(invalid.status.code(), StatusCode::Degenerate);
    EXPECT_EQ(triangleSet(third), unchanged);
    EXPECT_EQ(third.controlPoint(e), Point2(0.5, 0.5));
  }
  expectValid(third);
  // restoreDelaunay counts it as skipped (the square's diagonals are cocircular, so it
  // would not flip anyway: force the question with a point inside the circle).
  MeshInput pushed = inward;
  pushed.vertices[3] = Point2(0.3, 0.9);
  pushed.edgeControlPoints[1][1] = mid(pushed.vertices[2], pushed.vertices[3]);
  pushed.edgeControlPoints[1][2] = mid(pushed.vertices[3], pushed.vertices[0]);
  CurvedMesh fourth = CurvedMesh::fromTriangles(pushed);
  const EdgeId diagonal4 = fourth.edgeBetween(0, 2);
  ASSERT_FALSE(fourth.isLocallyDelaunay(diagonal4));
  const DelaunayResult skipped = fourth.restoreDelaunay();
  EXPECT_EQ(skipped.flips, 0);
  EXPECT_EQ(skipped.skippedInvalid, 1);
  // Non-Delaunay, but the flip is forbidden: still valid.
  expectValid(fourth);
}

TEST(CurvedMesh, InsertInTriangleKeepsGeometry)
{
  // One curved triangle: every edge bulges (two outward, one inward).
  MeshInput input;
  input.vertices = { Point2(0, 0), Point2(2, 0.2), Point2(0.7, 1.8) };
  input.triangles = { { { 0, 1, 2 } } };
  input.edgeControlPoints = { { { Point2(1.0, -0.3), Point2(1.6, 1.2), Point2(0.5, 0.9) } } };
  CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  expectValid(mesh);
  const QuadraticTriangle before = mesh.bezierTriangle(0);
  const double area = mesh.totalArea();
  const Point2 p(0.8, 0.6);
  const InsertResult result = mesh.insertInTriangle(0, p);
  ASSERT_TRUE(result.done()) << result.status.message();
  EXPECT_EQ(mesh.position(result.vertex), p);
  EXPECT_EQ(mesh.triangleCount(), 3);
  EXPECT_EQ(mesh.edgeCount(), 6);
  EXPECT_EQ(result.triangles[0], 0);
  expectValid(mesh);
  // The new vertex is p itself; the split's geometry is B at the inverted coordinates, so
  // the change is the inversion residual, at rounding level of coordinates ~ 1.
  const std::vector<TriangleId> created(result.triangles.begin(), result.triangles.end());
  EXPECT_LT(geometryChange(before, { { 0, 1, 2 } }, mesh, created, result.vertex,
              result.coords),
    1e-14);
  EXPECT_NEAR(mesh.totalArea(), area, 1e-14);

  // Bad input and refusals.
  EXPECT_THROW(mesh.insertInTriangle(0, Point2(std::nan(""), 0)), InputError);
  EXPECT_THROW(mesh.insertInTriangle(17, p), InputError);
  const InsertResult outside = mesh.insertInTriangle(0, Point2(5, 5));
  EXPECT_FALSE(outside.done());
  EXPECT_TRUE(outside.refusal == Refusal::Outside || outside.refusal == Refusal::NotConverged);
  EXPECT_EQ(mesh.triangleCount(), 3);
  Barycentric onEdge;
  onEdge.u = 0.5;
  onEdge.v = 0.5;
  onEdge.w = 0.0;
  EXPECT_EQ(mesh.insertAtCoordinates(0, onEdge).refusal, Refusal::OnEdge);
}

TEST(CurvedMesh, InsertInStraightTriangleGivesStraightEdges)
{
  CurvedMesh mesh = test::bigTriangleMesh();
  const Point2 p(3.0, -7.0);
  const InsertResult result = mesh.insertInTriangle(0, p);
  ASSERT_TRUE(result.done());
  for (const EdgeId e : mesh.edgesAround(result.vertex))
  {
    const MeshEdge& edge = mesh.edge(e);
    EXPECT_EQ(edge.controlPoint, mid(mesh.position(edge.vertices[0]),
                                   mesh.position(edge.vertices[1])));
  }
  EXPECT_EQ(mesh.totalArea(), 200.0 * 200.0 / 2.0);
  expectValid(mesh);
}

TEST(CurvedMesh, SplitInteriorEdgeKeepsGeometry)
{
  MeshInput input = squareInput();
  const Point2 bulged(0.62, 0.41);
  input.edgeControlPoints[0][2] = bulged;
  input.edgeControlPoints[1][0] = bulged;
  CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  const EdgeId e = mesh.edgeBetween(0, 2);
  const QuadraticTriangle left = mesh.bezierTriangle(mesh.edge(e).triangles[0]);
  const QuadraticTriangle right = mesh.bezierTriangle(mesh.edge(e).triangles[1]);
  const auto leftVertices = mesh.triangle(mesh.edge(e).triangles[0]).v;
  const auto rightVertices = mesh.triangle(mesh.edge(e).triangles[1]).v;
  const BezierCurve curve = mesh.edgeCurve(e);
  const VertexId from = mesh.edge(e).vertices[0];
  const double area = mesh.totalArea();
  const double s = 0.3;
  const SplitEdgeResult result = mesh.splitEdge(e, s);
  ASSERT_TRUE(result.done()) << result.status.message();
  EXPECT_EQ(mesh.triangleCount(), 4);
  EXPECT_EQ(mesh.vertexCount(), 5);
  EXPECT_EQ(mesh.edgeCount(), 8);
  EXPECT_EQ(mesh.position(result.vertex), curve.evaluate(s));
  EXPECT_EQ(mesh.edge(result.halves[0]).vertices[0], from);
  expectValid(mesh);
  // The halves are the curve's two pieces: same points at matching parameters.
  for (int k = 0; k <= 10; ++k)
  {
    const double t = k / 10.0;
    EXPECT_LT((mesh.edgeCurve(result.halves[0]).evaluate(t) - curve.evaluate(s * t)).norm(),
      1e-15);
    EXPECT_LT((mesh.edgeCurve(result.halves[1]).evaluate(t) -
                curve.evaluate(s + (1 - s) * t)).norm(),
      1e-15);
  }
  // Each old triangle at the split point (barycentric on the edge, in its own corner order).
  auto splitCoords = [&](const std::array<VertexId, 3>& v)
  {
    Barycentric b;
    const VertexId to = mesh.edge(result.halves[1]).vertices[1];
    b.u = v[0] == from ? 1 - s : (v[0] == to ? s : 0.0);
    b.v = v[1] == from ? 1 - s : (v[1] == to ? s : 0.0);
    b.w = v[2] == from ? 1 - s : (v[2] == to ? s : 0.0);
    return b;
  };
  // Coordinates of ~1: differences are rounding of the de Casteljau steps.
  EXPECT_LT(geometryChange(left, leftVertices, mesh, { result.triangles[0], result.triangles[1] },
              result.vertex, splitCoords(leftVertices)),
    1e-15);
  EXPECT_LT(geometryChange(right, rightVertices, mesh,
              { result.triangles[2], result.triangles[3] }, result.vertex,
              splitCoords(rightVertices)),
    1e-15);
  EXPECT_NEAR(mesh.totalArea(), area, 1e-15);
  EXPECT_THROW(mesh.splitEdge(e, 0.0), InputError);
  EXPECT_THROW(mesh.splitEdge(e, 1.0), InputError);
  EXPECT_THROW(mesh.splitEdge(e, std::nan("")), InputError);
}

// Walking along a curve from any of its vertices finds what the pass over all edges
// finds, in the same order (at a corner, the walk takes the curve it is asked for).
void expectWalksFindEveryCurve(const CurvedMesh& mesh)
{
  const CurvedMesh::CurveEdges curves = mesh.allBoundaryEdges();
  int walks = 0;
  for (std::size_t l = 0; l < curves.size(); ++l)
  {
    for (std::size_t c = 0; c < curves[l].size(); ++c)
    {
      const int loop = static_cast<int>(l);
      const int curve = static_cast<int>(c);
      ASSERT_EQ(curves[l][c], mesh.boundaryEdges(loop, curve));
      for (const EdgeId e : curves[l][c])
      {
        for (const VertexId v : mesh.edge(e).vertices)
        {
          ASSERT_EQ(mesh.boundaryEdgesThrough(v, loop, curve), curves[l][c])
            << "from vertex " << v << " of loop " << loop << " curve " << curve;
          ++walks;
        }
      }
    }
  }
  EXPECT_GT(walks, 0);
}

TEST(CurvedMesh, AnnulusBoundaryCurvesAreExact)
{
  const test::Annulus annulus = test::annulus();
  CurvedMesh mesh = CurvedMesh::fromTriangles(annulus.input);
  // The strip is not Delaunay as built; everything else holds.
  EXPECT_TRUE(mesh.check(MeshCheckOptions{ true, true, true, false, 1e-10 }).valid);
  EXPECT_FALSE(mesh.check().valid);
  const DelaunayResult delaunay = mesh.restoreDelaunay();
  EXPECT_GT(delaunay.flips, 0);
  expectValid(mesh);
  EXPECT_EQ(mesh.loopCount(), 2);
  EXPECT_EQ(mesh.curveCount(0), 1);
  const QuadraticBSpline outer = mesh.boundaryCurve(0, 0);
  const QuadraticBSpline inner = mesh.boundaryCurve(1, 0);
  EXPECT_TRUE(outer.isClosed());
  EXPECT_EQ(outer.knots(), annulus.outer.knots());
  EXPECT_EQ(outer.deBoorPoints(), annulus.outer.deBoorPoints());
  EXPECT_EQ(inner.knots(), annulus.inner.knots());
  EXPECT_EQ(inner.deBoorPoints(), annulus.inner.deBoorPoints());
  const std::vector<EdgeId> pieces = mesh.boundaryEdges(1, 0);
  ASSERT_EQ(pieces.size(), 8u);
  for (int i = 0; i < 8; ++i)
  {
    const MeshEdge& e = mesh.edge(pieces[i]);
    EXPECT_EQ(e.boundary.piece, i);
    EXPECT_EQ(e.vertices[0], 8 + i); // runs in the curve's direction
    EXPECT_TRUE(mesh.isConstraint(pieces[i]));
  }
  const Boundary boundary = mesh.boundary();
  ASSERT_EQ(boundary.size(), 2u);
  EXPECT_EQ(boundary[1].curves[0].knots(), annulus.inner.knots());
  EXPECT_NEAR(mesh.totalArea(), annulus.outer.signedArea() - annulus.inner.signedArea(), 1e-13);
  expectWalksFindEveryCurve(mesh);
  VertexId interior = NoId;
  for (const VertexId v : mesh.vertexIds())
  {
    interior = mesh.vertex(v).boundary.isBoundary() ? interior : v;
  }
  if (interior != NoId)
  {
    EXPECT_THROW(mesh.boundaryEdgesThrough(interior, 0, 0), InputError);
  }
  // A vertex of the inner loop is on no outer curve.
  EXPECT_THROW(mesh.boundaryEdgesThrough(mesh.edge(pieces[0]).vertices[0], 0, 0), InputError);
}

TEST(CurvedMesh, BoundarySplitIsKnotInsertion)
{
  const test::Annulus annulus = test::annulus();
  CurvedMesh mesh = CurvedMesh::fromTriangles(annulus.input);
  mesh.restoreDelaunay();
  for (const int loop : { 1, 0 })
  {
    for (const int piece : { 2, 7, 0 })
    {
      const QuadraticBSpline before = mesh.boundaryCurve(loop, 0);
      const EdgeId e = mesh.boundaryEdges(loop, 0)[piece];
      const EdgeBoundaryTag tag = mesh.edge(e).boundary;
      const double s = 0.37;
      const double u = tag.startParameter + s * (tag.endParameter - tag.startParameter);
      const SplitEdgeResult result = mesh.splitEdge(e, s);
      ASSERT_TRUE(result.done()) << result.status.message();
      EXPECT_EQ(mesh.vertex(result.vertex).boundary.parameter, u);
      QuadraticBSpline expected = before;
      expected.insertKnot(u);
      const QuadraticBSpline after = mesh.boundaryCurve(loop, 0);
      ASSERT_EQ(after.deBoorPointCount(), expected.deBoorPointCount());
      EXPECT_EQ(after.knots(), expected.knots());
      // Boehm's points and de Casteljau's agree up to rounding at coordinates ~ 2.
      for (int i = 0; i < after.deBoorPointCount(); ++i)
      {
        EXPECT_LT((after.deBoorPoint(i) - expected.deBoorPoint(i)).norm(), 1e-14);
      }
      for (int k = 0; k <= 200; ++k)
      {
        const double t = before.firstParameter() +
          (before.lastParameter() - before.firstParameter()) * k / 200.0;
        EXPECT_LT((after.evaluate(t) - before.evaluate(t)).norm(), 1e-14);
      }
      // The new vertex may encroach: flips restore Delaunay, never touching the curve.
      mesh.restoreDelaunay();
      EXPECT_EQ(mesh.boundaryCurve(loop, 0).deBoorPoints(), after.deBoorPoints());
      expectValid(mesh);
    }
  }
  EXPECT_EQ(mesh.boundaryEdges(0, 0).size(), 11u);
  expectWalksFindEveryCurve(mesh);
}

namespace
{
// The square [0, 3]^2 on a 4 x 4 grid; each side is an open straight spline of 3 pieces,
// knots 0, 1, 2, 3, between corners; side c (curve c) runs from corner c, counter-clockwise,
// along ring[3 c] ... ring[3 c + 3].
MeshInput squareWithFourSides(std::vector<VertexId>& ring)
{
  MeshInput input;
  const int n = 4;
  auto id = [](int i, int j) { return j * 4 + i; };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      input.vertices.emplace_back(i, j);
    }
  }
  input.vertexBoundary.resize(input.vertices.size());
  input.corners.assign(input.vertices.size(), 0);
  // Walk the boundary counter-clockwise: side c runs from corner c.
  ring.clear();
  for (int i = 0; i < 3; ++i) ring.push_back(id(i, 0));
  for (int j = 0; j < 3; ++j) ring.push_back(id(3, j));
  for (int i = 3; i > 0; --i) ring.push_back(id(i, 3));
  for (int j = 3; j > 0; --j) ring.push_back(id(0, j));
  for (int k = 0; k < 12; ++k)
  {
    VertexBoundaryTag& tag = input.vertexBoundary[ring[k]];
    tag.loop = 0;
    tag.curve = k / 3;
    tag.parameter = k % 3;
    if (k % 3 == 0)
    {
      tag.endingCurve = (k / 3 + 3) % 4;
      tag.endingParameter = 3.0;
      input.corners[ring[k]] = 1;
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::array<VertexId, 3> lower{ { id(i, j), id(i + 1, j), id(i + 1, j + 1) } };
      const std::array<VertexId, 3> upper{ { id(i, j), id(i + 1, j + 1), id(i, j + 1) } };
      for (const auto& tri : { lower, upper })
      {
        input.triangles.push_back(tri);
        std::array<Point2, 3> controls;
        for (int k = 0; k < 3; ++k)
        {
          controls[k] = mid(input.vertices[tri[k]], input.vertices[tri[(k + 1) % 3]]);
        }
        input.edgeControlPoints.push_back(controls);
      }
    }
  }
  return input;
}
} // namespace

TEST(CurvedMesh, OpenCurvesWithCorners)
{
  std::vector<VertexId> ring;
  const MeshInput input = squareWithFourSides(ring);
  CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  expectValid(mesh);
  EXPECT_EQ(mesh.curveCount(0), 4);
  for (int c = 0; c < 4; ++c)
  {
    const QuadraticBSpline side = mesh.boundaryCurve(0, c);
    EXPECT_FALSE(side.isClosed());
    EXPECT_EQ(side.knots(), (std::vector<double>{ 0, 1, 2, 3 }));
    EXPECT_EQ(side.deBoorPointCount(), 5);
    EXPECT_EQ(side.evaluate(0.0), input.vertices[ring[3 * c]]);
  }
  // The grid's diagonals are cocircular (incircle exactly 0): locally Delaunay.
  for (const EdgeId e : mesh.edgeIds())
  {
    EXPECT_TRUE(mesh.isLocallyDelaunay(e));
  }
  // Splitting a side edge at a corner end inserts a knot next to the corner.
  const EdgeId first = mesh.boundaryEdges(0, 1)[0];
  ASSERT_TRUE(mesh.splitEdge(first, 0.5).done());
  EXPECT_EQ(mesh.boundaryCurve(0, 1).knots(), (std::vector<double>{ 0, 0.5, 1, 2, 3 }));
  EXPECT_TRUE(mesh.check(MeshCheckOptions{ true, true, true, false, 1e-10 }).valid);
  mesh.restoreDelaunay();
  expectValid(mesh);
  expectWalksFindEveryCurve(mesh);
}

// Loop and curve ids size the tables per loop and per curve, so they are bounded: a loop id
// up to MaxLoopId, a curve id below its loop's piece count (curves from 0, a piece each).
TEST(CurvedMesh, BoundaryIdsAreBounded)
{
  std::vector<VertexId> ring;
  const MeshInput square = squareWithFourSides(ring);
  auto withLoop = [&](int loop)
  {
    MeshInput input = square;
    for (const VertexId v : ring)
    {
      input.vertexBoundary[v].loop = loop;
    }
    return input;
  };
  const CurvedMesh last = CurvedMesh::fromTriangles(withLoop(MaxLoopId));
  EXPECT_EQ(last.loopCount(), MaxLoopId + 1);
  EXPECT_EQ(last.curveCount(MaxLoopId), 4);
  EXPECT_TRUE(last.check(MeshCheckOptions()).valid);
  EXPECT_THROW(CurvedMesh::fromTriangles(withLoop(MaxLoopId + 1)), InputError);

  // The last side renumbered 11 (12 pieces in the loop) is accepted, 12 is refused.
  auto withLastSide = [&](int curve)
  {
    MeshInput input = square;
    for (const VertexId v : ring)
    {
      VertexBoundaryTag& tag = input.vertexBoundary[v];
      tag.curve = tag.curve == 3 ? curve : tag.curve;
      tag.endingCurve = tag.endingCurve == 3 ? curve : tag.endingCurve;
    }
    return input;
  };
  const CurvedMesh eleven = CurvedMesh::fromTriangles(withLastSide(11));
  EXPECT_EQ(eleven.boundaryEdges(0, 11).size(), 3u);
  try
  {
    CurvedMesh::fromTriangles(withLastSide(12));
    ADD_FAILURE() << "curve 12 of a loop of 12 pieces was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("loop 0 has curve 12 but 12 pieces"), std::string::npos)
      << e.what();
  }
}

TEST(CurvedMesh, RandomDelaunayMatchesBruteForce)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  int worstSkipped = 0;
  for (int trial = 0; trial < 4; ++trial)
  {
    CurvedMesh mesh = test::bigTriangleMesh();
    PointList points{ Point2(-100, -100), Point2(100, -100), Point2(0, 100) };
    for (int i = 0; i < 30; ++i)
    {
      const Point2 p(coordinate(random), coordinate(random));
      const VertexId v = test::insertDelaunay(mesh, p);
      ASSERT_EQ(v, static_cast<VertexId>(points.size()));
      points.push_back(p);
      ASSERT_TRUE(mesh.check(MeshCheckOptions{ true, false, false, false, 1e-10 }).valid);
    }
    expectValid(mesh);
    // Every interior edge passes the exact incircle test...
    for (const EdgeId e : mesh.edgeIds())
    {
      EXPECT_TRUE(mesh.isLocallyDelaunay(e));
    }
    // ... and the triangulation is THE Delaunay triangulation: O(n^4) empty circles.
    std::set<std::array<VertexId, 3>> expected;
    const int n = static_cast<int>(points.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c)
          if (emptyCircle(points, a, b, c))
            expected.insert({ { a, b, c } });
    EXPECT_EQ(triangleSet(mesh), expected);
    EXPECT_EQ(mesh.triangleCount(), 2 * n - 5); // all points inside the hull triangle
    // A second pass has nothing to do.
    const DelaunayResult again = mesh.restoreDelaunay();
    EXPECT_EQ(again.flips, 0);
    worstSkipped = std::max(worstSkipped, again.skippedInvalid);
  }
  EXPECT_EQ(worstSkipped, 0);
}

TEST(CurvedMesh, RestoreDelaunayFromScratchAndBudget)
{
  // Insert without restoring, then restore everything at once.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  CurvedMesh mesh = test::bigTriangleMesh();
  for (int i = 0; i < 40; ++i)
  {
    const Point2 p(coordinate(random), coordinate(random));
    for (const TriangleId t : mesh.triangleIds())
    {
      if (mesh.insertInTriangle(t, p).done())
      {
        break;
      }
    }
  }
  EXPECT_EQ(mesh.vertexCount(), 43);
  CurvedMesh copy = mesh;
  DelaunayOptions tight;
  tight.maxFlips = 3;
  const DelaunayResult limited = copy.restoreDelaunay(tight);
  EXPECT_EQ(limited.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(limited.flips, 3);
  EXPECT_TRUE(copy.check(MeshCheckOptions{ true, true, false, false, 1e-10 }).valid);
  const DelaunayResult full = mesh.restoreDelaunay();
  EXPECT_TRUE(full.status.isOk());
  EXPECT_GT(full.flips, 0);
  std::printf("[ figures  ] 40 points inserted without flips: %d Lawson flips to Delaunay\n",
    full.flips);
  expectValid(mesh);
  tight.maxFlips = -1;
  EXPECT_THROW(mesh.restoreDelaunay(tight), InputError);
}

TEST(CurvedMesh, CocircularLatticeAndCollinearRuns)
{
  // A 7 x 7 lattice: many points on edges of the current triangulation (split there) and
  // four-point cocircular sets everywhere.
  CurvedMesh mesh = test::bigTriangleMesh();
  std::vector<Point2> points;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i)
      points.emplace_back(i - 3.0, j - 3.0);
  std::mt19937 random(3);
  std::shuffle(points.begin(), points.end(), random);
  for (const Point2& p : points)
  {
    EXPECT_NE(test::insertDelaunay(mesh, p), NoId);
  }
  EXPECT_EQ(mesh.vertexCount(), 52);
  expectValid(mesh);

  // Collinear runs: 25 points on one line, inserted in order and out of order.
  for (const bool shuffled : { false, true })
  {
    CurvedMesh line = test::bigTriangleMesh();
    std::vector<Point2> run;
    for (int i = 0; i < 25; ++i)
    {
      run.emplace_back(-6.0 + 0.5 * i, 1.0 - 0.25 * i);
    }
    if (shuffled)
    {
      std::shuffle(run.begin(), run.end(), random);
    }
    for (const Point2& p : run)
    {
      EXPECT_NE(test::insertDelaunay(line, p), NoId);
    }
    EXPECT_EQ(line.vertexCount(), 28);
    expectValid(line);
  }
}

TEST(CurvedMesh, BuildingBlocksAndCompaction)
{
  CurvedMesh mesh = test::bigTriangleMesh();
  for (const Point2& p : { Point2(0, 0), Point2(5, -5), Point2(-5, -5), Point2(0, 20) })
  {
    test::insertDelaunay(mesh, p);
  }
  expectValid(mesh);
  // Remove every triangle touching the big triangle's corners: what stays is the hull of
  // the four inner points.
  for (const VertexId corner : { 0, 1, 2 })
  {
    for (const TriangleId t : mesh.trianglesAround(corner))
    {
      CurvedMeshBuilder(mesh).removeTriangle(t);
    }
    EXPECT_EQ(mesh.vertex(corner).triangle, NoId);
  }
  EXPECT_FALSE(mesh.isValid()); // isolated vertices
  for (const VertexId corner : { 0, 1, 2 })
  {
    CurvedMeshBuilder(mesh).removeIsolatedVertex(corner);
  }
  // (0, 0) lies inside the triangle of the other three.
  EXPECT_EQ(mesh.vertexCount(), 4);
  EXPECT_EQ(mesh.triangleCount(), 3);
  expectValid(mesh);
  EXPECT_THROW(CurvedMeshBuilder(mesh).removeIsolatedVertex(3), InputError);
  EXPECT_THROW(mesh.vertex(0), InputError);

  // Ids are reused, then compacted away.
  const VertexId reused = CurvedMeshBuilder(mesh).addVertex(Point2(40, 40));
  EXPECT_LT(reused, 3);
  CurvedMeshBuilder(mesh).removeIsolatedVertex(reused);
  const CompactionMaps maps = mesh.compact();
  EXPECT_EQ(mesh.vertexIdEnd(), 4);
  EXPECT_EQ(mesh.triangleIdEnd(), 3);
  EXPECT_EQ(maps.vertices[3], 0);
  EXPECT_EQ(maps.vertices[0], NoId);
  expectValid(mesh);

  // addTriangle links to existing edges; a repeated side is refused.
  CurvedMesh built;
  CurvedMeshBuilder build(built);
  const VertexId a = build.addVertex(Point2(0, 0));
  const VertexId b = build.addVertex(Point2(1, 0));
  const VertexId c = build.addVertex(Point2(0, 1));
  const VertexId d = build.addVertex(Point2(1, 1));
  const TriangleId t0 = build.addTriangle(a, b, c);
  const TriangleId t1 = build.addTriangle(b, d, c);
  EXPECT_EQ(built.triangle(t0).n[1], t1);
  EXPECT_EQ(built.triangle(t1).n[2], t0);
  EXPECT_THROW(build.addTriangle(a, b, d), InputError);
  EXPECT_THROW(build.addTriangle(a, a, d), InputError);
  expectValid(built);
  EXPECT_TRUE(built.flipEdge(built.edgeBetween(b, c)).done());
  expectValid(built);
}

TEST(CurvedMesh, TagsAndMovesRefuseInvalid)
{
  CurvedMesh mesh = CurvedMesh::fromTriangles(squareInput());
  const EdgeId diagonal = mesh.edgeBetween(0, 2);
  // A control point far past vertex 1 folds triangle (0, 1, 2).
  const MoveResult bad = mesh.moveEdgeControlPoint(diagonal, Point2(2.0, -1.0));
  EXPECT_EQ(bad.refusal, Refusal::InvalidElement);
  EXPECT_EQ(mesh.controlPoint(diagonal), Point2(0.5, 0.5));
  EXPECT_TRUE(mesh.moveEdgeControlPoint(diagonal, Point2(0.55, 0.45)).done());
  EXPECT_EQ(mesh.moveVertex(1, Point2(0.2, 0.8)).refusal, Refusal::InvalidElement);
  EXPECT_TRUE(mesh.moveVertex(1, Point2(1.1, -0.1)).done());
  EXPECT_THROW(mesh.moveVertex(1, Point2(std::nan(""), 0)), InputError);
  expectValid(mesh);
  EXPECT_THROW(CurvedMeshBuilder(mesh).setEdgeBoundary(diagonal, EdgeBoundaryTag(), 0), InputError);
  EdgeBoundaryTag tag;
  tag.loop = 0;
  tag.curve = 0;
  tag.piece = 0;
  tag.startParameter = 0;
  tag.endParameter = 1;
  EXPECT_THROW(CurvedMeshBuilder(mesh).setEdgeBoundary(diagonal, tag, 1), InputError);
  CurvedMeshBuilder(mesh).setEdgeBoundary(diagonal, tag, 2);
  EXPECT_EQ(mesh.edge(diagonal).vertices[0], 2);
  EXPECT_EQ(mesh.flipEdge(diagonal).refusal, Refusal::Constraint);
  // Left/right sides follow the new direction.
  const MeshEdge& e = mesh.edge(diagonal);
  EXPECT_EQ(mesh.edgeSlot(e.triangles[0], diagonal) >= 0, true);
  EXPECT_EQ(mesh.triangle(e.triangles[0]).v[mesh.edgeSlot(e.triangles[0], diagonal)], 2);
  // One tagged piece alone is not a spline: the check reports it.
  EXPECT_FALSE(mesh.check().valid);
  CurvedMeshBuilder(mesh).clearEdgeBoundary(diagonal);
  expectValid(mesh);
}

TEST(CurvedMesh, BadInput)
{
  MeshInput mismatch = squareInput();
  mismatch.edgeControlPoints[1][0] = Point2(0.5, 0.51);
  EXPECT_THROW(CurvedMesh::fromTriangles(mismatch), InputError);
  MeshInput clockwise = squareInput();
  clockwise.triangles[1] = { { 0, 3, 2 } };
  EXPECT_THROW(CurvedMesh::fromTriangles(clockwise), InputError);
  MeshInput nan = squareInput();
  nan.vertices[2].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(CurvedMesh::fromTriangles(nan), InputError);
  MeshInput nanControl = squareInput();
  nanControl.edgeControlPoints[0][0].y() = std::nan("");
  EXPECT_THROW(CurvedMesh::fromTriangles(nanControl), InputError);
  MeshInput range = squareInput();
  range.triangles[0][1] = 9;
  EXPECT_THROW(CurvedMesh::fromTriangles(range), InputError);
  MeshInput sizes = squareInput();
  sizes.edgeControlPoints.pop_back();
  EXPECT_THROW(CurvedMesh::fromTriangles(sizes), InputError);
  MeshInput objects = squareInput();
  objects.objectIds = { 1 };
  EXPECT_THROW(CurvedMesh::fromTriangles(objects), InputError);
  // A third triangle on edge (0, 2), in the direction already used.
  MeshInput third = squareInput();
  third.vertices.emplace_back(2, 0);
  third.triangles.push_back({ { 0, 4, 2 } });
  third.edgeControlPoints.push_back({ { Point2(1, 0), Point2(1.5, 0.5), Point2(0.5, 0.5) } });
  EXPECT_THROW(CurvedMesh::fromTriangles(third), InputError);
  // A boundary vertex tag without a finite parameter.
  MeshInput tags = squareInput();
  tags.vertexBoundary.resize(4);
  tags.vertexBoundary[0].loop = 0;
  tags.vertexBoundary[0].curve = 0;
  EXPECT_THROW(CurvedMesh::fromTriangles(tags), InputError);
  // Empty input is an empty mesh.
  const CurvedMesh empty = CurvedMesh::fromTriangles(MeshInput());
  EXPECT_EQ(empty.triangleCount(), 0);
  EXPECT_TRUE(empty.isValid());
  EXPECT_THROW(empty.boundaryCurve(0, 0), InputError);
  SubdivisionOptions options;
  options.maxSubTriangles = 0;
  CurvedMesh mesh;
  EXPECT_THROW(mesh.setValidityOptions(options), InputError);
}

// Two triangles that share only vertex 0 (a bowtie) are never a mesh: the star of vertex 0
// is two fans, which the check names (a frame read back from a file can hold one).
TEST(CurvedMesh, BowtieIsRefused)
{
  MeshInput bowtie;
  bowtie.vertices = { Point2(0, 0), Point2(1, 0), Point2(1, 1), Point2(-1, 0), Point2(-1, -1) };
  bowtie.triangles = { { { 0, 1, 2 } }, { { 0, 3, 4 } } };
  for (const auto& t : bowtie.triangles)
  {
    const Point2& a = bowtie.vertices[t[0]];
    const Point2& b = bowtie.vertices[t[1]];
    const Point2& c = bowtie.vertices[t[2]];
    bowtie.edgeControlPoints.push_back({ { mid(a, b), mid(b, c), mid(c, a) } });
  }
  CurvedMesh mesh;
  try
  {
    mesh = CurvedMesh::fromTriangles(bowtie);
  }
  catch (const InputError&)
  {
    SUCCEED() << "refused when built";
    return;
  }
  const MeshCheckReport report = mesh.check(MeshCheckOptions());
  EXPECT_FALSE(report.valid);
  const bool named = std::any_of(report.messages.begin(), report.messages.end(),
    [](const std::string& m)
    { return m.find("vertex 0 has a star that is not one fan") != std::string::npos; });
  EXPECT_TRUE(named) << (report.messages.empty() ? "no message" : report.messages.front());
}
