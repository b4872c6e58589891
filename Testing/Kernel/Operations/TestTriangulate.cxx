// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Triangulate.h"

#include "Geometry/BoundaryFile.h"
#include "Geometry/MortonOrder.h"
#include "Geometry/OutlineFit.h"
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <iostream>
#include <set>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

QuadraticBSpline fittedCircle(const Point2& centre, double radius, int n)
{
  PointList samples;
  for (int k = 0; k < 20 * n; ++k)
  {
    const double a = 2.0 * Pi * k / (20 * n);
    samples.push_back(centre + radius * Point2(std::cos(a), std::sin(a)));
  }
  OutlineFitResult fit = fitClosedOutline(samples, n);
  return *fit.spline;
}

BoundaryLoop loopOf(const QuadraticBSpline& s)
{
  return BoundaryLoop{ { s } };
}

// Every triangle certified, Delaunay except at constraints, boundary = B-spline pieces.
void expectSound(const TriangulationResult& r)
{
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  ASSERT_GT(r.mesh.triangleCount(), 0);
  const MeshCheckReport check = r.mesh.check();
  EXPECT_TRUE(check.valid) << (check.messages.empty() ? "" : check.messages.front());
  for (TriangleId t : r.mesh.triangleIds())
  {
    EXPECT_EQ(r.mesh.certify(t).validity, Validity::Valid);
  }
  EXPECT_GT(r.report.minJacobianLower, 0.0);
}

// The rebuilt curve equals the input curve (which knot insertion does not change).
void expectSameCurve(const QuadraticBSpline& rebuilt, const QuadraticBSpline& input)
{
  EXPECT_EQ(rebuilt.isClosed(), input.isClosed());
  ASSERT_DOUBLE_EQ(rebuilt.firstParameter(), input.firstParameter());
  ASSERT_DOUBLE_EQ(rebuilt.lastParameter(), input.lastParameter());
  const double scale = (input.deBoorPoint(0) - input.deBoorPoint(1)).norm() + 1.0;
  for (int k = 0; k <= 997; ++k)
  {
    const double t = input.firstParameter() +
      (input.lastParameter() - input.firstParameter()) * k / 997.0;
    // Boehm's insertion is a convex combination: rounding of a few ulps per insertion.
    EXPECT_LT((rebuilt.evaluate(t) - input.evaluate(t)).norm(), 1e-13 * scale);
  }
}

TEST(Triangulate, CircleIsValidQualityAndExactBoundary)
{
  const QuadraticBSpline circle = fittedCircle(Point2(0.3, -0.2), 1.0, 16);
  const TriangulationResult r = triangulate({ loopOf(circle) });
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.45);
  EXPECT_EQ(r.mesh.loopCount(), 1);
  expectSameCurve(r.mesh.boundaryCurve(0, 0), circle);
  // Area: the curved triangles tile the loop exactly (sum of closed-form areas).
  EXPECT_NEAR(r.mesh.totalArea(), circle.signedArea(), 1e-12 * std::abs(circle.signedArea()));
  for (TriangleId t : r.mesh.triangleIds())
  {
    EXPECT_EQ(r.mesh.triangle(t).objectId, 0);
  }
}

TEST(Triangulate, ThirtyDegreesOnSmoothInput)
{
  TriangulationSettings settings;
  settings.refinement.minAngle = 0.5236;
  const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 2.0, 16)) }, settings);
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.5236);
}

TEST(Triangulate, MaxSizeBoundsEveryLogicalEdge)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.1;
  const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, settings);
  expectSound(r);
  for (EdgeId e : r.mesh.edgeIds())
  {
    const MeshEdge& edge = r.mesh.edge(e);
    EXPECT_LE((r.mesh.position(edge.vertices[0]) - r.mesh.position(edge.vertices[1])).norm(), 0.1);
  }
  EXPECT_LE(r.report.maxBoundaryChord, 0.1);
}

