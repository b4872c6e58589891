// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/FieldTransfer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace bezmesh
{

namespace
{

bool samePoint(const Point2& p, const Point2& q)
{
  return p.x() == q.x() && p.y() == q.y();
}

std::array<VertexId, 2> sortedEnds(const MeshEdge& edge)
{
  return { { std::min(edge.vertices[0], edge.vertices[1]),
    std::max(edge.vertices[0], edge.vertices[1]) } };
}

std::uint64_t endsKey(const std::array<VertexId, 2>& ends)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ends[0])) << 32) |
    static_cast<std::uint32_t>(ends[1]);
}

void requireId(std::int32_t id, const char* where)
{
  if (id < 0)
  {
    throw InputError(std::string(where) + ": negative id " + std::to_string(id));
  }
}

// Grows `data` so that it holds `components` values for `id`.
double* grownValues(std::vector<double>& data, int components, std::int32_t id)
{
  const std::size_t end = (static_cast<std::size_t>(id) + 1) * components;
  if (data.size() < end)
  {
    data.resize(end, 0.0);
  }
  return data.data() + static_cast<std::size_t>(id) * components;
}

void addTo(FieldTransferReport* report, const FieldTransferReport& transfer)
{
  if (report)
  {
    report->add(transfer);
  }
}

// Whether triangle t (alive in both) has other vertices, positions or control points.
bool triangleDiffers(const CurvedMesh& before, const CurvedMesh& after, TriangleId t)
{
  const MeshTriangle& x = before.triangle(t);
  const MeshTriangle& y = after.triangle(t);
  for (int i = 0; i < 3; ++i)
  {
    if (x.v[i] != y.v[i] || !samePoint(before.position(x.v[i]), after.position(y.v[i])) ||
      !samePoint(before.controlPoint(x.e[i]), after.controlPoint(y.e[i])))
    {
      return true;
    }
  }
  return false;
}

struct EdgeState
{
  bool alive = false;
  std::array<VertexId, 2> vertices{ { NoId, NoId } };
  Point2 controlPoint = Point2::Zero();
};

// What identifies an edge's mid node, for every edge id (much cheaper than a mesh copy).
std::vector<EdgeState> edgeStates(const CurvedMesh& mesh)
{
  std::vector<EdgeState> states(mesh.edgeIdEnd());
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    states[e] = EdgeState{ true, edge.vertices, edge.controlPoint };
  }
  return states;
}

bool sameEdgeState(const CurvedMesh& mesh, EdgeId e, const std::vector<EdgeState>& states)
{
  if (e >= static_cast<EdgeId>(states.size()) || !states[e].alive)
  {
    return false;
  }
  const MeshEdge& edge = mesh.edge(e);
  return edge.vertices == states[e].vertices && samePoint(edge.controlPoint, states[e].controlPoint);
}

} // namespace

// --- NodeFields ---------------------------------------------------------------------------

int NodeFields::addField(const std::string& name, int components)
{
  if (name.empty())
  {
    throw InputError("NodeFields::addField: empty field name");
  }
  if (components < 1)
  {
    throw InputError("NodeFields::addField: field '" + name + "' needs components >= 1, got " +
      std::to_string(components));
  }
  if (this->findField(name) >= 0)
  {
    throw InputError("NodeFields::addField: a field named '" + name + "' exists already");
  }
  Field field;
  field.Name = name;
  field.Components = components;
  field.Zeros.assign(components, 0.0);
  this->Fields.push_back(std::move(field));
  return this->fieldCount() - 1;
}

const NodeFields::Field& NodeFields::checkedField(int field, const char* where) const
{
  if (field < 0 || field >= this->fieldCount())
  {
    throw InputError(std::string(where) + ": no field " + std::to_string(field) + " (there are " +
      std::to_string(this->fieldCount()) + ")");
  }
  return this->Fields[field];
}

