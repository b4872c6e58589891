// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/KnotSliding.h"

#include "Geometry/Shapes.h"
#include "Operations/Maintenance.h"
#include "Operations/Triangulate.h"
#include "Simulation/Advection.h"
#include "Simulation/VelocityField.h"

#include "OperationsTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;

CurvedMesh meshOf(const Boundary& boundary, double maxSize = 0.0)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(boundary, settings);
  EXPECT_TRUE(result.status.isOk()) << result.status.message();
  return std::move(result.mesh);
}

using test::lens;

void expectValid(const CurvedMesh& mesh)
{
  const MeshCheckReport report = mesh.check();
  EXPECT_TRUE(report.valid) << (report.messages.empty() ? "" : report.messages.front());
}

// The vertex at knot `knot` of (loop, curve): the start of its edge of that piece.
VertexId vertexAtKnot(const CurvedMesh& mesh, int loop, int curve, int knot)
{
  return mesh.edge(mesh.boundaryEdges(loop, curve)[knot]).vertices[0];
}

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

bool samePoint(const Point2& a, const Point2& b)
{
  return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y());
}

// Every alive record of the two meshes is the same, bit for bit (NaN tags included).
void expectBitIdentical(const CurvedMesh& a, const CurvedMesh& b)
{
  ASSERT_EQ(a.vertexIds(), b.vertexIds());
  ASSERT_EQ(a.edgeIds(), b.edgeIds());
  ASSERT_EQ(a.triangleIds(), b.triangleIds());
  for (const VertexId v : a.vertexIds())
  {
    const MeshVertex& p = a.vertex(v);
    const MeshVertex& q = b.vertex(v);
    EXPECT_TRUE(samePoint(p.position, q.position)) << "vertex " << v;
    EXPECT_EQ(p.triangle, q.triangle);
    EXPECT_EQ(p.corner, q.corner);
    EXPECT_EQ(p.boundary.loop, q.boundary.loop);
    EXPECT_EQ(p.boundary.curve, q.boundary.curve);
    EXPECT_EQ(p.boundary.endingCurve, q.boundary.endingCurve);
    EXPECT_TRUE(sameBits(p.boundary.parameter, q.boundary.parameter)) << "vertex " << v;
    EXPECT_TRUE(sameBits(p.boundary.endingParameter, q.boundary.endingParameter));
  }
  for (const EdgeId e : a.edgeIds())
  {
    const MeshEdge& p = a.edge(e);
    const MeshEdge& q = b.edge(e);
    EXPECT_EQ(p.vertices, q.vertices);
    EXPECT_EQ(p.triangles, q.triangles);
    EXPECT_TRUE(samePoint(p.controlPoint, q.controlPoint)) << "edge " << e;
    EXPECT_EQ(p.boundary.loop, q.boundary.loop);
    EXPECT_EQ(p.boundary.curve, q.boundary.curve);
    EXPECT_EQ(p.boundary.piece, q.boundary.piece);
    EXPECT_TRUE(sameBits(p.boundary.startParameter, q.boundary.startParameter));
    EXPECT_TRUE(sameBits(p.boundary.endParameter, q.boundary.endParameter));
  }
  for (const TriangleId t : a.triangleIds())
  {
    EXPECT_EQ(a.triangle(t).v, b.triangle(t).v);
    EXPECT_EQ(a.triangle(t).e, b.triangle(t).e);
    EXPECT_EQ(a.triangle(t).n, b.triangle(t).n);
  }
}

// The mesh's curve after a slide is the expected spline, bit for bit: same de Boor points
// (knot sliding keeps them), same knots, and every knot vertex on its knot point.
void expectCurveIs(const CurvedMesh& mesh, int loop, int curve, const QuadraticBSpline& expected)
{
  const QuadraticBSpline rebuilt = mesh.boundaryCurve(loop, curve);
  ASSERT_EQ(rebuilt.isClosed(), expected.isClosed());
  ASSERT_EQ(rebuilt.deBoorPointCount(), expected.deBoorPointCount());
  for (int j = 0; j < expected.deBoorPointCount(); ++j)
  {
    EXPECT_TRUE(samePoint(rebuilt.deBoorPoint(j), expected.deBoorPoint(j))) << "de Boor " << j;
  }
  ASSERT_EQ(rebuilt.knots().size(), expected.knots().size());
  for (std::size_t j = 0; j < expected.knots().size(); ++j)
  {
    EXPECT_TRUE(sameBits(rebuilt.knot(static_cast<int>(j)), expected.knot(static_cast<int>(j))))
      << "knot " << j;
  }
}

} // namespace

