// SPDX-License-Identifier: BSD-3-Clause
// CurvedMesh (Mesh/CurvedMesh.h): the certified operations (flips, insertions, edge splits,
// moves, Delaunay restoration) and the checkpoints that roll an operation back.
#include "Mesh/CurvedMesh.h"

#include "Mesh/CurvedMeshInternal.h"
#include "Mesh/LawsonFlips.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace bezmesh
{

using detail::midpoint;

namespace
{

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
    side.y = tri.v[nextSlot(slot)];
    side.o = tri.v[previousSlot(slot)];
    const QuadraticTriangle q = this->bezierTriangle(side.t);
    // Rotate q so that the edge is slot 0.
    const QuadraticTriangle r = makeTriangle(q[slot], q[nextSlot(slot)], q[previousSlot(slot)],
      q[3 + slot], q[3 + nextSlot(slot)], q[3 + previousSlot(slot)]);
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
  for (const EdgeId e : options.seeds)
  {
    this->edge(e);
  }
  DelaunayResult result;
  const FlipPolicy other = options.policy == FlipPolicy::Straighten
    ? FlipPolicy::KeepControlPoint
    : FlipPolicy::Straighten;
  flipToDelaunay(*this, options.seeds,
    [&](EdgeId e) -> std::optional<FlipResult>
    {
      if (result.flips >= options.maxFlips)
      {
        result.status = Status::error(StatusCode::BudgetExhausted,
          "CurvedMesh::restoreDelaunay: flip budget of " + std::to_string(options.maxFlips) +
            " reached");
        return std::nullopt;
      }
      FlipResult flip = this->flipEdge(e, options.policy);
      if (flip.refusal == Refusal::InvalidElement || flip.refusal == Refusal::UndecidedElement)
      {
        flip = this->flipEdge(e, other);
      }
      if (flip.done())
      {
        ++result.flips;
      }
      else if (flip.refusal == Refusal::NotConvex)
      {
        ++result.skippedNotConvex;
      }
      else
      {
        ++result.skippedInvalid;
      }
      return flip;
    });
  return result;
}

} // namespace bezmesh
