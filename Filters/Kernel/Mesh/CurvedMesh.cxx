#include "Mesh/CurvedMesh.h"

#include "Mesh/IdMarks.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bezmesh
{

namespace
{

constexpr int MaxMessages = 50;

int next3(int i)
{
  return (i + 1) % 3;
}

int prev3(int i)
{
  return (i + 2) % 3;
}

Point2 midpoint(const Point2& a, const Point2& b)
{
  return 0.5 * (a + b);
}

// A straight edge: its control point is exactly the chord midpoint (as computed here).
bool isStraight(const Point2& a, const Point2& control, const Point2& b)
{
  return control == midpoint(a, b);
}

QuadraticTriangle makeTriangle(const Point2& a, const Point2& b, const Point2& c,
  const Point2& ab, const Point2& bc, const Point2& ca)
{
  return QuadraticTriangle{ { a, b, c, ab, bc, ca } };
}

Status refusedStatus(Refusal refusal, const std::string& message)
{
  StatusCode code = StatusCode::Degenerate;
  if (refusal == Refusal::UndecidedElement)
  {
    code = StatusCode::BudgetExhausted;
  }
  else if (refusal == Refusal::NotConverged)
  {
    code = StatusCode::NotConverged;
  }
  return Status::error(code, message);
}

void addMessage(MeshCheckReport& report, const std::string& message)
{
  report.valid = false;
  if (static_cast<int>(report.messages.size()) < MaxMessages)
  {
    report.messages.push_back(message);
  }
}

// `records` with `count` elements, all about to be overwritten: in its own storage when
// that is large enough (constructing only those past its old size), else in a new block
// of count and an eighth (not the doubling of a growing resize, and without copying the
// old ones), touched whole at once. A mesh refilled every step that grows a little each
// step (refinement) then neither moves to a new block nor faults in new pages every step.
template <typename Records>
void resizeForOverwrite(Records& records, std::size_t count)
{
  if (records.capacity() < count)
  {
    records.clear();
    records.reserve(count + count / 8);
    records.resize(records.capacity());
  }
  records.resize(count);
}

// Room for `count` records and 1/8 more: a mesh refilled every step and then refined a
// little (a step's maintenance) keeps its arrays instead of doubling them.
template <typename Records>
void reserveWithRoom(Records& records, std::size_t count)
{
  if (records.capacity() < count)
  {
    records.clear();
    records.reserve(count + count / 8);
  }
}

} // namespace

const char* refusalName(Refusal refusal)
{
  switch (refusal)
  {
    case Refusal::None:
      return "none";
    case Refusal::Constraint:
      return "constraint edge";
    case Refusal::NotConvex:
      return "quadrilateral not strictly convex";
    case Refusal::InvalidElement:
      return "would create an invalid element";
    case Refusal::UndecidedElement:
      return "would create an element not certified within the budget";
    case Refusal::OnEdge:
      return "point on an edge or vertex";
    case Refusal::Outside:
      return "point outside the triangle";
    case Refusal::NotConverged:
      return "inversion did not converge";
    case Refusal::Degenerate:
      return "split point coincides with an end";
  }
  return "unknown";
}

// --- Records and ids ---------------------------------------------------------------------

bool CurvedMesh::isVertexAlive(VertexId v) const
{
  return v >= 0 && v < this->vertexIdEnd() && this->Vertices[v].alive;
}

bool CurvedMesh::isEdgeAlive(EdgeId e) const
{
  return e >= 0 && e < this->edgeIdEnd() && this->Edges[e].alive;
}

bool CurvedMesh::isTriangleAlive(TriangleId t) const
{
  return t >= 0 && t < this->triangleIdEnd() && this->Triangles[t].alive;
}

namespace
{
// Ids of the alive records, ascending.
template <typename Record>
std::vector<std::int32_t> aliveIds(const RecordVector<Record>& records, int aliveCount)
{
  std::vector<std::int32_t> ids;
  ids.reserve(aliveCount);
  for (std::size_t i = 0; i < records.size(); ++i)
  {
    if (records[i].alive)
    {
      ids.push_back(static_cast<std::int32_t>(i));
    }
  }
  return ids;
}
}

std::vector<VertexId> CurvedMesh::vertexIds() const
{
  return aliveIds(this->Vertices, this->AliveVertices);
}

std::vector<EdgeId> CurvedMesh::edgeIds() const
{
  return aliveIds(this->Edges, this->AliveEdges);
}

std::vector<TriangleId> CurvedMesh::triangleIds() const
{
  return aliveIds(this->Triangles, this->AliveTriangles);
}

const MeshVertex& CurvedMesh::vertex(VertexId v) const
{
  if (!this->isVertexAlive(v))
  {
    throw InputError("CurvedMesh: vertex " + std::to_string(v) + " is dead or out of range");
  }
  return this->Vertices[v];
}

const MeshEdge& CurvedMesh::edge(EdgeId e) const
{
  if (!this->isEdgeAlive(e))
  {
    throw InputError("CurvedMesh: edge " + std::to_string(e) + " is dead or out of range");
  }
  return this->Edges[e];
}

const MeshTriangle& CurvedMesh::triangle(TriangleId t) const
{
  if (!this->isTriangleAlive(t))
  {
    throw InputError("CurvedMesh: triangle " + std::to_string(t) + " is dead or out of range");
  }
  return this->Triangles[t];
}

std::uint64_t CurvedMesh::edgeKey(VertexId a, VertexId b)
{
  const auto lo = static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b)));
  const auto hi = static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::max(a, b)));
  return (lo << 32) | hi;
}

EdgeId CurvedMesh::newEdge(VertexId a, VertexId b, const Point2& controlPoint)
{
  EdgeId e;
  if (!this->FreeEdges.empty())
  {
    e = this->FreeEdges.back();
    this->FreeEdges.pop_back();
    this->FreeLowWater[1] = std::min(this->FreeLowWater[1], this->FreeEdges.size());
  }
  else
  {
    e = this->edgeIdEnd();
    this->Edges.emplace_back();
  }
  MeshEdge& record = this->Edges[e];
  record = MeshEdge();
  record.vertices = { { a, b } };
  record.controlPoint = controlPoint;
  record.alive = true;
  this->EdgeMap.assign(edgeKey(a, b), e);
  ++this->AliveEdges;
  return e;
}

void CurvedMesh::deleteEdge(EdgeId e)
{
  MeshEdge& record = this->Edges[e];
  this->EdgeMap.erase(edgeKey(record.vertices[0], record.vertices[1]));
  record = MeshEdge();
  this->FreeEdges.push_back(e);
  --this->AliveEdges;
}

TriangleId CurvedMesh::newTriangle()
{
  TriangleId t;
  if (!this->FreeTriangles.empty())
  {
    t = this->FreeTriangles.back();
    this->FreeTriangles.pop_back();
    this->FreeLowWater[2] = std::min(this->FreeLowWater[2], this->FreeTriangles.size());
  }
  else
  {
    t = this->triangleIdEnd();
    this->Triangles.emplace_back();
  }
  this->Triangles[t] = MeshTriangle();
  this->Triangles[t].alive = true;
  ++this->AliveTriangles;
  return t;
}

void CurvedMesh::setEdgeSide(EdgeId e, VertexId from, TriangleId t)
{
  MeshEdge& record = this->Edges[e];
  record.triangles[record.vertices[0] == from ? 0 : 1] = t;
}

