// SPDX-License-Identifier: BSD-3-Clause
// The protective lens of a quadratic Bezier boundary piece (a, d, b) with chord ab: the
// open diametral disk of the chord united with the open control triangle (a, d, b). The
// piece lies in its control triangle, so a point outside every lens and inside the logical
// domain is inside the curved domain. With a turn bound of at most pi/4 (the angles between
// the chord and the two end tangents, Geometry/TriangleGeometry.h's pieceTurn) the control
// triangle lies in the disk: the lens is the diametral disk, and Ruppert's encroachment
// arguments hold as for straight segments.
#ifndef bezmesh_ProtectiveLens_h
#define bezmesh_ProtectiveLens_h

#include "Geometry/Point.h"

namespace bezmesh
{

// p strictly inside the protective lens of the Bezier piece (a, d, b): the open diametral
// disk of chord ab, or the open control triangle (exact orient2d); false for p at an end.
bool encroachesLens(const Point2& a, const Point2& d, const Point2& b, const Point2& p);

} // namespace bezmesh

#endif
