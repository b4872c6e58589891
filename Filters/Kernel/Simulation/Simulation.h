// SPDX-License-Identifier: BSD-3-Clause
// The simulation loop (paper section 8): a CurvedMesh carried by a flow, step by step,
// maintained so that every element stays certified valid and well shaped.
//
// One step of MeshSimulation::advance(field), from time t to t + dt:
// 1. advect (Simulation/Advection.h): RK4 (or adaptive) moves of vertices and mid-edge
//    nodes, boundary B-splines refitted with the same knots, every element certified;
//    an invalid move is sub-stepped, with flipAndSmooth between the sub-steps
//    (maintainBetweenSubSteps);
// 2. maintainMesh (Operations/Maintenance.h): flips, smoothing, refinement;
// 3. every coarsenEvery steps (counted from step 0), coarsenMesh, undone when the repair
//    after it leaves a smaller logical angle than the mesh had before and below the bound;
// 4. checks: collisions and pinches (detectCollisions: the boundary loops of different
//    objects meet, or a loop meets itself: tearing and merging are out of scope, so the
//    step fails), and, when checkEveryStep, mesh.check() (every invariant of
//    Documentation/Design.md, "Invariants", but the Delaunay one, which refused flips may
//    leave).
// A step that fails anywhere leaves the mesh, the fields, the time and the step count
// exactly as they were before it, and its report says why.
//
// Objects: when the mesh falls apart into several connected parts (cells meshed alone,
// as in the paper's experiment), steps 1-3, the check and the canonical numbering run on
// each part as a mesh of its own (part k holds the k-th part in the order of its lowest
// triangle id, its vertices and loops numbered in order), then the parts are joined again
// in that order and collisions are detected on the whole. An operation then costs what
// its object costs, not what the whole mesh costs, and the parts can go in parallel
// (settings.parallelFor, for a field that isThreadSafe); the result does not depend on
// how the parts were run, and an object steps as it would alone in its mesh.
//
// A set of simulations (settings.exchange, Simulation/Collisions.h): the objects of one
// flow may be stepped by several simulations, one per process say, each holding some of
// them (or none: a member's mesh may be empty). Every step is then collective (every member
// makes the same steps, with the same dt), and ends with the outcome the set agrees on,
// the same on every member: that of one simulation of the mesh holding every member's
// objects member after member (its objects and loops in that order), which is the failure
// of the first member whose own objects failed (its move, then its check; a failed
// advection names the contact that every member's loops show, as in step 4), else the
// collisions and pinches of every member's loops (detectCollisionsAcross), else success. A
// member fails, keeping its state, exactly when every member does, with the same message.
// A member whose step throws makes the step fail on the others, and rethrows.
//
// Point fields (fields()) ride with the material (a node keeps its values as it moves)
// and are carried through every maintenance operation by interpolation.
//
// State: the mesh, the fields, time() and step() are the whole state; two simulations
// with equal state and settings make identical steps (everything is deterministic). At
// the end of every step the mesh is made canonical (Mesh/CanonicalMesh.h: rebuilt the way
// a written frame is read back; after a coarsening, numbered along a Morton curve,
// spatiallyOrderedMesh), so a restart from a frame matches the uninterrupted run bit for
// bit.
//
// Memory: between steps a simulation of one object holds its mesh and the memory of the
// last step's two working meshes and batch of advected points, which the next step
// overwrites (3.5-4 times the mesh, its peak during a step); one of several objects keeps
// each object's mesh for the next step (about 2.7 times the mesh). The next step
// starts from those instead of splitting the state again: the same meshes, bit for bit,
// as a split gives (a copy of the simulation, which keeps none, steps identically), and
// releaseStepMemory() gives that memory back between steps. The
// join of a successful step writes into the state's own storage, so an exception thrown
// there (out of memory) leaves the simulation with an empty mesh.
#ifndef bezmesh_Simulation_h
#define bezmesh_Simulation_h

#include "Mesh/CurvedMesh.h"
#include "Operations/FieldTransfer.h"
#include "Operations/Maintenance.h"
#include "Parallel.h"
#include "Simulation/Advection.h"
#include "Simulation/Collisions.h"
#include "Simulation/MeshStatistics.h"
#include "Simulation/VelocityField.h"
#include "Status.h"

#include <exception>
#include <functional>
#include <memory>
#include <vector>

