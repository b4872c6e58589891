#include "Simulation/Simulation.h"

#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace bezmesh
{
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

// Area enclosed by the tagged boundary edges of one loop: per piece (a, d, b) its chord fan
// cross(a, b) / 2 plus 2/3 of its signed control triangle (exact for quadratic pieces).
std::vector<double> loopAreas(const CurvedMesh& mesh)
{
  std::vector<double> areas(mesh.loopCount(), 0.0);
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    if (!edge.boundary.isTagged())
    {
      continue;
    }
    const Point2& a = mesh.position(edge.vertices[0]);
    const Point2& b = mesh.position(edge.vertices[1]);
    const Point2& d = edge.controlPoint;
    areas[edge.boundary.loop] += 0.5 * cross(a, b) + (1.0 / 3.0) * cross(d - a, b - a);
  }
  for (double& area : areas)
  {
    area = std::abs(area);
  }
  return areas;
}

Status stepFailure(const Status& why, int step, double time)
{
  return Status::error(why.code(),
    "step " + std::to_string(step) + " at t = " + std::to_string(time) + ": " + why.message());
}
} // namespace

MeshStatistics meshStatistics(const CurvedMesh& mesh)
{
  MeshStatistics statistics;
  statistics.triangles = mesh.triangleCount();
  statistics.vertices = mesh.vertexCount();
  statistics.edges = mesh.edgeCount();
  statistics.minAngle = smallestLogicalAngle(mesh);
  statistics.minJacobian = mesh.triangleCount() > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  for (const TriangleId t : mesh.triangleIds())
  {
    statistics.minJacobian = std::min(statistics.minJacobian, mesh.certify(t).lowerBound);
  }
  statistics.area = mesh.totalArea();
  statistics.objectAreas = loopAreas(mesh);
  return statistics;
}

Status detectCollisions(const CurvedMesh& mesh, double relativeResolution)
{
  const Status boundary = checkBoundary(mesh.boundary(), relativeResolution);
  if (boundary.isOk())
  {
    return boundary;
  }
  return Status::error(StatusCode::Degenerate,
    "objects collide or pinch (tearing and merging are not supported): " + boundary.message());
}

MeshSimulation::MeshSimulation(
  CurvedMesh mesh, const SimulationSettings& settings, double time, int step)
  : Mesh(std::move(mesh))
  , Settings(settings)
  , Time(time)
  , Step(step)
{
  validateSimulationSettings(settings);
  if (this->Mesh.triangleCount() == 0)
  {
    throw InputError("MeshSimulation: the mesh is empty");
  }
  if (!std::isfinite(time) || step < 0)
  {
    throw InputError("MeshSimulation: the start time must be finite and the step >= 0");
  }
}

void MeshSimulation::setSettings(const SimulationSettings& settings)
{
  validateSimulationSettings(settings);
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
  CurvedMesh savedMesh = this->Mesh;
  NodeFields savedFields = this->Fields;
  auto fail = [&](const Status& why)
  {
    this->Mesh = std::move(savedMesh);
    this->Fields = std::move(savedFields);
    report.status = stepFailure(why, report.step, report.time);
    report.statistics = meshStatistics(this->Mesh);
    return report;
  };
  NodeFields* fields = this->Fields.fieldCount() > 0 ? &this->Fields : nullptr;
  const MaintenanceSettings& maintenance = this->Settings.maintenance;

  AdvectionOptions options = this->Settings.advection;
  if (this->Settings.maintainBetweenSubSteps)
  {
    options.betweenSubSteps = [&report, &maintenance, fields](CurvedMesh& mesh, double)
    { report.maintenance.add(flipAndSmooth(mesh, maintenance, fields)); };
  }
  report.advection = advect(this->Mesh, field, this->Time, dt, options);
  if (!report.advection.status.isOk())
  {
    // Elements that cannot be kept valid are often the squeeze of a contact: name the
    // contact when the last valid sub-step already shows it.
    if (report.advection.status.code() == StatusCode::Degenerate && this->Settings.detectCollisions)
    {
      const Status contact = detectCollisions(this->Mesh);
      if (!contact.isOk())
      {
        return fail(Status::error(contact.code(),
          contact.message() + " (at t = " + std::to_string(report.advection.timeReached) +
            ", where the step could not be continued: " + report.advection.status.message() +
            ")"));
      }
    }
    return fail(report.advection.status);
  }
  report.maintenance.add(maintainMesh(this->Mesh, maintenance, fields));
  const int every = this->Settings.coarsenEvery;
  if (every > 0 && (this->Step + 1) % every == 0)
  {
    report.maintenance.add(coarsenMesh(this->Mesh, maintenance, fields));
    report.coarsened = true;
  }
  if (this->Settings.detectCollisions)
  {
    const Status collision = detectCollisions(this->Mesh);
    if (!collision.isOk())
    {
      return fail(collision);
    }
  }
  if (this->Settings.checkEveryStep)
  {
    MeshCheckOptions check;
    check.checkDelaunay = false; // refused flips may leave non-Delaunay edges
    const MeshCheckReport checked = this->Mesh.check(check);
    if (!checked.valid)
    {
      return fail(Status::error(StatusCode::Degenerate,
        "the mesh failed its check after the step" +
          (checked.messages.empty() ? std::string() : ": " + checked.messages.front())));
    }
  }
  // Canonical ids (the mesh exactly as a written frame gives it back), so that a restart
  // from a frame continues bit for bit like the uninterrupted run.
  CompactionMaps maps;
  this->Mesh = canonicalMesh(this->Mesh, &maps);
  this->Fields.remap(maps);
  this->Time = endTime;
  ++this->Step;
  report.time = this->Time;
  report.statistics = meshStatistics(this->Mesh);
  return report;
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
