// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Refinement.h"

#include "Geometry/Constants.h"
#include "Geometry/Shapes.h"
#include "Geometry/TriangleGeometry.h"
#include "Predicates/ExactPredicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace bezmesh
{
namespace
{
using LT = LogicalTriangulation;

// Counter-clockwise triangles, symmetric neighbours, and every non-segment interior edge
// locally Delaunay (exact incircle).
void expectConstrainedDelaunay(const LT& lt)
{
  const auto& tris = lt.triangles();
  const auto& vs = lt.vertices();
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (!tris[t].alive)
    {
      continue;
    }
    const auto& T = tris[t];
    ASSERT_EQ(orient2d(vs[T.v[0]].position, vs[T.v[1]].position, vs[T.v[2]].position),
      Sign::Positive);
    for (int i = 0; i < 3; ++i)
    {
      const int u = T.n[i];
      if (u < 0)
      {
        continue;
      }
      const auto& U = tris[u];
      int j = 0;
      while (j < 3 && U.n[j] != static_cast<int>(t))
      {
        ++j;
      }
      ASSERT_LT(j, 3) << "neighbour links not symmetric";
      EXPECT_EQ(U.segment[j], T.segment[i]);
      if (T.segment[i] < 0)
      {
        EXPECT_NE(incircle(vs[T.v[0]].position, vs[T.v[1]].position, vs[T.v[2]].position,
                    vs[U.v[j]].position),
          Sign::Positive);
      }
    }
  }
}

// The quick angle test never claims a bound an angle of triangleAngles falls below, and
// decides the triangles far from it: random triangles against bounds across (0, pi/2),
// isosceles triangles whose apex angle is the bound, and bounds out of range.
TEST(AngleLowerBound, HoldsOnlyWhenEveryAngleIsAtLeastTheBound)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  int held = 0;
  int undecided = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Point2 a(coordinate(random), coordinate(random));
    const Point2 b(coordinate(random), coordinate(random));
    const Point2 c(coordinate(random), coordinate(random));
    const double bound = 0.05 + 1.4 * (trial % 100) / 100.0;
    const std::array<double, 3> angles = triangleAngles(a, b, c);
    const double smallest = *std::min_element(angles.begin(), angles.end());
    if (AngleLowerBound(bound).clearlyHolds(a, b, c))
    {
      ASSERT_GE(smallest, bound) << trial;
      ++held;
    }
    else
    {
      ++undecided;
      // Far above the bound the test decides.
      EXPECT_FALSE(smallest > bound * (1.0 + 1e-6) && smallest < 0.5 * Pi - 1e-6 &&
        orient2d(a, b, c) != Sign::Zero && smallest > 1e-3) << trial;
    }
  }
  EXPECT_GT(held, 1000);
  EXPECT_GT(undecided, 1000);
  // An angle at the bound itself, at a, the apex of an isosceles triangle (the other two
  // angles are (pi - bound) / 2, above it).
  for (const double bound : { 0.1, 0.45, 1.0 })
  {
    const Point2 a(0.0, 0.0);
    const Point2 b(1.0, 0.0);
    const Point2 c(std::cos(bound), std::sin(bound));
    EXPECT_FALSE(AngleLowerBound(bound).clearlyHolds(a, b, c));
    EXPECT_FALSE(AngleLowerBound(bound * (1.0 + 1e-12)).clearlyHolds(a, b, c));
    EXPECT_TRUE(AngleLowerBound(bound * (1.0 - 1e-6)).clearlyHolds(a, b, c));
  }
  const Point2 a(0.0, 0.0);
  const Point2 b(1.0, 0.0);
  const Point2 c(0.5, 0.8);
  EXPECT_FALSE(AngleLowerBound(0.0).clearlyHolds(a, b, c));
  EXPECT_FALSE(AngleLowerBound(0.5 * Pi).clearlyHolds(a, b, c));
  EXPECT_FALSE(AngleLowerBound(std::nan("")).clearlyHolds(a, b, c));
  EXPECT_FALSE(AngleLowerBound(0.3).clearlyHolds(a, b, a)); // degenerate
}