namespace bezmesh
{

// A ParallelFor on `threads` threads, the caller's and threads - 1 workers started once and
// reused by every call (ThreadPool), for callers without VTK (benchmarks, the kernel's
// tests). Its copies share the workers; a call made while another runs runs in its caller.
ParallelFor threadedFor(int threads);

struct SimulationSettings
{
  double dt = 0.01; // > 0, finite
  AdvectionOptions advection;
  MaintenanceSettings maintenance;
  // Coarsen after every coarsenEvery-th step; 0: never. >= 0. The paper's experiment
  // coarsens every 20 steps; every 10 bounds what strong deformation adds between two
  // coarsenings at coarse time steps, and costs little more at fine ones.
  int coarsenEvery = 10;
  bool maintainBetweenSubSteps = true;
  bool detectCollisions = true;
  bool checkEveryStep = true;
  // How the objects of a mesh of several parts are stepped (see the file comment); empty:
  // one after the other.
  ParallelFor parallelFor;
  // The set this simulation is a member of (see the file comment), shared with its copies;
  // empty: none.
  std::shared_ptr<ObjectExchange> exchange;
};

struct StepReport
{
  Status status;           // Ok, or why the step failed (state unchanged then)
  int step = 0;            // index of the step (the value of step() before it)
  double time = 0.0;       // time at the end of the step (before it, on failure)
  AdvectionResult advection;
  MaintenanceReport maintenance; // between sub-steps, after the move, and coarsening
  bool coarsened = false;
  // The coarsening was undone: its repair left a smaller angle than the mesh had, below
  // the bound (the step then keeps the mesh before it; coarsened stays false).
  bool coarseningUndone = false;
  MeshStatistics statistics; // of the mesh at the end of the step
};

class MeshSimulation
{
public:
  // Throws InputError for bad settings or an empty mesh.
  explicit MeshSimulation(CurvedMesh mesh, const SimulationSettings& settings = SimulationSettings(),
    double time = 0.0, int step = 0);
  // A copy has the state and settings, not the objects kept for the next step (its first
  // step splits the mesh again, with the same result).
  MeshSimulation(const MeshSimulation& other);
  MeshSimulation& operator=(const MeshSimulation& other);
  MeshSimulation(MeshSimulation&&);
  MeshSimulation& operator=(MeshSimulation&&);
  ~MeshSimulation();

  const CurvedMesh& mesh() const { return this->Mesh; }
  const NodeFields& fields() const { return this->Fields; }
  NodeFields& fields() { return this->Fields; }
  double time() const { return this->Time; }
  int step() const { return this->Step; }
  const SimulationSettings& settings() const { return this->Settings; }
  // Throws InputError for bad settings.
  void setSettings(const SimulationSettings& settings);

  // One step of settings().dt (or of dt) in field; see the file comment.
  StepReport advance(const VelocityField& field);
  StepReport advance(const VelocityField& field, double dt);

  // Steps of settings().dt until time() reaches endTime (the last step is shortened so
  // that it lands there exactly). onStep, when set, sees each report and may return false
  // to stop (the run then ends with status Ok and stopped = true). Stops at the first
  // failed step.
  struct RunReport
  {
    Status status;
    int steps = 0;
    bool stopped = false;
    StepReport last;
  };
  RunReport runTo(const VelocityField& field, double endTime,
    const std::function<bool(const StepReport&)>& onStep = {});

  // Frees what the simulation keeps for its next step (see the file comment): the last
  // step's working meshes, the objects of a mesh of several and the refits of their
  // curves, and the batch of advected points. The state stays, and the next step is the
  // same, bit for bit; it costs what a copy's first step costs (a mesh of several is split
  // again, the curves' fits factorised again). For a simulation left idle, or one of many
  // held at once.
  void releaseStepMemory();

private:
  struct Objects; // the objects of a mesh of several, each a mesh of its own

  // One step of dt that ends at endTime (t + dt, or exactly the end of a run).
  StepReport advanceTo(const VelocityField& field, double dt, double endTime);
  // advanceTo's steps 1-4 for a mesh of several objects; on success the state's mesh and
  // fields are the joined objects, and the objects are kept for the next step.
  Status stepObjects(
    Objects& objects, const VelocityField& field, double dt, StepReport& report);
  // stepObjects' end for a member of a set: the set's agreement on the step whose outcome
  // here is `moved` (or `thrown`, rethrown after the agreement), then the join.
  Status agreeOnObjects(ObjectExchange& exchange, Objects& objects, const Status& moved,
    const std::exception_ptr& thrown, StepReport& report);
  // Keeps the objects of a successful step for the next, when they are what a split of the
  // joined mesh would give.
  void keepObjects(Objects& objects);
  // The objects for a step: those the last step kept, or the mesh split (none for a mesh
  // of one object).
  Objects objectsForStep();

  // The state's mesh: a join of several objects writes into it once the step has
  // succeeded, reusing its memory, so that a join faults in no fresh pages.
  CurvedMesh Mesh;
  std::unique_ptr<Objects> Kept; // the objects of the last step's join, or none
  AdvectionCache Cache;          // of the mesh's advection, for a mesh of one object
  // For a mesh of one object: the memory of the last step's meshes (stale records), which
  // the next step overwrites (the moved mesh, and its canonical renumbering) instead of
  // faulting in fresh pages.
  CurvedMesh Moved;
  CurvedMesh Renumbered;
  NodeFields Fields;
  SimulationSettings Settings;
  double Time = 0.0;
  int Step = 0;
};

} // namespace bezmesh

#endif