// Sets t's vertices and edges (the edges must exist), records t on its edges' sides and
// links t with the triangles on the other sides, both ways.
void CurvedMesh::linkTriangle(TriangleId t, const std::array<VertexId, 3>& v, int objectId)
{
  MeshTriangle& record = this->Triangles[t];
  record.v = v;
  record.objectId = objectId;
  for (int i = 0; i < 3; ++i)
  {
    record.e[i] = this->edgeBetween(v[i], v[next3(i)]);
  }
  for (int i = 0; i < 3; ++i)
  {
    const EdgeId e = record.e[i];
    this->setEdgeSide(e, v[i], t);
    const MeshEdge& edge = this->Edges[e];
    const TriangleId other = edge.vertices[0] == v[i] ? edge.triangles[1] : edge.triangles[0];
    record.n[i] = other;
    if (other != NoId)
    {
      MeshTriangle& neighbour = this->Triangles[other];
      for (int j = 0; j < 3; ++j)
      {
        if (neighbour.e[j] == e)
        {
          neighbour.n[j] = t;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    this->Vertices[v[i]].triangle = t;
  }
}

// --- Adjacency ---------------------------------------------------------------------------

EdgeId CurvedMesh::edgeBetween(VertexId a, VertexId b) const
{
  return this->EdgeMap.find(edgeKey(a, b), NoId);
}

int CurvedMesh::edgeSlot(TriangleId t, EdgeId e) const
{
  const MeshTriangle& record = this->triangle(t);
  for (int i = 0; i < 3; ++i)
  {
    if (record.e[i] == e)
    {
      return i;
    }
  }
  return -1;
}

int CurvedMesh::vertexSlot(TriangleId t, VertexId v) const
{
  const MeshTriangle& record = this->triangle(t);
  for (int i = 0; i < 3; ++i)
  {
    if (record.v[i] == v)
    {
      return i;
    }
  }
  return -1;
}

VertexId CurvedMesh::oppositeVertex(TriangleId t, int slot) const
{
  if (slot < 0 || slot > 2)
  {
    throw InputError("CurvedMesh::oppositeVertex: slot must be 0, 1 or 2");
  }
  return this->triangle(t).v[prev3(slot)];
}

std::vector<TriangleId> CurvedMesh::trianglesAround(VertexId v) const
{
  const MeshVertex& record = this->vertex(v);
  std::vector<TriangleId> fan;
  if (record.triangle == NoId)
  {
    return fan;
  }
  // Around v in t = (v, b, c): the counter-clockwise next triangle is across (c, v), the
  // previous one across (v, b). The step limit guards against corrupt adjacency.
  const int limit = this->AliveTriangles + 1;
  auto slotOf = [this, v](TriangleId t)
  {
    const MeshTriangle& tri = this->Triangles[t];
    return tri.v[0] == v ? 0 : (tri.v[1] == v ? 1 : 2);
  };
  TriangleId first = record.triangle;
  for (int step = 0; step < limit; ++step)
  {
    const TriangleId previous = this->Triangles[first].n[slotOf(first)];
    if (previous == NoId || previous == record.triangle)
    {
      break;
    }
    first = previous;
  }
  TriangleId t = first;
  for (int step = 0; step < limit; ++step)
  {
    fan.push_back(t);
    const TriangleId nextTriangle = this->Triangles[t].n[prev3(slotOf(t))];
    if (nextTriangle == NoId || nextTriangle == first)
    {
      break;
    }
    t = nextTriangle;
  }
  return fan;
}

std::vector<VertexId> CurvedMesh::verticesAround(VertexId v) const
{
  const std::vector<TriangleId> fan = this->trianglesAround(v);
  std::vector<VertexId> around;
  for (const TriangleId t : fan)
  {
    const MeshTriangle& tri = this->Triangles[t];
    const int k = this->vertexSlot(t, v);
    around.push_back(tri.v[next3(k)]);
  }
  if (!fan.empty())
  {
    const MeshTriangle& last = this->Triangles[fan.back()];
    const int k = this->vertexSlot(fan.back(), v);
    if (last.n[prev3(k)] == NoId)
    {
      around.push_back(last.v[prev3(k)]);
    }
  }
  return around;
}

std::vector<EdgeId> CurvedMesh::edgesAround(VertexId v) const
{
  const std::vector<TriangleId> fan = this->trianglesAround(v);
  std::vector<EdgeId> around;
  for (const TriangleId t : fan)
  {
    const int k = this->vertexSlot(t, v);
    around.push_back(this->Triangles[t].e[k]);
  }
  if (!fan.empty())
  {
    const MeshTriangle& last = this->Triangles[fan.back()];
    const int k = this->vertexSlot(fan.back(), v);
    if (last.n[prev3(k)] == NoId)
    {
      around.push_back(last.e[prev3(k)]);
    }
  }
  return around;
}

bool CurvedMesh::isBoundaryEdge(EdgeId e) const
{
  const MeshEdge& record = this->edge(e);
  return record.triangles[0] == NoId || record.triangles[1] == NoId;
}

bool CurvedMesh::isConstraint(EdgeId e) const
{
  const MeshEdge& record = this->edge(e);
  return record.constraint || record.boundary.isTagged() || record.triangles[0] == NoId ||
    record.triangles[1] == NoId;
}

// --- Views -------------------------------------------------------------------------------

QuadraticTriangle CurvedMesh::bezierTriangle(TriangleId t) const
{
  const MeshTriangle& tri = this->triangle(t);
  QuadraticTriangle points;
  for (int i = 0; i < 3; ++i)
  {
    points[i] = this->Vertices[tri.v[i]].position;
    points[3 + i] = this->Edges[tri.e[i]].controlPoint;
  }
  return points;
}

QuadraticTriangle CurvedMesh::lagrangeNodes(TriangleId t) const
{
  return lagrangeFromBezier(this->bezierTriangle(t));
}

std::array<Point2, 3> CurvedMesh::logicalTriangle(TriangleId t) const
{
  const MeshTriangle& tri = this->triangle(t);
  return { { this->Vertices[tri.v[0]].position, this->Vertices[tri.v[1]].position,
    this->Vertices[tri.v[2]].position } };
}

std::array<std::array<Point2, 3>, 4> CurvedMesh::controlNet(TriangleId t) const
{
  const QuadraticTriangle p = this->bezierTriangle(t);
  return { { { { p[0], p[3], p[5] } }, { { p[3], p[1], p[4] } }, { { p[5], p[4], p[2] } },
    { { p[3], p[4], p[5] } } } };
}

BezierCurve CurvedMesh::edgeCurve(EdgeId e) const
{
  const MeshEdge& record = this->edge(e);
  return BezierCurve(PointList{ this->Vertices[record.vertices[0]].position,
    record.controlPoint, this->Vertices[record.vertices[1]].position });
}

ValidityCertificate CurvedMesh::certify(TriangleId t) const
{
  return certifyValidity(this->bezierTriangle(t), this->ValidityOptions);
}

bool CurvedMesh::isCertifiedValid(TriangleId t) const
{
  return bezmesh::isCertifiedValid(this->bezierTriangle(t), this->ValidityOptions);
}

ValidityBound CurvedMesh::certifiedLowerBound(TriangleId t) const
{
  return bezmesh::certifiedLowerBound(this->bezierTriangle(t), this->ValidityOptions);
}

double CurvedMesh::area(TriangleId t) const
{
  return signedArea(this->bezierTriangle(t));
}

double CurvedMesh::totalArea() const
{
  double sum = 0.0;
  for (TriangleId t = 0; t < this->triangleIdEnd(); ++t)
  {
    if (this->Triangles[t].alive)
    {
      sum += this->area(t);
    }
  }
  return sum;
}

void CurvedMesh::setValidityOptions(const SubdivisionOptions& options)
{
  if (options.maxSubTriangles < 1 || !std::isfinite(options.relativeTolerance) ||
    options.relativeTolerance < 0.0)
  {
    throw InputError("CurvedMesh::setValidityOptions: maxSubTriangles must be >= 1 and "
                     "relativeTolerance finite and >= 0");
  }
  this->ValidityOptions = options;
}

// --- Construction ------------------------------------------------------------------------

namespace
{

using CurveKey = std::pair<int, int>;

// Knots of every (loop, curve), sorted and unique, from the vertex tags.
std::map<CurveKey, std::vector<double>> knotsFromVertexTags(
  const RecordVector<MeshVertex>& vertices)
{
  std::map<CurveKey, std::vector<double>> knots;
  for (const MeshVertex& vertex : vertices)
  {
    const VertexBoundaryTag& tag = vertex.boundary;
    if (!tag.isBoundary())
    {
      continue;
    }
    knots[{ tag.loop, tag.curve }].push_back(tag.parameter);
    if (tag.endingCurve >= 0)
    {
      knots[{ tag.loop, tag.endingCurve }].push_back(tag.endingParameter);
    }
  }
  for (auto& entry : knots)
  {
    std::sort(entry.second.begin(), entry.second.end());
    entry.second.erase(
      std::unique(entry.second.begin(), entry.second.end()), entry.second.end());
  }
  return knots;
}

// Whether from -> to is a piece of from's curve: the two knots are consecutive there.
bool pieceBetween(const VertexBoundaryTag& from, const VertexBoundaryTag& to,
  const std::map<CurveKey, std::vector<double>>& knots, EdgeBoundaryTag& piece)
{
  if (!from.isBoundary() || !to.isBoundary() || from.loop != to.loop)
  {
    return false;
  }
  const int curve = from.curve;
  const double start = from.parameter;
  double end;
  if (to.curve == curve && to.parameter > start)
  {
    end = to.parameter;
  }
  else if (to.endingCurve == curve)
  {
    end = to.endingParameter;
  }
  else
  {
    return false;
  }
  const auto found = knots.find({ from.loop, curve });
  if (found == knots.end())
  {
    return false;
  }
  const std::vector<double>& list = found->second;
  const auto position = std::lower_bound(list.begin(), list.end(), start);
  if (position == list.end() || *position != start || position + 1 == list.end() ||
    *(position + 1) != end)
  {
    return false;
  }
  piece.loop = from.loop;
  piece.curve = curve;
  piece.piece = static_cast<int>(position - list.begin());
  piece.startParameter = start;
  piece.endParameter = end;
  return true;
}

void requireTag(const VertexBoundaryTag& tag, std::size_t v)
{
  if (!tag.isBoundary())
  {
    return;
  }
  if (tag.curve < 0 || !std::isfinite(tag.parameter) ||
    (tag.endingCurve >= 0 && !std::isfinite(tag.endingParameter)))
  {
    throw InputError("CurvedMesh::fromTriangles: vertex " + std::to_string(v) +
      " has a boundary tag with a negative curve or a non-finite parameter");
  }
}

} // namespace

CurvedMesh CurvedMesh::fromTriangles(const MeshInput& input)
{
  const char* where = "CurvedMesh::fromTriangles";
  const std::size_t vertexCount = input.vertices.size();
  const std::size_t triangleCount = input.triangles.size();
  if (input.edgeControlPoints.size() != triangleCount)
  {
    throw InputError(std::string(where) + ": one edge control point triple per triangle needed");
  }
  if (!input.vertexBoundary.empty() && input.vertexBoundary.size() != vertexCount)
  {
    throw InputError(std::string(where) + ": vertexBoundary must be empty or one per vertex");
  }
  if (!input.corners.empty() && input.corners.size() != vertexCount)
  {
    throw InputError(std::string(where) + ": corners must be empty or one per vertex");
  }
  if (!input.objectIds.empty() && input.objectIds.size() != triangleCount)
  {
    throw InputError(std::string(where) + ": objectIds must be empty or one per triangle");
  }
  requireFinite(input.vertices, where);
  if (vertexCount > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    throw InputError(std::string(where) + ": too many vertices");
  }

  CurvedMesh mesh;
  // A planar mesh has about V + T edges (Euler); reserving avoids regrowing every record.
  mesh.Vertices.reserve(vertexCount);
  mesh.Triangles.reserve(triangleCount);
  mesh.Edges.reserve(vertexCount + triangleCount);
  mesh.EdgeMap.reserve(vertexCount + triangleCount);
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    const VertexId id = mesh.addVertex(input.vertices[v]);
    if (!input.vertexBoundary.empty())
    {
      requireTag(input.vertexBoundary[v], v);
      mesh.Vertices[id].boundary = input.vertexBoundary[v];
    }
    if (!input.corners.empty())
    {
      mesh.Vertices[id].corner = input.corners[v] != 0;
    }
  }

  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const std::array<VertexId, 3>& v = input.triangles[t];
    // Built only for a message: a string per triangle would cost more than the rest.
    auto name = [&] { return std::string(where) + ": triangle " + std::to_string(t); };
    for (int i = 0; i < 3; ++i)
    {
      if (v[i] < 0 || static_cast<std::size_t>(v[i]) >= vertexCount)
      {
        throw InputError(name() + " has a vertex id out of range");
      }
      if (!isFinite(input.edgeControlPoints[t][i]))
      {
        throw InputError(name() + " has a NaN or infinite control point");
      }
    }
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
    {
      throw InputError(name() + " repeats a vertex");
    }
    if (orient2d(input.vertices[v[0]], input.vertices[v[1]], input.vertices[v[2]]) !=
      Sign::Positive)
    {
      throw InputError(name() + " is clockwise or flat");
    }
    for (int i = 0; i < 3; ++i)
    {
      const VertexId a = v[i];
      const VertexId b = v[next3(i)];
      const Point2& control = input.edgeControlPoints[t][i];
      const EdgeId existing = mesh.edgeBetween(a, b);
      if (existing == NoId)
      {
        mesh.newEdge(a, b, control);
        continue;
      }
      const MeshEdge& record = mesh.Edges[existing];
      const int side = record.vertices[0] == a ? 0 : 1;
      if (record.triangles[side] != NoId)
      {
        throw InputError(name() + ": edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is used twice in the same direction (inconsistent orientation or more than two "
          "triangles)");
      }
      // Shared control points must agree; a few ulps allow for a conversion that computed
      // them separately per cell.
      const double scale = std::max(
        { 1.0, control.cwiseAbs().maxCoeff(), record.controlPoint.cwiseAbs().maxCoeff() });
      if ((control - record.controlPoint).cwiseAbs().maxCoeff() > 1e-13 * scale)
      {
        throw InputError(name() + ": the control point of edge (" + std::to_string(a) + ", " +
          std::to_string(b) + ") differs from the one given by its other triangle");
      }
    }
    const TriangleId id = mesh.newTriangle();
    mesh.linkTriangle(id, v, input.objectIds.empty() ? 0 : input.objectIds[t]);
  }

  mesh.tagEdgesFromVertexTags(where);
  return mesh;
}

// Boundary tags of edges from the vertex tags (a piece joins consecutive knots), and the
// constraint flags: fromTriangles' last pass.
void CurvedMesh::tagEdgesFromVertexTags(const char* where)
{
  const auto knots = knotsFromVertexTags(this->Vertices);
  for (EdgeId e = 0; e < this->edgeIdEnd(); ++e)
  {
    MeshEdge& record = this->Edges[e];
    const bool outside = record.triangles[0] == NoId || record.triangles[1] == NoId;
    record.constraint = outside;
    const VertexId a = record.vertices[0];
    const VertexId b = record.vertices[1];
    const VertexBoundaryTag& ta = this->Vertices[a].boundary;
    const VertexBoundaryTag& tb = this->Vertices[b].boundary;
    if (!ta.isBoundary() || !tb.isBoundary())
    {
      continue;
    }
    EdgeBoundaryTag forward;
    EdgeBoundaryTag backward;
    const bool isForward = pieceBetween(ta, tb, knots, forward);
    const bool isBackward = pieceBetween(tb, ta, knots, backward);
    if (isForward && isBackward)
    {
      throw InputError(std::string(where) + ": edge (" + std::to_string(a) + ", " +
        std::to_string(b) + ") is a piece in both directions (a curve with two pieces)");
    }
    if (isForward)
    {
      this->setEdgeBoundary(e, forward, a);
    }
    else if (isBackward)
    {
      this->setEdgeBoundary(e, backward, b);
    }
    else if (outside && ta.loop == tb.loop)
    {
      throw InputError(std::string(where) + ": boundary edge (" + std::to_string(a) + ", " +
        std::to_string(b) + ") joins two vertices of loop " + std::to_string(ta.loop) +
        " but is not a piece of any of its curves (knots not consecutive: curve " +
        std::to_string(ta.curve) + " knot " + std::to_string(ta.parameter) + " -> curve " +
        std::to_string(tb.curve) + " knot " + std::to_string(tb.parameter) + ")");
    }
  }
}

void CurvedMesh::clearFreeLists()
{
  this->FreeVertices.clear();
  this->FreeEdges.clear();
  this->FreeTriangles.clear();
  this->FreeLowWater = {};
}

void CurvedMesh::copyFrom(const CurvedMesh& other)
{
  if (&other == this)
  {
    return;
  }
  try
  {
    reserveWithRoom(this->Vertices, other.Vertices.size());
    reserveWithRoom(this->Edges, other.Edges.size());
    reserveWithRoom(this->Triangles, other.Triangles.size());
    *this = other; // a vector's copy assignment keeps its storage when that is large enough
  }
  catch (...)
  {
    this->clearKeepingStorage(); // not half a copy
    throw;
  }
}

// A mesh as a default-constructed one is, the vectors keeping their storage.
void CurvedMesh::clearKeepingStorage()
{
  this->Vertices.clear();
  this->Edges.clear();
  this->Triangles.clear();
  this->clearFreeLists();
  this->EdgeMap.clearFor(0);
  this->AliveVertices = 0;
  this->AliveEdges = 0;
  this->AliveTriangles = 0;
  this->ValidityOptions = SubdivisionOptions();
}

void CurvedMesh::renumberInto(const std::vector<VertexId>& vertices,
  const std::vector<TriangleId>& triangles, CurvedMesh& into, CompactionMaps& maps) const
{
  if (&into == this)
  {
    throw std::logic_error("CurvedMesh::renumberInto: `into` is the mesh itself");
  }
  into.clearKeepingStorage();
  try
  {
    this->renumberRecords(vertices, triangles, into, maps);
    into.tagEdgesFromVertexTags("CurvedMesh::renumberInto");
  }
  catch (...)
  {
    into.clearKeepingStorage();
    throw;
  }
  into.ValidityOptions = this->ValidityOptions;
}

// renumberInto's records before the boundary pass: what fromTriangles' vertex and
// triangle passes make of the same input, with the edges found through the triangles'
// own edge ids instead of looked up.
void CurvedMesh::renumberRecords(const std::vector<VertexId>& vertices,
  const std::vector<TriangleId>& triangles, CurvedMesh& into, CompactionMaps& maps) const
{
  const std::string where = "CurvedMesh::renumberInto: ";
  maps.vertices.assign(this->Vertices.size(), NoId);
  maps.edges.assign(this->Edges.size(), NoId);
  maps.triangles.assign(this->Triangles.size(), NoId);
  reserveWithRoom(into.Vertices, vertices.size());
  into.Vertices.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    const VertexId v = vertices[i];
    if (!this->isVertexAlive(v) || maps.vertices[v] != NoId)
    {
      throw InputError(where + "vertex " + std::to_string(v) + " is dead or listed twice");
    }
    maps.vertices[v] = static_cast<VertexId>(i);
    const MeshVertex& old = this->Vertices[v];
    MeshVertex& record = into.Vertices[i];
    record = MeshVertex();
    record.position = old.position;
    record.boundary = old.boundary.isBoundary() ? old.boundary : VertexBoundaryTag();
    record.corner = old.corner;
    record.alive = true;
  }

  reserveWithRoom(into.Triangles, triangles.size());
  into.Triangles.resize(triangles.size());
  reserveWithRoom(into.Edges, static_cast<std::size_t>(this->AliveEdges));
  into.EdgeMap.clearFor(static_cast<std::size_t>(this->AliveEdges));
  for (std::size_t j = 0; j < triangles.size(); ++j)
  {
    const TriangleId t = triangles[j];
    if (!this->isTriangleAlive(t) || maps.triangles[t] != NoId)
    {
      throw InputError(where + "triangle " + std::to_string(t) + " is dead or listed twice");
    }
    const TriangleId id = static_cast<TriangleId>(j);
    maps.triangles[t] = id;
    const MeshTriangle& old = this->Triangles[t];
    MeshTriangle& record = into.Triangles[j];
    record = MeshTriangle();
    record.objectId = old.objectId;
    record.alive = true;
    for (int i = 0; i < 3; ++i)
    {
      record.v[i] = maps.vertices[old.v[i]];
      if (record.v[i] == NoId)
      {
        throw InputError(where + "vertex " + std::to_string(old.v[i]) + " of triangle " +
          std::to_string(t) + " is not in the vertex list");
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      const EdgeId e = old.e[i];
      const VertexId a = old.v[i];
      const VertexId b = old.v[next3(i)];
      if (!this->isEdgeAlive(e) ||
        edgeKey(a, b) != edgeKey(this->Edges[e].vertices[0], this->Edges[e].vertices[1]))
      {
        throw InputError(where + "edge " + std::to_string(i) + " of triangle " +
          std::to_string(t) + " is dead or does not join its vertices");
      }
      if (maps.edges[e] == NoId)
      {
        maps.edges[e] = static_cast<EdgeId>(into.Edges.size());
        MeshEdge edge;
        edge.vertices = { { record.v[i], record.v[next3(i)] } };
        edge.controlPoint = this->Edges[e].controlPoint;
        edge.alive = true;
        into.Edges.push_back(edge);
        into.EdgeMap.assign(edgeKey(record.v[i], record.v[next3(i)]), maps.edges[e]);
      }
      record.e[i] = maps.edges[e];
      MeshEdge& edge = into.Edges[record.e[i]];
      TriangleId& side = edge.triangles[edge.vertices[0] == record.v[i] ? 0 : 1];
      if (side != NoId)
      {
        throw InputError(where + "edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is used twice in the same direction");
      }
      side = id;
    }
    for (const VertexId v : record.v)
    {
      into.Vertices[v].triangle = id;
    }
  }

  for (MeshTriangle& record : into.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const MeshEdge& edge = into.Edges[record.e[i]];
      record.n[i] = edge.vertices[0] == record.v[i] ? edge.triangles[1] : edge.triangles[0];
    }
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    if (into.Vertices[i].triangle == NoId)
    {
      throw InputError(where + "vertex " + std::to_string(vertices[i]) +
        " is not a vertex of the triangles listed");
    }
  }
  // Two edge records joining the same vertices share one key (an assign replaces): fewer
  // keys than edges (checked once here rather than by a lookup per edge).
  if (into.EdgeMap.size() != into.Edges.size())
  {
    throw InputError(where + "two edges join the same two vertices");
  }
  into.AliveVertices = static_cast<int>(into.Vertices.size());
  into.AliveEdges = static_cast<int>(into.Edges.size());
  into.AliveTriangles = static_cast<int>(into.Triangles.size());
}

