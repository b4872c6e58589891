// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/TriangleGeometry.h"

#include "Geometry/Constants.h"

#include <algorithm>
#include <cmath>

namespace bezmesh
{

double angleBetween(const Point2& u, const Point2& v)
{
  return std::atan2(std::abs(cross(u, v)), u.dot(v));
}

std::array<double, 3> triangleAngles(const Point2& a, const Point2& b, const Point2& c)
{
  return { { angleBetween(b - a, c - a), angleBetween(c - b, a - b),
    angleBetween(a - c, b - c) } };
}

double smallestAngle(const Point2& a, const Point2& b, const Point2& c)
{
  const std::array<double, 3> angles = triangleAngles(a, b, c);
  return std::min({ angles[0], angles[1], angles[2] });
}

AngleLowerBound::AngleLowerBound(double angle)
{
  if (angle > 0.0 && angle < 0.5 * Pi)
  {
    this->Slope = std::tan(angle) * (1.0 + 1e-9);
  }
}

bool AngleLowerBound::clearlyHolds(const Point2& a, const Point2& b, const Point2& c) const
{
  // angleBetween is atan2(|cross|, dot): above the bound when |cross| > tan(bound) dot, and
  // at least pi / 2 when dot <= 0 < |cross|.
  auto clearly = [this](const Point2& u, const Point2& v)
  {
    const double sine = std::abs(cross(u, v));
    const double cosine = u.dot(v);
    return cosine <= 0.0 ? sine > 0.0 : sine > this->Slope * cosine;
  };
  return this->Slope > 0.0 && clearly(b - a, c - a) && clearly(c - b, a - b) &&
    clearly(a - c, b - c);
}

Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c)
{
  const Point2 ab = b - a;
  const Point2 ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  const double ab2 = ab.squaredNorm();
  const double ac2 = ac.squaredNorm();
  return a + Point2(ac.y() * ab2 - ab.y() * ac2, ab.x() * ac2 - ac.x() * ab2) / d;
}

double pieceTurn(const Point2& a, const Point2& d, const Point2& b)
{
  return std::max(angleBetween(d - a, b - a), angleBetween(d - b, a - b));
}

} // namespace bezmesh
