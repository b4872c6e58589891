#include "Simulation/Simulation.h"

#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Simulation/ThreadPool.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <optional>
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

// Markers per loop (Geometry/BoundaryMarkers.h): one per tagged boundary edge, and one
// per corner (the end shared by two open curves).
std::vector<int> loopMarkers(const CurvedMesh& mesh)
{
  std::vector<int> markers(mesh.loopCount(), 0);
  for (const EdgeId e : mesh.edgeIds())
  {
    const EdgeBoundaryTag& tag = mesh.edge(e).boundary;
    if (tag.isTagged())
    {
      ++markers[tag.loop];
    }
  }
  for (const VertexId v : mesh.vertexIds())
  {
    const MeshVertex& vertex = mesh.vertex(v);
    if (vertex.corner && vertex.boundary.isBoundary())
    {
      ++markers[vertex.boundary.loop];
    }
  }
  return markers;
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

// The mesh renumbered as a written frame gives it back, its fields following. After a
// coarsening, which scatters the numbering over the whole mesh (at 1e5 triangles, 95% of
// neighbouring triangles were within 256 ids of each other before the first coarsening,
// 27% after it and 5% after the second), the triangles are renumbered along a Morton
// curve: the canonical form of the spatially ordered mesh, so a frame still gives it back.
// With `storage`, the canonical mesh is built in its memory, and the mesh's own is left in
// it (its records stale).
void canonicalize(CurvedMesh& mesh, NodeFields& fields, bool coarsened = false,
  CurvedMesh* storage = nullptr)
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

// The statistics of a stepped mesh: its check, when it ran, certified every triangle and
// gave minJacobian (a canonical mesh's certificates are those of the mesh it renumbers).
MeshStatistics stepStatistics(
  const CurvedMesh& mesh, const SimulationSettings& settings, double minJacobian)
{
  return settings.checkEveryStep ? meshStatistics(mesh, minJacobian) : meshStatistics(mesh);
}

// --- Objects: the connected parts of a mesh, stepped apart -------------------------------

// The connected part of every alive triangle, in ascending id order (the order of
// canonicalMeshInput's triangles): triangles sharing a vertex are in one part, parts
// numbered in the order of their first triangle.
std::vector<int> partOfTriangles(const CurvedMesh& mesh, int& parts)
{
  std::vector<VertexId> root(mesh.vertexIdEnd());
  for (std::size_t v = 0; v < root.size(); ++v)
  {
    root[v] = static_cast<VertexId>(v);
  }
  auto find = [&root](VertexId v)
  {
    while (root[v] != v)
    {
      root[v] = root[root[v]];
      v = root[v];
    }
    return v;
  };
  const std::vector<TriangleId> triangles = mesh.triangleIds();
  for (const TriangleId t : triangles)
  {
    const std::array<VertexId, 3>& v = mesh.triangle(t).v;
    root[find(v[1])] = find(v[0]);
    root[find(v[2])] = find(v[0]);
  }
  std::vector<int> partOfRoot(root.size(), -1);
  std::vector<int> part(triangles.size());
  parts = 0;
  for (std::size_t j = 0; j < part.size(); ++j)
  {
    int& p = partOfRoot[find(mesh.triangle(triangles[j]).v[0])];
    if (p < 0)
    {
      p = parts++;
    }
    part[j] = p;
  }
  return part;
}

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
  // With settings.detectCollisions, after a successful step: the control boxes of the
  // part's loops and the first failure of their own checks (by whole-mesh loop number;
  // see checkObjectLoops).
  std::vector<Eigen::AlignedBox2d> boxes;
  Status ownLoops;
  int failingLoop = -1;
  // After a successful step: the part's mesh is what partInput and buildPart would build
  // from the joined mesh (its loops are numbered in the order its vertices reach them).
  bool keepable = false;
};

void checkObjectLoops(ObjectPart& part);
bool loopsInVertexOrder(const CurvedMesh& mesh);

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
  if (settings.detectCollisions)
  {
    checkObjectLoops(part);
  }
  part.keepable = loopsInVertexOrder(part.mesh);
}

// The first vertex of each loop comes in loop order, as partInput numbers them.
bool loopsInVertexOrder(const CurvedMesh& mesh)
{
  int next = 0;
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    const VertexBoundaryTag& tag = mesh.vertex(v).boundary;
    if (tag.isBoundary() && tag.loop >= next)
    {
      if (tag.loop != next)
      {
        return false;
      }
      ++next;
    }
  }
  return true;
}