// The budget setter gives iterations 10 per insertion, and saturates instead of
// overflowing.
TEST(RefinementSettings, InsertionBudgetSetsTheIterationsToo)
{
  RefinementSettings settings;
  settings.setInsertionBudget(40);
  EXPECT_EQ(settings.maxInsertions, 40);
  EXPECT_EQ(settings.maxIterations, 400);
  const long most = std::numeric_limits<long>::max();
  settings.setInsertionBudget(most / 10);
  EXPECT_EQ(settings.maxIterations, most / 10 * 10);
  settings.setInsertionBudget(most / 10 + 1);
  EXPECT_EQ(settings.maxInsertions, most / 10 + 1);
  EXPECT_EQ(settings.maxIterations, most);
}

TEST(LogicalTriangulation, KnotPointsAreDelaunayAndRecoveredSegmentsAreEdges)
{
  const Boundary b{ BoundaryLoop{ { circleSpline(Point2(0, 0), 1.0, 12) } } };
  LT lt(b);
  expectConstrainedDelaunay(lt);
  long insertions = 0;
  long splits = 0;
  ASSERT_TRUE(recoverBoundary(lt, RefinementSettings(), insertions, splits).isOk());
  expectConstrainedDelaunay(lt);
  for (std::size_t s = 0; s < lt.segments().size(); ++s)
  {
    const auto& seg = lt.segments()[s];
    if (seg.alive)
    {
      EXPECT_GE(lt.findEdge(seg.a, seg.b)[0], 0);
      EXPECT_LE(lt.segmentTurn(static_cast<int>(s)), RefinementSettings().maxBoundaryTurn);
    }
  }
}

TEST(LogicalTriangulation, SegmentSplitIsKnotInsertion)
{
  const QuadraticBSpline circle = circleSpline(Point2(0, 0), 1.0, 12);
  LT lt(Boundary{ BoundaryLoop{ { circle } } });
  long insertions = 0;
  long splits = 0;
  ASSERT_TRUE(recoverBoundary(lt, RefinementSettings(), insertions, splits).isOk());
  const int before = lt.boundary()[0].curves[0].pieceCount();
  EXPECT_THROW(lt.splitSegment(-1), InputError);
  int alive = 0;
  while (!lt.segments()[alive].alive)
  {
    ++alive;
  }
  const int v = lt.splitSegment(alive);
  EXPECT_THROW(lt.splitSegment(alive), InputError);
  ASSERT_GE(v, 0);
  const QuadraticBSpline& refined = lt.boundary()[0].curves[0];
  EXPECT_EQ(refined.pieceCount(), before + 1);
  // The new vertex is on the (unchanged) curve; the curve is unchanged (Boehm).
  const auto& seg = lt.segments()[lt.segments().size() - 2];
  EXPECT_LT((circle.evaluate(seg.t1) - lt.vertices()[v].position).norm(), 1e-14);
  for (int k = 0; k < 100; ++k)
  {
    const double t = 12.0 * k / 100.0;
    EXPECT_LT((circle.evaluate(t) - refined.evaluate(t)).norm(), 1e-14);
  }
  expectConstrainedDelaunay(lt);
}

TEST(LogicalTriangulation, LensHoldsDiametralDiskAndControlTriangle)
{
  LT lt(Boundary{ BoundaryLoop{ { circleSpline(Point2(0, 0), 1.0, 8) } } });
  const auto& seg = lt.segments()[0];
  const Point2 a = lt.vertices()[seg.a].position;
  const Point2 b = lt.vertices()[seg.b].position;
  const Point2 mid = 0.5 * (a + b);
  const double r = 0.5 * (b - a).norm();
  EXPECT_TRUE(lt.encroaches(0, mid));
  EXPECT_TRUE(lt.encroaches(0, mid + 0.99 * r * Point2(0.6, 0.8)));
  EXPECT_FALSE(lt.encroaches(0, mid + 1.01 * r * Point2(0.6, 0.8)));
  EXPECT_FALSE(lt.encroaches(0, a));
  EXPECT_TRUE(lt.encroaches(0, 0.5 * (mid + lt.segmentControlPoint(0))));
}