NodeFields::Field& NodeFields::checkedField(int field, const char* where)
{
  const NodeFields& self = *this;
  return const_cast<Field&>(self.checkedField(field, where));
}

const std::string& NodeFields::name(int field) const
{
  return this->checkedField(field, "NodeFields::name").Name;
}

int NodeFields::components(int field) const
{
  return this->checkedField(field, "NodeFields::components").Components;
}

int NodeFields::findField(const std::string& name) const
{
  for (int f = 0; f < this->fieldCount(); ++f)
  {
    if (this->Fields[f].Name == name)
    {
      return f;
    }
  }
  return -1;
}

double* NodeFields::vertexValues(int field, VertexId v)
{
  Field& data = this->checkedField(field, "NodeFields::vertexValues");
  requireId(v, "NodeFields::vertexValues");
  return grownValues(data.VertexData, data.Components, v);
}

const double* NodeFields::vertexValues(int field, VertexId v) const
{
  const Field& data = this->checkedField(field, "NodeFields::vertexValues");
  requireId(v, "NodeFields::vertexValues");
  const std::size_t offset = static_cast<std::size_t>(v) * data.Components;
  return offset < data.VertexData.size() ? data.VertexData.data() + offset : data.Zeros.data();
}

double* NodeFields::edgeValues(int field, EdgeId e)
{
  Field& data = this->checkedField(field, "NodeFields::edgeValues");
  requireId(e, "NodeFields::edgeValues");
  return grownValues(data.EdgeData, data.Components, e);
}

const double* NodeFields::edgeValues(int field, EdgeId e) const
{
  const Field& data = this->checkedField(field, "NodeFields::edgeValues");
  requireId(e, "NodeFields::edgeValues");
  const std::size_t offset = static_cast<std::size_t>(e) * data.Components;
  return offset < data.EdgeData.size() ? data.EdgeData.data() + offset : data.Zeros.data();
}

void NodeFields::setFromFunction(const CurvedMesh& mesh, int field,
  const std::function<std::vector<double>(const Point2&)>& f)
{
  const int components = this->checkedField(field, "NodeFields::setFromFunction").Components;
  if (!f)
  {
    throw InputError("NodeFields::setFromFunction: empty function");
  }
  auto sample = [&](const Point2& p, double* out)
  {
    const std::vector<double> values = f(p);
    if (static_cast<int>(values.size()) != components)
    {
      throw InputError("NodeFields::setFromFunction: the function returned " +
        std::to_string(values.size()) + " values for a field of " + std::to_string(components) +
        " components");
    }
    for (int c = 0; c < components; ++c)
    {
      if (!std::isfinite(values[c]))
      {
        throw InputError("NodeFields::setFromFunction: the function returned a NaN or "
                         "infinite value");
      }
      out[c] = values[c];
    }
  };
  for (const VertexId v : mesh.vertexIds())
  {
    sample(mesh.position(v), this->vertexValues(field, v));
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    sample(midEdgeNode(mesh, e), this->edgeValues(field, e));
  }
}

std::vector<double> NodeFields::interpolate(
  const CurvedMesh& mesh, int field, TriangleId t, const Barycentric& coords) const
{
  const int components = this->checkedField(field, "NodeFields::interpolate").Components;
  const MeshTriangle& triangle = mesh.triangle(t);
  if (!std::isfinite(coords.u) || !std::isfinite(coords.v) || !std::isfinite(coords.w))
  {
    throw InputError("NodeFields::interpolate: non-finite barycentric coordinates");
  }
  const std::array<double, 6> n = quadraticShapeFunctions(coords);
  std::vector<double> result(components, 0.0);
  for (int i = 0; i < 6; ++i)
  {
    const double* values = i < 3 ? this->vertexValues(field, triangle.v[i])
                                 : this->edgeValues(field, triangle.e[i - 3]);
    for (int c = 0; c < components; ++c)
    {
      result[c] += n[i] * values[c];
    }
  }
  return result;
}

