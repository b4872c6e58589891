// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/EarClipping.h"

#include "Predicates/ExactPredicates.h"

namespace bezmesh
{

bool clipEars(const CurvedMesh& mesh, std::vector<VertexId> polygon,
  std::vector<std::array<VertexId, 3>>& out, bool* allDelaunay)
{
  bool everyEarDelaunay = true;
  while (polygon.size() > 3)
  {
    const int k = static_cast<int>(polygon.size());
    int chosen = -1;
    bool chosenDelaunay = false;
    for (int i = 0; i < k && !chosenDelaunay; ++i)
    {
      const Point2& pa = mesh.position(polygon[(i + k - 1) % k]);
      const Point2& pb = mesh.position(polygon[i]);
      const Point2& pc = mesh.position(polygon[(i + 1) % k]);
      if (orient2d(pa, pb, pc) != Sign::Positive)
      {
        continue;
      }
      bool empty = true;
      bool delaunay = true;
      for (int j = 0; j < k && empty; ++j)
      {
        if (j == i || j == (i + k - 1) % k || j == (i + 1) % k)
        {
          continue;
        }
        const Point2& p = mesh.position(polygon[j]);
        empty = orient2d(pa, pb, p) == Sign::Negative || orient2d(pb, pc, p) == Sign::Negative ||
          orient2d(pc, pa, p) == Sign::Negative;
        delaunay = delaunay && incircle(pa, pb, pc, p) != Sign::Positive;
      }
      if (empty && (chosen < 0 || delaunay))
      {
        chosen = i;
        chosenDelaunay = delaunay;
      }
    }
    if (chosen < 0)
    {
      if (allDelaunay)
      {
        *allDelaunay = everyEarDelaunay;
      }
      return false;
    }
    everyEarDelaunay = everyEarDelaunay && chosenDelaunay;
    out.push_back(
      { { polygon[(chosen + k - 1) % k], polygon[chosen], polygon[(chosen + 1) % k] } });
    polygon.erase(polygon.begin() + chosen);
  }
  out.push_back({ { polygon[0], polygon[1], polygon[2] } });
  if (allDelaunay)
  {
    *allDelaunay = everyEarDelaunay;
  }
  return true;
}

} // namespace bezmesh