// --- slideBoundaryKnot ------------------------------------------------------------------

TEST(KnotSliding, RectangleSideKnotMovesToTheSlidKnotPoint)
{
  // Bottom side (0,0)-(2,0) in 4 pieces: de Boor x = 0, 0.25, 0.75, 1.25, 1.75, 2 and
  // knots 0..4 (the triangulator splits nothing here).
  CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 3) });
  const CurvedMesh before = mesh;
  QuadraticBSpline expected = mesh.boundaryCurve(0, 0);
  ASSERT_EQ(expected.knots(), (std::vector<double>{ 0, 1, 2, 3, 4 }));
  const VertexId v = vertexAtKnot(mesh, 0, 0, 2);
  const VertexId left = vertexAtKnot(mesh, 0, 0, 1);
  const VertexId right = vertexAtKnot(mesh, 0, 0, 3);
  ASSERT_EQ(mesh.position(v), Point2(1, 0));

  const KnotSlideResult r = slideBoundaryKnot(mesh, v, 2.3);
  ASSERT_TRUE(r.done()) << r.status.message();
  EXPECT_TRUE(r.status.isOk());
  EXPECT_TRUE(r.slid);
  EXPECT_EQ(r.knot, 2);
  EXPECT_EQ(r.curve, 0);
  EXPECT_EQ(r.oldParameter, 2.0);
  EXPECT_EQ(r.newParameter, 2.3);
  EXPECT_EQ(r.moved, (std::array<VertexId, 3>{ { left, v, right } }));
  EXPECT_GT(r.triangleCount, 0);

  expected.slideKnot(2, 2.3);
  expectCurveIs(mesh, 0, 0, expected);
  for (int j = 1; j <= 3; ++j)
  {
    EXPECT_TRUE(samePoint(mesh.position(vertexAtKnot(mesh, 0, 0, j)), expected.knotPoint(j)));
  }
  // q_i at fraction h_{i-1} / (h_{i-1} + h_i) of its leg (d_i, d_{i+1}); h = 1, 1.3, 0.7, 1.
  // A convex combination of exact doubles: a few ulps of 1. y stays 0 exactly.
  EXPECT_NEAR(mesh.position(left).x(), 0.25 + 0.5 / 2.3, 1e-15);
  EXPECT_NEAR(mesh.position(v).x(), 0.75 + 0.5 * 1.3 / 2.0, 1e-15);
  EXPECT_NEAR(mesh.position(right).x(), 1.25 + 0.5 * 0.7 / 1.7, 1e-15);
  for (const VertexId u : { left, v, right })
  {
    EXPECT_EQ(mesh.position(u).y(), 0.0);
  }
  EXPECT_NEAR(r.displacement[1], 0.075, 1e-15);
  EXPECT_NEAR(r.maxDisplacement, 0.075, 1e-15);
  EXPECT_NEAR(r.displacement[0], 0.25 - 0.5 / 2.3, 1e-15);

  // Tags: the vertex and the two edges at the knot carry 2.3; the other curves untouched.
  EXPECT_EQ(mesh.vertex(v).boundary.parameter, 2.3);
  EXPECT_EQ(mesh.edge(mesh.boundaryEdges(0, 0)[1]).boundary.endParameter, 2.3);
  EXPECT_EQ(mesh.edge(mesh.boundaryEdges(0, 0)[2]).boundary.startParameter, 2.3);
  for (int c = 1; c < 4; ++c)
  {
    expectCurveIs(mesh, 0, c, before.boundaryCurve(0, c));
  }
  for (const VertexId u : mesh.vertexIds())
  {
    if (u != left && u != v && u != right)
    {
      EXPECT_TRUE(samePoint(mesh.position(u), before.position(u))) << "vertex " << u;
    }
  }
  expectValid(mesh);
  std::cout << "rectangle knot 2 -> 2.3: displacement " << r.maxDisplacement << ", "
            << r.triangleCount << " triangles certified, " << r.flips << " flips" << std::endl;
}

