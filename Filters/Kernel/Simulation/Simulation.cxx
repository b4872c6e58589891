// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Simulation.h"

#include "Mesh/CanonicalMesh.h"
#include "Simulation/SimulationInternal.h"
#include "Simulation/ThreadPool.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace bezmesh
{
using detail::agreedStepOutcome;
using detail::buildPart;
using detail::canonicalize;
using detail::checkObjectLoops;
using detail::collisionsOfParts;
using detail::failureNamingContact;
using detail::JoinedIds;
using detail::joinedStatistics;
using detail::joinParts;
using detail::loopCountOfParts;
using detail::loopsInVertexOrder;
using detail::ObjectPart;
using detail::partInput;
using detail::partOfTriangles;
using detail::prepareKeptPart;
using detail::splitIntoParts;
using detail::stepStatistics;

namespace
{
void validateSimulationSettings(const SimulationSettings& settings)
{
  if (!std::isfinite(settings.dt) || settings.dt <= 0.0)
  {
    throw InputError("MeshSimulation: dt must be finite and > 0");
  }
  if (settings.coarsenEvery < 0)
  {
    throw InputError("MeshSimulation: coarsenEvery must be >= 0");
  }
  validateMaintenanceSettings(settings.maintenance);
}

Status stepFailure(const Status& why, int step, double time)
{
  return Status::error(why.code(),
    "step " + std::to_string(step) + " at t = " + std::to_string(time) + ": " + why.message());
}

// Steps 1-3 of a step on one mesh (advect `from` into `mesh`, which may be `from`, with
// its advection cache; then maintain, and coarsen when due), filling in the report's
// advection and maintenance. After a failed advection `mesh` is the last valid sub-step's.
Status moveAndMaintain(const CurvedMesh& from, CurvedMesh& mesh, NodeFields& fields,
  AdvectionCache& cache, const VelocityField& field, double time, double dt, int step,
  const SimulationSettings& settings, StepReport& report)
{
  NodeFields* carried = fields.fieldCount() > 0 ? &fields : nullptr;
  const MaintenanceSettings& maintenance = settings.maintenance;
  AdvectionOptions options = settings.advection;
  if (settings.maintainBetweenSubSteps)
  {
    options.betweenSubSteps = [&report, &maintenance, carried](CurvedMesh& moved, double)
    { report.maintenance.add(flipAndSmooth(moved, maintenance, carried)); };
  }
  report.advection = advect(from, mesh, field, time, dt, options, cache);
  if (!report.advection.status.isOk())
  {
    return report.advection.status;
  }
  report.maintenance.add(
    maintainMesh(mesh, maintenance, carried, &report.advection.pieceResiduals));
  const int every = settings.coarsenEvery;
  if (every > 0 && (step + 1) % every == 0)
  {
    // A coarsening whose repair leaves a smaller angle than the mesh had (and below the
    // bound) is not kept: the step goes on with the mesh before it.
    const double before = smallestLogicalAngle(mesh);
    CurvedMesh kept = mesh;
    NodeFields keptFields = fields;
    const MaintenanceReport coarsened =
      coarsenMesh(mesh, maintenance, carried, &report.advection.pieceResiduals);
    if (smallestLogicalAngle(mesh) < std::min(before, maintenance.minAngle))
    {
      mesh = std::move(kept);
      fields = std::move(keptFields);
      report.coarseningUndone = true;
    }
    else
    {
      report.maintenance.add(coarsened);
      report.coarsened = true;
    }
  }
  return Status::ok();
}

// Every invariant but the Delaunay one (refused flips may leave non-Delaunay edges);
// *minJacobian receives the smallest certified det J bound.
Status checkAfterStep(const CurvedMesh& mesh, double* minJacobian)
{
  MeshCheckOptions check;
  check.checkDelaunay = false;
  const MeshCheckReport checked = mesh.check(check);
  *minJacobian = checked.minJacobianLowerBound;
  if (checked.valid)
  {
    return Status::ok();
  }
  return Status::error(StatusCode::Degenerate,
    "the mesh failed its check after the step" +
      (checked.messages.empty() ? std::string() : ": " + checked.messages.front()));
}

// One part's share of a step, all that needs only the part (its mesh built): steps 1-3,
// the check, the canonical numbering and the statistics.
void stepPart(ObjectPart& part, const VelocityField& field, double time, double dt, int step,
  const SimulationSettings& settings)
{
  part.status = moveAndMaintain(part.mesh, part.mesh, part.fields, part.cache, field, time,
    dt, step, settings, part.report);
  // An object's batch is small, and malloc recycles it as cheaply: kept, the batches of
  // 1e5 triangles of cells cost 185 bytes per triangle and no time.
  part.cache.releasePoints();
  double minJacobian = 0.0;
  if (part.status.isOk() && settings.checkEveryStep)
  {
    part.status = checkAfterStep(part.mesh, &minJacobian);
  }
  if (!part.status.isOk())
  {
    return;
  }
  canonicalize(part.mesh, part.fields, part.report.coarsened);
  part.report.statistics = stepStatistics(part.mesh, settings, minJacobian);
  if (settings.detectCollisions && !settings.exchange)
  {
    checkObjectLoops(part); // a set's members check their loops with every member's
  }
  part.keepable = loopsInVertexOrder(part.mesh);
}

// What a member of a set (settings.exchange) tells the others when its step threw: the
// step fails on every member, and the member that threw rethrows after the agreement.
Status thrownStatus(const std::exception_ptr& thrown)
{
  try
  {
    std::rethrow_exception(thrown);
  }
  catch (const std::exception& e)
  {
    return Status::error(StatusCode::InvalidInput, std::string("the step threw: ") + e.what());
  }
  catch (...)
  {
    return Status::error(StatusCode::InvalidInput, "the step threw");
  }
}

// The advection figures of the parts as one: every part moved over the whole dt.
void addAdvection(AdvectionResult& total, const AdvectionResult& part, bool first)
{
  if (first)
  {
    total = part;
    total.pieceResiduals.clear(); // the part's edge ids
    return;
  }
  total.subSteps = std::max(total.subSteps, part.subSteps);
  total.attempts += part.attempts;
  total.smallestFraction = std::min(total.smallestFraction, part.smallestFraction);
  total.maxRefitResidual = std::max(total.maxRefitResidual, part.maxRefitResidual);
  total.pieceResiduals.clear(); // the parts' edge ids
  total.timeReached = std::min(total.timeReached, part.timeReached);
}
} // namespace

namespace detail
{
void canonicalize(CurvedMesh& mesh, NodeFields& fields, bool coarsened, CurvedMesh* storage)
{
  CompactionMaps maps;
  if (coarsened)
  {
    mesh = spatiallyOrderedMesh(mesh, &maps);
  }
  else
  {
    CurvedMesh fresh;
    CurvedMesh& into = storage ? *storage : fresh;
    canonicalMeshInto(mesh, into, &maps);
    std::swap(mesh, into);
  }
  fields.remap(maps);
}
} // namespace detail

ParallelFor threadedFor(int threads)
{
  if (threads < 1)
  {
    throw InputError("threadedFor: threads must be >= 1");
  }
  // Shared by the copies of the returned function (settings are copied by value).
  auto pool = std::make_shared<ThreadPool>(threads);
  return [pool](int count, const std::function<void(int)>& body) { pool->run(count, body); };
}

MeshSimulation::MeshSimulation(
  CurvedMesh mesh, const SimulationSettings& settings, double time, int step)
  : Mesh(std::move(mesh))
  , Settings(settings)
  , Time(time)
  , Step(step)
{
  validateSimulationSettings(settings);
  if (this->Mesh.triangleCount() == 0 && !settings.exchange)
  {
    throw InputError("MeshSimulation: the mesh is empty (allowed only for a member of a set)");
  }
  if (!std::isfinite(time) || step < 0)
  {
    throw InputError("MeshSimulation: the start time must be finite and the step >= 0");
  }
}

// The objects of a mesh of several, in the order of its parts: split from the mesh for
// this step (with each vertex's number in its part), or kept by the last step (with
// where each begins in the mesh).
struct MeshSimulation::Objects
{
  std::vector<ObjectPart> parts;
  std::vector<VertexId> local;
  std::vector<JoinedIds> firstIds;
};

MeshSimulation::MeshSimulation(const MeshSimulation& other)
  : Mesh(other.Mesh)
  , Fields(other.Fields)
  , Settings(other.Settings)
  , Time(other.Time)
  , Step(other.Step)
{
}

MeshSimulation& MeshSimulation::operator=(const MeshSimulation& other)
{
  if (this != &other)
  {
    this->Mesh = other.Mesh;
    this->releaseStepMemory();
    this->Fields = other.Fields;
    this->Settings = other.Settings;
    this->Time = other.Time;
    this->Step = other.Step;
  }
  return *this;
}

MeshSimulation::MeshSimulation(MeshSimulation&&) = default;
MeshSimulation& MeshSimulation::operator=(MeshSimulation&&) = default;
MeshSimulation::~MeshSimulation() = default;

void MeshSimulation::setSettings(const SimulationSettings& settings)
{
  validateSimulationSettings(settings);
  if (this->Mesh.triangleCount() == 0 && !settings.exchange)
  {
    throw InputError("MeshSimulation::setSettings: the mesh is empty, and no exchange is given");
  }
  this->Settings = settings;
}

StepReport MeshSimulation::advance(const VelocityField& field)
{
  return this->advance(field, this->Settings.dt);
}

StepReport MeshSimulation::advance(const VelocityField& field, double dt)
{
  if (!std::isfinite(dt) || dt <= 0.0)
  {
    throw InputError("MeshSimulation::advance: dt must be finite and > 0");
  }
  return this->advanceTo(field, dt, this->Time + dt);
}

StepReport MeshSimulation::advanceTo(const VelocityField& field, double dt, double endTime)
{
  StepReport report;
  report.step = this->Step;
  report.time = this->Time;
  auto fail = [&](const Status& why)
  {
    report.status = stepFailure(why, report.step, report.time);
    report.statistics = meshStatistics(this->Mesh);
    return report;
  };
  ObjectExchange* const exchange = this->Settings.exchange.get();
  if (this->Mesh.triangleCount() == 0)
  {
    // A member of a set without objects: it takes part in the agreement with no loops.
    const Status agreed = agreedStepOutcome(
      *exchange, Status::ok(), report.advection, [] { return Boundary(); }, this->Settings);
    if (!agreed.isOk())
    {
      return fail(agreed);
    }
    report.statistics = meshStatistics(this->Mesh);
    this->Time = endTime;
    ++this->Step;
    report.time = this->Time;
    return report;
  }
  Objects objects = this->objectsForStep();
  if (objects.parts.size() > 1)
  {
    const Status stepped = this->stepObjects(objects, field, dt, report);
    if (!stepped.isOk())
    {
      return fail(stepped);
    }
  }
  else
  {
    CurvedMesh& mesh = this->Moved; // an earlier step's memory, overwritten
    NodeFields fields = this->Fields;
    double minJacobian = 0.0;
    if (exchange)
    {
      // A member's own outcome (the move, then the check; a throw is a failure the set
      // hears of), then the set's.
      Status moved;
      std::exception_ptr thrown;
      try
      {
        moved = moveAndMaintain(this->Mesh, mesh, fields, this->Cache, field, this->Time, dt,
          this->Step, this->Settings, report);
        if (moved.isOk() && this->Settings.checkEveryStep)
        {
          moved = checkAfterStep(mesh, &minJacobian);
        }
      }
      catch (...)
      {
        thrown = std::current_exception();
        moved = thrownStatus(thrown);
      }
      const Status agreed = agreedStepOutcome(
        *exchange, moved, report.advection, [&] { return thrown ? Boundary() : mesh.boundary(); },
        this->Settings);
      if (thrown)
      {
        std::rethrow_exception(thrown);
      }
      if (!agreed.isOk())
      {
        return fail(agreed);
      }
    }
    else
    {
      // Advected from the state itself, which the step leaves as it is (kept on failure).
      const Status moved = moveAndMaintain(this->Mesh, mesh, fields, this->Cache, field,
        this->Time, dt, this->Step, this->Settings, report);
      if (!moved.isOk())
      {
        return fail(failureNamingContact(moved, mesh, report.advection, this->Settings));
      }
      if (this->Settings.detectCollisions)
      {
        const Status collision = detectCollisions(mesh);
        if (!collision.isOk())
        {
          return fail(collision);
        }
      }
      if (this->Settings.checkEveryStep)
      {
        const Status checked = checkAfterStep(mesh, &minJacobian);
        if (!checked.isOk())
        {
          return fail(checked);
        }
      }
    }
    // Canonical ids (the mesh exactly as a written frame gives it back), so that a restart
    // from a frame continues bit for bit like the uninterrupted run.
    canonicalize(mesh, fields, report.coarsened, &this->Renumbered);
    report.statistics = stepStatistics(mesh, this->Settings, minJacobian);
    std::swap(this->Mesh, mesh); // the state's old memory is the next step's
    this->Fields = std::move(fields);
  }
  this->Time = endTime;
  ++this->Step;
  report.time = this->Time;
  return report;
}

MeshSimulation::Objects MeshSimulation::objectsForStep()
{
  Objects objects;
  if (this->Kept)
  {
    objects = std::move(*this->Kept); // the state is their join (see stepObjects)
    this->Kept.reset();
    JoinedIds first;
    for (const ObjectPart& part : objects.parts)
    {
      objects.firstIds.push_back(first);
      first = first.after(part.mesh);
    }
    return objects;
  }
  int parts = 0;
  const std::vector<int> partOf = partOfTriangles(this->Mesh, parts);
  if (parts > 1)
  {
    objects.parts = splitIntoParts(this->Mesh, partOf, parts, objects.local);
  }
  return objects;
}

Status MeshSimulation::stepObjects(
  Objects& objects, const VelocityField& field, double dt, StepReport& report)
{
  std::vector<ObjectPart>& pieces = objects.parts;
  const int parts = static_cast<int>(pieces.size());
  std::vector<std::exception_ptr> thrown(parts);
  auto stepOne = [&](int p)
  {
    try
    {
      if (objects.firstIds.empty())
      {
        partInput(pieces[p], this->Mesh, objects.local);
        buildPart(pieces[p], this->Mesh, this->Fields);
      }
      else
      {
        prepareKeptPart(pieces[p], this->Fields, objects.firstIds[p]);
      }
      stepPart(pieces[p], field, this->Time, dt, this->Step, this->Settings);
    }
    catch (...)
    {
      thrown[p] = std::current_exception(); // rethrown below, on the caller's thread
    }
  };
  forEachIndex(field.isThreadSafe() ? this->Settings.parallelFor : ParallelFor(), parts, stepOne);
  const auto error =
    std::find_if(thrown.begin(), thrown.end(), [](const std::exception_ptr& e) { return bool(e); });
  ObjectExchange* const exchange = this->Settings.exchange.get();
  if (error != thrown.end() && !exchange)
  {
    std::rethrow_exception(*error);
  }
  Status moved;
  for (int p = 0; p < parts; ++p)
  {
    addAdvection(report.advection, pieces[p].report.advection, p == 0);
    report.maintenance.add(pieces[p].report.maintenance);
    report.coarsened = report.coarsened || pieces[p].report.coarsened;
    if (moved.isOk() && !pieces[p].status.isOk())
    {
      moved = pieces[p].status;
      report.advection.status = pieces[p].report.advection.status;
    }
  }
  if (exchange)
  {
    return this->agreeOnObjects(
      *exchange, objects, moved, error == thrown.end() ? std::exception_ptr() : *error, report);
  }
  if (!moved.isOk())
  {
    CurvedMesh lastValid; // to name a contact
    NodeFields ignored;
    if (!report.advection.status.isOk())
    {
      joinParts(pieces, lastValid, ignored, this->Settings.parallelFor);
    }
    return failureNamingContact(moved, lastValid, report.advection, this->Settings);
  }
  const int loops = loopCountOfParts(pieces);
  std::optional<Status> collision;
  if (this->Settings.detectCollisions)
  {
    collision = collisionsOfParts(pieces, loops);
    if (collision && !collision->isOk())
    {
      return *collision;
    }
  }
  // The step has succeeded: the join overwrites the state. It reads no velocity: parallel
  // even when the field is not thread-safe.
  NodeFields fields;
  if (this->Settings.detectCollisions && !collision)
  {
    CurvedMesh joined; // with a loop that no part has: checked whole, as detectCollisions does
    joinParts(pieces, joined, fields, this->Settings.parallelFor);
    const Status found = detectCollisions(joined);
    if (!found.isOk())
    {
      return found;
    }
    std::swap(this->Mesh, joined);
  }
  else
  {
    joinParts(pieces, this->Mesh, fields, this->Settings.parallelFor);
  }
  this->Fields = std::move(fields);
  report.statistics = joinedStatistics(pieces, loops);
  this->keepObjects(objects);
  return Status::ok();
}

Status MeshSimulation::agreeOnObjects(ObjectExchange& exchange, Objects& objects,
  const Status& moved, const std::exception_ptr& thrown, StepReport& report)
{
  std::vector<ObjectPart>& pieces = objects.parts;
  // The join is the step's loops (those of the last valid sub-steps after a failed
  // advection), made when the agreement needs them, else after it; a successful step keeps
  // it, and the state's old memory is the next step's.
  CurvedMesh& joined = this->Moved;
  NodeFields fields;
  bool isJoined = false;
  auto loops = [&]
  {
    if (thrown)
    {
      return Boundary();
    }
    joinParts(pieces, joined, fields, this->Settings.parallelFor);
    isJoined = true;
    return joined.boundary();
  };
  const Status agreed = agreedStepOutcome(
    exchange, thrown ? thrownStatus(thrown) : moved, report.advection, loops, this->Settings);
  if (thrown)
  {
    std::rethrow_exception(thrown);
  }
  if (!agreed.isOk())
  {
    return agreed;
  }
  if (!isJoined)
  {
    joinParts(pieces, joined, fields, this->Settings.parallelFor);
  }
  std::swap(this->Mesh, joined);
  this->Fields = std::move(fields);
  report.statistics = joinedStatistics(pieces, loopCountOfParts(pieces));
  this->keepObjects(objects);
  return Status::ok();
}

void MeshSimulation::keepObjects(Objects& objects)
{
  if (std::all_of(objects.parts.begin(), objects.parts.end(),
        [](const ObjectPart& part) { return part.keepable; }))
  {
    objects.local.clear();
    objects.firstIds.clear();
    this->Kept = std::make_unique<Objects>(std::move(objects));
  }
}

void MeshSimulation::releaseStepMemory()
{
  this->Kept.reset();
  this->Cache = AdvectionCache();
  this->Moved = CurvedMesh();
  this->Renumbered = CurvedMesh();
}

MeshSimulation::RunReport MeshSimulation::runTo(const VelocityField& field, double endTime,
  const std::function<bool(const StepReport&)>& onStep)
{
  if (!std::isfinite(endTime))
  {
    throw InputError("MeshSimulation::runTo: the end time must be finite");
  }
  RunReport run;
  const double dt = this->Settings.dt;
  // A remainder below this is merged into the last step instead of being a step of its own.
  const double merge = 1e-9 * dt;
  while (this->Time < endTime)
  {
    const double left = endTime - this->Time;
    const bool last = left <= dt + merge;
    run.last = last ? this->advanceTo(field, left, endTime) : this->advance(field, dt);
    if (!run.last.status.isOk())
    {
      run.status = run.last.status;
      return run;
    }
    ++run.steps;
    if (onStep && !onStep(run.last))
    {
      run.stopped = this->Time < endTime;
      return run;
    }
  }
  return run;
}

} // namespace bezmesh