CurvedMesh CurvedMesh::sideBySide(
  const std::vector<const CurvedMesh*>& parts, const std::vector<std::vector<int>>& loops)
{
  CurvedMesh mesh;
  sideBySide(parts, loops, mesh);
  return mesh;
}

void CurvedMesh::sideBySide(const std::vector<const CurvedMesh*>& parts,
  const std::vector<std::vector<int>>& loops, CurvedMesh& into, const ParallelFor& parallelFor)
{
  if (std::find(parts.begin(), parts.end(), &into) != parts.end())
  {
    throw std::logic_error("CurvedMesh::sideBySide: `into` is one of the parts");
  }
  try
  {
    into.fillSideBySide(parts, loops, parallelFor);
  }
  catch (...)
  {
    into.clearKeepingStorage();
    throw;
  }
}

// sideBySide's work: this mesh's records resized to the parts' (the old ones are all
// overwritten, so a mesh refilled every step constructs no records), then filled part by
// part, in parallel.
void CurvedMesh::fillSideBySide(const std::vector<const CurvedMesh*>& parts,
  const std::vector<std::vector<int>>& loops, const ParallelFor& parallelFor)
{
  const char* where = "CurvedMesh::sideBySide";
  if (parts.size() != loops.size())
  {
    throw InputError(std::string(where) + ": one loop map per part");
  }
  std::vector<std::array<std::size_t, 3>> offsets(parts.size() + 1, { 0, 0, 0 });
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const CurvedMesh& part = *parts[p];
    if (part.vertexCount() != part.vertexIdEnd() || part.edgeCount() != part.edgeIdEnd() ||
      part.triangleCount() != part.triangleIdEnd())
    {
      throw InputError(std::string(where) + ": a part has dead records (compact it first)");
    }
    offsets[p + 1] = { offsets[p][0] + part.Vertices.size(), offsets[p][1] + part.Edges.size(),
      offsets[p][2] + part.Triangles.size() };
  }
  const std::array<std::size_t, 3>& total = offsets.back();
  resizeForOverwrite(this->Vertices, total[0]);
  resizeForOverwrite(this->Edges, total[1]);
  resizeForOverwrite(this->Triangles, total[2]);
  this->clearFreeLists();
  this->EdgeMap.clearFor(total[1], total[0]); // the parts fill apart (EdgeTable.h)
  std::vector<std::string> errors(parts.size());
  forEachIndex(parallelFor, static_cast<int>(parts.size()),
    [&](int p)
    {
      try
      {
        this->copyPartInto(*parts[p], loops[p], offsets[p], static_cast<std::size_t>(p));
      }
      catch (const std::exception& error)
      {
        errors[p] = error.what(); // thrown below, the first part's first
      }
    });
  for (const std::string& error : errors)
  {
    if (!error.empty())
    {
      throw InputError(error);
    }
  }
  this->EdgeMap.addToSize(total[1]);
  this->AliveVertices = static_cast<int>(total[0]);
  this->AliveEdges = static_cast<int>(total[1]);
  this->AliveTriangles = static_cast<int>(total[2]);
  this->ValidityOptions = parts.empty() ? SubdivisionOptions() : parts.front()->ValidityOptions;
}

