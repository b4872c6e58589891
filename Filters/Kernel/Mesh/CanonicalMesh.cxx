// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/CanonicalMesh.h"

#include "Geometry/MortonOrder.h"
#include "Mesh/CurvedMeshBuilder.h"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
// The alive vertices that are corners of an alive triangle, ascending: the vertices of
// the canonical input, in its order.
std::vector<VertexId> usedVertices(const CurvedMesh& mesh)
{
  std::vector<char> used(mesh.vertexIdEnd(), 0);
  for (const TriangleId t : mesh.triangleIds())
  {
    for (const VertexId v : mesh.triangle(t).v)
    {
      used[v] = 1;
    }
  }
  std::vector<VertexId> vertices;
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    if (used[v])
    {
      vertices.push_back(v);
    }
  }
  return vertices;
}

// A grid keeps the tag of a boundary point only (BoundaryLoopId >= 0).
VertexBoundaryTag storedTag(const VertexBoundaryTag& tag)
{
  return tag.isBoundary() ? tag : VertexBoundaryTag();
}
bool sameBits(double a, double b)
{
  std::uint64_t x;
  std::uint64_t y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

bool samePoint(const Point2& a, const Point2& b)
{
  return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y());
}

bool sameTag(const VertexBoundaryTag& a, const VertexBoundaryTag& b)
{
  return a.loop == b.loop && a.curve == b.curve && sameBits(a.parameter, b.parameter) &&
    a.endingCurve == b.endingCurve && sameBits(a.endingParameter, b.endingParameter);
}

bool sameTag(const EdgeBoundaryTag& a, const EdgeBoundaryTag& b)
{
  return a.loop == b.loop && a.curve == b.curve && a.piece == b.piece &&
    sameBits(a.startParameter, b.startParameter) && sameBits(a.endParameter, b.endParameter);
}

bool sameVertex(const MeshVertex& a, const MeshVertex& b)
{
  return samePoint(a.position, b.position) && a.triangle == b.triangle &&
    sameTag(a.boundary, b.boundary) && a.corner == b.corner && a.alive == b.alive;
}

bool sameEdge(const MeshEdge& a, const MeshEdge& b)
{
  return a.vertices == b.vertices && a.triangles == b.triangles &&
    samePoint(a.controlPoint, b.controlPoint) && sameTag(a.boundary, b.boundary) &&
    a.constraint == b.constraint && a.alive == b.alive;
}

bool sameTriangle(const MeshTriangle& a, const MeshTriangle& b)
{
  return a.v == b.v && a.e == b.e && a.n == b.n && a.objectId == b.objectId && a.alive == b.alive;
}

// Compares the records of one kind; alive flags first, then the records themselves.
template <typename Record>
bool sameRecords(const CurvedMesh& a, const CurvedMesh& b, std::int32_t endA, std::int32_t endB,
  const char* kind, bool (CurvedMesh::*alive)(std::int32_t) const,
  const Record& (CurvedMesh::*record)(std::int32_t) const,
  bool (*same)(const Record&, const Record&), std::string* difference)
{
  std::ostringstream why;
  if (endA != endB)
  {
    why << kind << " id ranges differ: " << endA << " and " << endB;
  }
  for (std::int32_t i = 0; why.tellp() == 0 && i < endA; ++i)
  {
    const bool inA = (a.*alive)(i);
    const bool inB = (b.*alive)(i);
    if (inA != inB)
    {
      why << kind << " " << i << " is alive in one mesh only";
    }
    else if (inA && !same((a.*record)(i), (b.*record)(i)))
    {
      why << kind << " " << i << " differs";
    }
  }
  if (why.tellp() == 0)
  {
    return true;
  }
  if (difference)
  {
    *difference = why.str();
  }
  return false;
}
} // namespace

bool identicalRecords(const CurvedMesh& a, const CurvedMesh& b, std::string* difference)
{
  return sameRecords<MeshVertex>(a, b, a.vertexIdEnd(), b.vertexIdEnd(), "vertex",
           &CurvedMesh::isVertexAlive, &CurvedMesh::vertex, &sameVertex, difference) &&
    sameRecords<MeshEdge>(a, b, a.edgeIdEnd(), b.edgeIdEnd(), "edge", &CurvedMesh::isEdgeAlive,
      &CurvedMesh::edge, &sameEdge, difference) &&
    sameRecords<MeshTriangle>(a, b, a.triangleIdEnd(), b.triangleIdEnd(), "triangle",
      &CurvedMesh::isTriangleAlive, &CurvedMesh::triangle, &sameTriangle, difference);
}