void NodeFields::remap(const CompactionMaps& maps)
{
  auto renumber = [](const std::vector<double>& data, int components,
                    const std::vector<std::int32_t>& map)
  {
    std::int32_t end = 0;
    for (const std::int32_t id : map)
    {
      end = std::max(end, id + 1);
    }
    std::vector<double> result(static_cast<std::size_t>(end) * components, 0.0);
    const std::size_t stored = data.size() / components;
    for (std::size_t old = 0; old < map.size() && old < stored; ++old)
    {
      if (map[old] >= 0)
      {
        std::copy_n(data.begin() + old * components, components,
          result.begin() + static_cast<std::size_t>(map[old]) * components);
      }
    }
    return result;
  };
  for (Field& field : this->Fields)
  {
    field.VertexData = renumber(field.VertexData, field.Components, maps.vertices);
    field.EdgeData = renumber(field.EdgeData, field.Components, maps.edges);
  }
}

// --- Helpers ------------------------------------------------------------------------------

std::array<double, 6> quadraticShapeFunctions(const Barycentric& b)
{
  return { { b.u * (2.0 * b.u - 1.0), b.v * (2.0 * b.v - 1.0), b.w * (2.0 * b.w - 1.0),
    4.0 * b.u * b.v, 4.0 * b.v * b.w, 4.0 * b.w * b.u } };
}

Point2 midEdgeNode(const CurvedMesh& mesh, EdgeId e)
{
  const MeshEdge& edge = mesh.edge(e);
  return 0.25 * (mesh.position(edge.vertices[0]) + mesh.position(edge.vertices[1])) +
    0.5 * edge.controlPoint;
}

void FieldTransferReport::add(const FieldTransferReport& other)
{
  this->nodesKept += other.nodesKept;
  this->nodesInterpolated += other.nodesInterpolated;
  this->nodesExtrapolated += other.nodesExtrapolated;
  this->largestOutside = std::max(this->largestOutside, other.largestOutside);
}

std::vector<TriangleId> trianglesTouching(
  const CurvedMesh& mesh, const std::vector<VertexId>& vertices)
{
  std::vector<TriangleId> triangles;
  for (const VertexId v : vertices)
  {
    mesh.vertex(v);
    const std::vector<TriangleId> around = mesh.trianglesAround(v);
    triangles.insert(triangles.end(), around.begin(), around.end());
  }
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  return triangles;
}

// --- FieldPatch ---------------------------------------------------------------------------

int FieldPatch::addNode(const Node& node, const NodeFields& fields)
{
  const int index = this->nodeCount();
  this->Nodes.push_back(node);
  for (int f = 0; f < fields.fieldCount(); ++f)
  {
    const double* values =
      node.vertex != NoId ? fields.vertexValues(f, node.vertex) : fields.edgeValues(f, node.edge);
    this->Values.insert(this->Values.end(), values, values + fields.components(f));
  }
  return index;
}

// A grid of about one element per cell, so that locating a node in a large patch (a
// whole coarsening) inverts only the elements whose boxes hold it.
void FieldPatch::buildGrid()
{
  Point2 low = this->Triangles.front().low;
  Point2 high = this->Triangles.front().high;
  for (const Element& element : this->Triangles)
  {
    low = low.cwiseMin(element.low);
    high = high.cwiseMax(element.high);
  }
  const Point2 size = high - low;
  const double divisions = std::ceil(std::sqrt(static_cast<double>(this->triangleCount())));
  this->GridCell = std::max(size.maxCoeff() / divisions, std::numeric_limits<double>::min());
  this->GridLow = low;
  this->GridColumns = static_cast<int>(size.x() / this->GridCell) + 1;
  this->GridRows = static_cast<int>(size.y() / this->GridCell) + 1;
  this->Grid.assign(static_cast<std::size_t>(this->GridColumns) * this->GridRows, {});
  auto cellOf = [this](double x, double origin, int count)
  {
    return std::clamp(static_cast<int>((x - origin) / this->GridCell), 0, count - 1);
  };
  for (int k = 0; k < this->triangleCount(); ++k)
  {
    const Element& element = this->Triangles[k];
    const int i0 = cellOf(element.low.x(), low.x(), this->GridColumns);
    const int i1 = cellOf(element.high.x(), low.x(), this->GridColumns);
    const int j0 = cellOf(element.low.y(), low.y(), this->GridRows);
    const int j1 = cellOf(element.high.y(), low.y(), this->GridRows);
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        this->Grid[static_cast<std::size_t>(j) * this->GridColumns + i].push_back(k);
      }
    }
  }
}

