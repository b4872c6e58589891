// SPDX-License-Identifier: BSD-3-Clause
// Points in the order of a Z (Morton) curve over their bounding box.
//
// Mesh records stored in creation order scatter neighbours over the whole arrays: at 1e6
// triangles every vertex, edge and triangle a local operation touches is a cache miss.
// Numbered along a space-filling curve, neighbours are mostly near in memory too.
#ifndef bezmesh_MortonOrder_h
#define bezmesh_MortonOrder_h

#include "Geometry/Point.h"

#include <cstdint>
#include <vector>

namespace bezmesh
{

// The cell of p on a 2^32 x 2^32 grid over `box`, its two coordinates' bits interleaved
// (x in the even bits): cells in increasing key follow the Z curve. Points outside the box
// are clamped to it; a box that is flat in one direction gives that coordinate 0.
std::uint64_t mortonKey(const Point2& p, const Eigen::AlignedBox2d& box);

// The indices 0..n-1 of `points` in increasing Morton key over their bounding box; equal
// keys keep their input order, so the order is a function of the points alone.
std::vector<std::int32_t> mortonOrder(const PointList& points);
// `ids` reordered as mortonOrder orders `points`, points[k] being the point of ids[k]
// (records numbered along the curve: triangles by their centroids, say).
std::vector<std::int32_t> inMortonOrder(
  const std::vector<std::int32_t>& ids, const PointList& points);

} // namespace bezmesh

#endif