// Part p's records at `offsets` (its first vertex, edge and triangle in this mesh), its
// edges into the edge table (safely beside the other parts' copies: each writes its own
// records and edge keys).
void CurvedMesh::copyPartInto(const CurvedMesh& part, const std::vector<int>& loops,
  const std::array<std::size_t, 3>& offsets, std::size_t p)
{
  const auto vertexOffset = static_cast<VertexId>(offsets[0]);
  const auto edgeOffset = static_cast<EdgeId>(offsets[1]);
  const auto triangleOffset = static_cast<TriangleId>(offsets[2]);
  auto triangle = [triangleOffset](TriangleId t) { return t == NoId ? NoId : t + triangleOffset; };
  auto loop = [&](int l)
  {
    if (l < 0 || static_cast<std::size_t>(l) >= loops.size())
    {
      throw InputError("CurvedMesh::sideBySide: part " + std::to_string(p) + " has loop " +
        std::to_string(l) + ", which its loop map does not map");
    }
    return loops[l];
  };
  for (std::size_t k = 0; k < part.Vertices.size(); ++k)
  {
    MeshVertex record = part.Vertices[k];
    record.triangle = triangle(record.triangle);
    if (record.boundary.isBoundary())
    {
      record.boundary.loop = loop(record.boundary.loop);
    }
    this->Vertices[offsets[0] + k] = record;
  }
  for (std::size_t k = 0; k < part.Edges.size(); ++k)
  {
    MeshEdge record = part.Edges[k];
    for (int i = 0; i < 2; ++i)
    {
      record.vertices[i] += vertexOffset;
      record.triangles[i] = triangle(record.triangles[i]);
    }
    if (record.boundary.isTagged())
    {
      record.boundary.loop = loop(record.boundary.loop);
    }
    this->EdgeMap.insertDistinctConcurrently(
      edgeKey(record.vertices[0], record.vertices[1]), edgeOffset + static_cast<EdgeId>(k));
    this->Edges[offsets[1] + k] = record;
  }
  for (std::size_t k = 0; k < part.Triangles.size(); ++k)
  {
    MeshTriangle record = part.Triangles[k];
    for (int i = 0; i < 3; ++i)
    {
      record.v[i] += vertexOffset;
      record.e[i] += edgeOffset;
      record.n[i] = triangle(record.n[i]);
    }
    this->Triangles[offsets[2] + k] = record;
  }
}

VertexId CurvedMesh::addVertex(const Point2& p)
{
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::addVertex: NaN or infinite coordinate");
  }
  VertexId v;
  if (!this->FreeVertices.empty())
  {
    v = this->FreeVertices.back();
    this->FreeVertices.pop_back();
    this->FreeLowWater[0] = std::min(this->FreeLowWater[0], this->FreeVertices.size());
  }
  else
  {
    if (this->vertexIdEnd() == std::numeric_limits<std::int32_t>::max())
    {
      throw InputError("CurvedMesh::addVertex: too many vertices");
    }
    v = this->vertexIdEnd();
    this->Vertices.emplace_back();
  }
  MeshVertex& record = this->Vertices[v];
  record = MeshVertex();
  record.position = p;
  record.alive = true;
  ++this->AliveVertices;
  return v;
}

TriangleId CurvedMesh::addTriangle(VertexId a, VertexId b, VertexId c, int objectId)
{
  const std::array<VertexId, 3> v{ { a, b, c } };
  for (const VertexId id : v)
  {
    this->vertex(id);
  }
  if (a == b || b == c || c == a)
  {
    throw InputError("CurvedMesh::addTriangle: repeated vertex");
  }
  for (int i = 0; i < 3; ++i)
  {
    const EdgeId e = this->edgeBetween(v[i], v[next3(i)]);
    if (e != NoId)
    {
      const MeshEdge& record = this->Edges[e];
      if (record.triangles[record.vertices[0] == v[i] ? 0 : 1] != NoId)
      {
        throw InputError("CurvedMesh::addTriangle: edge (" + std::to_string(v[i]) + ", " +
          std::to_string(v[next3(i)]) + ") already has a triangle on that side");
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (this->edgeBetween(v[i], v[next3(i)]) == NoId)
    {
      this->newEdge(v[i], v[next3(i)],
        midpoint(this->Vertices[v[i]].position, this->Vertices[v[next3(i)]].position));
    }
  }
  const TriangleId t = this->newTriangle();
  this->linkTriangle(t, v, objectId);
  return t;
}

void CurvedMesh::removeTriangle(TriangleId t)
{
  this->removeTriangleKnowing(t, NoId);
}

void CurvedMesh::removeTrianglesAround(VertexId v)
{
  for (const TriangleId t : this->trianglesAround(v))
  {
    this->removeTriangleKnowing(t, v);
  }
  this->Vertices[v].triangle = NoId;
}

// removeTriangle; `leaving` (or NoId) is a vertex whose other triangles are all going, so
// that no search for one is needed.
void CurvedMesh::removeTriangleKnowing(TriangleId t, VertexId leaving)
{
  const MeshTriangle tri = this->triangle(t);
  for (int i = 0; i < 3; ++i)
  {
    const EdgeId e = tri.e[i];
    this->setEdgeSide(e, tri.v[i], NoId);
    if (tri.n[i] != NoId)
    {
      MeshTriangle& neighbour = this->Triangles[tri.n[i]];
      for (int j = 0; j < 3; ++j)
      {
        if (neighbour.e[j] == e)
        {
          neighbour.n[j] = NoId;
        }
      }
    }
  }
  this->Triangles[t] = MeshTriangle();
  this->FreeTriangles.push_back(t);
  --this->AliveTriangles;
  for (int i = 0; i < 3; ++i)
  {
    const MeshEdge& record = this->Edges[tri.e[i]];
    if (record.triangles[0] == NoId && record.triangles[1] == NoId)
    {
      this->deleteEdge(tri.e[i]);
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    MeshVertex& v = this->Vertices[tri.v[i]];
    if (v.triangle != t)
    {
      continue;
    }
    // A neighbour across one of the vertex's two edges, else (a bowtie, or the last
    // triangle) any triangle that still has it.
    v.triangle = NoId;
    for (const TriangleId candidate : { tri.n[i], tri.n[prev3(i)] })
    {
      if (candidate != NoId && this->Triangles[candidate].alive)
      {
        v.triangle = candidate;
        break;
      }
    }
    for (TriangleId s = 0; v.triangle == NoId && tri.v[i] != leaving && s < this->triangleIdEnd(); ++s)
    {
      const MeshTriangle& other = this->Triangles[s];
      if (other.alive && (other.v[0] == tri.v[i] || other.v[1] == tri.v[i] ||
                           other.v[2] == tri.v[i]))
      {
        v.triangle = s;
      }
    }
  }
}

void CurvedMesh::removeIsolatedVertex(VertexId v)
{
  if (this->vertex(v).triangle != NoId)
  {
    throw InputError("CurvedMesh::removeIsolatedVertex: vertex " + std::to_string(v) +
      " still has triangles");
  }
  this->Vertices[v] = MeshVertex();
  this->FreeVertices.push_back(v);
  --this->AliveVertices;
}

void CurvedMesh::setEdgeControlPoint(EdgeId e, const Point2& p)
{
  this->edge(e);
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::setEdgeControlPoint: NaN or infinite coordinate");
  }
  this->Edges[e].controlPoint = p;
}

void CurvedMesh::setVertexPosition(VertexId v, const Point2& p)
{
  this->vertex(v);
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::setVertexPosition: NaN or infinite coordinate");
  }
  this->Vertices[v].position = p;
}

void CurvedMesh::setEdgeBoundary(EdgeId e, const EdgeBoundaryTag& tag, VertexId start)
{
  this->edge(e);
  MeshEdge& record = this->Edges[e];
  if (start != record.vertices[0] && start != record.vertices[1])
  {
    throw InputError("CurvedMesh::setEdgeBoundary: start is not a vertex of the edge");
  }
  if (tag.loop < 0 || tag.curve < 0 || tag.piece < 0 || !std::isfinite(tag.startParameter) ||
    !std::isfinite(tag.endParameter))
  {
    throw InputError("CurvedMesh::setEdgeBoundary: the tag needs loop, curve, piece >= 0 "
                     "and finite parameters");
  }
  if (start == record.vertices[1])
  {
    std::swap(record.vertices[0], record.vertices[1]);
    std::swap(record.triangles[0], record.triangles[1]);
  }
  record.boundary = tag;
}

void CurvedMesh::clearEdgeBoundary(EdgeId e)
{
  this->edge(e);
  this->Edges[e].boundary = EdgeBoundaryTag();
}

void CurvedMesh::setConstraint(EdgeId e, bool constraint)
{
  this->edge(e);
  this->Edges[e].constraint = constraint;
}

void CurvedMesh::setVertexBoundary(VertexId v, const VertexBoundaryTag& tag)
{
  this->vertex(v);
  requireTag(tag, static_cast<std::size_t>(v));
  this->Vertices[v].boundary = tag;
}

void CurvedMesh::setCorner(VertexId v, bool corner)
{
  this->vertex(v);
  this->Vertices[v].corner = corner;
}

void CurvedMesh::setObjectId(TriangleId t, int objectId)
{
  this->triangle(t);
  this->Triangles[t].objectId = objectId;
}

CompactionMaps CurvedMesh::compact()
{
  CompactionMaps maps;
  maps.vertices.assign(this->Vertices.size(), NoId);
  maps.edges.assign(this->Edges.size(), NoId);
  maps.triangles.assign(this->Triangles.size(), NoId);
  RecordVector<MeshVertex> vertices;
  RecordVector<MeshEdge> edges;
  RecordVector<MeshTriangle> triangles;
  for (std::size_t i = 0; i < this->Vertices.size(); ++i)
  {
    if (this->Vertices[i].alive)
    {
      maps.vertices[i] = static_cast<VertexId>(vertices.size());
      vertices.push_back(this->Vertices[i]);
    }
  }
  for (std::size_t i = 0; i < this->Edges.size(); ++i)
  {
    if (this->Edges[i].alive)
    {
      maps.edges[i] = static_cast<EdgeId>(edges.size());
      edges.push_back(this->Edges[i]);
    }
  }
  for (std::size_t i = 0; i < this->Triangles.size(); ++i)
  {
    if (this->Triangles[i].alive)
    {
      maps.triangles[i] = static_cast<TriangleId>(triangles.size());
      triangles.push_back(this->Triangles[i]);
    }
  }
  auto mapTriangle = [&maps](TriangleId t) { return t == NoId ? NoId : maps.triangles[t]; };
  for (MeshVertex& v : vertices)
  {
    v.triangle = mapTriangle(v.triangle);
  }
  this->EdgeMap.clear();
  this->EdgeMap.reserve(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    MeshEdge& e = edges[i];
    for (int k = 0; k < 2; ++k)
    {
      e.vertices[k] = maps.vertices[e.vertices[k]];
      e.triangles[k] = mapTriangle(e.triangles[k]);
    }
    this->EdgeMap.assign(edgeKey(e.vertices[0], e.vertices[1]), static_cast<EdgeId>(i));
  }
  for (MeshTriangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      t.v[k] = maps.vertices[t.v[k]];
      t.e[k] = maps.edges[t.e[k]];
      t.n[k] = mapTriangle(t.n[k]);
    }
  }
  this->Vertices = std::move(vertices);
  this->Edges = std::move(edges);
  this->Triangles = std::move(triangles);
  this->FreeVertices.clear();
  this->FreeEdges.clear();
  this->FreeTriangles.clear();
  return maps;
}