// The collision check's per-loop half on the part's own thread: a pinch shows in one
// loop, so only the check of loops against each other needs the whole mesh.
void checkObjectLoops(ObjectPart& part)
{
  const Boundary boundary = part.mesh.boundary();
  part.boxes = controlBoxes(boundary);
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const int whole = part.loops.at(l);
    if (part.failingLoop >= 0 && whole > part.failingLoop)
    {
      continue; // the first failure in the whole mesh's loop order is the one reported
    }
    const Status own = checkBoundaryLoop(boundary[l], static_cast<std::size_t>(whole));
    if (!own.isOk())
    {
      part.ownLoops = own;
      part.failingLoop = whole;
    }
  }
}

// The number of loops of the mesh the parts were split from (CurvedMesh::loopCount), from
// the parts' loop maps: every loop is some part's. Read off the mesh instead, it cost a
// scan of all its edges on one thread every step, and at 1e3 triangles of four cells on 2
// threads that scan, by the caller, of edges the worker then overwrote in the join made
// the worker's copy of its part take 9 us instead of 3 (the 2-thread step: 632-638 us
// against 648-665).
int loopCountOfParts(const std::vector<ObjectPart>& parts)
{
  int count = 0;
  for (const ObjectPart& part : parts)
  {
    for (const int loop : part.loops)
    {
      count = std::max(count, loop + 1);
    }
  }
  return count;
}

// The statistics of the joined mesh from those of its parts (loop areas back in the whole
// mesh's numbering).
MeshStatistics joinedStatistics(const std::vector<ObjectPart>& parts, int loops)
{
  MeshStatistics total;
  total.minAngle = std::numeric_limits<double>::infinity();
  total.minJacobian = std::numeric_limits<double>::infinity();
  total.objectAreas.assign(loops, 0.0);
  total.objectMarkers.assign(loops, 0);
  for (const ObjectPart& part : parts)
  {
    const MeshStatistics& s = part.report.statistics;
    total.triangles += s.triangles;
    total.vertices += s.vertices;
    total.edges += s.edges;
    total.minAngle = std::min(total.minAngle, s.minAngle);
    total.minJacobian = std::min(total.minJacobian, s.minJacobian);
    total.area += s.area;
    for (std::size_t l = 0; l < s.objectAreas.size(); ++l)
    {
      total.objectAreas.at(part.loops.at(l)) = s.objectAreas[l];
      total.objectMarkers.at(part.loops.at(l)) = s.objectMarkers[l];
    }
  }
  return total;
}

// A NodeFields with the fields of `like` and no values.
NodeFields emptyFieldsLike(const NodeFields& like)
{
  NodeFields fields;
  for (int f = 0; f < like.fieldCount(); ++f)
  {
    fields.addField(like.name(f), like.components(f));
  }
  return fields;
}

void copyVertexValues(const NodeFields& from, VertexId a, NodeFields& to, VertexId b)
{
  for (int f = 0; f < from.fieldCount(); ++f)
  {
    std::copy_n(from.vertexValues(f, a), from.components(f), to.vertexValues(f, b));
  }
}

void copyEdgeValues(const NodeFields& from, EdgeId a, NodeFields& to, EdgeId b)
{
  for (int f = 0; f < from.fieldCount(); ++f)
  {
    std::copy_n(from.edgeValues(f, a), from.components(f), to.edgeValues(f, b));
  }
}

// The edges' values of triangle `from` of one mesh to triangle `to` of another with the
// same vertices in the same order (so slot i holds the same edge in both).
void copyTriangleEdgeValues(const CurvedMesh& fromMesh, TriangleId from, const NodeFields& fromFields,
  const CurvedMesh& toMesh, TriangleId to, NodeFields& toFields)
{
  for (int i = 0; i < 3; ++i)
  {
    copyEdgeValues(fromFields, fromMesh.triangle(from).e[i], toFields, toMesh.triangle(to).e[i]);
  }
}

// The parts of the mesh (see Simulation.h): the vertices and triangles of each, their
// inputs and meshes left to buildPart (which runs part by part, in parallel). *local
// receives each vertex's number in its part.
std::vector<ObjectPart> splitIntoParts(
  const CurvedMesh& mesh, const std::vector<int>& partOf, int parts, std::vector<VertexId>& local)
{
  std::vector<ObjectPart> result(parts);
  const std::vector<TriangleId> ids = mesh.triangleIds(); // partOf[j] is triangle ids[j]'s
  std::vector<int> partOfVertex(mesh.vertexIdEnd(), -1);
  for (std::size_t j = 0; j < ids.size(); ++j)
  {
    result[partOf[j]].triangles.push_back(ids[j]);
    for (const VertexId v : mesh.triangle(ids[j]).v)
    {
      partOfVertex[v] = partOf[j];
    }
  }
  // Vertices numbered in each part in ascending order, as canonicalMeshInput numbers them:
  // an object is then stepped the same whether it is alone in its mesh or not.
  local.assign(mesh.vertexIdEnd(), NoId);
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    const int p = partOfVertex[v];
    if (p >= 0)
    {
      local[v] = static_cast<VertexId>(result[p].vertices.size());
      result[p].vertices.push_back(v);
    }
  }
  return result;
}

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