void FieldPatch::inspect(int element, const Point2& p, Location& best) const
{
  const InversionResult inversion = invert(this->Triangles[element].triangle, p);
  const Barycentric& b = inversion.coords;
  // A failed inversion is a last resort only: any converged one beats it.
  const double smallest =
    inversion.status.isOk() ? std::min({ b.u, b.v, b.w }) : -std::numeric_limits<double>::max();
  if (best.element < 0 || smallest > best.smallest)
  {
    best.element = element;
    best.coords = b;
    best.smallest = smallest;
  }
}

FieldPatch::Location FieldPatch::locate(const Point2& p) const
{
  Location best;
  std::vector<char> inspected(this->Triangles.size(), 0);
  auto tryElement = [&](int k)
  {
    const Element& element = this->Triangles[k];
    // The box of the control points holds the curved element (convex hull property); the
    // margin lets points on its edges through despite rounding.
    const double margin = 1e-9 * (element.high - element.low).maxCoeff();
    if (inspected[k] || (p.array() < element.low.array() - margin).any() ||
      (p.array() > element.high.array() + margin).any())
    {
      return false;
    }
    inspected[k] = 1;
    this->inspect(k, p, best);
    return best.smallest >= -insideTolerance;
  };
  if (!this->Grid.empty())
  {
    const double x = (p.x() - this->GridLow.x()) / this->GridCell;
    const double y = (p.y() - this->GridLow.y()) / this->GridCell;
    if (x >= 0.0 && y >= 0.0 && x < this->GridColumns && y < this->GridRows)
    {
      const auto& cell =
        this->Grid[static_cast<std::size_t>(y) * this->GridColumns + static_cast<std::size_t>(x)];
      for (const int k : cell)
      {
        if (tryElement(k))
        {
          return best;
        }
      }
    }
  }
  else
  {
    for (int k = 0; k < this->triangleCount(); ++k)
    {
      if (tryElement(k))
      {
        return best;
      }
    }
  }
  // In no element: the nearest of all in barycentric terms.
  for (int k = 0; k < this->triangleCount(); ++k)
  {
    if (!inspected[k])
    {
      this->inspect(k, p, best);
    }
  }
  return best;
}

void FieldPatch::interpolate(const Location& where, std::vector<double>& out) const
{
  const std::array<double, 6> n = quadraticShapeFunctions(where.coords);
  const std::array<int, 6>& nodes = this->Triangles[where.element].nodes;
  out.assign(this->Stride, 0.0);
  for (int i = 0; i < 6; ++i)
  {
    const double* values = this->Values.data() + static_cast<std::size_t>(nodes[i]) * this->Stride;
    for (int c = 0; c < this->Stride; ++c)
    {
      out[c] += n[i] * values[c];
    }
  }
}