TEST(Triangulate, TrianglesAreNumberedAlongAMortonCurve)
{
  // Neighbours near in memory: the triangles in Morton order of their centroids, the
  // vertices in the order the triangles first reach them.
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.05;
  const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, settings);
  expectSound(r);
  PointList centroids;
  for (TriangleId t : r.mesh.triangleIds())
  {
    const auto p = r.mesh.logicalTriangle(t);
    centroids.push_back((p[0] + p[1] + p[2]) / 3.0);
  }
  const std::vector<std::int32_t> order = mortonOrder(centroids);
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    ASSERT_EQ(order[k], static_cast<std::int32_t>(k));
  }
  VertexId reached = 0;
  for (TriangleId t : r.mesh.triangleIds())
  {
    for (const VertexId v : r.mesh.triangle(t).v)
    {
      ASSERT_LE(v, reached);
      reached = std::max<VertexId>(reached, v + 1);
    }
  }
  EXPECT_GT(r.mesh.triangleCount(), 1000);
}

TEST(Triangulate, SizingFunctionGrades)
{
  TriangulationSettings settings;
  settings.refinement.sizing = [](const Point2& p) { return 0.05 + 0.3 * std::abs(p.x()); };
  const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, settings);
  expectSound(r);
  for (TriangleId t : r.mesh.triangleIds())
  {
    const auto p = r.mesh.logicalTriangle(t);
    const Point2 c = (p[0] + p[1] + p[2]) / 3.0;
    const double longest = std::max({ (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm() });
    EXPECT_LE(longest, 0.05 + 0.3 * std::abs(c.x()));
  }
}

TEST(Triangulate, AnnulusHasNoTriangleInTheHole)
{
  const QuadraticBSpline outer = fittedCircle(Point2(0, 0), 2.0, 16);
  const QuadraticBSpline inner = fittedCircle(Point2(0, 0), 1.0, 12);
  const TriangulationResult r = triangulate({ loopOf(outer), loopOf(inner) });
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.45);
  for (TriangleId t : r.mesh.triangleIds())
  {
    const auto p = r.mesh.logicalTriangle(t);
    EXPECT_GT(((p[0] + p[1] + p[2]) / 3.0).norm(), 0.95);
    EXPECT_EQ(r.mesh.triangle(t).objectId, 0);
  }
  const double area = outer.signedArea() - inner.signedArea();
  EXPECT_NEAR(r.mesh.totalArea(), area, 1e-12 * area);
  expectSameCurve(r.mesh.boundaryCurve(1, 0), inner);
}

TEST(Triangulate, GridOfCirclesGetsObjectIds)
{
  const BoundaryLoop cell = loopOf(fittedCircle(Point2(0, 0), 0.3, 8));
  CopyLayout layout;
  layout.columns = 10;
  layout.rows = 10;
  const Boundary boundary = copyLoop(cell, layout);
  const TriangulationResult r = triangulate(boundary);
  expectSound(r);
  std::vector<double> area(100, 0.0);
  for (TriangleId t : r.mesh.triangleIds())
  {
    const int id = r.mesh.triangle(t).objectId;
    ASSERT_GE(id, 0);
    ASSERT_LT(id, 100);
    const auto p = r.mesh.logicalTriangle(t);
    const Point2 c = (p[0] + p[1] + p[2]) / 3.0;
    // Copy k = j columns + i sits at (i, j).
    EXPECT_EQ(id, static_cast<int>(std::lround(c.y())) * 10 + static_cast<int>(std::lround(c.x())));
    area[id] += r.mesh.area(t);
  }
  for (int k = 0; k < 100; ++k)
  {
    EXPECT_NEAR(area[k], boundary[k].curves[0].signedArea(), 1e-12);
  }
}

// The default budgets are enough for a mesh of a million triangles: 25000 red blood cells
// (about 40 triangles each) need 275000 insertions, and their first triangulation alone
// gives more than a million triangles to visit, so the default iteration budget must
// exceed the insertion budget.
TEST(Triangulate, MillionTrianglesOfCellsWithinTheDefaultBudgets)
{
  const RedBloodCellFit fit = redBloodCell();
  ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
  CopyLayout layout;
  layout.columns = 200;
  layout.rows = 125;
  layout.spacing = Point2(10.0, 5.5);
  const TriangulationResult r = triangulate(copyLoop(BoundaryLoop{ { *fit.spline } }, layout));
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_FALSE(r.report.budgetHit);
  EXPECT_GT(r.report.triangles, 990000);
  EXPECT_GT(r.report.minJacobianLower, 0.0);
}

