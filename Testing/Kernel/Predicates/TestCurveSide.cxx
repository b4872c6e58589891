#include "Predicates/CurveSide.h"

#include <gtest/gtest.h>

using namespace bezmesh;

TEST(CurveSide, Smoke)
{
  // Parabola below its chord from (0,0) to (2,0): curve is right of chord.
  BezierCurve c({ Point2(0, 0), Point2(1, -2), Point2(2, 0) });
  EXPECT_EQ(curveSide(c, Point2(1, 1), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(1, -0.5), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(curveSide(c, Point2(1, -1.5), 1e-9).side, CurveSide::Right);
  EXPECT_EQ(curveSide(c, Point2(1, 0), 1e-9).side, CurveSide::Left);
  EXPECT_EQ(carrierRegionMembership(c, Point2(1, -0.5), 1e-9).membership, RegionMembership::Inside);
  auto r = curveSide(c, Point2(1, -1), 1e-9);
  EXPECT_EQ(r.side, CurveSide::On);
  EXPECT_NEAR(r.t0, 0.5, 1e-6);
}
