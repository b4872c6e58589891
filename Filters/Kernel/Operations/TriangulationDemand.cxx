// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/TriangulationDemand.h"

#include "Geometry/Point.h"
#include "Operations/Refinement.h"

#include <algorithm>
#include <cmath>

namespace bezmesh
{

TriangulationDemand triangulationDemand(
  const Boundary& boundary, const TriangulationSettings& settings)
{
  TriangulationDemand demand;
  demand.status = checkTriangulationInput(boundary, settings);
  if (!demand.status.isOk())
  {
    return demand;
  }
  LogicalTriangulation lt(boundary);
  long splits = 0;
  demand.status = recoverBoundary(lt, settings.refinement, demand.recoveryInsertions, splits);
  if (!demand.status.isOk())
  {
    demand.recoveryInsertions = 0;
    return demand;
  }
  lt.classifyRegions(settings.regionRule == RegionRule::AllEnclosed);

  double area = 0.0;
  for (const LogicalTriangulation::Triangle& t : lt.triangles())
  {
    if (t.alive)
    {
      const Point2& a = lt.vertices()[t.v[0]].position;
      area += 0.5 * cross(lt.vertices()[t.v[1]].position - a, lt.vertices()[t.v[2]].position - a);
    }
  }
  for (int s = 0; s < static_cast<int>(lt.segments().size()); ++s)
  {
    const LogicalTriangulation::Segment& segment = lt.segments()[s];
    if (segment.alive)
    {
      // Between a quadratic piece and its chord: 2/3 of its control triangle.
      const Point2& a = lt.vertices()[segment.a].position;
      const Point2& b = lt.vertices()[segment.b].position;
      area -= (2.0 / 3.0) * 0.5 * std::abs(cross(lt.segmentControlPoint(s) - a, b - a));
    }
  }
  demand.meshedArea = std::max(0.0, area);

  const double h = settings.refinement.maxSize;
  if (h > 0.0 && !settings.refinement.sizing)
  {
    const double boundaryVertices = static_cast<double>(std::count_if(lt.vertices().begin(),
      lt.vertices().end(), [](const LogicalTriangulation::Vertex& v) { return !v.auxiliary; }));
    const double loops = static_cast<double>(boundary.size());
    demand.fewestTriangles = demand.meshedArea / (std::sqrt(3.0) / 4.0 * h * h);
    demand.fewestInsertions = static_cast<double>(demand.recoveryInsertions) +
      std::max(0.0, 0.5 * demand.fewestTriangles - 0.5 * boundaryVertices + 1.0 - loops);
  }
  demand.exceedsInsertionBudget =
    demand.fewestInsertions > static_cast<double>(settings.refinement.maxInsertions);
  return demand;
}

} // namespace bezmesh