TEST(Triangulate, NestedLoopsUnderBothRules)
{
  // Three concentric circles: parity meshes the outer ring and the core, AllEnclosed also
  // the middle ring.
  const Boundary boundary{ loopOf(fittedCircle(Point2(0, 0), 3.0, 16)),
    loopOf(fittedCircle(Point2(0, 0), 2.0, 12)), loopOf(fittedCircle(Point2(0, 0), 1.0, 10)) };
  const double a0 = boundary[0].curves[0].signedArea();
  const double a1 = boundary[1].curves[0].signedArea();
  const double a2 = boundary[2].curves[0].signedArea();
  for (RegionRule rule : { RegionRule::NestingParity, RegionRule::AllEnclosed })
  {
    TriangulationSettings settings;
    settings.regionRule = rule;
    const TriangulationResult r = triangulate(boundary, settings);
    expectSound(r);
    std::vector<double> area(3, 0.0);
    for (TriangleId t : r.mesh.triangleIds())
    {
      area[r.mesh.triangle(t).objectId] += r.mesh.area(t);
    }
    EXPECT_NEAR(area[0], a0 - a1, 1e-11);
    EXPECT_NEAR(area[1], rule == RegionRule::AllEnclosed ? a1 - a2 : 0.0, 1e-11);
    EXPECT_NEAR(area[2], a2, 1e-11);
  }
}

TEST(Triangulate, ChannelWithCellUnderAllEnclosed)
{
  const BoundaryLoop channel = rectangleLoop(Point2(0, 0), Point2(6, 2), 6, 2);
  const RedBloodCellFit cell = [] {
    RedBloodCellOptions o;
    o.placement.centre = Point2(3, 1);
    o.placement.scale = 0.15;
    return redBloodCell(o);
  }();
  ASSERT_TRUE(cell.status.isOk());
  TriangulationSettings settings;
  settings.regionRule = RegionRule::AllEnclosed;
  const TriangulationResult r = triangulate({ channel, loopOf(*cell.spline) }, settings);
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.45 - 1e-12);
  double fluid = 0.0;
  double inside = 0.0;
  for (TriangleId t : r.mesh.triangleIds())
  {
    (r.mesh.triangle(t).objectId == 0 ? fluid : inside) += r.mesh.area(t);
  }
  const double cellArea = cell.spline->signedArea();
  EXPECT_NEAR(fluid, 12.0 - cellArea, 1e-11);
  EXPECT_NEAR(inside, cellArea, 1e-12);
  // The cell's curve is recovered from edges with triangles on both sides.
  expectSameCurve(r.mesh.boundaryCurve(1, 0), *cell.spline);
}

TEST(Triangulate, SquareWithCocircularLatticeSizing)
{
  // Square loop, size bound 1/8 of the side: the refinement meets cocircular lattices.
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.125;
  const TriangulationResult r = triangulate({ rectangleLoop(Point2(0, 0), Point2(1, 1), 4, 4) }, settings);
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.45);
  EXPECT_NEAR(r.mesh.totalArea(), 1.0, 1e-12);
  EXPECT_EQ(r.mesh.curveCount(0), 4);
}

TEST(Triangulate, NearTouchingLoops)
{
  // Gap 1e-3 of the size between two circles of radius 1.
  const Boundary boundary{ loopOf(circleSpline(Point2(0, 0), 1.0, 16)),
    loopOf(circleSpline(Point2(2.001, 0), 1.0, 16)) };
  const TriangulationResult r = triangulate(boundary);
  expectSound(r);
  EXPECT_GE(r.report.minAngle, 0.45);
  EXPECT_NEAR(r.mesh.totalArea(),
    boundary[0].curves[0].signedArea() + boundary[1].curves[0].signedArea(), 1e-11);
}

