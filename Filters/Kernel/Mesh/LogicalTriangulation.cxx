// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/LogicalTriangulation.h"

#include "Geometry/Constants.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/LawsonFlips.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/ProtectiveLens.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace bezmesh
{

// --- Construction ------------------------------------------------------------------------

LogicalTriangulation::LogicalTriangulation(Boundary boundary)
  : Curves(std::move(boundary))
{
  Point2 low(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Point2 high = -low;
  for (const BoundaryLoop& loop : this->Curves)
  {
    for (const QuadraticBSpline& s : loop.curves)
    {
      for (const Point2& p : s.deBoorPoints())
      {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
    }
  }
  const Point2 centre = 0.5 * (low + high);
  const double extent = std::max((high - low).maxCoeff(), 1e-300);
  // An enclosing triangle far outside: its corners take part in the Delaunay flips only
  // until the outside is removed; exact predicates make the distance harmless.
  const double r = 64.0 * extent;
  const VertexId s0 = this->addVertex(centre + Point2(-2.0 * r, -r));
  const VertexId s1 = this->addVertex(centre + Point2(2.0 * r, -r));
  const VertexId s2 = this->addVertex(centre + Point2(0.0, 2.0 * r));
  for (const VertexId v : { s0, s1, s2 })
  {
    this->Vertices[v].auxiliary = true;
  }
  this->newTriangle(s0, s1, s2);

  this->CurveEnds.resize(this->Curves.size());
  for (std::size_t l = 0; l < this->Curves.size(); ++l)
  {
    const BoundaryLoop& loop = this->Curves[l];
    this->CurveEnds[l].assign(loop.curves.size(), { { NoId, NoId } });
    VertexId chainStart = NoId; // first vertex of the loop's first open curve
    VertexId previousEnd = NoId;
    for (std::size_t c = 0; c < loop.curves.size(); ++c)
    {
      const QuadraticBSpline& s = loop.curves[c];
      const int pieces = s.pieceCount();
      std::vector<VertexId> ids;
      for (int i = 0; i < pieces; ++i)
      {
        if (i == 0 && c == 0 && !s.isClosed())
        {
          const VertexId v = this->insertPoint(s.knotPoint(0), this->LastTriangle, nullptr);
          this->Vertices[v].boundary = true;
          ids.push_back(v);
          chainStart = v;
          continue;
        }
        if (i == 0 && previousEnd != NoId)
        {
          ids.push_back(previousEnd);
          continue;
        }
        const VertexId v = this->insertPoint(s.knotPoint(i), this->LastTriangle, nullptr);
        this->Vertices[v].boundary = true;
        ids.push_back(v);
      }
      if (s.isClosed())
      {
        ids.push_back(ids.front());
      }
      else
      {
        const bool lastCurve = c + 1 == loop.curves.size();
        VertexId endVertex = lastCurve ? chainStart : NoId;
        if (endVertex == NoId)
        {
          endVertex = this->insertPoint(s.knotPoint(pieces), this->LastTriangle, nullptr);
          this->Vertices[endVertex].boundary = true;
        }
        ids.push_back(endVertex);
        this->Vertices[ids.front()].corner = true;
        this->Vertices[endVertex].corner = true;
        this->CurveEnds[l][c] = { { ids.front(), endVertex } };
        previousEnd = endVertex;
      }
      for (int i = 0; i < pieces; ++i)
      {
        Segment seg;
        seg.a = ids[i];
        seg.b = ids[i + 1];
        seg.loop = static_cast<int>(l);
        seg.curve = static_cast<int>(c);
        seg.t0 = s.knot(i);
        seg.t1 = s.knot(i + 1);
        this->Segments.push_back(seg);
      }
    }
  }
}

VertexId LogicalTriangulation::addVertex(const Point2& p)
{
  Vertex v;
  v.position = p;
  this->Vertices.push_back(v);
  this->VertexTriangle.push_back(NoId);
  return static_cast<VertexId>(this->Vertices.size()) - 1;
}

TriangleId LogicalTriangulation::newTriangle(VertexId a, VertexId b, VertexId c)
{
  Triangle t;
  t.v = { { a, b, c } };
  this->Triangles.push_back(t);
  const TriangleId id = static_cast<TriangleId>(this->Triangles.size()) - 1;
  this->refreshVertexTriangles(id);
  return id;
}

void LogicalTriangulation::refreshVertexTriangles(TriangleId t)
{
  for (const VertexId v : this->Triangles[t].v)
  {
    this->VertexTriangle[v] = t;
  }
  this->LastTriangle = t;
}

void LogicalTriangulation::setNeighbour(
  TriangleId t, int side, TriangleId across, SegmentId segment)
{
  this->Triangles[t].n[side] = across;
  this->Triangles[t].segment[side] = segment;
}

// The neighbour link of `outer` that pointed to `from` points to `to`.
void LogicalTriangulation::relink(TriangleId outer, TriangleId from, TriangleId to)
{
  if (outer == NoId)
  {
    return;
  }
  for (TriangleId& across : this->Triangles[outer].n)
  {
    if (across == from)
    {
      across = to;
    }
  }
}

int LogicalTriangulation::aliveTriangleCount() const
{
  return static_cast<int>(std::count_if(this->Triangles.begin(), this->Triangles.end(),
    [](const Triangle& t) { return t.alive; }));
}

// --- Geometry of segments ----------------------------------------------------------------

Point2 LogicalTriangulation::segmentControlPoint(SegmentId s) const
{
  const Segment& seg = this->Segments[s];
  const QuadraticBSpline& spline = this->Curves[seg.loop].curves[seg.curve];
  const int piece = spline.pieceAt(0.5 * (seg.t0 + seg.t1));
  return spline.deBoorPoint(spline.middlePointIndex(piece));
}

bool LogicalTriangulation::encroaches(SegmentId s, const Point2& p) const
{
  const Segment& seg = this->Segments[s];
  return encroachesLens(this->Vertices[seg.a].position, this->segmentControlPoint(s),
    this->Vertices[seg.b].position, p);
}

double LogicalTriangulation::segmentTurn(SegmentId s) const
{
  const Segment& seg = this->Segments[s];
  return pieceTurn(this->Vertices[seg.a].position, this->segmentControlPoint(s),
    this->Vertices[seg.b].position);
}

// Midpoint of the knot interval, or, next to a corner, the parameter where the chord from the
// corner has the power-of-two length nearest half the chord (concentric shells: every curve
// at the corner is cut at the same radii, so the secants around the apex come out equal).
double LogicalTriangulation::splitParameter(const Segment& seg) const
{
  const double mid = 0.5 * (seg.t0 + seg.t1);
  const bool cornerA = this->Vertices[seg.a].corner;
  const bool cornerB = this->Vertices[seg.b].corner;
  if (cornerA == cornerB)
  {
    return mid;
  }
  const QuadraticBSpline& spline = this->Curves[seg.loop].curves[seg.curve];
  const Point2 apex = this->Vertices[cornerA ? seg.a : seg.b].position;
  const double chord =
    (this->Vertices[seg.b].position - this->Vertices[seg.a].position).norm();
  const double radius = std::exp2(std::round(std::log2(0.5 * chord)));
  const int piece = spline.pieceAt(mid);
  double near = cornerA ? seg.t0 : seg.t1;
  double far = cornerA ? seg.t1 : seg.t0;
  for (int k = 0; k < 60; ++k)
  {
    const double t = 0.5 * (near + far);
    if ((spline.evaluateOnPiece(piece, t) - apex).norm() < radius)
    {
      near = t;
    }
    else
    {
      far = t;
    }
  }
  const double t = 0.5 * (near + far);
  const double span = seg.t1 - seg.t0;
  // Keep away from the ends (a shell very close to an end would make a tiny piece).
  if (!(t > seg.t0 + 0.2 * span && t < seg.t1 - 0.2 * span))
  {
    return mid;
  }
  return t;
}

// --- Topology ----------------------------------------------------------------------------

std::vector<TriangleId> LogicalTriangulation::trianglesAround(VertexId v) const
{
  std::vector<TriangleId> result;
  const TriangleId start = this->VertexTriangle[v];
  if (start == NoId || !this->Triangles[start].alive)
  {
    return result;
  }
  constexpr std::size_t most = 100000;
  auto cornerOf = [&](const Triangle& tri)
  { return static_cast<int>(std::find(tri.v.begin(), tri.v.end(), v) - tri.v.begin()); };
  // Counter-clockwise: across the side from v to the next corner.
  TriangleId t = start;
  do
  {
    result.push_back(t);
    const Triangle& tri = this->Triangles[t];
    t = tri.n[cornerOf(tri)];
  } while (t != NoId && t != start && result.size() < most);
  if (t == start)
  {
    return result;
  }
  // Open fan: walk the other way from start, across the side from the previous corner to v.
  t = start;
  while (true)
  {
    const Triangle& tri = this->Triangles[t];
    t = tri.n[previousSlot(cornerOf(tri))];
    if (t == NoId || t == start || result.size() >= most)
    {
      break;
    }
    result.push_back(t);
  }
  return result;
}

LogicalTriangulation::Side LogicalTriangulation::findEdge(VertexId a, VertexId b) const
{
  for (const TriangleId t : this->trianglesAround(a))
  {
    const Triangle& tri = this->Triangles[t];
    // The sides in the order of their opposite corners.
    for (int corner = 0; corner < 3; ++corner)
    {
      const int side = nextSlot(corner);
      const VertexId p = tri.v[side];
      const VertexId q = tri.v[nextSlot(side)];
      if ((p == a && q == b) || (p == b && q == a))
      {
        return { { t, side } };
      }
    }
  }
  return { { NoId, -1 } };
}

std::vector<TriangleId> LogicalTriangulation::trianglesNearSegment(SegmentId s) const
{
  const Segment& seg = this->Segments[s];
  const Side e = this->findEdge(seg.a, seg.b);
  std::vector<TriangleId> near{ e[0] };
  const TriangleId other = this->Triangles[e[0]].n[e[1]];
  if (other != NoId)
  {
    near.push_back(other);
  }
  const std::size_t firstRing = near.size();
  for (std::size_t k = 0; k < firstRing; ++k)
  {
    for (const TriangleId u : this->Triangles[near[k]].n)
    {
      if (u != NoId)
      {
        near.push_back(u);
      }
    }
  }
  return near;
}

void LogicalTriangulation::markSegment(SegmentId s)
{
  this->setSegmentMark(s, s);
}

// Sets both sides of the segment's edge (when it exists) to `mark`: the segment, or NoId.
void LogicalTriangulation::setSegmentMark(SegmentId s, SegmentId mark)
{
  const Segment& seg = this->Segments[s];
  const Side e = this->findEdge(seg.a, seg.b);
  if (e[0] == NoId)
  {
    return;
  }
  Triangle& t = this->Triangles[e[0]];
  t.segment[e[1]] = mark;
  const TriangleId u = t.n[e[1]];
  if (u != NoId)
  {
    Triangle& other = this->Triangles[u];
    for (int j = 0; j < 3; ++j)
    {
      if (other.n[j] == e[0])
      {
        other.segment[j] = mark;
      }
    }
  }
}

std::vector<SegmentId> LogicalTriangulation::segmentsNear(VertexId v) const
{
  std::vector<SegmentId> result;
  const std::vector<TriangleId> ring = this->trianglesAround(v);
  std::vector<TriangleId> all = ring;
  for (const TriangleId t : ring)
  {
    for (const TriangleId u : this->Triangles[t].n)
    {
      if (u != NoId)
      {
        all.push_back(u);
      }
    }
  }
  for (const TriangleId t : all)
  {
    for (const SegmentId s : this->Triangles[t].segment)
    {
      if (s != NoId)
      {
        result.push_back(s);
      }
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

// --- Point location ----------------------------------------------------------------------

LogicalTriangulation::Located LogicalTriangulation::locate(
  const Point2& p, TriangleId start) const
{
  Located result;
  TriangleId t = (start >= 0 && start < static_cast<TriangleId>(this->Triangles.size()) &&
                   this->Triangles[start].alive)
    ? start
    : NoId;
  if (t == NoId)
  {
    for (std::size_t k = 0; k < this->Triangles.size(); ++k)
    {
      if (this->Triangles[k].alive)
      {
        t = static_cast<TriangleId>(k);
        break;
      }
    }
  }
  if (t == NoId)
  {
    return result;
  }
  const std::size_t budget = 4 * this->Triangles.size() + 100;
  for (std::size_t step = 0; step < budget; ++step)
  {
    const Triangle& tri = this->Triangles[t];
    // Remembering stochastic walk: a random first side avoids cycles. signs[i]: p against
    // side i.
    this->WalkSeed = this->WalkSeed * 1664525u + 1013904223u;
    const int first = static_cast<int>((this->WalkSeed >> 16) % 3);
    TriangleId next = NoId;
    bool leaves = false;
    std::array<Sign, 3> signs{};
    for (int k = 0; k < 3; ++k)
    {
      const int side = nextSlot((first + k) % 3);
      signs[side] =
        orient2d(this->Vertices[tri.v[side]].position, this->Vertices[tri.v[nextSlot(side)]].position, p);
      if (signs[side] == Sign::Negative)
      {
        next = tri.n[side];
        if (next == NoId)
        {
          result.where = Location::Outside;
          result.triangle = t;
          result.slot = side;
          return result;
        }
        leaves = true;
        break;
      }
    }
    if (leaves)
    {
      t = next;
      continue;
    }
    result.triangle = t;
    int zeros = 0;
    int zeroSide = -1;
    for (int side = 0; side < 3; ++side)
    {
      if (signs[side] == Sign::Zero)
      {
        ++zeros;
        zeroSide = side;
      }
    }
    if (zeros == 0)
    {
      result.where = Location::InTriangle;
    }
    else if (zeros == 1)
    {
      result.where = Location::OnEdge;
      result.slot = zeroSide;
    }
    else
    {
      result.where = Location::OnVertex;
      for (int i = 0; i < 3; ++i)
      {
        if (this->Vertices[tri.v[i]].position == p)
        {
          result.slot = i;
        }
      }
    }
    return result;
  }
  return result;
}

LogicalTriangulation::Located LogicalTriangulation::walkTowards(
  TriangleId from, const Point2& p, SegmentId& segmentHit) const
{
  segmentHit = NoId;
  Located result;
  const Triangle& start = this->Triangles[from];
  const Point2 s = (this->Vertices[start.v[0]].position + this->Vertices[start.v[1]].position +
                     this->Vertices[start.v[2]].position) /
    3.0;
  TriangleId t = from;
  TriangleId came = NoId;
  const std::size_t budget = 4 * this->Triangles.size() + 100;
  for (std::size_t step = 0; step < budget; ++step)
  {
    const Triangle& tri = this->Triangles[t];
    int exit = -1;
    // The sides in the order of their opposite corners.
    for (int corner = 0; corner < 3 && exit < 0; ++corner)
    {
      const int side = nextSlot(corner);
      if (tri.n[side] == came && came != NoId)
      {
        continue;
      }
      const Point2& a = this->Vertices[tri.v[side]].position;
      const Point2& b = this->Vertices[tri.v[nextSlot(side)]].position;
      if (orient2d(a, b, p) != Sign::Negative)
      {
        continue;
      }
      const Sign oa = orient2d(s, p, a);
      const Sign ob = orient2d(s, p, b);
      if (oa != ob || oa == Sign::Zero)
      {
        exit = side;
      }
    }
    if (exit < 0)
    {
      // p is in t, or the walk lost the line (rounding cannot happen, degeneracy can):
      // finish with the visibility walk, which cannot see segments.
      return this->locate(p, t);
    }
    if (tri.segment[exit] != NoId)
    {
      segmentHit = tri.segment[exit];
      return result;
    }
    if (tri.n[exit] == NoId)
    {
      result.where = Location::Outside;
      result.triangle = t;
      return result;
    }
    came = t;
    t = tri.n[exit];
  }
  return result;
}

// --- Insertion and flips -----------------------------------------------------------------

void LogicalTriangulation::flip(TriangleId t, int side)
{
  // t = (p, a, b) with the side (a, b) opposite p; u = (q, b, a) across it.
  const Triangle T = this->Triangles[t];
  const TriangleId u = T.n[side];
  const Triangle U = this->Triangles[u];
  const int k = previousSlot(side); // p's corner
  const VertexId p = T.v[k];
  const VertexId a = T.v[side];
  const VertexId b = T.v[nextSlot(side)];
  int j = 0; // U's side across from t, (b, a)
  while (U.n[j] != t)
  {
    ++j;
  }
  const VertexId q = U.v[previousSlot(j)];
  // Outer neighbours and their segments.
  const TriangleId tPA = T.n[k], sPA = T.segment[k];                     // (p, a)
  const TriangleId tBP = T.n[nextSlot(side)], sBP = T.segment[nextSlot(side)]; // (b, p)
  const TriangleId uAQ = U.n[nextSlot(j)], sAQ = U.segment[nextSlot(j)];       // (a, q)
  const TriangleId uQB = U.n[previousSlot(j)], sQB = U.segment[previousSlot(j)]; // (q, b)

  Triangle& nt = this->Triangles[t];
  nt.v = { { p, a, q } };
  nt.n = { { tPA, uAQ, u } };
  nt.segment = { { sPA, sAQ, NoId } };
  Triangle& nu = this->Triangles[u];
  nu.v = { { p, q, b } };
  nu.n = { { t, uQB, tBP } };
  nu.segment = { { NoId, sQB, sBP } };
  this->relink(uAQ, u, t);
  this->relink(tBP, t, u);
  this->refreshVertexTriangles(u);
  this->refreshVertexTriangles(t);
}

// Lawson: t has the new vertex at v[previousSlot(side)]; the side is tested against the
// triangle across it, and flipped (never a segment) while the incircle test fails. After a
// flip the new vertex is corner 0 of both triangles: their far sides are side 1.
void LogicalTriangulation::legalise(TriangleId t0, int side0, Touched* touched)
{
  constexpr std::size_t maxFlips = 10000000;
  std::size_t flips = 0;
  lawsonFlips(
    std::vector<Side>{ { { t0, side0 } } },
    [this](const Side& edge)
    {
      const auto [t, side] = edge;
      const Triangle& T = this->Triangles[t];
      const TriangleId u = T.n[side];
      if (u == NoId || T.segment[side] != NoId)
      {
        return false;
      }
      const Triangle& U = this->Triangles[u];
      int j = 0;
      while (U.n[j] != t)
      {
        ++j;
      }
      return incircle(this->Vertices[T.v[0]].position, this->Vertices[T.v[1]].position,
               this->Vertices[T.v[2]].position, this->Vertices[U.v[previousSlot(j)]].position) ==
        Sign::Positive;
    },
    [&](const Side& edge, std::vector<Side>& stack)
    {
      const auto [t, side] = edge;
      const TriangleId u = this->Triangles[t].n[side];
      this->flip(t, side);
      if (touched)
      {
        touched->triangles.push_back(t);
        touched->triangles.push_back(u);
      }
      stack.push_back({ { t, 1 } });
      stack.push_back({ { u, 1 } });
      return ++flips < maxFlips;
    });
}

VertexId LogicalTriangulation::insertPoint(const Point2& p, TriangleId start, Touched* touched)
{
  const Located where = this->locate(p, start);
  if (where.where == Location::InTriangle)
  {
    const TriangleId t = where.triangle;
    const Triangle T = this->Triangles[t];
    const VertexId v = this->addVertex(p);
    // (v, v1, v2) keeps t; (v, v2, v0) -> t1 and (v, v0, v1) -> t2: v is corner 0 of each,
    // the old side is side 1.
    const TriangleId t1 = this->newTriangle(v, T.v[2], T.v[0]);
    const TriangleId t2 = this->newTriangle(v, T.v[0], T.v[1]);
    this->Triangles[t1].objectId = T.objectId;
    this->Triangles[t2].objectId = T.objectId;
    Triangle& nt = this->Triangles[t];
    nt.v = { { v, T.v[1], T.v[2] } };
    this->setNeighbour(t, 1, T.n[1], T.segment[1]);
    this->setNeighbour(t, 2, t1, NoId);
    this->setNeighbour(t, 0, t2, NoId);
    this->setNeighbour(t1, 1, T.n[2], T.segment[2]);
    this->setNeighbour(t1, 2, t2, NoId);
    this->setNeighbour(t1, 0, t, NoId);
    this->setNeighbour(t2, 1, T.n[0], T.segment[0]);
    this->setNeighbour(t2, 2, t, NoId);
    this->setNeighbour(t2, 0, t1, NoId);
    this->relink(T.n[2], t, t1);
    this->relink(T.n[0], t, t2);
    this->refreshVertexTriangles(t);
    if (touched)
    {
      touched->triangles.insert(touched->triangles.end(), { t, t1, t2 });
    }
    for (const TriangleId tri : { t, t1, t2 })
    {
      this->legalise(tri, 1, touched);
    }
    return v;
  }
  if (where.where == Location::OnEdge)
  {
    if (this->Triangles[where.triangle].segment[where.slot] != NoId)
    {
      return NoId; // never on a segment: the caller splits segments by knot insertion
    }
    return this->insertIntoEdge(where.triangle, where.slot, p, touched);
  }
  return NoId;
}

VertexId LogicalTriangulation::insertIntoEdge(
  TriangleId t, int side, const Point2& p, Touched* touched)
{
  const Triangle T = this->Triangles[t];
  const TriangleId u = T.n[side];
  const VertexId v = this->addVertex(p);
  const int k = previousSlot(side);
  const VertexId c = T.v[k];
  const VertexId a = T.v[side];
  const VertexId b = T.v[nextSlot(side)];
  // t = (c, a, b) -> (v, b, c) [t] and (v, c, a) [t1].
  const TriangleId t1 = this->newTriangle(v, c, a);
  this->Triangles[t1].objectId = T.objectId;
  std::vector<TriangleId> created{ t, t1 };
  const TriangleId nCA = T.n[k], sCA = T.segment[k];                           // (c, a)
  const TriangleId nBC = T.n[nextSlot(side)], sBC = T.segment[nextSlot(side)]; // (b, c)
  TriangleId u1 = NoId;
  TriangleId nAD = NoId, nDB = NoId;
  SegmentId sAD = NoId, sDB = NoId;
  VertexId d = NoId;
  if (u != NoId)
  {
    const Triangle U = this->Triangles[u];
    int j = 0; // U = (d, b, a), side j = (b, a)
    while (U.n[j] != t)
    {
      ++j;
    }
    d = U.v[previousSlot(j)];
    nAD = U.n[nextSlot(j)];
    sAD = U.segment[nextSlot(j)];
    nDB = U.n[previousSlot(j)];
    sDB = U.segment[previousSlot(j)];
    u1 = this->newTriangle(v, d, b);
    this->Triangles[u1].objectId = U.objectId;
    created.push_back(u);
    created.push_back(u1);
  }
  Triangle& nt = this->Triangles[t];
  nt.v = { { v, b, c } };
  this->setNeighbour(t, 1, nBC, sBC);
  this->setNeighbour(t, 2, t1, NoId);
  this->setNeighbour(t, 0, u1, NoId);
  this->setNeighbour(t1, 1, nCA, sCA);
  this->setNeighbour(t1, 2, u, NoId);
  this->setNeighbour(t1, 0, t, NoId);
  this->relink(nCA, t, t1);
  if (u != NoId)
  {
    // u = (d, b, a) -> (v, a, d) [u] and (v, d, b) [u1].
    Triangle& nu = this->Triangles[u];
    nu.v = { { v, a, d } };
    this->setNeighbour(u, 1, nAD, sAD);
    this->setNeighbour(u, 2, u1, NoId);
    this->setNeighbour(u, 0, t1, NoId);
    this->setNeighbour(u1, 1, nDB, sDB);
    this->setNeighbour(u1, 2, t, NoId);
    this->setNeighbour(u1, 0, u, NoId);
    this->relink(nDB, u, u1);
    this->refreshVertexTriangles(u);
  }
  this->refreshVertexTriangles(t);
  if (touched)
  {
    touched->triangles.insert(touched->triangles.end(), created.begin(), created.end());
  }
  for (const TriangleId tri : created)
  {
    this->legalise(tri, 1, touched);
  }
  return v;
}

// --- Boundary ----------------------------------------------------------------------------

VertexId LogicalTriangulation::splitSegment(SegmentId s)
{
  if (s < 0 || s >= static_cast<SegmentId>(this->Segments.size()) || !this->Segments[s].alive)
  {
    throw InputError("LogicalTriangulation::splitSegment: segment " + std::to_string(s) +
      " does not exist or was split already");
  }
  const Segment seg = this->Segments[s];
  const double t = this->splitParameter(seg);
  // Knot insertion on a copy, committed only once the point is in the mesh.
  QuadraticBSpline spline = this->Curves[seg.loop].curves[seg.curve];
  const int knot = spline.insertKnot(t);
  const Point2 m = spline.knotPoint(knot);
  const Side edge = this->findEdge(seg.a, seg.b);
  this->setSegmentMark(s, NoId);
  // Inside the mesh: plain Delaunay insertion (the chord is no constraint any more). Beyond
  // the domain's outer edge (a piece bulging outwards, nothing meshed there): split the
  // chord's edge, m as the apex of the triangles on either side of it, if they stay
  // counter-clockwise.
  VertexId v = NoId;
  const TriangleId start = edge[0] != NoId ? edge[0] : this->VertexTriangle[seg.a];
  const Located where = this->locate(m, start);
  if (where.where == Location::InTriangle ||
    (where.where == Location::OnEdge &&
      this->Triangles[where.triangle].segment[where.slot] == NoId))
  {
    v = this->insertPoint(m, where.triangle, nullptr);
  }
  else if (where.where == Location::Outside && edge[0] != NoId &&
    this->Triangles[edge[0]].n[edge[1]] == NoId)
  {
    const Triangle& T = this->Triangles[edge[0]];
    const int side = edge[1];
    const Point2& c = this->Vertices[T.v[previousSlot(side)]].position;
    const Point2& a = this->Vertices[T.v[side]].position;
    const Point2& b = this->Vertices[T.v[nextSlot(side)]].position;
    if (orient2d(b, c, m) == Sign::Positive && orient2d(c, a, m) == Sign::Positive)
    {
      v = this->insertIntoEdge(edge[0], side, m, nullptr);
    }
  }
  if (v == NoId)
  {
    // Only for a knot point on another segment or an existing vertex (the lens invariant
    // rules that out); nothing has changed.
    this->markSegment(s);
    return NoId;
  }
  this->removeSliverOutsideCurve(seg.a, seg.b, v);
  this->Curves[seg.loop].curves[seg.curve] = std::move(spline);
  this->Segments[s].alive = false;
  this->Vertices[v].boundary = true;
  Segment first = seg;
  first.b = v;
  first.t1 = t;
  Segment second = seg;
  second.a = v;
  second.t0 = t;
  this->Segments.push_back(first);
  this->markSegment(static_cast<SegmentId>(this->Segments.size()) - 1);
  this->Segments.push_back(second);
  this->markSegment(static_cast<SegmentId>(this->Segments.size()) - 1);
  return v;
}

// A piece bulging into the meshed domain, split at v after the regions were classified:
// the triangle (a, b, v) between the old chord and the curve lies outside the curved
// domain (the chord is on the domain's outer boundary), so it goes.
void LogicalTriangulation::removeSliverOutsideCurve(VertexId a, VertexId b, VertexId v)
{
  const Side chord = this->findEdge(a, b);
  if (chord[0] == NoId || this->Triangles[chord[0]].n[chord[1]] != NoId ||
    this->Triangles[chord[0]].v[previousSlot(chord[1])] != v)
  {
    return;
  }
  const TriangleId sliver = chord[0];
  Triangle& dead = this->Triangles[sliver];
  dead.alive = false;
  // The neighbours in the order of the sides' opposite corners.
  for (int corner = 0; corner < 3; ++corner)
  {
    const TriangleId u = dead.n[nextSlot(corner)];
    if (u == NoId)
    {
      continue;
    }
    this->relink(u, sliver, NoId);
    this->refreshVertexTriangles(u);
  }
}

// --- Regions -----------------------------------------------------------------------------

void LogicalTriangulation::classifyRegions(bool allEnclosed)
{
  const int count = static_cast<int>(this->Triangles.size());
  std::vector<int> depth(count, -1);
  std::vector<int> innermost(count, -1);
  // Regions form a tree (the loops are disjoint closed curves): a breadth-first fill from
  // the outside reaches each region first through its outer loop.
  std::deque<TriangleId> regionSeeds;
  TriangleId seed = NoId;
  for (TriangleId t = 0; t < count && seed == NoId; ++t)
  {
    if (this->Triangles[t].alive)
    {
      for (const VertexId v : this->Triangles[t].v)
      {
        if (this->Vertices[v].auxiliary)
        {
          seed = t;
        }
      }
    }
  }
  depth[seed] = 0;
  regionSeeds.push_back(seed);
  while (!regionSeeds.empty())
  {
    const TriangleId regionStart = regionSeeds.front();
    regionSeeds.pop_front();
    std::vector<TriangleId> stack{ regionStart };
    while (!stack.empty())
    {
      const TriangleId t = stack.back();
      stack.pop_back();
      for (int side = 0; side < 3; ++side)
      {
        const TriangleId u = this->Triangles[t].n[side];
        if (u == NoId || depth[u] >= 0)
        {
          continue;
        }
        const SegmentId s = this->Triangles[t].segment[side];
        if (s == NoId)
        {
          depth[u] = depth[t];
          innermost[u] = innermost[t];
          stack.push_back(u);
        }
        else
        {
          depth[u] = depth[t] + 1;
          innermost[u] = this->Segments[s].loop;
          regionSeeds.push_back(u);
        }
      }
    }
  }
  for (TriangleId t = 0; t < count; ++t)
  {
    Triangle& tri = this->Triangles[t];
    if (!tri.alive)
    {
      continue;
    }
    const bool meshed = depth[t] > 0 && (allEnclosed || depth[t] % 2 == 1);
    if (meshed)
    {
      tri.objectId = innermost[t];
    }
    else
    {
      tri.alive = false;
    }
  }
  for (TriangleId t = 0; t < count; ++t)
  {
    Triangle& tri = this->Triangles[t];
    if (!tri.alive)
    {
      continue;
    }
    for (TriangleId& across : tri.n)
    {
      if (across != NoId && !this->Triangles[across].alive)
      {
        across = NoId;
      }
    }
    this->refreshVertexTriangles(t);
  }
}

} // namespace bezmesh