// --- Boundary ----------------------------------------------------------------------------

int CurvedMesh::loopCount() const
{
  int count = 0;
  for (const MeshEdge& e : this->Edges)
  {
    if (e.alive && e.boundary.isTagged())
    {
      count = std::max(count, e.boundary.loop + 1);
    }
  }
  return count;
}

int CurvedMesh::curveCount(int loop) const
{
  int count = 0;
  for (const MeshEdge& e : this->Edges)
  {
    if (e.alive && e.boundary.loop == loop && loop >= 0)
    {
      count = std::max(count, e.boundary.curve + 1);
    }
  }
  return count;
}

void CurvedMesh::sortByPiece(std::vector<EdgeId>& edges) const
{
  std::sort(edges.begin(), edges.end(), [this](EdgeId a, EdgeId b)
    { return this->Edges[a].boundary.piece < this->Edges[b].boundary.piece; });
}

std::vector<EdgeId> CurvedMesh::boundaryEdges(int loop, int curve) const
{
  std::vector<EdgeId> edges;
  for (EdgeId e = 0; e < this->edgeIdEnd(); ++e)
  {
    const MeshEdge& record = this->Edges[e];
    if (record.alive && record.boundary.isTagged() && record.boundary.loop == loop &&
      record.boundary.curve == curve)
    {
      edges.push_back(e);
    }
  }
  if (edges.empty())
  {
    throw InputError("CurvedMesh::boundaryEdges: no edge of loop " + std::to_string(loop) +
      " curve " + std::to_string(curve));
  }
  this->sortByPiece(edges);
  return edges;
}

std::vector<EdgeId> CurvedMesh::boundaryEdgesThrough(VertexId v, int loop, int curve) const
{
  auto onCurve = [&](EdgeId e)
  {
    const EdgeBoundaryTag& tag = this->Edges[e].boundary;
    return tag.isTagged() && tag.loop == loop && tag.curve == curve;
  };
  // The piece of the curve with the given number that has its `end` (0 start, 1 end) at w.
  auto pieceAt = [&](VertexId w, int piece, int end)
  {
    for (const EdgeId e : this->edgesAround(w))
    {
      if (onCurve(e) && this->Edges[e].boundary.piece == piece && this->Edges[e].vertices[end] == w)
      {
        return e;
      }
    }
    return NoId;
  };
  const std::vector<EdgeId> around = this->edgesAround(v);
  const auto first = std::find_if(around.begin(), around.end(), onCurve);
  const EdgeId start = first == around.end() ? NoId : *first;
  if (start == NoId)
  {
    throw InputError("CurvedMesh::boundaryEdgesThrough: no edge at vertex " + std::to_string(v) +
      " is on curve " + std::to_string(curve) + " of loop " + std::to_string(loop));
  }
  // Piece numbers fall backwards and rise forwards, so both walks end, even on bad tags.
  std::vector<EdgeId> edges;
  for (EdgeId e = start; e != NoId;
       e = pieceAt(this->Edges[e].vertices[0], this->Edges[e].boundary.piece - 1, 1))
  {
    edges.push_back(e);
  }
  std::reverse(edges.begin(), edges.end());
  for (EdgeId e = pieceAt(this->Edges[start].vertices[1], this->Edges[start].boundary.piece + 1, 0);
       e != NoId; e = pieceAt(this->Edges[e].vertices[1], this->Edges[e].boundary.piece + 1, 0))
  {
    edges.push_back(e);
  }
  return edges;
}

CurvedMesh::CurveEdges CurvedMesh::allBoundaryEdges() const
{
  CurveEdges edges;
  for (EdgeId e = 0; e < this->edgeIdEnd(); ++e)
  {
    const MeshEdge& record = this->Edges[e];
    if (record.alive && record.boundary.isTagged())
    {
      const std::size_t loop = static_cast<std::size_t>(record.boundary.loop);
      const std::size_t curve = static_cast<std::size_t>(record.boundary.curve);
      if (edges.size() <= loop)
      {
        edges.resize(loop + 1);
      }
      if (edges[loop].size() <= curve)
      {
        edges[loop].resize(curve + 1);
      }
      edges[loop][curve].push_back(e);
    }
  }
  for (std::vector<std::vector<EdgeId>>& loop : edges)
  {
    for (std::vector<EdgeId>& curve : loop)
    {
      this->sortByPiece(curve);
    }
  }
  return edges;
}

QuadraticBSpline CurvedMesh::boundaryCurve(int loop, int curve) const
{
  return this->boundaryCurve(loop, curve, this->boundaryEdges(loop, curve));
}

QuadraticBSpline CurvedMesh::boundaryCurve(
  int loop, int curve, const std::vector<EdgeId>& edges) const
{
  if (edges.empty())
  {
    throw InputError("CurvedMesh::boundaryCurve: no edge of loop " + std::to_string(loop) +
      " curve " + std::to_string(curve));
  }
  const std::string name = "CurvedMesh::boundaryCurve(" + std::to_string(loop) + ", " +
    std::to_string(curve) + ")";
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    const MeshEdge& e = this->Edges[edges[k]];
    if (e.boundary.piece != static_cast<int>(k))
    {
      throw InputError(name + ": pieces are not numbered 0, 1, 2, ... (piece " +
        std::to_string(e.boundary.piece) + " at position " + std::to_string(k) + ")");
    }
    if (k + 1 < edges.size())
    {
      const MeshEdge& next = this->Edges[edges[k + 1]];
      if (e.vertices[1] != next.vertices[0] ||
        e.boundary.endParameter != next.boundary.startParameter)
      {
        throw InputError(name + ": piece " + std::to_string(k) +
          " does not end where the next one starts");
      }
    }
  }
  const MeshEdge& first = this->Edges[edges.front()];
  const MeshEdge& last = this->Edges[edges.back()];
  const VertexId start = first.vertices[0];
  const bool closed = last.vertices[1] == start && !this->Vertices[start].corner;
  PointList points;
  std::vector<double> knots;
  if (!closed)
  {
    points.push_back(this->Vertices[start].position);
  }
  for (const EdgeId e : edges)
  {
    points.push_back(this->Edges[e].controlPoint);
    knots.push_back(this->Edges[e].boundary.startParameter);
  }
  knots.push_back(last.boundary.endParameter);
  if (!closed)
  {
    points.push_back(this->Vertices[last.vertices[1]].position);
  }
  if (points.size() < 3)
  {
    throw InputError(name + ": fewer than 3 de Boor points");
  }
  return QuadraticBSpline(std::move(points), std::move(knots), closed);
}

BoundaryLoop CurvedMesh::boundaryLoop(int loop) const
{
  BoundaryLoop result;
  const int curves = this->curveCount(loop);
  for (int c = 0; c < curves; ++c)
  {
    result.curves.push_back(this->boundaryCurve(loop, c));
  }
  return result;
}

Boundary CurvedMesh::boundary() const
{
  const CurveEdges edges = this->allBoundaryEdges();
  Boundary result(edges.size());
  for (std::size_t l = 0; l < edges.size(); ++l)
  {
    for (std::size_t c = 0; c < edges[l].size(); ++c)
    {
      result[l].curves.push_back(
        this->boundaryCurve(static_cast<int>(l), static_cast<int>(c), edges[l][c]));
    }
  }
  return result;
}

// --- Operations --------------------------------------------------------------------------

Refusal CurvedMesh::certifyAll(
  const std::vector<QuadraticTriangle>& triangles, std::string& why) const
{
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    const QuadraticTriangle& q = triangles[i];
    if (orient2d(q[0], q[1], q[2]) != Sign::Positive)
    {
      why = "new triangle " + std::to_string(i) + " is not counter-clockwise";
      return Refusal::InvalidElement;
    }
    if (bezmesh::isCertifiedValid(q, this->ValidityOptions))
    {
      continue; // the common case, decided without the certificate
    }
    const ValidityCertificate certificate = certifyValidity(q, this->ValidityOptions);
    if (certificate.validity == Validity::Invalid)
    {
      why = "new triangle " + std::to_string(i) + " has det J <= 0";
      return Refusal::InvalidElement;
    }
    if (certificate.validity == Validity::Undecided)
    {
      why = "new triangle " + std::to_string(i) + " is not certified within the budget";
      return Refusal::UndecidedElement;
    }
  }
  return Refusal::None;
}

FlipResult CurvedMesh::decideFlip(
  EdgeId e, FlipPolicy policy, QuadraticTriangle* first, QuadraticTriangle* second) const
{
  FlipResult result;
  const MeshEdge& record = this->edge(e);
  auto refuse = [&result](Refusal refusal, const std::string& why)
  {
    result.refusal = refusal;
    result.status = refusedStatus(refusal, "CurvedMesh::flipEdge: " + why);
    return result;
  };
  if (this->isConstraint(e))
  {
    return refuse(Refusal::Constraint, "edge is a boundary or constraint edge");
  }
  // e = (a, c); left triangle (a, c, d), right triangle (c, a, b); quad (a, b, c, d).
  const VertexId a = record.vertices[0];
  const VertexId c = record.vertices[1];
  const TriangleId left = record.triangles[0];
  const TriangleId right = record.triangles[1];
  const VertexId d = this->oppositeVertex(left, this->edgeSlot(left, e));
  const VertexId b = this->oppositeVertex(right, this->edgeSlot(right, e));
  const Point2& pa = this->Vertices[a].position;
  const Point2& pb = this->Vertices[b].position;
  const Point2& pc = this->Vertices[c].position;
  const Point2& pd = this->Vertices[d].position;
  if (orient2d(pa, pb, pd) != Sign::Positive || orient2d(pb, pc, pd) != Sign::Positive)
  {
    return refuse(Refusal::NotConvex, "the quadrilateral is not strictly convex");
  }
  const Point2 control =
    policy == FlipPolicy::KeepControlPoint ? record.controlPoint : midpoint(pb, pd);
  const Point2& ab = this->Edges[this->edgeBetween(a, b)].controlPoint;
  const Point2& bc = this->Edges[this->edgeBetween(b, c)].controlPoint;
  const Point2& cd = this->Edges[this->edgeBetween(c, d)].controlPoint;
  const Point2& da = this->Edges[this->edgeBetween(d, a)].controlPoint;
  std::vector<QuadraticTriangle> created{ makeTriangle(pa, pb, pd, ab, control, da),
    makeTriangle(pb, pc, pd, bc, cd, control) };
  std::string why;
  const Refusal refusal = this->certifyAll(created, why);
  if (refusal != Refusal::None)
  {
    return refuse(refusal, why);
  }
  if (first)
  {
    *first = created[0];
  }
  if (second)
  {
    *second = created[1];
  }
  return result;
}