TEST(Triangulate, BudgetExhaustionKeepsAValidMesh)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.01;
  settings.refinement.maxInsertions = 200;
  const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, settings);
  EXPECT_EQ(r.status.code(), StatusCode::BudgetExhausted) << r.status.message();
  EXPECT_TRUE(r.report.budgetHit);
  ASSERT_GT(r.mesh.triangleCount(), 0);
  for (TriangleId t : r.mesh.triangleIds())
  {
    EXPECT_EQ(r.mesh.certify(t).validity, Validity::Valid);
  }
}

TEST(Triangulate, BadInputGivesAClearErrorAndAnEmptyMesh)
{
  auto expectRefused = [](const Boundary& b, const TriangulationSettings& s, const char* what)
  {
    const TriangulationResult r = triangulate(b, s);
    EXPECT_EQ(r.status.code(), StatusCode::InvalidInput) << what;
    EXPECT_FALSE(r.status.message().empty());
    EXPECT_EQ(r.mesh.triangleCount(), 0) << what;
    EXPECT_EQ(r.mesh.vertexCount(), 0) << what;
  };
  const TriangulationSettings defaults;
  // Figure-eight: self-intersecting.
  const QuadraticBSpline eight = QuadraticBSpline::uniformClosed(
    { { 0, 0 }, { 1, 1 }, { 2, 0 }, { 1, -1 }, { 0, 0.01 }, { -1, 1 }, { -2, 0 }, { -1, -1 } });
  expectRefused({ loopOf(eight) }, defaults, "self-intersecting");
  expectRefused({ loopOf(circleSpline(Point2(0, 0), 1.0, 12)), loopOf(circleSpline(Point2(1, 0), 1.0, 12)) },
    defaults, "overlapping");
  expectRefused({ loopOf(circleSpline(Point2(0, 0), 1.0, 12)), loopOf(circleSpline(Point2(0, 0), 1.0, 12)) },
    defaults, "duplicate loops");
  expectRefused({}, defaults, "empty");
  expectRefused({ BoundaryLoop{} }, defaults, "empty loop");
  TriangulationSettings steep;
  steep.refinement.minAngle = 0.7;
  expectRefused({ loopOf(circleSpline(Point2(0, 0), 1.0, 12)) }, steep, "min angle 0.7");
  TriangulationSettings negative;
  negative.refinement.maxSize = -1.0;
  expectRefused({ loopOf(circleSpline(Point2(0, 0), 1.0, 12)) }, negative, "negative size");
  // A chain whose curves do not meet.
  BoundaryLoop broken = rectangleLoop(Point2(0, 0), Point2(1, 1), 1, 1);
  broken.curves.pop_back();
  expectRefused({ broken }, defaults, "open chain");
  // Degenerate (zero area) loop: collinear de Boor points.
  expectRefused({ loopOf(QuadraticBSpline::uniformClosed({ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 } })) },
    defaults, "degenerate");
}

