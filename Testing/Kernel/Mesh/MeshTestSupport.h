// SPDX-License-Identifier: BSD-3-Clause
// Small meshes and checks shared by the mesh and operations tests.
#ifndef bezmesh_MeshTestSupport_h
#define bezmesh_MeshTestSupport_h

#include "Geometry/QuadraticBSpline.h"
#include "Mesh/CurvedMesh.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Predicates/ExactPredicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bezmesh
{
namespace test
{

// The boundary B-splines of two meshes are the same, bit for bit (nothing recomputed).
inline void expectSameCurves(const CurvedMesh& before, const CurvedMesh& after)
{
  ASSERT_EQ(before.loopCount(), after.loopCount());
  for (int l = 0; l < before.loopCount(); ++l)
  {
    ASSERT_EQ(before.curveCount(l), after.curveCount(l));
    for (int c = 0; c < before.curveCount(l); ++c)
    {
      const QuadraticBSpline x = before.boundaryCurve(l, c);
      const QuadraticBSpline y = after.boundaryCurve(l, c);
      EXPECT_EQ(x.isClosed(), y.isClosed());
      EXPECT_EQ(x.knots(), y.knots());
      ASSERT_EQ(x.deBoorPointCount(), y.deBoorPointCount());
      for (int i = 0; i < x.deBoorPointCount(); ++i)
      {
        EXPECT_EQ(x.deBoorPoint(i), y.deBoorPoint(i));
      }
    }
  }
}


inline Point2 mid(const Point2& a, const Point2& b)
{
  return 0.5 * (a + b);
}

// A straight triangle with integer corners that contains [-10, 10]^2 with room to spare.
inline CurvedMesh bigTriangleMesh()
{
  CurvedMesh mesh;
  CurvedMeshBuilder build(mesh);
  const VertexId a = build.addVertex(Point2(-100.0, -100.0));
  const VertexId b = build.addVertex(Point2(100.0, -100.0));
  const VertexId c = build.addVertex(Point2(0.0, 100.0));
  build.addTriangle(a, b, c);
  return mesh;
}

// Inserts p into a straight mesh (every edge straight) and restores the Delaunay property
// around it: inside a triangle by insertInTriangle, on an edge by splitEdge. Returns the
// new vertex or NoId (p already a vertex, outside, or refused).
inline VertexId insertDelaunay(CurvedMesh& mesh, const Point2& p)
{
  for (const TriangleId t : mesh.triangleIds())
  {
    const auto corners = mesh.logicalTriangle(t);
    const Sign s0 = orient2d(corners[1], corners[2], p);
    const Sign s1 = orient2d(corners[2], corners[0], p);
    const Sign s2 = orient2d(corners[0], corners[1], p);
    if (s0 == Sign::Negative || s1 == Sign::Negative || s2 == Sign::Negative)
    {
      continue;
    }
    VertexId v = NoId;
    const int zeros = (s0 == Sign::Zero) + (s1 == Sign::Zero) + (s2 == Sign::Zero);
    if (zeros >= 2)
    {
      return NoId; // at a vertex
    }
    if (zeros == 0)
    {
      const InsertResult inserted = mesh.insertInTriangle(t, p);
      v = inserted.vertex;
      if (inserted.refusal == Refusal::OnEdge)
      {
        // Strictly inside, but within rounding of an edge: split that edge instead.
        const Barycentric& b = inserted.coords;
        const int opposite = b.u <= std::min(b.v, b.w) ? 0 : (b.v <= b.w ? 1 : 2);
        v = mesh.splitEdgeAtPoint(mesh.triangle(t).e[(opposite + 1) % 3], p).vertex;
      }
    }
    else
    {
      const int slot = s2 == Sign::Zero ? 0 : (s0 == Sign::Zero ? 1 : 2);
      v = mesh.splitEdgeAtPoint(mesh.triangle(t).e[slot], p).vertex;
    }
    if (v == NoId)
    {
      return NoId;
    }
    DelaunayOptions options;
    for (const TriangleId around : mesh.trianglesAround(v))
    {
      for (const EdgeId e : mesh.triangle(around).e)
      {
        options.seeds.push_back(e);
      }
    }
    mesh.restoreDelaunay(options);
    return v;
  }
  return NoId;
}

// A closed quadratic B-spline close to a circle: de Boor points on a regular polygon.
inline QuadraticBSpline circleSpline(
  double radius, int pieces, const std::vector<double>& knots, double phase = 0.0)
{
  PointList points;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < pieces; ++i)
  {
    const double angle = phase + 2.0 * pi * (i + 0.5) / pieces;
    points.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  return QuadraticBSpline(points, knots, true);
}

struct Annulus
{
  QuadraticBSpline outer;
  QuadraticBSpline inner;
  MeshInput input;
};

// The strip between two closed splines with the same number of pieces (outer: loop 0,
// uniform knots; inner: loop 1, non-uniform knots), two straight-sided triangles per
// pair of pieces; boundary edges carry the splines' de Boor points.
inline Annulus annulus(int pieces = 8, double outerRadius = 2.0, double innerRadius = 1.0)
{
  std::vector<double> uniform;
  std::vector<double> uneven;
  double u = 0.0;
  for (int i = 0; i <= pieces; ++i)
  {
    uniform.push_back(i);
    uneven.push_back(u);
    u += (i % 3 == 0) ? 1.5 : ((i % 3 == 1) ? 0.75 : 1.0);
  }
  Annulus result{ circleSpline(outerRadius, pieces, uniform),
    circleSpline(innerRadius, pieces, uneven), MeshInput() };
  MeshInput& input = result.input;
  const PointList q = result.outer.knotPoints();
  const PointList r = result.inner.knotPoints();
  for (int i = 0; i < pieces; ++i)
  {
    input.vertices.push_back(q[i]);
    VertexBoundaryTag tag;
    tag.loop = 0;
    tag.curve = 0;
    tag.parameter = uniform[i];
    if (i == 0)
    {
      tag.endingCurve = 0;
      tag.endingParameter = uniform[pieces];
    }
    input.vertexBoundary.push_back(tag);
  }
  for (int i = 0; i < pieces; ++i)
  {
    input.vertices.push_back(r[i]);
    VertexBoundaryTag tag;
    tag.loop = 1;
    tag.curve = 0;
    tag.parameter = uneven[i];
    if (i == 0)
    {
      tag.endingCurve = 0;
      tag.endingParameter = uneven[pieces];
    }
    input.vertexBoundary.push_back(tag);
  }
  for (int i = 0; i < pieces; ++i)
  {
    const int j = (i + 1) % pieces;
    const VertexId qi = i;
    const VertexId qj = j;
    const VertexId ri = pieces + i;
    const VertexId rj = pieces + j;
    // (r_i, q_i, q_j): outer piece i is edge 1; (r_i, q_j, r_j): inner piece i is edge 2.
    input.triangles.push_back({ { ri, qi, qj } });
    input.edgeControlPoints.push_back({ { mid(r[i], q[i]),
      result.outer.deBoorPoint(result.outer.middlePointIndex(i)), mid(q[j], r[i]) } });
    input.triangles.push_back({ { ri, qj, rj } });
    input.edgeControlPoints.push_back({ { mid(r[i], q[j]), mid(q[j], r[j]),
      result.inner.deBoorPoint(result.inner.middlePointIndex(i)) } });
  }
  return result;
}

} // namespace test
} // namespace bezmesh

#endif
