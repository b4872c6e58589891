// SPDX-License-Identifier: BSD-3-Clause
// CurvedMesh (Mesh/CurvedMesh.h): boundary tags of edges and vertices, and the boundary curves
// rebuilt from them.
#include "Mesh/CurvedMesh.h"

#include "Mesh/CurvedMeshInternal.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace bezmesh
{

using detail::requireTag;

// --- Boundary tags ------------------------------------------------------------------------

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

} // namespace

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

} // namespace bezmesh