TEST(Triangulate, Figures)
{
  auto run = [](const char* name, const Boundary& b, const TriangulationSettings& s)
  {
    const auto start = std::chrono::steady_clock::now();
    const TriangulationResult r = triangulate(b, s);
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << name << ": " << r.report.triangles << " triangles, min angle "
              << r.report.minAngle << " rad, certified min det J >= " << r.report.minJacobianLower
              << ", " << ms << " ms" << std::endl;
    EXPECT_TRUE(r.status.isOk()) << r.status.message();
  };
  for (double size : { 0.0, 0.2, 0.05 })
  {
    TriangulationSettings s;
    s.refinement.maxSize = size;
    run(("circle N=16 maxSize " + std::to_string(size)).c_str(),
      { loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, s);
  }
  const RedBloodCellFit cell = redBloodCell();
  ASSERT_TRUE(cell.status.isOk());
  run("Evans-Fung cell N=24", { loopOf(*cell.spline) }, TriangulationSettings());
  run("annulus", { loopOf(fittedCircle(Point2(0, 0), 2.0, 16)), loopOf(fittedCircle(Point2(0, 0), 1.0, 12)) },
    TriangulationSettings());
}


// --- Step 6: interior edges straight unless validity needs smoothing -----------------------

// An open spline of one straight piece p -> q (control point at the chord midpoint).
QuadraticBSpline straightPiece(const Point2& p, const Point2& q)
{
  return QuadraticBSpline(PointList{ p, 0.5 * (p + q), q }, { 0.0, 1.0 }, false);
}

VertexId vertexAt(const CurvedMesh& mesh, const Point2& p)
{
  for (VertexId v : mesh.vertexIds())
  {
    if (mesh.position(v) == p)
    {
      return v;
    }
  }
  return NoId;
}

bool isStraightInterior(const CurvedMesh& mesh, EdgeId e)
{
  const MeshEdge& edge = mesh.edge(e);
  return edge.controlPoint == 0.5 * (mesh.position(edge.vertices[0]) + mesh.position(edge.vertices[1]));
}

int curvedInteriorEdges(const CurvedMesh& mesh)
{
  int count = 0;
  for (EdgeId e : mesh.edgeIds())
  {
    if (!mesh.edge(e).boundary.isTagged() && !isStraightInterior(mesh, e))
    {
      ++count;
    }
  }
  return count;
}

TEST(Triangulate, SmoothingCurvesTheInteriorEdgeNextToAnInwardBulgingPiece)
{
  // A pentagon A B C E F whose side A -> B is one quadratic piece bulging into the domain,
  // turning atan(0.2 / 0.22) = 42.3 deg at A (allowed by maxBoundaryTurn = pi/4). The
  // Delaunay triangle (A, B, C) has only 34.3 deg at A: with A C straight, det J at corner A
  // is 4 cross(d - A, mid(A, C) - A) = 2 cross(d - A, C - A) < 0, so the element is invalid
  // straight; every angle is above minAngle and nothing encroaches, so refinement leaves it.
  const Point2 A(0, 0), B(1, 0), C(1.1, 0.75), E(0.3, 1.5), F(-0.6, 0.8);
  const Point2 d(0.22, 0.2);
  BoundaryLoop loop;
  loop.curves = { QuadraticBSpline(PointList{ A, d, B }, { 0.0, 1.0 }, false), straightPiece(B, C),
    straightPiece(C, E), straightPiece(E, F), straightPiece(F, A) };
  ASSERT_LT(cross(d - A, C - A), 0.0);
  const QuadraticTriangle straight{ { A, B, C, d, 0.5 * (B + C), 0.5 * (C + A) } };
  ASSERT_EQ(certifyValidity(straight).validity, Validity::Invalid);

  TriangulationSettings settings;
  settings.refinement.maxBoundaryTurn = 0.25 * Pi;
  const TriangulationResult r = triangulate({ loop }, settings);
  expectSound(r);
  EXPECT_GE(r.report.smoothedEdges, 1);
  // Smoothing alone repaired it: no piece was split, no second round.
  EXPECT_EQ(r.report.boundarySplits, 0);
  EXPECT_EQ(r.report.validityRounds, 0);
  // Exactly the smoothed edges are curved, and A C is one of them, now leaving A to the
  // left of the boundary tangent (det J at A positive).
  EXPECT_EQ(curvedInteriorEdges(r.mesh), r.report.smoothedEdges);
  const EdgeId ac = r.mesh.edgeBetween(vertexAt(r.mesh, A), vertexAt(r.mesh, C));
  ASSERT_NE(ac, NoId);
  EXPECT_FALSE(r.mesh.edge(ac).boundary.isTagged());
  EXPECT_FALSE(r.mesh.isBoundaryEdge(ac));
  EXPECT_FALSE(isStraightInterior(r.mesh, ac));
  EXPECT_GT(cross(d - A, r.mesh.controlPoint(ac) - A), 0.0);
  for (int c = 0; c < 5; ++c)
  {
    expectSameCurve(r.mesh.boundaryCurve(0, c), loop.curves[c]);
  }
  EXPECT_NEAR(r.mesh.totalArea(), loopSignedArea(loop), 1e-13);
}

TEST(Triangulate, SmoothConvexInputKeepsEveryInteriorEdgeStraight)
{
  for (double size : { 0.0, 0.2 })
  {
    TriangulationSettings settings;
    settings.refinement.maxSize = size;
    const TriangulationResult r = triangulate({ loopOf(fittedCircle(Point2(0, 0), 1.0, 16)) }, settings);
    expectSound(r);
    EXPECT_EQ(r.report.smoothedEdges, 0);
    int interior = 0;
    for (EdgeId e : r.mesh.edgeIds())
    {
      if (!r.mesh.edge(e).boundary.isTagged())
      {
        ++interior;
        EXPECT_TRUE(isStraightInterior(r.mesh, e)) << "edge " << e; // bit for bit
      }
    }
    EXPECT_GT(interior, 0);
  }
}

// --- Corner lopping (paper section 7) ---------------------------------------------------------

// A circular arc from p to q as an open quadratic B-spline of `pieces` pieces, bulging to the
// right of p -> q and meeting the chord at angle phi at both ends. De Boor points: p, the
// tangent intersections of `pieces` equal sub-arcs, q (uniform knots put the knot points,
// midpoints of consecutive tangent intersections, exactly on the circle).
QuadraticBSpline arc(const Point2& p, const Point2& q, double phi, int pieces)
{
  const Point2 u = (q - p).normalized();
  const Point2 left(-u.y(), u.x());
  const double half = 0.5 * (q - p).norm();
  const double radius = half / std::sin(phi);
  const Point2 centre = 0.5 * (p + q) + left * (half / std::tan(phi));
  const double start = std::atan2((p - centre).y(), (p - centre).x());
  const double alpha = 2.0 * phi / pieces;
  PointList points{ p };
  std::vector<double> knots{ 0.0 };
  for (int j = 0; j < pieces; ++j)
  {
    const double a = start + (j + 0.5) * alpha;
    points.push_back(centre + radius / std::cos(0.5 * alpha) * Point2(std::cos(a), std::sin(a)));
    knots.push_back(j + 1.0);
  }
  points.push_back(q);
  return QuadraticBSpline(points, knots, false);
}

double angleBetween(const Point2& u, const Point2& v)
{
  return std::atan2(std::abs(cross(u, v)), u.dot(v));
}

struct CornerFigures
{
  int smallCorners = 0;
  int exceptions = 0; // triangles below minAngle (each holds a small input corner)
  std::vector<std::array<double, 2>> secants; // the two boundary chords at each small corner
};

// Checks a triangulation of loops with (convex) corners: sound; every triangle below
// minAngle has a corner vertex whose input angle is below minAngle; those exceptions are
// counted; the boundary is the input; the secants at corners below 60 deg are collected.
CornerFigures checkCorners(const Boundary& boundary, const TriangulationResult& r, double minAngle)
{
  CornerFigures figures;
  EXPECT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_FALSE(r.report.budgetHit);
  expectSound(r);
  // Input corner angles: between the incoming curve's last leg (reversed) and the outgoing
  // curve's first leg, the tangents of the B-splines at their clamped ends.
  std::map<std::array<double, 2>, double> cornerAngle;
  for (const BoundaryLoop& loop : boundary)
  {
    const std::size_t m = loop.curves.size();
    for (std::size_t c = 0; c < m && !loop.curves[0].isClosed(); ++c)
    {
      const PointList& in = loop.curves[c].deBoorPoints();
      const PointList& out = loop.curves[(c + 1) % m].deBoorPoints();
      const Point2 corner = out[0];
      cornerAngle[{ { corner.x(), corner.y() } }] =
        angleBetween(in[in.size() - 2] - in.back(), out[1] - out[0]);
    }
  }
  auto smallAngleAt = [&](VertexId v, double bound)
  {
    const Point2& p = r.mesh.position(v);
    const auto found = cornerAngle.find({ { p.x(), p.y() } });
    return r.mesh.vertex(v).corner && found != cornerAngle.end() && found->second < bound;
  };
  for (const auto& [corner, angle] : cornerAngle)
  {
    figures.smallCorners += angle < minAngle ? 1 : 0;
  }
  for (TriangleId t : r.mesh.triangleIds())
  {
    if (logicalMinAngle(r.mesh.bezierTriangle(t)) >= minAngle)
    {
      continue;
    }
    ++figures.exceptions;
    const auto& v = r.mesh.triangle(t).v;
    EXPECT_TRUE(smallAngleAt(v[0], minAngle) || smallAngleAt(v[1], minAngle) || smallAngleAt(v[2], minAngle))
      << "triangle " << t << " is below minAngle without a small input corner";
  }
  EXPECT_EQ(r.report.skippedInputAngle, figures.exceptions);
  for (VertexId v : r.mesh.vertexIds())
  {
    if (!smallAngleAt(v, Pi / 3.0))
    {
      continue;
    }
    std::vector<double> chords;
    for (EdgeId e : r.mesh.edgesAround(v))
    {
      if (r.mesh.edge(e).boundary.isTagged())
      {
        const MeshEdge& edge = r.mesh.edge(e);
        chords.push_back((r.mesh.position(edge.vertices[1]) - r.mesh.position(edge.vertices[0])).norm());
      }
    }
    EXPECT_EQ(chords.size(), 2u);
    if (chords.size() == 2)
    {
      figures.secants.push_back({ { chords[0], chords[1] } });
    }
  }
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    for (std::size_t c = 0; c < boundary[l].curves.size(); ++c)
    {
      expectSameCurve(r.mesh.boundaryCurve(static_cast<int>(l), static_cast<int>(c)), boundary[l].curves[c]);
    }
  }
  return figures;
}

