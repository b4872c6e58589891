// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/MeshStatistics.h"

#include "Simulation/SimulationInternal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bezmesh
{
namespace
{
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
} // namespace

namespace detail
{
MeshStatistics stepStatistics(
  const CurvedMesh& mesh, const SimulationSettings& settings, double minJacobian)
{
  return settings.checkEveryStep ? meshStatistics(mesh, minJacobian) : meshStatistics(mesh);
}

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

} // namespace detail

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

} // namespace bezmesh