MeshInput meshInputOf(const CurvedMesh& mesh, const std::vector<VertexId>& vertices,
  const std::vector<TriangleId>& triangles, const std::vector<VertexId>& index)
{
  MeshInput input;
  for (const VertexId v : vertices)
  {
    const MeshVertex& record = mesh.vertex(v);
    input.vertices.push_back(record.position);
    input.vertexBoundary.push_back(storedTag(record.boundary));
    input.corners.push_back(static_cast<char>(record.corner));
  }
  for (const TriangleId t : triangles)
  {
    const MeshTriangle& record = mesh.triangle(t);
    std::array<VertexId, 3> v;
    std::array<Point2, 3> controls;
    for (int i = 0; i < 3; ++i)
    {
      v[i] = index[record.v[i]];
      controls[i] = mesh.controlPoint(record.e[i]);
    }
    input.triangles.push_back(v);
    input.edgeControlPoints.push_back(controls);
    input.objectIds.push_back(record.objectId);
  }
  return input;
}

MeshInput canonicalMeshInput(const CurvedMesh& mesh)
{
  const std::vector<VertexId> vertices = usedVertices(mesh);
  std::vector<VertexId> index(mesh.vertexIdEnd(), NoId);
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    index[vertices[i]] = static_cast<VertexId>(i);
  }
  return meshInputOf(mesh, vertices, mesh.triangleIds(), index);
}

void appendMeshInput(MeshInput& joined, const MeshInput& part, const std::vector<int>& loops)
{
  const VertexId offset = static_cast<VertexId>(joined.vertices.size());
  for (std::size_t v = 0; v < part.vertices.size(); ++v)
  {
    joined.vertices.push_back(part.vertices[v]);
    joined.corners.push_back(part.corners.empty() ? 0 : part.corners[v]);
    VertexBoundaryTag tag = part.vertexBoundary.empty() ? VertexBoundaryTag() : part.vertexBoundary[v];
    if (tag.isBoundary())
    {
      tag.loop = loops.at(tag.loop);
    }
    joined.vertexBoundary.push_back(tag);
  }
  for (std::size_t j = 0; j < part.triangles.size(); ++j)
  {
    std::array<VertexId, 3> corners = part.triangles[j];
    for (VertexId& v : corners)
    {
      v += offset;
    }
    joined.triangles.push_back(corners);
    joined.edgeControlPoints.push_back(part.edgeControlPoints[j]);
    joined.objectIds.push_back(part.objectIds.empty() ? 0 : part.objectIds[j]);
  }
}

void canonicalMeshInto(const CurvedMesh& mesh, CurvedMesh& into, CompactionMaps* maps)
{
  CompactionMaps renumbering;
  CurvedMeshBuilder(into).renumberFrom(
    mesh, usedVertices(mesh), mesh.triangleIds(), maps ? *maps : renumbering);
}

CurvedMesh spatiallyOrderedMesh(const CurvedMesh& mesh, CompactionMaps* maps)
{
  const std::vector<TriangleId> alive = mesh.triangleIds();
  PointList centroids;
  centroids.reserve(alive.size());
  for (const TriangleId t : alive)
  {
    const std::array<Point2, 3> corners = mesh.logicalTriangle(t);
    centroids.push_back((corners[0] + corners[1] + corners[2]) / 3.0);
  }
  const std::vector<TriangleId> triangles = inMortonOrder(alive, centroids);
  std::vector<char> reached(mesh.vertexIdEnd(), 0);
  std::vector<VertexId> vertices;
  vertices.reserve(static_cast<std::size_t>(mesh.vertexCount()));
  for (const TriangleId t : triangles)
  {
    for (const VertexId v : mesh.triangle(t).v)
    {
      if (!reached[v])
      {
        reached[v] = 1;
        vertices.push_back(v);
      }
    }
  }
  CurvedMesh ordered;
  CompactionMaps renumbering;
  CurvedMeshBuilder(ordered).renumberFrom(mesh, vertices, triangles, maps ? *maps : renumbering);
  return ordered;
}

CurvedMesh canonicalMesh(const CurvedMesh& mesh, CompactionMaps* maps)
{
  CurvedMesh canonical;
  canonicalMeshInto(mesh, canonical, maps);
  return canonical;
}

} // namespace bezmesh