// Equal secants at a lopped corner: both chords end on the same concentric shell of radius
// 2^k around the corner. The shell point is found by 60 bisections of the knot interval
// (2^-60 of it) and recomputed by Boehm's knot insertion (a few ulps), so the two lengths
// agree to ~1e-15 of the loop's size (1 here); 1e-12 leaves room and is far below the
// O(1) relative difference of unlopped splits (the two arcs have different knot spacings).
void expectEqualSecants(const CornerFigures& figures)
{
  for (const auto& s : figures.secants)
  {
    EXPECT_NEAR(s[0], s[1], 1e-12) << s[0] << " vs " << s[1];
    EXPECT_NEAR(std::log2(s[0]), std::round(std::log2(s[0])), 1e-12) << "not on a 2^k shell";
  }
}

TEST(Triangulate, LensCornersOfFifteenThirtyAndFortyFiveDegrees)
{
  const double degree = Pi / 180.0;
  // Corner = phi1 + phi2; the arcs differ (angles and piece counts), so their first
  // chords at a corner differ before lopping.
  for (const auto& [phi1, phi2] : { std::pair<double, double>{ 5.0, 10.0 }, { 10.0, 20.0 }, { 15.0, 30.0 } })
  {
    for (double size : { 0.0, 0.05 })
    {
      const Point2 A(0, 0), B(1, 0);
      BoundaryLoop lens;
      lens.curves = { arc(A, B, phi1 * degree, 3), arc(B, A, phi2 * degree, 4) };
      TriangulationSettings settings;
      settings.refinement.maxSize = size;
      const TriangulationResult r = triangulate({ lens }, settings);
      SCOPED_TRACE("corner " + std::to_string(phi1 + phi2) + " deg, maxSize " + std::to_string(size));
      const CornerFigures f = checkCorners({ lens }, r, settings.refinement.minAngle);
      std::cout << "lens " << phi1 + phi2 << " deg, maxSize " << size << ": " << r.report.triangles
                << " triangles, min angle " << r.report.minAngle / degree << " deg, "
                << f.exceptions << " corner exceptions, secants " << (f.secants.empty() ? 0.0 : f.secants[0][0])
                << std::endl;
      const bool small = phi1 + phi2 < settings.refinement.minAngle / degree;
      EXPECT_EQ(f.smallCorners, small ? 2 : 0);
      // Each small corner's fan lies inside its input angle (convex arcs), so every
      // triangle at it is an exception; the lopping leaves one per corner.
      EXPECT_GE(f.exceptions, f.smallCorners);
      EXPECT_LE(f.exceptions, 2 * f.smallCorners);
      if (!small)
      {
        EXPECT_GE(r.report.minAngle, settings.refinement.minAngle);
      }
      EXPECT_EQ(f.secants.size(), 2u);
      expectEqualSecants(f);
    }
  }
}