FlipResult CurvedMesh::canFlip(EdgeId e, FlipPolicy policy) const
{
  return this->decideFlip(e, policy, nullptr, nullptr);
}

FlipResult CurvedMesh::flipEdge(EdgeId e, FlipPolicy policy)
{
  QuadraticTriangle first;
  QuadraticTriangle second;
  FlipResult result = this->decideFlip(e, policy, &first, &second);
  if (!result.done())
  {
    return result;
  }
  MeshEdge& record = this->Edges[e];
  const VertexId a = record.vertices[0];
  const VertexId c = record.vertices[1];
  const TriangleId left = record.triangles[0];
  const TriangleId right = record.triangles[1];
  const VertexId d = this->oppositeVertex(left, this->edgeSlot(left, e));
  const VertexId b = this->oppositeVertex(right, this->edgeSlot(right, e));
  const int objectLeft = this->Triangles[left].objectId;
  const int objectRight = this->Triangles[right].objectId;

  this->EdgeMap.erase(edgeKey(a, c));
  record.vertices = { { b, d } };
  record.triangles = { { NoId, NoId } };
  record.controlPoint = first[4];
  this->EdgeMap.assign(edgeKey(b, d), e);
  // Two triangles of one edge have the same object unless the edge is an interface, which is
  // a tagged constraint and never flipped.
  this->linkTriangle(left, { { a, b, d } }, objectLeft);
  this->linkTriangle(right, { { b, c, d } }, objectRight);
  result.edge = e;
  result.triangles = { { left, right } };
  return result;
}

void CurvedMesh::dropEdgeKey(EdgeId e)
{
  const MeshEdge& now = this->Edges[e];
  if (now.alive)
  {
    this->EdgeMap.erase(edgeKey(now.vertices[0], now.vertices[1]));
  }
}

void CurvedMesh::restoreRecords(const SavedRecords& saved)
{
  // Flips change edges' ends, so their keys go first and come back with the old ends.
  for (const auto& entry : saved.edges)
  {
    this->dropEdgeKey(entry.first);
  }
  for (const auto& entry : saved.edges)
  {
    this->Edges[entry.first] = entry.second;
    if (entry.second.alive)
    {
      const MeshEdge& saved = entry.second;
      this->EdgeMap.assign(edgeKey(saved.vertices[0], saved.vertices[1]), entry.first);
    }
  }
  for (const auto& entry : saved.triangles)
  {
    this->Triangles[entry.first] = entry.second;
  }
  for (const auto& entry : saved.vertices)
  {
    this->Vertices[entry.first] = entry.second;
  }
}

CurvedMesh::Checkpoint CurvedMesh::checkpoint(const std::vector<VertexId>& vertices,
  const std::vector<EdgeId>& edges, const std::vector<TriangleId>& triangles)
{
  Checkpoint point;
  for (const VertexId v : std::set<VertexId>(vertices.begin(), vertices.end()))
  {
    point.records.vertices.emplace_back(v, this->Vertices[v]);
  }
  for (const EdgeId e : std::set<EdgeId>(edges.begin(), edges.end()))
  {
    point.records.edges.emplace_back(e, this->Edges[e]);
  }
  for (const TriangleId t : std::set<TriangleId>(triangles.begin(), triangles.end()))
  {
    point.records.triangles.emplace_back(t, this->Triangles[t]);
  }
  point.ends = { { this->Vertices.size(), this->Edges.size(), this->Triangles.size() } };
  point.freeSizes = { { this->FreeVertices.size(), this->FreeEdges.size(), this->FreeTriangles.size() } };
  point.alive = { { this->AliveVertices, this->AliveEdges, this->AliveTriangles } };
  this->FreeLowWater = point.freeSizes;
  return point;
}

CurvedMesh::Checkpoint CurvedMesh::checkpointStar(VertexId v,
  const std::vector<VertexId>& moreVertices, const std::vector<EdgeId>& moreEdges)
{
  std::vector<TriangleId> triangles = this->trianglesAround(v);
  std::vector<VertexId> vertices = moreVertices;
  std::vector<EdgeId> edges = moreEdges;
  for (std::size_t k = 0, star = triangles.size(); k < star; ++k)
  {
    const MeshTriangle& record = this->Triangles[triangles[k]];
    vertices.insert(vertices.end(), record.v.begin(), record.v.end());
    for (const TriangleId n : record.n)
    {
      if (n != NoId)
      {
        triangles.push_back(n);
      }
    }
  }
  for (const TriangleId t : triangles)
  {
    const MeshTriangle& record = this->Triangles[t];
    edges.insert(edges.end(), record.e.begin(), record.e.end());
  }
  return this->checkpoint(vertices, edges, triangles);
}

void CurvedMesh::rollBack(const Checkpoint& point)
{
  for (int k = 0; k < 3; ++k)
  {
    if (this->FreeLowWater[k] < point.freeSizes[k])
    {
      throw std::logic_error("CurvedMesh::rollBack: the operation took records it had not freed");
    }
  }
  // Keys of edges the operation appended go here, those of the saved edges in
  // restoreRecords, which puts the saved ones back.
  for (std::size_t e = point.ends[1]; e < this->Edges.size(); ++e)
  {
    this->dropEdgeKey(static_cast<EdgeId>(e));
  }
  this->Vertices.resize(point.ends[0]);
  this->Edges.resize(point.ends[1]);
  this->Triangles.resize(point.ends[2]);
  this->FreeVertices.resize(point.freeSizes[0]);
  this->FreeEdges.resize(point.freeSizes[1]);
  this->FreeTriangles.resize(point.freeSizes[2]);
  this->restoreRecords(point.records);
  this->AliveVertices = point.alive[0];
  this->AliveEdges = point.alive[1];
  this->AliveTriangles = point.alive[2];
}

InsertResult CurvedMesh::insertInTriangle(TriangleId t, const Point2& p)
{
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::insertInTriangle: NaN or infinite point");
  }
  const QuadraticTriangle q = this->bezierTriangle(t);
  const InversionResult inversion = invert(toBezierTriangle(q), p);
  InsertResult result;
  result.coords = inversion.coords;
  if (!inversion.status.isOk())
  {
    result.refusal = Refusal::NotConverged;
    result.status = refusedStatus(result.refusal,
      "CurvedMesh::insertInTriangle: " + inversion.status.message());
    return result;
  }
  return this->insertAtCoordinatesImpl(t, inversion.coords, &p);
}

InsertResult CurvedMesh::insertAtCoordinates(TriangleId t, const Barycentric& coords)
{
  this->triangle(t);
  if (!std::isfinite(coords.u) || !std::isfinite(coords.v) || !std::isfinite(coords.w))
  {
    throw InputError("CurvedMesh::insertAtCoordinates: non-finite coordinates");
  }
  return this->insertAtCoordinatesImpl(t, coords, nullptr);
}

InsertResult CurvedMesh::insertAtCoordinatesImpl(
  TriangleId t, const Barycentric& coords, const Point2* exact)
{
  InsertResult result;
  result.coords = coords;
  auto refuse = [&result](Refusal refusal, const std::string& why)
  {
    result.refusal = refusal;
    result.status = refusedStatus(refusal, "CurvedMesh::insertInTriangle: " + why);
    return result;
  };
  // Within 1e-12 of an edge in parameter space (unit legs) counts as on it: such a split
  // would leave a sliver of relative width 1e-12; splitEdge is the operation for it.
  constexpr double onEdge = 1e-12;
  const double smallest = std::min({ coords.u, coords.v, coords.w });
  if (smallest < -onEdge)
  {
    return refuse(Refusal::Outside, "the point is outside the curved triangle");
  }
  if (smallest <= onEdge)
  {
    return refuse(Refusal::OnEdge, "the point is on an edge or vertex (use splitEdge)");
  }
  const QuadraticTriangle q = this->bezierTriangle(t);
  const auto parts = toBezierTriangle(q).splitAt(coords);
  std::array<QuadraticTriangle, 3> sub;
  for (int i = 0; i < 3; ++i)
  {
    sub[i] = toQuadraticTriangle(parts[i]);
  }
  // The new vertex: p itself when given (the geometry then moves by the inversion residual,
  // rounding level), else the split point.
  const Point2 p = exact ? *exact : sub[0][0];
  const bool straight = isStraight(q[0], q[3], q[1]) && isStraight(q[1], q[4], q[2]) &&
    isStraight(q[2], q[5], q[0]);
  // New edges p-v0, p-v1, p-v2 (one control point each, shared by two sub-triangles).
  Point2 toV0 = sub[1][3];
  Point2 toV1 = sub[0][3];
  Point2 toV2 = sub[0][5];
  if (straight)
  {
    toV0 = midpoint(q[0], p);
    toV1 = midpoint(q[1], p);
    toV2 = midpoint(q[2], p);
  }
  std::vector<QuadraticTriangle> created{ makeTriangle(p, q[1], q[2], toV1, q[4], toV2),
    makeTriangle(q[0], p, q[2], toV0, toV2, q[5]),
    makeTriangle(q[0], q[1], p, q[3], toV1, toV0) };
  std::string why;
  const Refusal refusal = this->certifyAll(created, why);
  if (refusal != Refusal::None)
  {
    return refuse(refusal, why);
  }
  const MeshTriangle old = this->Triangles[t];
  const VertexId v = this->addVertex(p);
  this->newEdge(v, old.v[0], toV0);
  this->newEdge(v, old.v[1], toV1);
  this->newEdge(v, old.v[2], toV2);
  const TriangleId t1 = this->newTriangle();
  const TriangleId t2 = this->newTriangle();
  this->linkTriangle(t, { { v, old.v[1], old.v[2] } }, old.objectId);
  this->linkTriangle(t1, { { old.v[0], v, old.v[2] } }, old.objectId);
  this->linkTriangle(t2, { { old.v[0], old.v[1], v } }, old.objectId);
  result.vertex = v;
  result.position = p;
  result.triangles = { { t, t1, t2 } };
  return result;
}

SplitEdgeResult CurvedMesh::splitEdge(EdgeId e, double s)
{
  this->edge(e);
  if (!(s > 0.0 && s < 1.0))
  {
    throw InputError("CurvedMesh::splitEdge: s must lie in (0, 1)");
  }
  return this->splitEdgeImpl(e, s, nullptr);
}

SplitEdgeResult CurvedMesh::splitEdgeAtPoint(EdgeId e, const Point2& p)
{
  const MeshEdge& record = this->edge(e);
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::splitEdgeAtPoint: NaN or infinite point");
  }
  const Point2& a = this->Vertices[record.vertices[0]].position;
  const Point2& b = this->Vertices[record.vertices[1]].position;
  const BezierCurve curve = this->edgeCurve(e);
  // Nearest point: Newton on f(s) = (C(s) - p) . C'(s), from the chord's projection.
  double s = (p - a).dot(b - a) / (b - a).squaredNorm();
  const bool straight = isStraight(a, record.controlPoint, b);
  if (!straight)
  {
    for (int iteration = 0; iteration < 30; ++iteration)
    {
      const Point2 d = curve.evaluate(s) - p;
      const Point2 d1 = curve.derivativeAt(s);
      const Point2 d2 = 2.0 * (a - 2.0 * record.controlPoint + b);
      const double f = d.dot(d1);
      const double df = d1.squaredNorm() + d.dot(d2);
      if (!(df > 0.0))
      {
        break;
      }
      const double step = f / df;
      s = std::min(1.0, std::max(0.0, s - step));
      if (std::abs(step) < 1e-15)
      {
        break;
      }
    }
  }
  if (!(s > 0.0 && s < 1.0))
  {
    SplitEdgeResult result;
    result.refusal = Refusal::Degenerate;
    result.status = refusedStatus(result.refusal,
      "CurvedMesh::splitEdgeAtPoint: the nearest point of the edge is one of its ends");
    return result;
  }
  const bool onChord = straight && orient2d(a, b, p) == Sign::Zero;
  return this->splitEdgeImpl(e, s, onChord ? &p : nullptr);
}

