// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/TriangulationDemand.h"

#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

Boundary disc(double radius)
{
  return Boundary{ BoundaryLoop{ { circleSpline(Point2(0, 0), radius, 24) } } };
}

TriangulationSettings sizeBound(double h)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = h;
  return settings;
}

// The fewest triangles and insertions are lower bounds of what triangulate makes, and the
// meshed area one of the region's exact area.
void expectBelowTriangulation(const Boundary& boundary, double h, double exactArea)
{
  const TriangulationSettings settings = sizeBound(h);
  const TriangulationDemand demand = triangulationDemand(boundary, settings);
  ASSERT_TRUE(demand.status.isOk()) << demand.status.message();
  EXPECT_LE(demand.meshedArea, exactArea);
  EXPECT_GT(demand.meshedArea, 0.9 * exactArea);
  EXPECT_NEAR(demand.fewestTriangles, demand.meshedArea / (std::sqrt(3.0) / 4.0 * h * h),
    1e-9 * demand.fewestTriangles);
  EXPECT_FALSE(demand.exceedsInsertionBudget);
  const TriangulationResult result = triangulate(boundary, settings);
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  const double insertions =
    static_cast<double>(result.report.circumcentres + result.report.boundarySplits);
  EXPECT_LE(demand.fewestTriangles, result.mesh.triangleCount());
  EXPECT_LE(demand.fewestInsertions, insertions);
  // Not far below either: the size bound drives these meshes.
  EXPECT_GT(2.0 * demand.fewestTriangles, 0.5 * result.mesh.triangleCount());
  EXPECT_GT(demand.fewestInsertions, 0.25 * insertions);
}

TEST(TriangulationDemand, BoundsTheTrianglesAndInsertionsOfADisc)
{
  expectBelowTriangulation(disc(1.0), 0.05, std::abs(loopSignedArea(disc(1.0).front())));
}

TEST(TriangulationDemand, CountsOnlyTheMeshedRegionOfAnAnnulus)
{
  Boundary annulus = disc(1.0);
  annulus.push_back(disc(0.8).front());
  expectBelowTriangulation(annulus, 0.02,
    std::abs(loopSignedArea(annulus[0])) - std::abs(loopSignedArea(annulus[1])));
}

TEST(TriangulationDemand, CountsEveryCopy)
{
  CopyLayout layout;
  layout.columns = 3;
  layout.spacing = Point2(3.0, 0.0);
  expectBelowTriangulation(
    copyLoop(disc(1.0).front(), layout), 0.05, 3.0 * std::abs(loopSignedArea(disc(1.0).front())));
}

TEST(TriangulationDemand, ATinySizeBoundExceedsTheBudget)
{
  const TriangulationDemand demand = triangulationDemand(disc(1.0), sizeBound(1e-9));
  ASSERT_TRUE(demand.status.isOk()) << demand.status.message();
  EXPECT_GT(demand.fewestTriangles, 1e18);
  EXPECT_GT(demand.fewestInsertions, 0.45 * demand.fewestTriangles);
  EXPECT_TRUE(demand.exceedsInsertionBudget);
}

TEST(TriangulationDemand, TheBudgetDecides)
{
  TriangulationSettings settings = sizeBound(0.01);
  const TriangulationDemand demand = triangulationDemand(disc(1.0), settings);
  ASSERT_TRUE(demand.status.isOk());
  settings.refinement.setInsertionBudget(static_cast<long>(demand.fewestInsertions));
  EXPECT_TRUE(triangulationDemand(disc(1.0), settings).exceedsInsertionBudget);
  settings.refinement.setInsertionBudget(static_cast<long>(demand.fewestInsertions) + 1);
  EXPECT_FALSE(triangulationDemand(disc(1.0), settings).exceedsInsertionBudget);
}

TEST(TriangulationDemand, NoSizeBoundDemandsNothing)
{
  const TriangulationDemand demand = triangulationDemand(disc(1.0), TriangulationSettings());
  ASSERT_TRUE(demand.status.isOk());
  EXPECT_GT(demand.meshedArea, 0.9 * Pi);
  EXPECT_EQ(demand.fewestTriangles, 0.0);
  EXPECT_EQ(demand.fewestInsertions, 0.0);
  EXPECT_FALSE(demand.exceedsInsertionBudget);
  TriangulationSettings graded = sizeBound(0.01);
  graded.refinement.sizing = [](const Point2&) { return 0.01; };
  EXPECT_EQ(triangulationDemand(disc(1.0), graded).fewestTriangles, 0.0);
}

TEST(TriangulationDemand, FailsAsTriangulateDoes)
{
  TriangulationSettings settings = sizeBound(0.1);
  settings.refinement.minAngle = 0.7;
  const TriangulationDemand badAngle = triangulationDemand(disc(1.0), settings);
  EXPECT_EQ(badAngle.status.code(), StatusCode::InvalidInput);
  EXPECT_EQ(badAngle.status.message(), triangulate(disc(1.0), settings).status.message());
  EXPECT_EQ(badAngle.fewestTriangles, 0.0);
  EXPECT_FALSE(badAngle.exceedsInsertionBudget);

  // Twelve pieces turn more than the default bound: the recovery splits them.
  const Boundary coarse{ BoundaryLoop{ { circleSpline(Point2(0, 0), 1.0, 12) } } };
  settings = sizeBound(0.1);
  settings.refinement.setInsertionBudget(1);
  const TriangulationDemand recovery = triangulationDemand(coarse, settings);
  EXPECT_EQ(recovery.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(recovery.status.message(), triangulate(coarse, settings).status.message());
  EXPECT_FALSE(recovery.exceedsInsertionBudget);
}
}
}
