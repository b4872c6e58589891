#include "Operations/Triangulate.h"

#include "Geometry/OutlineFit.h"
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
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

} // namespace
} // namespace bezmesh