TEST(KnotSliding, ClosedCurveSeamKeepsThePeriod)
{
  BoundaryLoop loop;
  loop.curves.push_back(circleSpline(Point2(0.2, -0.1), 1.0, 12));
  CurvedMesh mesh = meshOf({ loop });
  const QuadraticBSpline original = mesh.boundaryCurve(0, 0);
  ASSERT_TRUE(original.isClosed());
  const int m = original.pieceCount();
  const double period = original.lastParameter() - original.firstParameter();
  const VertexId seam = vertexAtKnot(mesh, 0, 0, 0);
  ASSERT_EQ(mesh.vertex(seam).boundary.endingCurve, 0);

  // Forward, then backward past u_0 (into the last interval, one period back).
  for (const double shift : { 0.3, -0.3 })
  {
    SCOPED_TRACE("shift " + std::to_string(shift));
    QuadraticBSpline expected = mesh.boundaryCurve(0, 0);
    const double u = original.firstParameter() + shift;
    expected.slideKnot(0, u);
    const KnotSlideResult r = slideBoundaryKnot(mesh, seam, u);
    ASSERT_TRUE(r.done()) << r.status.message();
    expectCurveIs(mesh, 0, 0, expected);
    // The knot's neighbours are the last and the first interior knot points.
    EXPECT_EQ(r.moved[0], vertexAtKnot(mesh, 0, 0, m - 1));
    EXPECT_EQ(r.moved[2], vertexAtKnot(mesh, 0, 0, 1));
    for (const int j : { m - 1, 0, 1 })
    {
      EXPECT_TRUE(samePoint(mesh.position(vertexAtKnot(mesh, 0, 0, j)), expected.knotPoint(j)));
    }
    const VertexBoundaryTag& tag = mesh.vertex(seam).boundary;
    EXPECT_EQ(tag.parameter, u);
    EXPECT_EQ(tag.endingParameter, expected.knot(m));
    // u_n = u_n + (u - u_0): one rounding of numbers near the period.
    EXPECT_NEAR(expected.knot(m) - expected.knot(0), period, 1e-14 * period);
    expectValid(mesh);
    std::cout << "circle seam shift " << shift << ": displacement " << r.maxDisplacement
              << ", " << r.flips << " flips" << std::endl;
  }

  // Knot 1 moves the seam vertex too (its neighbour at knot 0).
  QuadraticBSpline expected = mesh.boundaryCurve(0, 0);
  const VertexId v1 = vertexAtKnot(mesh, 0, 0, 1);
  const double u1 = 0.5 * (expected.knot(0) + expected.knot(1)) + 0.1;
  expected.slideKnot(1, u1);
  const KnotSlideResult r = slideBoundaryKnot(mesh, v1, u1);
  ASSERT_TRUE(r.done()) << r.status.message();
  EXPECT_EQ(r.moved[0], seam);
  expectCurveIs(mesh, 0, 0, expected);
  EXPECT_TRUE(samePoint(mesh.position(seam), expected.knotPoint(0)));
  expectValid(mesh);
}

TEST(KnotSliding, LensArcChangesOnlyNearTheKnot)
{
  CurvedMesh mesh = meshOf(lens(20 * Degree, 25 * Degree));
  const QuadraticBSpline before = mesh.boundaryCurve(0, 1);
  const int m = before.pieceCount();
  ASSERT_GE(m, 6);
  const int k = 3;
  const VertexId v = vertexAtKnot(mesh, 0, 1, k);
  const double u = before.knot(k) + 0.3 * (before.knot(k + 1) - before.knot(k));
  QuadraticBSpline expected = before;
  expected.slideKnot(k, u);
  const KnotSlideResult r = slideBoundaryKnot(mesh, v, u);
  ASSERT_TRUE(r.done()) << r.status.message();
  expectCurveIs(mesh, 0, 1, expected);
  expectValid(mesh); // includes C1: every vertex on its knot point
  // Pieces whose two knot points did not move are the same curves, bit for bit.
  const QuadraticBSpline after = mesh.boundaryCurve(0, 1);
  for (int p = 0; p < m; ++p)
  {
    if (p + 1 < k - 1 || p > k + 1)
    {
      for (int j = 0; j < 3; ++j)
      {
        EXPECT_TRUE(samePoint(after.bezierPiece(p).controlPoints()[j],
          before.bezierPiece(p).controlPoints()[j])) << "piece " << p;
      }
    }
  }
  // Still a C1 curve: the one-sided tangents agree at the moved knot (within rounding).
  const Point2 incoming = after.derivativeOnPiece(k - 1, u);
  const Point2 outgoing = after.derivativeOnPiece(k, u);
  EXPECT_LT((incoming - outgoing).norm(), 1e-12 * incoming.norm());
  expectCurveIs(mesh, 0, 0, mesh.boundaryCurve(0, 0));
  std::cout << "lens arc knot " << k << ": displacement " << r.maxDisplacement << std::endl;
}

