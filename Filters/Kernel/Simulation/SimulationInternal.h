// SPDX-License-Identifier: BSD-3-Clause
// What the MeshSimulation sources (Simulation/Simulation.cxx, the step loop, and
// Simulation/ObjectParts.cxx, Simulation/Collisions.cxx, Simulation/MeshStatistics.cxx)
// share: the objects of a mesh of several parts, stepped apart and joined again. Private to
// them: no other file includes this header.
#ifndef bezmesh_SimulationInternal_h
#define bezmesh_SimulationInternal_h

#include "Simulation/Simulation.h"

#include <functional>
#include <optional>
#include <vector>

namespace bezmesh
{
namespace detail
{

struct ObjectPart
{
  std::vector<VertexId> vertices;    // the whole mesh's vertex of each input vertex
  std::vector<TriangleId> triangles; // the whole mesh's triangle of each input triangle
  MeshInput input;                   // the part as canonicalMeshInput numbers it
  CurvedMesh mesh;
  NodeFields fields;
  AdvectionCache cache;   // kept with the part from step to step
  std::vector<int> loops; // loop l of the part is loop loops[l] of the whole mesh
  StepReport report;      // with the statistics of the part after its step
  Status status;
  // With settings.detectCollisions (and no exchange), after a successful step: the control
  // boxes of the part's loops and the first failure of their own checks (by whole-mesh loop
  // number; see checkObjectLoops).
  std::vector<Eigen::AlignedBox2d> boxes;
  Status ownLoops;
  int failingLoop = -1;
  // After a successful step: the part's mesh is what partInput and buildPart would build
  // from the joined mesh (its loops are numbered in the order its vertices reach them).
  bool keepable = false;
};

// Where a part's records begin in the joined mesh (sideBySide lists the parts in order).
struct JoinedIds
{
  VertexId vertex = 0;
  EdgeId edge = 0;
  JoinedIds after(const CurvedMesh& part) const
  {
    return { this->vertex + part.vertexIdEnd(), this->edge + part.edgeIdEnd() };
  }
};

// The mesh renumbered as a written frame gives it back, its fields following. After a
// coarsening, whose refilled holes take ids freed anywhere in the mesh and so scatter the
// numbering, the triangles are renumbered along a Morton curve, so that neighbours stay
// near in memory: the canonical form of the spatially ordered mesh, so a frame still gives
// it back.
// With `storage`, the canonical mesh is built in its memory, and the mesh's own is left in
// it (its records stale).
void canonicalize(
  CurvedMesh& mesh, NodeFields& fields, bool coarsened = false, CurvedMesh* storage = nullptr);

// --- Object parts (Simulation/ObjectParts.cxx) ------------------------------------------

// The connected part of every alive triangle, in ascending id order (the order of
// canonicalMeshInput's triangles): triangles sharing a vertex are in one part, parts
// numbered in the order of their first triangle.
std::vector<int> partOfTriangles(const CurvedMesh& mesh, int& parts);

// The parts of the mesh (see Simulation.h): the vertices and triangles of each, their
// inputs and meshes left to buildPart (which runs part by part, in parallel). *local
// receives each vertex's number in its part.
std::vector<ObjectPart> splitIntoParts(
  const CurvedMesh& mesh, const std::vector<int>& partOf, int parts, std::vector<VertexId>& local);

// The part's canonical input, its loops numbered in the order its vertices reach them.
void partInput(ObjectPart& part, const CurvedMesh& whole, const std::vector<VertexId>& local);

// The part's mesh from its input, with its share of the whole mesh's fields.
void buildPart(ObjectPart& part, const CurvedMesh& whole, const NodeFields& fields);

// The canonical parts joined again, in order, as one canonical mesh (what canonicalMesh
// would give: part by part, the canonical input of each), by CurvedMesh::sideBySide on
// parallelFor.
void joinParts(std::vector<ObjectPart>& parts, CurvedMesh& mesh, NodeFields& fields,
  const ParallelFor& parallelFor);

// A part the last step kept, ready for this one: its last step's results cleared, and
// its share of the state's fields (the caller may have changed them since).
void prepareKeptPart(ObjectPart& part, const NodeFields& fields, const JoinedIds& first);

// The first vertex of each loop comes in loop order, as partInput numbers them.
bool loopsInVertexOrder(const CurvedMesh& mesh);

// The number of loops of the mesh the parts were split from (CurvedMesh::loopCount), from
// the parts' loop maps: every loop is some part's. Read off the mesh instead, it would
// cost a scan of all its edges on one thread every step, by the caller, of edges a worker
// then overwrites in the join (which slows the worker's copy of its part).
int loopCountOfParts(const std::vector<ObjectPart>& parts);

// --- Collisions (Simulation/Collisions.cxx) ---------------------------------------------

// The collision check's per-loop half on the part's own thread: a pinch shows in one
// loop, so only the check of loops against each other needs the whole mesh.
void checkObjectLoops(ObjectPart& part);

// detectCollisions of the joined mesh, from its parts' own checks (checkObjectLoops) and
// the check of loops against each other: the same first failure, as the parts' loops are
// the joined mesh's (no value if a loop of the whole mesh is missing from every part).
std::optional<Status> collisionsOfParts(const std::vector<ObjectPart>& parts, int loops);

// A step that could not keep its elements valid is often the squeeze of a contact: the
// contact, named, when the last valid sub-step of a failed advection already shows it;
// else why the step failed.
Status failureNamingContact(const Status& moved, const CurvedMesh& lastValid,
  const AdvectionResult& advection, const SimulationSettings& settings);

// The outcome a set of simulations (SimulationSettings::exchange) agrees on for a step
// whose outcome here is `moved` (Ok, or why this member's objects failed: the move, then
// the check), with the step's advection report: the failure of the first member that
// failed, its failed advection naming a contact of every member's loops as
// failureNamingContact does; else, with settings.detectCollisions, detectCollisionsAcross
// every member's loops; else Ok. `loops` gives this member's loops (those of the last valid
// sub-step after a failed advection) and is called only when a check needs them.
// Collective.
Status agreedStepOutcome(ObjectExchange& exchange, const Status& moved,
  const AdvectionResult& advection, const std::function<Boundary()>& loops,
  const SimulationSettings& settings);

// --- Statistics (Simulation/MeshStatistics.cxx) -----------------------------------------

// The statistics of a stepped mesh: its check, when it ran, certified every triangle and
// gave minJacobian (a canonical mesh's certificates are those of the mesh it renumbers).
MeshStatistics stepStatistics(
  const CurvedMesh& mesh, const SimulationSettings& settings, double minJacobian);

// The statistics of the joined mesh from those of its parts (loop areas back in the whole
// mesh's numbering).
MeshStatistics joinedStatistics(const std::vector<ObjectPart>& parts, int loops);

} // namespace detail
} // namespace bezmesh

#endif