TEST(Triangulate, StraightTriangleWithFifteenAndThirtyDegreeCorners)
{
  // Angles 15 deg at A, 30 at B, 135 at C; sides of 3, 2 and 4 pieces.
  const double degree = Pi / 180.0;
  const Point2 A(0, 0), B(1, 0);
  const Point2 C = A + std::sin(30 * degree) / std::sin(135 * degree) *
      Point2(std::cos(15 * degree), std::sin(15 * degree));
  const Boundary boundary{ BoundaryLoop{
    { straightSpline(A, B, 3), straightSpline(B, C, 2), straightSpline(C, A, 4) } } };
  for (double minAngle : { 0.45, 0.5236 })
  {
    TriangulationSettings settings;
    settings.refinement.minAngle = minAngle;
    settings.refinement.maxSize = 0.05;
    const TriangulationResult r = triangulate(boundary, settings);
    const CornerFigures f = checkCorners(boundary, r, minAngle);
    std::cout << "triangle 15/30/135 deg, minAngle " << minAngle << ": " << r.report.triangles
              << " triangles, " << f.exceptions << " corner exceptions" << std::endl;
    EXPECT_EQ(f.smallCorners, minAngle > 30 * degree ? 2 : 1);
    EXPECT_GE(f.exceptions, f.smallCorners);
    EXPECT_LE(f.exceptions, 2 * f.smallCorners);
    EXPECT_EQ(f.secants.size(), 2u); // 15 and 30 deg
    expectEqualSecants(f);
  }
}