TEST(LogicalTriangulation, RefinementReachesTheAngleBoundAndStaysDelaunay)
{
  LT lt(Boundary{ rectangleLoop(Point2(0, 0), Point2(3, 1), 3, 1) });
  RefinementSettings settings;
  settings.minAngle = 0.5;
  settings.maxSize = 0.2;
  long insertions = 0;
  long splits = 0;
  ASSERT_TRUE(recoverBoundary(lt, settings, insertions, splits).isOk());
  lt.classifyRegions(false);
  const RefinementReport report = refine(lt, settings);
  ASSERT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_FALSE(report.budgetHit);
  expectConstrainedDelaunay(lt);
  double area = 0.0;
  for (const auto& t : lt.triangles())
  {
    if (!t.alive)
    {
      continue;
    }
    const Point2 p = lt.vertices()[t.v[0]].position;
    const Point2 q = lt.vertices()[t.v[1]].position;
    const Point2 s = lt.vertices()[t.v[2]].position;
    area += 0.5 * cross(q - p, s - p);
    for (int i = 0; i < 3; ++i)
    {
      const Point2 e1 = lt.vertices()[t.v[(i + 1) % 3]].position - lt.vertices()[t.v[i]].position;
      const Point2 e2 = lt.vertices()[t.v[(i + 2) % 3]].position - lt.vertices()[t.v[i]].position;
      EXPECT_GE(std::atan2(std::abs(cross(e1, e2)), e1.dot(e2)), 0.5);
      EXPECT_LE(e1.norm(), 0.2);
    }
    EXPECT_EQ(t.objectId, 0);
  }
  EXPECT_NEAR(area, 3.0, 1e-13);
}

TEST(LogicalTriangulation, IterationBudgetEndsTheLoop)
{
  LT lt(Boundary{ BoundaryLoop{ { circleSpline(Point2(0, 0), 1.0, 12) } } });
  RefinementSettings settings;
  settings.maxSize = 0.01;
  settings.maxIterations = 50;
  long insertions = 0;
  long splits = 0;
  ASSERT_TRUE(recoverBoundary(lt, settings, insertions, splits).isOk());
  lt.classifyRegions(false);
  const RefinementReport report = refine(lt, settings);
  EXPECT_EQ(report.status.code(), StatusCode::BudgetExhausted);
  EXPECT_TRUE(report.budgetHit);
  EXPECT_EQ(report.iterations, 50);
  expectConstrainedDelaunay(lt);
}


TEST(LogicalTriangulation, SmallInputAngleIsLeftAloneAndCounted)
{
  // A straight triangle with a 15 deg corner at the origin (sides of 2, 2 and 1 pieces):
  // the triangle at that corner keeps the input's angle, every other one reaches the bound.
  constexpr double degree = 3.14159265358979323846 / 180.0;
  const Point2 a(0, 0), b(1, 0);
  const Point2 c = a + std::sin(80 * degree) / std::sin(85 * degree) *
      Point2(std::cos(15 * degree), std::sin(15 * degree)); // angles 15, 80, 85
  LT lt(Boundary{ BoundaryLoop{
    { straightSpline(a, b, 2), straightSpline(b, c, 1), straightSpline(c, a, 2) } } });
  RefinementSettings settings;
  long insertions = 0;
  long splits = 0;
  ASSERT_TRUE(recoverBoundary(lt, settings, insertions, splits).isOk());
  lt.classifyRegions(false);
  const RefinementReport report = refine(lt, settings);
  ASSERT_TRUE(report.status.isOk()) << report.status.message();
  expectConstrainedDelaunay(lt);
  long skinny = 0;
  for (const auto& t : lt.triangles())
  {
    if (!t.alive)
    {
      continue;
    }
    double smallest = 10.0;
    bool atApex = false;
    for (int i = 0; i < 3; ++i)
    {
      const Point2 p = lt.vertices()[t.v[i]].position;
      const Point2 e1 = lt.vertices()[t.v[(i + 1) % 3]].position - p;
      const Point2 e2 = lt.vertices()[t.v[(i + 2) % 3]].position - p;
      smallest = std::min(smallest, std::atan2(std::abs(cross(e1, e2)), e1.dot(e2)));
      atApex = atApex || p == a;
    }
    if (smallest < settings.minAngle)
    {
      ++skinny;
      EXPECT_TRUE(atApex);
      // Its angle at the apex is the input's, 15 deg (straight sides).
      EXPECT_NEAR(smallest, 15 * degree, 1e-12);
    }
  }
  EXPECT_EQ(skinny, 1);
  EXPECT_EQ(report.skippedInputAngle, 1);
  EXPECT_EQ(inputAngleTriangles(lt, settings), 1);
}

} // namespace
} // namespace bezmesh
