// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/MortonOrder.h"

#include <algorithm>
#include <numeric>

namespace bezmesh
{
namespace
{
// The 32 bits of x spread to the even bits of the result.
std::uint64_t spreadBits(std::uint64_t x)
{
  x &= 0xffffffffULL;
  x = (x | (x << 16)) & 0x0000ffff0000ffffULL;
  x = (x | (x << 8)) & 0x00ff00ff00ff00ffULL;
  x = (x | (x << 4)) & 0x0f0f0f0f0f0f0f0fULL;
  x = (x | (x << 2)) & 0x3333333333333333ULL;
  x = (x | (x << 1)) & 0x5555555555555555ULL;
  return x;
}

std::uint64_t gridCoordinate(double value, double low, double high)
{
  const double cells = 4294967295.0; // 2^32 - 1
  if (!(high > low))
  {
    return 0;
  }
  const double scaled = (value - low) / (high - low) * cells;
  if (!(scaled > 0.0)) // below the box, or NaN
  {
    return 0;
  }
  return static_cast<std::uint64_t>(std::min(scaled, cells));
}
} // namespace

std::uint64_t mortonKey(const Point2& p, const Eigen::AlignedBox2d& box)
{
  const std::uint64_t x = gridCoordinate(p.x(), box.min().x(), box.max().x());
  const std::uint64_t y = gridCoordinate(p.y(), box.min().y(), box.max().y());
  return spreadBits(x) | (spreadBits(y) << 1);
}

std::vector<std::int32_t> mortonOrder(const PointList& points)
{
  const Eigen::AlignedBox2d box = boundingBox(points);
  std::vector<std::uint64_t> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    keys[i] = mortonKey(points[i], box);
  }
  std::vector<std::int32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&keys](std::int32_t a, std::int32_t b) { return keys[a] < keys[b]; });
  return order;
}

std::vector<std::int32_t> inMortonOrder(
  const std::vector<std::int32_t>& ids, const PointList& points)
{
  std::vector<std::int32_t> ordered;
  ordered.reserve(ids.size());
  for (const std::int32_t k : mortonOrder(points))
  {
    ordered.push_back(ids.at(k));
  }
  return ordered;
}

} // namespace bezmesh