// A 2 x 1 rectangle, each side one straight open curve, the bottom (0,0) -> (2,0) in two
// pieces (de Boor points (0,0), (0.5,0), (1.5,0), (2,0), knots 0, 1, 2: its knot vertex
// M = (1,0)), and two interior vertices P = (1.2, 0.05) and Q = (1, 0.6), triangle (M, P, Q)
// among the seven. Moving M to (m, 0) turns (M, P, Q) clockwise once
// cross(P - M, Q - M) = 0.67 - 0.55 m < 0, i.e. m > 1.218.
CurvedMesh rectangleWithLowVertex()
{
  const Point2 A(0, 0), M(1, 0), B(2, 0), C(2, 1), D(0, 1), P(1.2, 0.05), Q(1, 0.6);
  auto mid = [](const Point2& a, const Point2& b) { return Point2(0.5 * (a + b)); };
  MeshInput input;
  input.vertices = { A, M, B, C, D, P, Q };
  input.triangles = { { 0, 1, 6 }, { 1, 5, 6 }, { 1, 2, 5 }, { 2, 3, 5 }, { 5, 3, 6 },
    { 3, 4, 6 }, { 4, 0, 6 } };
  input.edgeControlPoints = {
    { Point2(0.5, 0), mid(M, Q), mid(Q, A) },
    { mid(M, P), mid(P, Q), mid(Q, M) },
    { Point2(1.5, 0), mid(B, P), mid(P, M) },
    { Point2(2, 0.5), mid(C, P), mid(P, B) },
    { mid(P, C), mid(C, Q), mid(Q, P) },
    { Point2(1, 1), mid(D, Q), mid(Q, C) },
    { Point2(0, 0.5), mid(A, Q), mid(Q, D) },
  };
  auto tag = [](int curve, double u, int ending = -1, double endingU = 0.0)
  {
    VertexBoundaryTag t;
    t.loop = 0;
    t.curve = curve;
    t.parameter = u;
    if (ending >= 0)
    {
      t.endingCurve = ending;
      t.endingParameter = endingU;
    }
    return t;
  };
  input.vertexBoundary = { tag(0, 0, 3, 1), tag(0, 1), tag(1, 0, 0, 2), tag(2, 0, 1, 1),
    tag(3, 0, 2, 1), VertexBoundaryTag(), VertexBoundaryTag() };
  input.corners = { 1, 0, 1, 1, 1, 0, 0 };
  return CurvedMesh::fromTriangles(input);
}