// The values of the vertices and edges of `part`, from `from` at ids from `fromFirst` on
// to `to` at ids from `toFirst` on (a part's share of the joined mesh, or back).
void copyFieldRanges(const CurvedMesh& part, const NodeFields& from, const JoinedIds& fromFirst,
  NodeFields& to, const JoinedIds& toFirst)
{
  if (from.fieldCount() == 0)
  {
    return;
  }
  for (VertexId v = 0; v < part.vertexIdEnd(); ++v)
  {
    copyVertexValues(from, fromFirst.vertex + v, to, toFirst.vertex + v);
  }
  for (EdgeId e = 0; e < part.edgeIdEnd(); ++e)
  {
    copyEdgeValues(from, fromFirst.edge + e, to, toFirst.edge + e);
  }
}

// The part's canonical input, its loops numbered in the order its vertices reach them.
void partInput(ObjectPart& part, const CurvedMesh& whole, const std::vector<VertexId>& local)
{
  part.input = meshInputOf(whole, part.vertices, part.triangles, local);
  for (VertexBoundaryTag& tag : part.input.vertexBoundary)
  {
    if (tag.isBoundary())
    {
      const auto known = std::find(part.loops.begin(), part.loops.end(), tag.loop);
      const int loop = static_cast<int>(known - part.loops.begin());
      if (known == part.loops.end())
      {
        part.loops.push_back(tag.loop);
      }
      tag.loop = loop;
    }
  }
}

// The part's mesh from its input, with its share of the whole mesh's fields.
void buildPart(ObjectPart& part, const CurvedMesh& whole, const NodeFields& fields)
{
  part.mesh = CurvedMesh::fromTriangles(part.input);
  part.mesh.setValidityOptions(whole.validityOptions());
  part.input = MeshInput();
  if (fields.fieldCount() == 0)
  {
    return;
  }
  part.fields = emptyFieldsLike(fields);
  for (std::size_t k = 0; k < part.triangles.size(); ++k)
  {
    const TriangleId from = part.triangles[k];
    const TriangleId t = static_cast<TriangleId>(k); // fromTriangles numbers in order
    for (int i = 0; i < 3; ++i)
    {
      copyVertexValues(fields, whole.triangle(from).v[i], part.fields, part.mesh.triangle(t).v[i]);
    }
    copyTriangleEdgeValues(whole, from, fields, part.mesh, t, part.fields);
  }
}

// The canonical parts joined again, in order, as one canonical mesh (what canonicalMesh
// would give: part by part, the canonical input of each), by CurvedMesh::sideBySide on
// parallelFor.
void joinParts(std::vector<ObjectPart>& parts, CurvedMesh& mesh, NodeFields& fields,
  const ParallelFor& parallelFor)
{
  std::vector<const CurvedMesh*> meshes;
  std::vector<std::vector<int>> loops;
  for (ObjectPart& part : parts)
  {
    if (!part.status.isOk()) // a failed part stops before its canonical numbering
    {
      canonicalize(part.mesh, part.fields);
    }
    meshes.push_back(&part.mesh);
    loops.push_back(part.loops);
  }
  CurvedMesh::sideBySide(meshes, loops, mesh, parallelFor);
  fields = emptyFieldsLike(parts.empty() ? NodeFields() : parts.front().fields);
  if (fields.fieldCount() == 0)
  {
    return;
  }
  JoinedIds first;
  for (const ObjectPart& part : parts)
  {
    copyFieldRanges(part.mesh, part.fields, JoinedIds(), fields, first);
    first = first.after(part.mesh);
  }
}

// A part the last step kept, ready for this one: its last step's results cleared, and
// its share of the state's fields (the caller may have changed them since).
void prepareKeptPart(ObjectPart& part, const NodeFields& fields, const JoinedIds& first)
{
  part.report = StepReport();
  part.status = Status::ok();
  part.boxes.clear();
  part.ownLoops = Status::ok();
  part.failingLoop = -1;
  part.keepable = false;
  part.fields = emptyFieldsLike(fields);
  copyFieldRanges(part.mesh, fields, first, part.fields, JoinedIds());
}

