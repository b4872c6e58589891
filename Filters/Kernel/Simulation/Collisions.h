// SPDX-License-Identifier: BSD-3-Clause
// The collision and pinch check of a simulation: tearing and merging are out of scope, so
// boundary loops that meet fail the step.
#ifndef bezmesh_Collisions_h
#define bezmesh_Collisions_h

#include "Geometry/BoundaryLoop.h"
#include "Mesh/CurvedMesh.h"
#include "Parallel.h"
#include "Status.h"

#include <string>
#include <vector>

namespace bezmesh
{

// Ok, or Degenerate with a message naming the objects (boundary loops) that meet and
// where: two loops that meet or touch (collision), or a loop that meets itself (pinch).
// relativeResolution as in findCurveIntersection.
Status detectCollisions(const CurvedMesh& mesh, double relativeResolution = 1e-10);

// --- Objects stepped by a set of simulations --------------------------------------------
//
// A set of simulations may step the objects of one flow between them, each member a
// MeshSimulation of some of the objects (one per process, say: SimulationSettings::exchange).
// Their loops are numbered member after member: member r's loop l is loop
// L_0 + ... + L_{r-1} + l, L_k the number of loops of member k, as in the one mesh that
// would hold every member's objects in member order.

// The communication within such a set. Every call is collective: every member makes the
// same calls in the same order, and a call returns on every member the arguments of all
// the members, in member order.
class ObjectExchange
{
public:
  virtual ~ObjectExchange() = default;
  // This member's place in the set, from 0.
  virtual int rank() const = 0;
  virtual std::vector<std::vector<double>> allGather(const std::vector<double>& mine) = 0;
  virtual std::vector<std::string> allGather(const std::string& mine) = 0;
};

// detectCollisions of the one mesh that would hold every member's loops (`loops` are this
// member's, in its own numbering): the same first failure, on every member. Collective.
// Each member checks its own loops alone (on parallelFor); the members' control boxes are
// exchanged, then the curves of the loops whose boxes meet another loop's (few), and every
// member tests those pairs exactly: boxes that overlap fail nothing unless the curves meet.
Status detectCollisionsAcross(ObjectExchange& exchange, const Boundary& loops,
  const ParallelFor& parallelFor = ParallelFor(), double relativeResolution = 1e-10);

} // namespace bezmesh

#endif