TEST(KnotSliding, RefusalLeavesTheMeshBitIdentical)
{
  CurvedMesh mesh = rectangleWithLowVertex();
  MeshCheckOptions noDelaunay;
  noDelaunay.checkDelaunay = false;
  const MeshCheckReport initial = mesh.check(noDelaunay);
  ASSERT_TRUE(initial.valid) << (initial.messages.empty() ? "" : initial.messages.front());
  const CurvedMesh before = mesh;
  // Knot 1 -> 1.9: M at fraction 1.9 / 2 of its leg (0.5,0) -> (1.5,0), (1.45, 0).
  const KnotSlideResult r = slideBoundaryKnot(mesh, 1, 1.9);
  EXPECT_FALSE(r.done());
  EXPECT_EQ(r.refusal, Refusal::InvalidElement);
  EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
  EXPECT_FALSE(r.status.message().empty());
  expectBitIdentical(mesh, before);

  // A modest slide is done and keeps the hand-made mesh valid.
  const KnotSlideResult ok = slideBoundaryKnot(mesh, 1, 1.2, KnotSlideOptions{ false });
  ASSERT_TRUE(ok.done()) << ok.status.message();
  EXPECT_EQ(ok.flips, 0);
  // Fraction 1.2 / 2: M = (1.1, 0), (M, P, Q) still counter-clockwise; ends A, B stay.
  EXPECT_NEAR((mesh.position(1) - Point2(1.1, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(ok.moved[0], NoId);
  EXPECT_EQ(ok.moved[2], NoId);
  EXPECT_TRUE(samePoint(mesh.position(0), before.position(0)));
  EXPECT_TRUE(samePoint(mesh.position(2), before.position(2)));
  const MeshCheckReport report = mesh.check(noDelaunay);
  EXPECT_TRUE(report.valid) << (report.messages.empty() ? "" : report.messages.front());
}

TEST(KnotSliding, BadInputThrows)
{
  CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 3) });
  const CurvedMesh before = mesh;
  VertexId interior = NoId;
  VertexId corner = NoId;
  for (const VertexId v : mesh.vertexIds())
  {
    if (!mesh.vertex(v).boundary.isBoundary())
    {
      interior = v;
    }
    if (mesh.vertex(v).corner)
    {
      corner = v;
    }
  }
  ASSERT_NE(interior, NoId);
  ASSERT_NE(corner, NoId);
  const VertexId v = vertexAtKnot(mesh, 0, 0, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(slideBoundaryKnot(mesh, interior, 0.5), InputError);
  EXPECT_THROW(slideBoundaryKnot(mesh, corner, 0.5), InputError);
  EXPECT_THROW(slideBoundaryKnot(mesh, mesh.vertexIdEnd(), 0.5), InputError);
  EXPECT_THROW(slideBoundaryKnot(mesh, NoId, 0.5), InputError);
  // The knot must stay strictly between its neighbours 1 and 3.
  for (const double u : { 1.0, 3.0, 0.5, 3.5, -7.0, nan,
         std::numeric_limits<double>::infinity() })
  {
    EXPECT_THROW(slideBoundaryKnot(mesh, v, u), InputError) << u;
  }
  EXPECT_THROW(snapCornerSecants(mesh, v), InputError);
  EXPECT_THROW(snapCornerSecants(mesh, interior), InputError);
  for (const double a : { 0.0, -0.1, Pi, nan })
  {
    EXPECT_THROW(snapSkinnyCorners(mesh, a), InputError) << a;
  }
  expectBitIdentical(mesh, before);
}

// --- snapCornerSecants ------------------------------------------------------------------

// The corner of the rectangle at p.
VertexId cornerAt(const CurvedMesh& mesh, const Point2& p)
{
  for (const VertexId v : mesh.vertexIds())
  {
    if (mesh.vertex(v).corner && mesh.position(v) == p)
    {
      return v;
    }
  }
  return NoId;
}

void expectEqualSecants(const KnotSlideResult& r)
{
  // The knot point is a convex combination at a fraction recomputed from the new knots:
  // a few ulps of the loop's size (1 here), far below 1e-12 relative.
  EXPECT_NEAR(r.secantsAfter[0], r.secantsAfter[1], 1e-12 * r.secantsAfter[0])
    << r.secantsAfter[0] << " vs " << r.secantsAfter[1];
}

TEST(KnotSliding, SnapRectangleCornerIsAnalytic)
{
  // Bottom chords 0.5, left chords 1/3: at (0,0) the bottom's knot 1 slides until its
  // point is 1/3 from the corner: fraction (1/3 - 0.25) / 0.5 = 1/6 of the leg
  // (0.25, 0.75), i.e. h_0 / (h_0 + h_1) = 1/6 with h_0 + h_1 = 2: knot 1/3.
  CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 3) });
  const VertexId c = cornerAt(mesh, Point2(0, 0));
  ASSERT_NE(c, NoId);
  const VertexId x = vertexAtKnot(mesh, 0, 0, 1);
  const KnotSlideResult r = snapCornerSecants(mesh, c);
  ASSERT_TRUE(r.done()) << r.status.message();
  EXPECT_TRUE(r.slid);
  EXPECT_EQ(r.vertex, x);
  EXPECT_EQ(r.knot, 1);
  EXPECT_NEAR(r.secantsBefore[0], 0.5, 1e-15);
  EXPECT_NEAR(r.secantsBefore[1], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(r.newParameter, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR((mesh.position(x) - Point2(1.0 / 3.0, 0)).norm(), 0.0, 1e-15);
  expectEqualSecants(r);
  expectValid(mesh);

  // The other three corners (each slides a knot of a horizontal side), then nothing left.
  for (const Point2& p : { Point2(2, 0), Point2(2, 1), Point2(0, 1) })
  {
    const KnotSlideResult s = snapCornerSecants(mesh, cornerAt(mesh, p));
    ASSERT_TRUE(s.done()) << s.status.message();
    EXPECT_TRUE(s.slid);
    expectEqualSecants(s);
    expectValid(mesh);
  }
  const CurvedMesh snapped = mesh;
  for (const Point2& p : { Point2(0, 0), Point2(2, 0), Point2(2, 1), Point2(0, 1) })
  {
    const KnotSlideResult s = snapCornerSecants(mesh, cornerAt(mesh, p));
    EXPECT_TRUE(s.done());
    // Secants equal to rounding: at most a slide of a few ulps.
    EXPECT_LT(s.maxDisplacement, 1e-14);
    expectEqualSecants(s);
  }
  std::cout << "rectangle corners snapped: secant " << r.secantsAfter[0] << " = "
            << r.secantsAfter[1] << ", displacement " << r.maxDisplacement << std::endl;
}

TEST(KnotSliding, SnapDegenerateLeavesTheMeshForRefinement)
{
  // Left side in one piece: at (0,0) the longer piece (0,0)-(0,1) ends at a corner.
  {
    CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 1) });
    const VertexId c = cornerAt(mesh, Point2(0, 0));
    const CurvedMesh before = mesh;
    ASSERT_GT((mesh.position(cornerAt(mesh, Point2(0, 1))) - mesh.position(c)).norm(),
      (mesh.position(vertexAtKnot(mesh, 0, 0, 1)) - mesh.position(c)).norm());
    const KnotSlideResult r = snapCornerSecants(mesh, c);
    EXPECT_FALSE(r.done());
    EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
    expectBitIdentical(mesh, before);
  }
  // Bottom chords 0.5; the left side's last knot (2, of 0..3; leg (0,1/2) -> (0,1/6))
  // slides to 2.8, fraction 0.9: its vertex (0, 0.2). The bottom's knot point can only
  // move within x in (0.25, 0.75), so no point of its leg lies 0.2 from the corner.
  {
    CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 3) });
    const VertexId c = cornerAt(mesh, Point2(0, 0));
    const VertexId y = vertexAtKnot(mesh, 0, 3, 2);
    ASSERT_TRUE(slideBoundaryKnot(mesh, y, 2.8).done());
    ASSERT_NEAR((mesh.position(y) - Point2(0, 0.2)).norm(), 0.0, 1e-15);
    const CurvedMesh before = mesh;
    const KnotSlideResult r = snapCornerSecants(mesh, c);
    EXPECT_FALSE(r.done());
    EXPECT_EQ(r.refusal, Refusal::Degenerate);
    EXPECT_EQ(r.status.code(), StatusCode::Degenerate);
    EXPECT_NEAR(r.secantsBefore[0], 0.5, 1e-15);
    expectBitIdentical(mesh, before);
  }
}