FieldPatch captureFieldPatch(
  const CurvedMesh& mesh, const NodeFields& fields, const std::vector<TriangleId>& triangles)
{
  FieldPatch patch;
  for (int f = 0; f < fields.fieldCount(); ++f)
  {
    patch.Components.push_back(fields.components(f));
    patch.Stride += fields.components(f);
  }
  std::vector<TriangleId> ids = triangles;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (const TriangleId t : ids)
  {
    const MeshTriangle& triangle = mesh.triangle(t);
    std::array<int, 6> nodes{};
    for (int i = 0; i < 3; ++i)
    {
      const VertexId v = triangle.v[i];
      auto found = patch.VertexNodes.find(v);
      if (found == patch.VertexNodes.end())
      {
        FieldPatch::Node node;
        node.position = mesh.position(v);
        node.vertex = v;
        found = patch.VertexNodes.emplace(v, patch.addNode(node, fields)).first;
      }
      nodes[i] = found->second;
    }
    for (int i = 0; i < 3; ++i)
    {
      const EdgeId e = triangle.e[i];
      auto found = patch.EdgeNodes.find(e);
      if (found == patch.EdgeNodes.end())
      {
        FieldPatch::Node node;
        node.position = midEdgeNode(mesh, e);
        node.edge = e;
        node.ends = sortedEnds(mesh.edge(e));
        found = patch.EdgeNodes.emplace(e, patch.addNode(node, fields)).first;
        patch.EdgeNodesByEnds[endsKey(node.ends)] = found->second;
      }
      nodes[3 + i] = found->second;
    }
    const QuadraticTriangle q = mesh.bezierTriangle(t);
    Point2 low = q[0];
    Point2 high = q[0];
    for (const Point2& p : q)
    {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    patch.Triangles.push_back(FieldPatch::Element{ toBezierTriangle(q), nodes, low, high });
  }
  constexpr int smallPatch = 32; // below this, scanning the boxes is as fast as a grid
  if (patch.triangleCount() > smallPatch)
  {
    patch.buildGrid();
  }
  return patch;
}

FieldTransferReport transferFieldPatch(const CurvedMesh& mesh, NodeFields& fields,
  const FieldPatch& patch, const std::vector<TriangleId>& triangles)
{
  bool sameLayout = fields.fieldCount() == static_cast<int>(patch.Components.size());
  for (int f = 0; sameLayout && f < fields.fieldCount(); ++f)
  {
    sameLayout = fields.components(f) == patch.Components[f];
  }
  if (!sameLayout)
  {
    throw InputError("transferFieldPatch: the fields changed since the patch was captured");
  }
  std::vector<VertexId> vertices;
  std::vector<EdgeId> edges;
  for (const TriangleId t : triangles)
  {
    const MeshTriangle& triangle = mesh.triangle(t);
    vertices.insert(vertices.end(), triangle.v.begin(), triangle.v.end());
    edges.insert(edges.end(), triangle.e.begin(), triangle.e.end());
  }
  for (auto* ids : { &vertices, &edges })
  {
    std::sort(ids->begin(), ids->end());
    ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  }

  FieldTransferReport report;
  std::vector<double> values;
  // Writes the values of all fields (field after field) to a vertex or an edge.
  auto write = [&fields](bool vertex, std::int32_t id, const double* source)
  {
    for (int f = 0; f < fields.fieldCount(); ++f)
    {
      double* target = vertex ? fields.vertexValues(f, id) : fields.edgeValues(f, id);
      std::copy_n(source, fields.components(f), target);
      source += fields.components(f);
    }
  };
  auto captured = [&patch](int node)
  {
    return patch.Values.data() + static_cast<std::size_t>(node) * patch.Stride;
  };
  auto interpolated = [&](const Point2& p, const char* what, std::int32_t id)
  {
    if (patch.Triangles.empty())
    {
      throw InputError(std::string("transferFieldPatch: ") + what + " " + std::to_string(id) +
        " is new, but the patch has no triangles to interpolate in");
    }
    const FieldPatch::Location where = patch.locate(p);
    patch.interpolate(where, values);
    if (where.smallest >= -FieldPatch::insideTolerance)
    {
      ++report.nodesInterpolated;
    }
    else
    {
      ++report.nodesExtrapolated;
      const Barycentric& b = where.coords;
      report.largestOutside = std::max(report.largestOutside, -std::min({ b.u, b.v, b.w }));
    }
    return values.data();
  };

  for (const VertexId v : vertices)
  {
    const Point2& p = mesh.position(v);
    const auto found = patch.VertexNodes.find(v);
    if (found != patch.VertexNodes.end() && samePoint(patch.Nodes[found->second].position, p))
    {
      write(true, v, captured(found->second));
      ++report.nodesKept;
    }
    else
    {
      write(true, v, interpolated(p, "vertex", v));
    }
  }
  for (const EdgeId e : edges)
  {
    const Point2 p = midEdgeNode(mesh, e);
    const std::array<VertexId, 2> ends = sortedEnds(mesh.edge(e));
    auto same = [&](int node)
    {
      return patch.Nodes[node].ends == ends && samePoint(patch.Nodes[node].position, p);
    };
    int node = -1;
    const auto byId = patch.EdgeNodes.find(e);
    if (byId != patch.EdgeNodes.end() && same(byId->second))
    {
      node = byId->second;
    }
    else
    {
      // The same edge recreated with another id (deleteVertex re-adds the link's edges).
      const auto byEnds = patch.EdgeNodesByEnds.find(endsKey(ends));
      if (byEnds != patch.EdgeNodesByEnds.end() && same(byEnds->second))
      {
        node = byEnds->second;
      }
    }
    if (node >= 0)
    {
      write(false, e, captured(node));
      ++report.nodesKept;
    }
    else
    {
      write(false, e, interpolated(p, "edge", e));
    }
  }
  return report;
}

FieldTransferReport transferMeshChange(
  const CurvedMesh& before, const CurvedMesh& after, NodeFields& fields)
{
  std::vector<TriangleId> removed;
  for (const TriangleId t : before.triangleIds())
  {
    if (!after.isTriangleAlive(t) || triangleDiffers(before, after, t))
    {
      removed.push_back(t);
    }
  }
  std::vector<TriangleId> added;
  for (const TriangleId t : after.triangleIds())
  {
    if (!before.isTriangleAlive(t) || triangleDiffers(before, after, t))
    {
      added.push_back(t);
    }
  }
  if (added.empty())
  {
    return FieldTransferReport();
  }
  const FieldPatch patch = captureFieldPatch(before, fields, removed);
  return transferFieldPatch(after, fields, patch, added);
}

// --- Operations with fields ---------------------------------------------------------------

FlipResult flipEdgeWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e, FlipPolicy policy,
  FieldTransferReport* report)
{
  const FieldPatch patch = captureFieldPatch(mesh, fields, aliveOnly(mesh.edge(e).triangles));
  const FlipResult result = mesh.flipEdge(e, policy);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, aliveOnly(result.triangles)));
  }
  return result;
}