SplitEdgeResult CurvedMesh::splitEdgeImpl(EdgeId e, double s, const Point2* exact)
{
  const MeshEdge record = this->Edges[e];
  SplitEdgeResult result;
  auto refuse = [&result](Refusal refusal, const std::string& why)
  {
    result.refusal = refusal;
    result.status = refusedStatus(refusal, "CurvedMesh::splitEdge: " + why);
    return result;
  };
  const VertexId a = record.vertices[0];
  const VertexId b = record.vertices[1];
  const Point2& pa = this->Vertices[a].position;
  const Point2& pb = this->Vertices[b].position;
  const auto halves = this->edgeCurve(e).split(s);
  const Point2 m = exact ? *exact : halves.first.endPoint();
  Point2 toA = halves.first.controlPoint(1);
  Point2 toB = halves.second.controlPoint(1);
  if (isStraight(pa, record.controlPoint, pb))
  {
    toA = midpoint(pa, m);
    toB = midpoint(m, pb);
  }
  if (m == pa || m == pb)
  {
    return refuse(Refusal::Degenerate, "the split point coincides with an end");
  }
  double knot = std::numeric_limits<double>::quiet_NaN();
  if (record.boundary.isTagged())
  {
    const double u0 = record.boundary.startParameter;
    const double u1 = record.boundary.endParameter;
    knot = u0 + s * (u1 - u0);
    if (!(knot > u0 && knot < u1))
    {
      return refuse(Refusal::Degenerate, "the new knot coincides with an end knot");
    }
  }

  // Each side triangle, written from the edge: (x, y, opposite) with x -> y its direction of
  // the edge; splitting at (1 - r, r, 0) keeps the sub-triangles (m, y, o) and (x, m, o).
  struct Side
  {
    TriangleId t = NoId;
    VertexId x = NoId, y = NoId, o = NoId;
    QuadraticTriangle first, second; // (x, m, o), (m, y, o)
  };
  std::array<Side, 2> sides;
  std::vector<QuadraticTriangle> created;
  for (int k = 0; k < 2; ++k)
  {
    Side& side = sides[k];
    side.t = record.triangles[k];
    if (side.t == NoId)
    {
      continue;
    }
    const int slot = this->edgeSlot(side.t, e);
    const MeshTriangle& tri = this->Triangles[side.t];
    side.x = tri.v[slot];
    side.y = tri.v[next3(slot)];
    side.o = tri.v[prev3(slot)];
    const QuadraticTriangle q = this->bezierTriangle(side.t);
    // Rotate q so that the edge is slot 0.
    const QuadraticTriangle r = makeTriangle(q[slot], q[next3(slot)], q[prev3(slot)],
      q[3 + slot], q[3 + next3(slot)], q[3 + prev3(slot)]);
    const double along = side.x == a ? s : 1.0 - s;
    Barycentric at;
    at.u = 1.0 - along;
    at.v = along;
    at.w = 0.0;
    const auto parts = toBezierTriangle(r).splitAt(at);
    const QuadraticTriangle sub0 = toQuadraticTriangle(parts[0]); // (m, y, o)
    Point2 toO = sub0[5];
    if (isStraight(r[0], r[3], r[1]) && isStraight(r[1], r[4], r[2]) &&
      isStraight(r[2], r[5], r[0]))
    {
      toO = midpoint(m, r[2]);
    }
    const Point2& toX = side.x == a ? toA : toB;
    const Point2& toY = side.x == a ? toB : toA;
    side.first = makeTriangle(r[0], m, r[2], toX, toO, r[5]);
    side.second = makeTriangle(m, r[1], r[2], toY, r[4], toO);
    created.push_back(side.first);
    created.push_back(side.second);
  }
  std::string why;
  const Refusal refusal = this->certifyAll(created, why);
  if (refusal != Refusal::None)
  {
    return refuse(refusal, why);
  }

  const VertexId v = this->addVertex(m);
  // The edge keeps its id as the half (a, m); a tag keeps its direction on both halves.
  this->EdgeMap.erase(edgeKey(a, b));
  this->Edges[e].vertices = { { a, v } };
  this->Edges[e].triangles = { { NoId, NoId } };
  this->Edges[e].controlPoint = toA;
  this->EdgeMap.assign(edgeKey(a, v), e);
  const EdgeId second = this->newEdge(v, b, toB);
  this->Edges[second].constraint = record.constraint;
  if (record.boundary.isTagged())
  {
    this->Edges[e].boundary.endParameter = knot;
    EdgeBoundaryTag tag = record.boundary;
    tag.piece = record.boundary.piece + 1;
    tag.startParameter = knot;
    this->Edges[second].boundary = tag;
    VertexBoundaryTag vertexTag;
    vertexTag.loop = tag.loop;
    vertexTag.curve = tag.curve;
    vertexTag.parameter = knot;
    this->Vertices[v].boundary = vertexTag;
  }
  result.vertex = v;
  result.halves = { { e, second } };
  for (int k = 0; k < 2; ++k)
  {
    const Side& side = sides[k];
    if (side.t == NoId)
    {
      continue;
    }
    this->newEdge(v, side.o, side.first[4]);
  }
  for (int k = 0; k < 2; ++k)
  {
    const Side& side = sides[k];
    if (side.t == NoId)
    {
      continue;
    }
    const int object = this->Triangles[side.t].objectId;
    const TriangleId extra = this->newTriangle();
    this->linkTriangle(side.t, { { side.x, v, side.o } }, object);
    this->linkTriangle(extra, { { v, side.y, side.o } }, object);
    result.triangles[2 * k] = side.t;
    result.triangles[2 * k + 1] = extra;
  }
  if (record.boundary.isTagged())
  {
    this->renumberPiecesFrom(second);
  }
  return result;
}

// After a split, the pieces following `e` in its curve move up by one: walk along the
// curve from e's end until it ends, wraps to piece 0, or meets a corner.
void CurvedMesh::renumberPiecesFrom(EdgeId e)
{
  const EdgeBoundaryTag tag = this->Edges[e].boundary;
  int piece = tag.piece;
  EdgeId current = e;
  for (int step = 0; step < this->AliveEdges; ++step)
  {
    const VertexId end = this->Edges[current].vertices[1];
    EdgeId following = NoId;
    for (const EdgeId candidate : this->edgesAround(end))
    {
      const MeshEdge& c = this->Edges[candidate];
      if (candidate != current && c.boundary.isTagged() && c.boundary.loop == tag.loop &&
        c.boundary.curve == tag.curve && c.vertices[0] == end)
      {
        following = candidate;
      }
    }
    if (following == NoId || this->Edges[following].boundary.piece < piece)
    {
      return;
    }
    ++piece;
    this->Edges[following].boundary.piece = piece;
    current = following;
  }
}

MoveResult CurvedMesh::moveEdgeControlPoint(EdgeId e, const Point2& p)
{
  const MeshEdge& record = this->edge(e);
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::moveEdgeControlPoint: NaN or infinite coordinate");
  }
  std::vector<QuadraticTriangle> created;
  for (const TriangleId t : record.triangles)
  {
    if (t != NoId)
    {
      QuadraticTriangle q = this->bezierTriangle(t);
      q[3 + this->edgeSlot(t, e)] = p;
      created.push_back(q);
    }
  }
  MoveResult result;
  std::string why;
  result.refusal = this->certifyAll(created, why);
  if (!result.done())
  {
    result.status = refusedStatus(result.refusal, "CurvedMesh::moveEdgeControlPoint: " + why);
    return result;
  }
  this->Edges[e].controlPoint = p;
  return result;
}

MoveResult CurvedMesh::moveVertex(VertexId v, const Point2& p)
{
  this->vertex(v);
  if (!isFinite(p))
  {
    throw InputError("CurvedMesh::moveVertex: NaN or infinite coordinate");
  }
  std::vector<QuadraticTriangle> created;
  for (const TriangleId t : this->trianglesAround(v))
  {
    QuadraticTriangle q = this->bezierTriangle(t);
    q[this->vertexSlot(t, v)] = p;
    created.push_back(q);
  }
  MoveResult result;
  std::string why;
  result.refusal = this->certifyAll(created, why);
  if (!result.done())
  {
    result.status = refusedStatus(result.refusal, "CurvedMesh::moveVertex: " + why);
    return result;
  }
  this->Vertices[v].position = p;
  return result;
}

bool CurvedMesh::isLocallyDelaunay(EdgeId e) const
{
  if (this->isConstraint(e))
  {
    return true;
  }
  const MeshEdge& record = this->Edges[e];
  const TriangleId left = record.triangles[0];
  const TriangleId right = record.triangles[1];
  const VertexId d = this->oppositeVertex(left, this->edgeSlot(left, e));
  const VertexId b = this->oppositeVertex(right, this->edgeSlot(right, e));
  return incircle(this->Vertices[record.vertices[0]].position,
           this->Vertices[record.vertices[1]].position, this->Vertices[d].position,
           this->Vertices[b].position) != Sign::Positive;
}

DelaunayResult CurvedMesh::restoreDelaunay(const DelaunayOptions& options)
{
  if (options.maxFlips < 0)
  {
    throw InputError("CurvedMesh::restoreDelaunay: maxFlips must be >= 0");
  }
  DelaunayResult result;
  std::vector<EdgeId> stack;
  if (options.seeds.empty())
  {
    stack = this->edgeIds();
  }
  else
  {
    for (const EdgeId e : options.seeds)
    {
      this->edge(e);
      stack.push_back(e);
    }
  }
  IdMarks queued(this->Edges.size(), options.seeds.empty());
  for (const EdgeId e : stack)
  {
    queued.mark(e);
  }
  const FlipPolicy other = options.policy == FlipPolicy::Straighten
    ? FlipPolicy::KeepControlPoint
    : FlipPolicy::Straighten;
  // Termination: every flip of a failing edge lowers the lifted (paraboloid) triangulation,
  // so no flip sequence repeats; skipped flips change nothing. The budget bounds the work.
  while (!stack.empty())
  {
    const EdgeId e = stack.back();
    stack.pop_back();
    queued.unmark(e);
    if (!this->isEdgeAlive(e) || this->isLocallyDelaunay(e))
    {
      continue;
    }
    if (result.flips >= options.maxFlips)
    {
      result.status = Status::error(StatusCode::BudgetExhausted,
        "CurvedMesh::restoreDelaunay: flip budget of " + std::to_string(options.maxFlips) +
          " reached");
      return result;
    }
    FlipResult flip = this->flipEdge(e, options.policy);
    if (flip.refusal == Refusal::InvalidElement || flip.refusal == Refusal::UndecidedElement)
    {
      flip = this->flipEdge(e, other);
    }
    if (!flip.done())
    {
      if (flip.refusal == Refusal::NotConvex)
      {
        ++result.skippedNotConvex;
      }
      else
      {
        ++result.skippedInvalid;
      }
      continue;
    }
    ++result.flips;
    for (const TriangleId t : flip.triangles)
    {
      for (const EdgeId outer : this->Triangles[t].e)
      {
        if (outer == e)
        {
          continue;
        }
        if (!queued.has(outer))
        {
          queued.mark(outer);
          stack.push_back(outer);
        }
      }
    }
  }
  return result;
}

