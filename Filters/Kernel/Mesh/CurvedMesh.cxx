// SPDX-License-Identifier: BSD-3-Clause
// CurvedMesh (Mesh/CurvedMesh.h): records and ids, adjacency, the three views, accessors.
#include "Mesh/CurvedMesh.h"

#include "Mesh/CurvedMeshInternal.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace bezmesh
{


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
    record.e[i] = this->edgeBetween(v[i], v[nextSlot(i)]);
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
  return this->triangle(t).v[previousSlot(slot)];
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
    const TriangleId nextTriangle = this->Triangles[t].n[previousSlot(slotOf(t))];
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
    around.push_back(tri.v[nextSlot(k)]);
  }
  if (!fan.empty())
  {
    const MeshTriangle& last = this->Triangles[fan.back()];
    const int k = this->vertexSlot(fan.back(), v);
    if (last.n[previousSlot(k)] == NoId)
    {
      around.push_back(last.v[previousSlot(k)]);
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
    if (last.n[previousSlot(k)] == NoId)
    {
      around.push_back(last.e[previousSlot(k)]);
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

} // namespace bezmesh
