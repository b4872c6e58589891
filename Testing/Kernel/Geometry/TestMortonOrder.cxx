// SPDX-License-Identifier: BSD-3-Clause
// mortonOrder: points along the Z curve over their bounding box, ties in input order.
#include "Geometry/MortonOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace bezmesh
{
namespace
{
// The 4 x 4 grid's Z curve: the 2 x 2 blocks in Z order, each visited in Z order
// (x varies fastest).
const std::vector<std::pair<int, int>> ZCurve{ { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 },
  { 2, 0 }, { 3, 0 }, { 2, 1 }, { 3, 1 }, { 0, 2 }, { 1, 2 }, { 0, 3 }, { 1, 3 }, { 2, 2 },
  { 3, 2 }, { 2, 3 }, { 3, 3 } };

TEST(MortonOrder, GridPointsInAnyOrderComeOutAlongTheZCurve)
{
  std::vector<std::pair<int, int>> cells = ZCurve;
  std::mt19937 random(3);
  std::shuffle(cells.begin(), cells.end(), random);
  PointList points;
  for (const auto& cell : cells)
  {
    // A box that is not the unit square, so that the scaling is exercised.
    points.emplace_back(-2.0 + 0.5 * cell.first, 10.0 + 3.0 * cell.second);
  }
  const std::vector<std::int32_t> order = mortonOrder(points);
  ASSERT_EQ(order.size(), cells.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    EXPECT_EQ(cells[order[k]], ZCurve[k]) << "position " << k;
  }
}

TEST(MortonOrder, IdsFollowTheirPointsAlongTheCurve)
{
  const PointList points{ { 1.0, 1.0 }, { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
  EXPECT_EQ(inMortonOrder({ 40, 10, 30, 20 }, points),
    (std::vector<std::int32_t>{ 10, 30, 20, 40 }));
  EXPECT_THROW(inMortonOrder({ 1 }, points), std::out_of_range);
}

TEST(MortonOrder, EqualPointsKeepTheirInputOrder)
{
  const PointList points{ { 1.0, 1.0 }, { 0.0, 0.0 }, { 1.0, 1.0 }, { 0.0, 0.0 }, { 1.0, 1.0 } };
  EXPECT_EQ(mortonOrder(points), (std::vector<std::int32_t>{ 1, 3, 0, 2, 4 }));
}

TEST(MortonOrder, PointsOnALineAreSortedAlongIt)
{
  const PointList points{ { 3.0, 5.0 }, { -1.0, 5.0 }, { 2.0, 5.0 }, { 0.5, 5.0 } };
  EXPECT_EQ(mortonOrder(points), (std::vector<std::int32_t>{ 1, 3, 2, 0 }));
  EXPECT_TRUE(mortonOrder(PointList()).empty());
  EXPECT_EQ(mortonOrder(PointList{ { 7.0, 7.0 } }), std::vector<std::int32_t>{ 0 });
}

TEST(MortonOrder, KeysInterleaveTheCellsAndClampToTheBox)
{
  const Eigen::AlignedBox2d box(Point2(0.0, 0.0), Point2(1.0, 1.0));
  EXPECT_EQ(mortonKey(Point2(0.0, 0.0), box), 0u);
  EXPECT_EQ(mortonKey(Point2(1.0, 1.0), box), ~std::uint64_t(0));
  // x alone fills the even bits, y alone the odd ones.
  EXPECT_EQ(mortonKey(Point2(1.0, 0.0), box), 0x5555555555555555ULL);
  EXPECT_EQ(mortonKey(Point2(0.0, 1.0), box), 0xaaaaaaaaaaaaaaaaULL);
  EXPECT_EQ(mortonKey(Point2(-5.0, 9.0), box), mortonKey(Point2(0.0, 1.0), box));
}
} // namespace
} // namespace bezmesh
