// The collision and pinch check of a simulation: tearing and merging are out of scope, so
// boundary loops that meet fail the step.
#ifndef bezmesh_Collisions_h
#define bezmesh_Collisions_h

#include "Mesh/CurvedMesh.h"
#include "Status.h"

namespace bezmesh
{

// Ok, or Degenerate with a message naming the objects (boundary loops) that meet and
// where: two loops that meet or touch (collision), or a loop that meets itself (pinch).
// relativeResolution as in findCurveIntersection.
Status detectCollisions(const CurvedMesh& mesh, double relativeResolution = 1e-10);

} // namespace bezmesh

#endif