TEST(KnotSliding, SkinnyLensCornerSnappedAfterTheFlowSpoiledIt)
{
  // A 15 deg lens: the triangulator lops both corners (equal 2^-k secants). Sliding the
  // first knot of the upper arc stands in for the flow spoiling one of them.
  CurvedMesh mesh = meshOf(lens(5 * Degree, 10 * Degree));
  EXPECT_EQ(snapSkinnyCorners(mesh, 0.45), 0); // lopped: equal already
  const QuadraticBSpline arc0 = mesh.boundaryCurve(0, 0);
  const VertexId x = vertexAtKnot(mesh, 0, 0, 1);
  const double u = arc0.knot(1) + 0.25 * (arc0.knot(2) - arc0.knot(1));
  ASSERT_TRUE(slideBoundaryKnot(mesh, x, u).done());
  const VertexId c = mesh.edge(mesh.boundaryEdges(0, 0).front()).vertices[0];
  ASSERT_TRUE(mesh.vertex(c).corner);
  const CurvedMesh spoiled = mesh;
  const KnotSlideResult preview = snapCornerSecants(mesh, c);
  ASSERT_TRUE(preview.done()) << preview.status.message();
  mesh = spoiled;
  EXPECT_GT(std::abs(preview.secantsBefore[0] - preview.secantsBefore[1]),
    SecantSnapTolerance * preview.secantsBefore[0]);

  EXPECT_EQ(snapSkinnyCorners(mesh, 0.45), 1);
  const KnotSlideResult after = snapCornerSecants(mesh, c);
  expectEqualSecants(after);
  expectValid(mesh);
  EXPECT_EQ(snapSkinnyCorners(mesh, 0.45), 0);
  std::cout << "15 deg lens corner: secants " << preview.secantsBefore[0] << ", "
            << preview.secantsBefore[1] << " -> " << after.secantsAfter[0] << ", "
            << after.secantsAfter[1] << "; slid vertex moved " << preview.maxDisplacement
            << std::endl;
}