// --- Checks ------------------------------------------------------------------------------

bool CurvedMesh::isValid(bool verbose, std::ostream* out) const
{
  const MeshCheckReport report = this->check();
  if (verbose && !report.valid)
  {
    std::ostream& stream = out ? *out : std::cerr;
    stream << "CurvedMesh::isValid: " << report.topologyErrors << " topology errors, "
           << report.invalidTriangles << " invalid and " << report.undecidedTriangles
           << " undecided triangles, " << report.boundaryErrors << " boundary errors, "
           << report.nonDelaunayEdges << " non-Delaunay edges\n";
    for (const std::string& message : report.messages)
    {
      stream << "  " << message << "\n";
    }
  }
  return report.valid;
}

MeshCheckReport CurvedMesh::check(const MeshCheckOptions& options) const
{
  MeshCheckReport report;
  if (options.checkTopology)
  {
    this->checkTopology(report);
  }
  if (report.topologyErrors > 0)
  {
    // The other checks walk the adjacency; they would only repeat its errors.
    return report;
  }
  if (options.checkValidity)
  {
    for (TriangleId t = 0; t < this->triangleIdEnd(); ++t)
    {
      if (!this->Triangles[t].alive)
      {
        continue;
      }
      const ValidityBound certificate = this->certifiedLowerBound(t);
      report.minJacobianLowerBound = std::min(report.minJacobianLowerBound, certificate.lowerBound);
      if (certificate.validity == Validity::Invalid)
      {
        ++report.invalidTriangles;
        addMessage(report, "validity: triangle " + std::to_string(t) +
            " is invalid (det J lower bound " + std::to_string(certificate.lowerBound) + ")");
      }
      else if (certificate.validity == Validity::Undecided)
      {
        ++report.undecidedTriangles;
        addMessage(report, "validity: triangle " + std::to_string(t) + " is not certified");
      }
    }
  }
  if (options.checkBoundary)
  {
    this->checkBoundary(options.boundaryTolerance, report);
  }
  if (options.checkDelaunay)
  {
    for (EdgeId e = 0; e < this->edgeIdEnd(); ++e)
    {
      if (!this->Edges[e].alive || this->isLocallyDelaunay(e))
      {
        continue;
      }
      if (this->canFlip(e, FlipPolicy::Straighten).done() ||
        this->canFlip(e, FlipPolicy::KeepControlPoint).done())
      {
        ++report.nonDelaunayEdges;
        addMessage(report, "delaunay: edge " + std::to_string(e) +
            " fails the incircle test and could be flipped");
      }
    }
  }
  return report;
}

void CurvedMesh::checkTopology(MeshCheckReport& report) const
{
  auto topology = [&report](const std::string& message)
  {
    ++report.topologyErrors;
    addMessage(report, "topology: " + message);
  };
  auto name = [](const char* kind, std::int32_t id)
  { return std::string(kind) + " " + std::to_string(id); };
  std::vector<int> incidence(this->Vertices.size(), 0);
  int alive = 0;
  for (TriangleId t = 0; t < this->triangleIdEnd(); ++t)
  {
    const MeshTriangle& tri = this->Triangles[t];
    if (!tri.alive)
    {
      continue;
    }
    ++alive;
    bool recordsAlive = true;
    for (int i = 0; i < 3; ++i)
    {
      if (!this->isVertexAlive(tri.v[i]) || !this->isEdgeAlive(tri.e[i]))
      {
        topology(name("triangle", t) + " has a dead vertex or edge");
        recordsAlive = false;
      }
    }
    if (!recordsAlive)
    {
      continue;
    }
    if (tri.v[0] == tri.v[1] || tri.v[1] == tri.v[2] || tri.v[2] == tri.v[0])
    {
      topology(name("triangle", t) + " repeats a vertex");
      continue;
    }
    for (int i = 0; i < 3; ++i)
    {
      ++incidence[tri.v[i]];
      const MeshEdge& e = this->Edges[tri.e[i]];
      const VertexId from = tri.v[i];
      const VertexId to = tri.v[next3(i)];
      int side = -1;
      if (e.vertices[0] == from && e.vertices[1] == to)
      {
        side = 0;
      }
      else if (e.vertices[0] == to && e.vertices[1] == from)
      {
        side = 1;
      }
      if (side < 0)
      {
        topology(name("triangle", t) + " slot " + std::to_string(i) + ": " +
          name("edge", tri.e[i]) + " does not join its vertices");
        continue;
      }
      if (e.triangles[side] != t)
      {
        topology(name("edge", tri.e[i]) + " does not name " + name("triangle", t) +
          " on its side");
      }
      const TriangleId other = e.triangles[1 - side];
      if (tri.n[i] != other)
      {
        topology(name("triangle", t) + " slot " + std::to_string(i) +
          ": neighbour differs from the edge's other side");
      }
      if (tri.n[i] != NoId)
      {
        if (!this->isTriangleAlive(tri.n[i]))
        {
          topology(name("triangle", t) + " has a dead neighbour");
        }
        else
        {
          const MeshTriangle& n = this->Triangles[tri.n[i]];
          bool symmetric = false;
          for (int j = 0; j < 3; ++j)
          {
            symmetric = symmetric || (n.e[j] == tri.e[i] && n.n[j] == t);
          }
          if (!symmetric)
          {
            topology(name("triangle", t) + " and its neighbour across " +
              name("edge", tri.e[i]) + " are not symmetric");
          }
        }
      }
    }
    if (orient2d(this->Vertices[tri.v[0]].position, this->Vertices[tri.v[1]].position,
          this->Vertices[tri.v[2]].position) != Sign::Positive)
    {
      topology(name("triangle", t) + " is not counter-clockwise");
    }
  }
  if (alive != this->AliveTriangles)
  {
    topology("triangle count differs from the alive records");
  }
  int aliveEdges = 0;
  for (EdgeId e = 0; e < this->edgeIdEnd(); ++e)
  {
    const MeshEdge& record = this->Edges[e];
    if (!record.alive)
    {
      continue;
    }
    ++aliveEdges;
    if (this->edgeBetween(record.vertices[0], record.vertices[1]) != e)
    {
      topology(name("edge", e) + " is not in the edge map");
    }
    if (record.triangles[0] == NoId && record.triangles[1] == NoId)
    {
      topology(name("edge", e) + " has no triangle");
    }
    for (int k = 0; k < 2; ++k)
    {
      const TriangleId t = record.triangles[k];
      if (t != NoId && (!this->isTriangleAlive(t) || this->edgeSlot(t, e) < 0))
      {
        topology(name("edge", e) + " names a triangle that does not have it");
      }
    }
  }
  if (aliveEdges != this->AliveEdges || static_cast<int>(this->EdgeMap.size()) != aliveEdges)
  {
    topology("edge count, alive records and edge map differ");
  }
  int aliveVertices = 0;
  for (VertexId v = 0; v < this->vertexIdEnd(); ++v)
  {
    const MeshVertex& record = this->Vertices[v];
    if (!record.alive)
    {
      continue;
    }
    ++aliveVertices;
    if (record.triangle == NoId)
    {
      topology(name("vertex", v) + " is isolated");
      continue;
    }
    if (!this->isTriangleAlive(record.triangle) || this->vertexSlot(record.triangle, v) < 0)
    {
      topology(name("vertex", v) + " names a triangle that does not have it");
      continue;
    }
    if (static_cast<int>(this->trianglesAround(v).size()) != incidence[v])
    {
      topology(name("vertex", v) + " has a star that is not one fan");
    }
  }
  if (aliveVertices != this->AliveVertices)
  {
    topology("vertex count differs from the alive records");
  }
}

void CurvedMesh::checkBoundary(double tolerance, MeshCheckReport& report) const
{
  auto boundaryError = [&report](const std::string& message)
  {
    ++report.boundaryErrors;
    addMessage(report, "boundary: " + message);
  };
  const CurveEdges curveEdges = this->allBoundaryEdges();
  for (std::size_t l = 0; l < curveEdges.size(); ++l)
  {
    for (std::size_t c = 0; c < curveEdges[l].size(); ++c)
    {
      const std::vector<EdgeId>& edges = curveEdges[l][c];
      if (edges.empty())
      {
        continue;
      }
      const int loop = static_cast<int>(l);
      const int curve = static_cast<int>(c);
      const std::string name =
        "loop " + std::to_string(loop) + " curve " + std::to_string(curve);
      try
      {
        const QuadraticBSpline spline = this->boundaryCurve(loop, curve, edges);
        double extent = 0.0;
        for (const Point2& d : spline.deBoorPoints())
        {
          extent = std::max(extent, d.cwiseAbs().maxCoeff());
        }
        const double allowed = tolerance * std::max(extent, 1.0);
        for (std::size_t k = 0; k < edges.size(); ++k)
        {
          const MeshEdge& e = this->Edges[edges[k]];
          const VertexId start = e.vertices[0];
          // C1: the vertex is the knot point the spline's knots put on its de Boor leg.
          const double gap = (spline.knotPoint(static_cast<int>(k)) -
            this->Vertices[start].position).norm();
          if (gap > allowed)
          {
            boundaryError(name + ": vertex " + std::to_string(start) + " is " +
              std::to_string(gap) + " from the knot point (not C1)");
          }
          const VertexBoundaryTag& tag = this->Vertices[start].boundary;
          const bool startsHere = tag.loop == loop && tag.curve == curve &&
            tag.parameter == e.boundary.startParameter;
          if (!startsHere)
          {
            boundaryError(name + ": vertex " + std::to_string(start) +
              " is not tagged with the knot of piece " + std::to_string(k));
          }
        }
        const MeshEdge& last = this->Edges[edges.back()];
        const VertexBoundaryTag& endTag = this->Vertices[last.vertices[1]].boundary;
        if (endTag.loop != loop || endTag.endingCurve != curve ||
          endTag.endingParameter != last.boundary.endParameter)
        {
          boundaryError(name + ": the last vertex does not record the curve's last knot");
        }
        for (const EdgeId e : edges)
        {
          if (this->Edges[e].triangles[0] == NoId && this->Edges[e].triangles[1] == NoId)
          {
            boundaryError(name + ": edge " + std::to_string(e) + " has no triangle");
          }
        }
      }
      catch (const InputError& error)
      {
        boundaryError(error.what());
      }
    }
  }
}

} // namespace bezmesh
