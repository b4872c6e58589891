// SPDX-License-Identifier: BSD-3-Clause
// What a size bound asks of the first triangulation, known before any refinement: the
// fewest triangles and vertex insertions that any mesh of the boundary's meshed regions
// meeting the bound has, so that a bound the insertion budget cannot meet is refused at
// once instead of after the whole budget is spent.
//
// The bound is proved, not estimated: a triangle whose edges are all at most h has an area
// of at most sqrt(3)/4 h^2 (the equilateral triangle), so covering an area A takes at least
// A / (sqrt(3)/4 h^2) triangles. A is the area of the polygon of the recovered boundary's
// chords (steps 1 to 4 of triangulate: input checks, Delaunay triangulation of the knot
// points, boundary recovery, regions) less the area between each chord and its curved
// piece: the polygon of any finer split of the pieces differs from this one only inside
// those lenses. By Euler's formula a triangulation of T triangles whose V_b boundary
// vertices lie on L loops has at least T/2 + V_b/2 + 1 - L vertices, and every vertex the
// recovery leaves lies on the boundary; the difference to the vertices there is what
// refinement must insert. Where the size bound drives the refinement, triangulate makes
// 2.2 - 2.7 times the fewest triangles and inserts 2.2 - 2.8 times the fewest vertices (a
// circle, a red blood cell, a rectangle, an annulus and a thin ellipse, at angle bounds
// 0.1 and 0.45): a bound refused here is far beyond the budget, and one just within it
// may still spend the whole budget (triangulate then returns a coarser valid mesh).
#ifndef bezmesh_TriangulationDemand_h
#define bezmesh_TriangulationDemand_h

#include "Geometry/BoundaryLoop.h"
#include "Operations/Triangulate.h"
#include "Status.h"

namespace bezmesh
{

struct TriangulationDemand
{
  // Ok, or the failure of steps 1 to 4 (triangulate fails the same way): then the
  // figures below are 0.
  Status status;
  double meshedArea = 0.0;       // the lower bound A above
  long recoveryInsertions = 0;   // vertices the boundary recovery inserted
  // 0 without a uniform size bound (maxSize 0, or a sizing function). Doubles: a tiny
  // bound asks for more than any integer type holds.
  double fewestTriangles = 0.0;
  double fewestInsertions = 0.0; // the recovery's and refinement's together
  // fewestInsertions > settings.refinement.maxInsertions: the budget cannot meet the bound.
  bool exceedsInsertionBudget = false;
};

// Steps 1 to 4 of triangulate on `boundary` with `settings` (as fast as they are there:
// linear in the boundary's pieces, not in the triangles asked for), then the bounds above.
TriangulationDemand triangulationDemand(
  const Boundary& boundary, const TriangulationSettings& settings);

} // namespace bezmesh

#endif