TEST(Triangulate, TeardropAndLensFile)
{
  namespace fs = std::filesystem;
  const fs::path file =
    fs::path(__FILE__).parent_path() / ".." / ".." / ".." / "Data" / "Boundaries" / "teardrop-and-lens.bnd";
  const BoundaryReadResult read = readBoundaryFile(file.string());
  ASSERT_TRUE(read.status.isOk()) << read.status.message();
  // The teardrop (one open curve ending where it starts) has a 2 atan(1/2) = 53 deg corner,
  // the lens two 180 deg ones: none below minAngle.
  for (double size : { 0.0, 0.2 })
  {
    TriangulationSettings settings;
    settings.refinement.maxSize = size;
    const TriangulationResult r = triangulate(read.boundary, settings);
    const CornerFigures f = checkCorners(read.boundary, r, settings.refinement.minAngle);
    EXPECT_EQ(f.smallCorners, 0);
    EXPECT_EQ(f.exceptions, 0);
    EXPECT_GE(r.report.minAngle, settings.refinement.minAngle);
    EXPECT_EQ(f.secants.size(), 1u); // the teardrop's corner
    expectEqualSecants(f);
    EXPECT_EQ(r.mesh.loopCount(), 2);
  }
}

TEST(Triangulate, EvansFungCellAtThirtyDegrees)
{
  const RedBloodCellFit cell = redBloodCell();
  ASSERT_TRUE(cell.status.isOk());
  for (double size : { 0.0, 0.5, 0.2 })
  {
    TriangulationSettings settings;
    settings.refinement.minAngle = 0.5236;
    settings.refinement.maxSize = size;
    const TriangulationResult r = triangulate({ loopOf(*cell.spline) }, settings);
    expectSound(r);
    EXPECT_FALSE(r.report.budgetHit);
    EXPECT_GE(r.report.minAngle, 0.5236);
    std::cout << "Evans-Fung cell, 30 deg, maxSize " << size << ": " << r.report.triangles
              << " triangles, min angle " << r.report.minAngle << " rad, " << r.report.circumcentres
              << " circumcentres, " << r.report.boundarySplits << " boundary splits, "
              << r.report.smoothedEdges << " smoothed edges" << std::endl;
    expectSameCurve(r.mesh.boundaryCurve(0, 0), *cell.spline);
  }
}

} // namespace
} // namespace bezmesh
