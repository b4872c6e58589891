// SPDX-License-Identifier: BSD-3-Clause
// CurvedMesh (Mesh/CurvedMesh.h): the checks of topology, validity, boundary and Delaunay.
#include "Mesh/CurvedMesh.h"

#include "Mesh/CurvedMeshInternal.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <iostream>
#include <string>

namespace bezmesh
{


namespace
{

constexpr int MaxMessages = 50;

void addMessage(MeshCheckReport& report, const std::string& message)
{
  report.valid = false;
  if (static_cast<int>(report.messages.size()) < MaxMessages)
  {
    report.messages.push_back(message);
  }
}

} // namespace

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
      const VertexId to = tri.v[nextSlot(i)];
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
