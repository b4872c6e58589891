// SPDX-License-Identifier: BSD-3-Clause
// Points and small vector helpers shared by the whole kernel.
#ifndef bezmesh_Point_h
#define bezmesh_Point_h

#include "Status.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace bezmesh
{

using Point2 = Eigen::Vector2d;
using PointList = std::vector<Point2>;

// z-component of the 3D cross product of two plane vectors.
inline double cross(const Point2& a, const Point2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

inline bool isFinite(const Point2& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

// The smallest axis-aligned box holding the points (empty for no points); a B-spline lies
// in the box of its de Boor points.
inline Eigen::AlignedBox2d boundingBox(const PointList& points)
{
  Eigen::AlignedBox2d box;
  for (const Point2& p : points)
  {
    box.extend(p);
  }
  return box;
}

// Throws InputError naming `where` if any point has a NaN or infinite coordinate.
inline void requireFinite(const PointList& points, const char* where)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!isFinite(points[i]))
    {
      throw InputError(std::string(where) + ": point " + std::to_string(i) +
        " has a NaN or infinite coordinate");
    }
  }
}

} // namespace bezmesh

#endif