TEST(KnotSliding, ShearedLensCornersSnappedBack)
{
  // Figure 13(b): a shear u = (y, 0) for t = 0.3 keeps the corners (on y = 0) but lengthens
  // the secant above the axis and shortens the one below, so the lopped corners of a
  // 15 deg lens are no longer isosceles; snapping restores them at both corners.
  CurvedMesh mesh = meshOf(lens(5 * Degree, 10 * Degree));
  const AdvectionResult moved = advect(mesh, ShearField(1.0), 0.0, 0.3);
  ASSERT_TRUE(moved.status.isOk()) << moved.status.message();
  std::vector<VertexId> corners;
  for (const VertexId v : mesh.vertexIds())
  {
    if (mesh.vertex(v).corner)
    {
      corners.push_back(v);
    }
  }
  ASSERT_EQ(corners.size(), 2u);
  std::vector<std::array<double, 2>> before;
  for (const VertexId c : corners)
  {
    CurvedMesh probe = mesh;
    before.push_back(snapCornerSecants(probe, c).secantsBefore);
    EXPECT_GT(std::abs(before.back()[0] - before.back()[1]),
      SecantSnapTolerance * std::max(before.back()[0], before.back()[1]));
  }
  EXPECT_EQ(snapSkinnyCorners(mesh, 0.45), 2);
  MeshCheckOptions noDelaunay; // advection does not flip; maintenance will
  noDelaunay.checkDelaunay = false;
  const MeshCheckReport report = mesh.check(noDelaunay);
  EXPECT_TRUE(report.valid) << (report.messages.empty() ? "" : report.messages.front());
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    const KnotSlideResult after = snapCornerSecants(mesh, corners[i]);
    expectEqualSecants(after);
    std::cout << "sheared 15 deg lens, corner " << corners[i] << ": secants " << before[i][0]
              << ", " << before[i][1] << " -> " << after.secantsAfter[0] << ", "
              << after.secantsAfter[1] << std::endl;
  }
}

TEST(KnotSliding, SnapSkinnyCornersOnlyBelowTheAngle)
{
  // Below the mesh's smallest angle nothing qualifies; every angle at a 90 deg corner is
  // below 1.6 rad. The 4 x 3 rectangle has secants 0.5 and 1/3 at each corner.
  CurvedMesh mesh = meshOf({ rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 3) });
  const CurvedMesh before = mesh;
  ASSERT_GT(smallestLogicalAngle(mesh), 0.1);
  EXPECT_EQ(snapSkinnyCorners(mesh, 0.1), 0);
  expectBitIdentical(mesh, before);
  EXPECT_EQ(snapSkinnyCorners(mesh, 1.6), 4);
  expectValid(mesh);
  for (const Point2& p : { Point2(0, 0), Point2(2, 0), Point2(2, 1), Point2(0, 1) })
  {
    expectEqualSecants(snapCornerSecants(mesh, cornerAt(mesh, p)));
  }
  EXPECT_EQ(snapSkinnyCorners(mesh, 1.6), 0);
}

} // namespace bezmesh