InsertResult insertInTriangleWithFields(CurvedMesh& mesh, NodeFields& fields, TriangleId t,
  const Point2& p, FieldTransferReport* report)
{
  const FieldPatch patch = captureFieldPatch(mesh, fields, { t });
  const InsertResult result = mesh.insertInTriangle(t, p);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, aliveOnly(result.triangles)));
  }
  return result;
}

InsertResult insertAtCoordinatesWithFields(CurvedMesh& mesh, NodeFields& fields, TriangleId t,
  const Barycentric& coords, FieldTransferReport* report)
{
  const FieldPatch patch = captureFieldPatch(mesh, fields, { t });
  const InsertResult result = mesh.insertAtCoordinates(t, coords);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, aliveOnly(result.triangles)));
  }
  return result;
}

SplitEdgeResult splitEdgeWithFields(
  CurvedMesh& mesh, NodeFields& fields, EdgeId e, double s, FieldTransferReport* report)
{
  const FieldPatch patch = captureFieldPatch(mesh, fields, aliveOnly(mesh.edge(e).triangles));
  const SplitEdgeResult result = mesh.splitEdge(e, s);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, aliveOnly(result.triangles)));
  }
  return result;
}

SplitEdgeResult splitEdgeAtPointWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const Point2& p, FieldTransferReport* report)
{
  const FieldPatch patch = captureFieldPatch(mesh, fields, aliveOnly(mesh.edge(e).triangles));
  const SplitEdgeResult result = mesh.splitEdgeAtPoint(e, p);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, aliveOnly(result.triangles)));
  }
  return result;
}