Status asCollision(const Status& boundary)
{
  if (boundary.isOk())
  {
    return boundary;
  }
  return Status::error(StatusCode::Degenerate,
    "objects collide or pinch (tearing and merging are not supported): " + boundary.message());
}

// detectCollisions of the joined mesh, from its parts' own checks (checkObjectLoops) and
// the check of loops against each other: the same first failure, as the parts' loops are
// the joined mesh's (no value if a loop of the whole mesh is missing from every part).
std::optional<Status> collisionsOfParts(const std::vector<ObjectPart>& parts, int loops)
{
  const ObjectPart* first = nullptr;
  for (const ObjectPart& part : parts)
  {
    if (part.failingLoop >= 0 && (!first || part.failingLoop < first->failingLoop))
    {
      first = &part;
    }
  }
  if (first)
  {
    return asCollision(first->ownLoops);
  }
  // Each loop's box, and where it is: its part and its number there.
  std::vector<Eigen::AlignedBox2d> boxes(static_cast<std::size_t>(loops));
  std::vector<std::pair<const ObjectPart*, std::size_t>> where(static_cast<std::size_t>(loops));
  for (const ObjectPart& part : parts)
  {
    for (std::size_t l = 0; l < part.boxes.size(); ++l)
    {
      const auto whole = static_cast<std::size_t>(part.loops.at(l));
      boxes.at(whole) = part.boxes[l];
      where.at(whole) = { &part, l };
    }
  }
  if (where.empty() ||
    std::any_of(where.begin(), where.end(), [](const auto& at) { return at.first == nullptr; }))
  {
    return std::nullopt;
  }
  // The curves of the parts whose loops' boxes meet (few of them), extracted once each.
  std::map<const ObjectPart*, Boundary> curves;
  auto loopAt = [&](std::size_t l) -> const BoundaryLoop&
  {
    const auto& [part, local] = where[l];
    auto known = curves.find(part);
    if (known == curves.end())
    {
      known = curves.emplace(part, part->mesh.boundary()).first;
    }
    return known->second.at(local);
  };
  return asCollision(checkLoopsApart(boxes, loopAt));
}

// A step that could not keep its elements valid is often the squeeze of a contact: the
// contact, named, when the last valid sub-step of a failed advection already shows it;
// else why the step failed.
Status failureNamingContact(const Status& moved, const CurvedMesh& lastValid,
  const AdvectionResult& advection, const SimulationSettings& settings)
{
  if (advection.status.isOk() || moved.code() != StatusCode::Degenerate ||
    !settings.detectCollisions)
  {
    return moved;
  }
  const Status contact = detectCollisions(lastValid);
  if (contact.isOk())
  {
    return moved;
  }
  return Status::error(contact.code(),
    contact.message() + " (at t = " + std::to_string(advection.timeReached) +
      ", where the step could not be continued: " + moved.message() + ")");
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

MeshStatistics meshStatistics(const CurvedMesh& mesh)
{
  double minJacobian = std::numeric_limits<double>::infinity();
  for (const TriangleId t : mesh.triangleIds())
  {
    minJacobian = std::min(minJacobian, mesh.certifiedLowerBound(t).lowerBound);
  }
  return meshStatistics(mesh, minJacobian);
}

MeshStatistics meshStatistics(const CurvedMesh& mesh, double minJacobian)
{
  MeshStatistics statistics;
  statistics.triangles = mesh.triangleCount();
  statistics.vertices = mesh.vertexCount();
  statistics.edges = mesh.edgeCount();
  statistics.minAngle = smallestLogicalAngle(mesh);
  statistics.minJacobian = mesh.triangleCount() > 0 ? minJacobian : 0.0;
  statistics.area = mesh.totalArea();
  statistics.objectAreas = loopAreas(mesh);
  statistics.objectMarkers = loopMarkers(mesh);
  return statistics;
}

Status detectCollisions(const CurvedMesh& mesh, double relativeResolution)
{
  return asCollision(checkBoundary(mesh.boundary(), relativeResolution));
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
    double minJacobian = 0.0;
    if (this->Settings.checkEveryStep)
    {
      const Status checked = checkAfterStep(mesh, &minJacobian);
      if (!checked.isOk())
      {
        return fail(checked);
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
  for (const std::exception_ptr& error : thrown)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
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
  if (std::all_of(pieces.begin(), pieces.end(), [](const ObjectPart& part) { return part.keepable; }))
  {
    objects.local.clear();
    objects.firstIds.clear();
    this->Kept = std::make_unique<Objects>(std::move(objects));
  }
  return Status::ok();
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
