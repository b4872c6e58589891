// SPDX-License-Identifier: BSD-3-Clause
// CurvedMesh (Mesh/CurvedMesh.h): construction, copies, renumbering and compaction, joining
// meshes side by side, and the unchecked building blocks.
#include "Mesh/CurvedMesh.h"

#include "Mesh/CurvedMeshInternal.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace bezmesh
{

using detail::midpoint;
using detail::requireTag;

namespace
{

// A loop's curves are numbered from 0 and each has a piece at least, so a curve id is
// below the loop's piece count (the tables of a loop's curves are indexed by curve id); an
// input that breaks this throws InputError. Meshes built from a checked one keep it.
void requireCurvesBelowPieceCount(const CurvedMesh& mesh, const char* where)
{
  std::map<int, std::pair<int, int>> piecesAndLastCurve;
  for (const EdgeId e : mesh.edgeIds())
  {
    const EdgeBoundaryTag& tag = mesh.edge(e).boundary;
    if (tag.isTagged())
    {
      std::pair<int, int>& loop = piecesAndLastCurve[tag.loop];
      ++loop.first;
      loop.second = std::max(loop.second, tag.curve);
    }
  }
  for (const auto& [loop, counts] : piecesAndLastCurve)
  {
    if (counts.second >= counts.first)
    {
      throw InputError(std::string(where) + ": loop " + std::to_string(loop) + " has curve " +
        std::to_string(counts.second) + " but " + std::to_string(counts.first) +
        " pieces (its curves are numbered from 0 and each has a piece)");
    }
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

// --- Construction ------------------------------------------------------------------------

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
      const VertexId b = v[nextSlot(i)];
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
  requireCurvesBelowPieceCount(mesh, where);
  return mesh;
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
    throw std::logic_error("CurvedMeshBuilder::renumberFrom: the source is the mesh itself");
  }
  into.clearKeepingStorage();
  try
  {
    this->renumberRecords(vertices, triangles, into, maps);
    into.tagEdgesFromVertexTags("CurvedMeshBuilder::renumberFrom");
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
  const std::string where = "CurvedMeshBuilder::renumberFrom: ";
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
      const VertexId b = old.v[nextSlot(i)];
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
        edge.vertices = { { record.v[i], record.v[nextSlot(i)] } };
        edge.controlPoint = this->Edges[e].controlPoint;
        edge.alive = true;
        into.Edges.push_back(edge);
        into.EdgeMap.assign(edgeKey(record.v[i], record.v[nextSlot(i)]), maps.edges[e]);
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
    throw std::logic_error("CurvedMeshBuilder::sideBySideFrom: the mesh is one of the parts");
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
    const EdgeId e = this->edgeBetween(v[i], v[nextSlot(i)]);
    if (e != NoId)
    {
      const MeshEdge& record = this->Edges[e];
      if (record.triangles[record.vertices[0] == v[i] ? 0 : 1] != NoId)
      {
        throw InputError("CurvedMesh::addTriangle: edge (" + std::to_string(v[i]) + ", " +
          std::to_string(v[nextSlot(i)]) + ") already has a triangle on that side");
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (this->edgeBetween(v[i], v[nextSlot(i)]) == NoId)
    {
      this->newEdge(v[i], v[nextSlot(i)],
        midpoint(this->Vertices[v[i]].position, this->Vertices[v[nextSlot(i)]].position));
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
    for (const TriangleId candidate : { tri.n[i], tri.n[previousSlot(i)] })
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

void CurvedMesh::setConstraint(EdgeId e, bool constraint)
{
  this->edge(e);
  this->Edges[e].constraint = constraint;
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

} // namespace bezmesh