SmoothingResult smoothEdgeWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const SmoothingOptions& options, FieldTransferReport* report)
{
  const std::vector<TriangleId> star = aliveOnly(mesh.edge(e).triangles);
  const FieldPatch patch = captureFieldPatch(mesh, fields, star);
  const SmoothingResult result = smoothEdge(mesh, e, options);
  if (result.moved)
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, star));
  }
  return result;
}

MoveResult moveVertexWithFields(CurvedMesh& mesh, NodeFields& fields, VertexId v,
  const Point2& p, FieldTransferReport* report)
{
  const std::vector<TriangleId> star = trianglesTouching(mesh, { v });
  const FieldPatch patch = captureFieldPatch(mesh, fields, star);
  const MoveResult result = mesh.moveVertex(v, p);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, star));
  }
  return result;
}

MoveResult moveEdgeControlPointWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const Point2& p, FieldTransferReport* report)
{
  const std::vector<TriangleId> star = aliveOnly(mesh.edge(e).triangles);
  const FieldPatch patch = captureFieldPatch(mesh, fields, star);
  const MoveResult result = mesh.moveEdgeControlPoint(e, p);
  if (result.done())
  {
    addTo(report, transferFieldPatch(mesh, fields, patch, star));
  }
  return result;
}

VertexDeletionResult deleteVertexWithFields(CurvedMesh& mesh, NodeFields& fields, VertexId v,
  const VertexDeletionOptions& options, FieldTransferReport* report)
{
  mesh.vertex(v);
  if (isBoundaryVertex(mesh, v))
  {
    return deleteVertex(mesh, v, options); // refused, nothing to transfer
  }
  // The hole is re-triangulated inside the star of v; Lawson flips after a non-Delaunay
  // ear may reach further, so the patch is the star of the link (the new triangles' nodes
  // all lie in it unless the flips spread beyond it: those would be reported as
  // extrapolated), and the edges that changed anywhere are found from a snapshot.
  const std::vector<VertexId> link = mesh.verticesAround(v);
  const FieldPatch patch = captureFieldPatch(mesh, fields, trianglesTouching(mesh, link));
  std::vector<EdgeState> edges = edgeStates(mesh);
  const VertexDeletionResult result = deleteVertex(mesh, v, options);
  if (result.done())
  {
    std::vector<TriangleId> region = trianglesTouching(mesh, link);
    for (const EdgeId e : mesh.edgeIds())
    {
      if (!sameEdgeState(mesh, e, edges))
      {
        const std::vector<TriangleId> sides = aliveOnly(mesh.edge(e).triangles);
        region.insert(region.end(), sides.begin(), sides.end());
      }
    }
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    addTo(report, transferFieldPatch(mesh, fields, patch, region));
  }
  return result;
}

DelaunayResult restoreDelaunayWithFields(CurvedMesh& mesh, NodeFields& fields,
  const DelaunayOptions& options, FieldTransferReport* report)
{
  const CurvedMesh before = mesh;
  const DelaunayResult result = mesh.restoreDelaunay(options);
  if (result.flips > 0)
  {
    addTo(report, transferMeshChange(before, mesh, fields));
  }
  return result;
}

CoarseningResult coarsenWithFields(CurvedMesh& mesh, NodeFields& fields,
  const CoarseningOptions& options, FieldTransferReport* report)
{
  const CurvedMesh before = mesh;
  const CoarseningResult result = coarsen(mesh, options);
  if (result.removed > 0)
  {
    addTo(report, transferMeshChange(before, mesh, fields));
  }
  return result;
}

} // namespace bezmesh
