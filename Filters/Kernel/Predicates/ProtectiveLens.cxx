// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/ProtectiveLens.h"

#include "Predicates/ExactPredicates.h"

namespace bezmesh
{

bool encroachesLens(const Point2& a, const Point2& d, const Point2& b, const Point2& p)
{
  if (p == a || p == b)
  {
    return false;
  }
  if ((a - p).dot(b - p) < 0.0)
  {
    return true;
  }
  const Sign o1 = orient2d(a, d, p);
  const Sign o2 = orient2d(d, b, p);
  const Sign o3 = orient2d(b, a, p);
  return o1 != Sign::Zero && o1 == o2 && o2 == o3;
}

} // namespace bezmesh
