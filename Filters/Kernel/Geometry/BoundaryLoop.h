// SPDX-License-Identifier: BSD-3-Clause
// The boundary description shared by the boundary source, the triangulator and the mesh
// (paper section 8: "a topological cell complex representing the boundary, whose edges
// are B-splines, which may be closed loops").
//
// A loop is either one closed quadratic B-spline (a smooth outline: a cell, a droplet) or
// a cyclic chain of open quadratic B-splines, the end of each being the start of the next
// (an outline with corners: a channel, a rectangle). The points where two open curves meet
// are the loop's corners. Loops are numbered by their index in a boundary; which side of a
// loop is meshed follows from nesting (see Operations/Triangulate.h), not from orientation.
#ifndef bezmesh_BoundaryLoop_h
#define bezmesh_BoundaryLoop_h

#include "Geometry/QuadraticBSpline.h"

#include <vector>

namespace bezmesh
{

struct BoundaryLoop
{
  std::vector<QuadraticBSpline> curves;
};

using Boundary = std::vector<BoundaryLoop>;

} // namespace bezmesh

#endif
