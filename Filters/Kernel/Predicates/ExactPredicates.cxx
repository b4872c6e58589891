// PLACEHOLDER, not exact: plain floating-point determinants until the adaptive version lands.
#include "Predicates/ExactPredicates.h"

namespace bezmesh
{
namespace
{
Sign signOf(double x)
{
  return x > 0 ? Sign::Positive : (x < 0 ? Sign::Negative : Sign::Zero);
}
}

Sign orient2d(const Point2& a, const Point2& b, const Point2& c)
{
  return signOf(cross(b - a, c - a));
}

Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const Point2 ad = a - d, bd = b - d, cd = c - d;
  const double det = ad.squaredNorm() * cross(bd, cd) - bd.squaredNorm() * cross(ad, cd) +
    cd.squaredNorm() * cross(ad, bd);
  return signOf(det);
}
}
