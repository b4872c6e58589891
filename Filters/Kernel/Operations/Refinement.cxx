// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Refinement.h"

#include "Geometry/Constants.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/IdMarks.h"
#include "Operations/DelaunayRefinement.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace bezmesh
{
namespace
{
using Located = LogicalTriangulation::Located;
using Location = LogicalTriangulation::Location;
using Segment = LogicalTriangulation::Segment;
using Touched = LogicalTriangulation::Touched;
using Triangle = LogicalTriangulation::Triangle;

double sizeBound(const RefinementSettings& settings, const Point2& p)
{
  const double h = settings.sizing ? settings.sizing(p) : settings.maxSize;
  return (std::isfinite(h) && h > 0.0) ? h : std::numeric_limits<double>::infinity();
}

bool segmentNeedsSplit(const LogicalTriangulation& lt, SegmentId s,
  const RefinementSettings& settings, bool checkSize)
{
  const Segment& seg = lt.segments()[s];
  if (lt.findEdge(seg.a, seg.b)[0] == NoId)
  {
    return true;
  }
  const Point2& a = lt.vertices()[seg.a].position;
  const Point2& b = lt.vertices()[seg.b].position;
  if (lt.segmentTurn(s) > settings.maxBoundaryTurn)
  {
    return true;
  }
  if (checkSize && (b - a).norm() > sizeBound(settings, 0.5 * (a + b)))
  {
    return true;
  }
  for (const TriangleId t : lt.trianglesNearSegment(s))
  {
    for (const VertexId v : lt.triangles()[t].v)
    {
      if (v != seg.a && v != seg.b && lt.encroaches(s, lt.vertices()[v].position))
      {
        return true;
      }
    }
  }
  return false;
}

// Splits s, queues its halves and the segments the new vertex encroaches on, and (when
// touched) records the triangles around the new vertex and their neighbours.
VertexId splitAndQueue(LogicalTriangulation& lt, SegmentId s, std::deque<SegmentId>& queue,
  Touched* touched, long& splits)
{
  const SegmentId first = static_cast<SegmentId>(lt.segments().size());
  const VertexId v = lt.splitSegment(s);
  if (v == NoId)
  {
    return NoId;
  }
  ++splits;
  queue.push_back(first);
  queue.push_back(first + 1);
  for (const SegmentId near : lt.segmentsNear(v))
  {
    if (lt.encroaches(near, lt.vertices()[v].position))
    {
      queue.push_back(near);
    }
  }
  if (touched)
  {
    for (const TriangleId t : lt.trianglesAround(v))
    {
      touched->triangles.push_back(t);
      // The neighbours in the order of the sides' opposite corners.
      for (int corner = 0; corner < 3; ++corner)
      {
        const TriangleId u = lt.triangles()[t].n[nextSlot(corner)];
        if (u != NoId)
        {
          touched->triangles.push_back(u);
        }
      }
    }
  }
  return v;
}

bool isBad(const LogicalTriangulation& lt, TriangleId t, const RefinementSettings& settings,
  bool& inputAngle)
{
  inputAngle = false;
  const Triangle& tri = lt.triangles()[t];
  const auto& vertices = lt.vertices();
  const Point2& a = vertices[tri.v[0]].position;
  const Point2& b = vertices[tri.v[1]].position;
  const Point2& c = vertices[tri.v[2]].position;
  const double longest = std::max({ (b - a).norm(), (c - b).norm(), (a - c).norm() });
  if (longest > sizeBound(settings, (a + b + c) / 3.0))
  {
    return true;
  }
  const std::array<double, 3> angles = triangleAngles(a, b, c);
  const int k = static_cast<int>(std::min_element(angles.begin(), angles.end()) - angles.begin());
  if (angles[k] >= settings.minAngle)
  {
    return false;
  }
  // The small angle at corner k lies between sides k and previousSlot(k).
  if (tri.segment[k] != NoId && tri.segment[previousSlot(k)] != NoId)
  {
    inputAngle = true;
    return false;
  }
  // Shortest edge (opposite k) joining two curves that end at a common corner with a small
  // angle: the lopped corner's triangle, which refinement cannot improve.
  const VertexId p = tri.v[nextSlot(k)];
  const VertexId q = tri.v[previousSlot(k)];
  if (vertices[p].boundary && vertices[q].boundary)
  {
    const VertexId apex = tri.v[k];
    if (vertices[apex].corner)
    {
      auto onCurveAt = [&lt](VertexId v, VertexId corner)
      {
        for (const SegmentId s : lt.segmentsNear(v))
        {
          const Segment& seg = lt.segments()[s];
          if (seg.alive && (seg.a == v || seg.b == v))
          {
            const std::array<VertexId, 2>& ends = lt.curveEnds(seg.loop, seg.curve);
            if (ends[0] == corner || ends[1] == corner)
            {
              return seg.curve;
            }
          }
        }
        return -1;
      };
      const int cp = onCurveAt(p, apex);
      const int cq = onCurveAt(q, apex);
      if (cp >= 0 && cq >= 0 && cp != cq)
      {
        inputAngle = true;
        return false;
      }
    }
  }
  return true;
}

// Segments on the sides of the triangles whose circumcircle holds p (reached from t without
// crossing a segment), and of their neighbours.
std::vector<SegmentId> cavitySegments(const LogicalTriangulation& lt, TriangleId t, const Point2& p)
{
  const auto& triangles = lt.triangles();
  const auto& vertices = lt.vertices();
  constexpr std::size_t maxCavity = 10000;
  std::vector<TriangleId> cavity{ t };
  IdMarks seen(triangles.size(), false);
  seen.mark(t);
  for (std::size_t k = 0; k < cavity.size() && cavity.size() < maxCavity; ++k)
  {
    const Triangle& tri = triangles[cavity[k]];
    // The sides in the order of their opposite corners.
    for (int corner = 0; corner < 3; ++corner)
    {
      const int side = nextSlot(corner);
      const TriangleId u = tri.n[side];
      if (u == NoId || seen.has(u) || tri.segment[side] != NoId)
      {
        continue;
      }
      const Triangle& other = triangles[u];
      if (incircle(vertices[other.v[0]].position, vertices[other.v[1]].position,
            vertices[other.v[2]].position, p) == Sign::Positive)
      {
        seen.mark(u);
        cavity.push_back(u);
      }
    }
  }
  std::vector<SegmentId> result;
  const std::size_t inner = cavity.size();
  for (std::size_t k = 0; k < inner; ++k)
  {
    for (const TriangleId u : triangles[cavity[k]].n)
    {
      if (u != NoId && !seen.has(u))
      {
        seen.mark(u);
        cavity.push_back(u);
      }
    }
  }
  for (const TriangleId c : cavity)
  {
    for (const SegmentId s : triangles[c].segment)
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
} // namespace

Status recoverBoundary(
  LogicalTriangulation& lt, const RefinementSettings& settings, long& insertions, long& splits)
{
  std::deque<SegmentId> queue;
  for (std::size_t s = 0; s < lt.segments().size(); ++s)
  {
    queue.push_back(static_cast<SegmentId>(s));
  }
  while (!queue.empty())
  {
    const SegmentId s = queue.front();
    queue.pop_front();
    if (!lt.segments()[s].alive)
    {
      continue;
    }
    if (!segmentNeedsSplit(lt, s, settings, false))
    {
      lt.markSegment(s);
      continue;
    }
    if (insertions >= settings.maxInsertions)
    {
      return Status::error(StatusCode::BudgetExhausted,
        "triangulate: boundary recovery ran out of its insertion budget (" +
          std::to_string(settings.maxInsertions) + ")");
    }
    if (splitAndQueue(lt, s, queue, nullptr, splits) == NoId)
    {
      return Status::error(StatusCode::Degenerate,
        "triangulate: boundary recovery could not insert a knot point of loop " +
          std::to_string(lt.segments()[s].loop));
    }
    ++insertions;
  }
  // Every alive segment is an edge now; mark all (later splits may have unmarked none, but
  // marking is idempotent).
  for (std::size_t k = 0; k < lt.segments().size(); ++k)
  {
    const Segment& seg = lt.segments()[k];
    if (seg.alive)
    {
      if (lt.findEdge(seg.a, seg.b)[0] == NoId)
      {
        return Status::error(StatusCode::Degenerate,
          "triangulate: a boundary piece of loop " + std::to_string(seg.loop) +
            " could not be recovered");
      }
      lt.markSegment(static_cast<SegmentId>(k));
    }
  }
  return Status::ok();
}

long inputAngleTriangles(const LogicalTriangulation& lt, const RefinementSettings& settings)
{
  long count = 0;
  for (std::size_t t = 0; t < lt.triangles().size(); ++t)
  {
    bool inputAngle = false;
    if (lt.triangles()[t].alive && !isBad(lt, static_cast<TriangleId>(t), settings, inputAngle) &&
      inputAngle)
    {
      ++count;
    }
  }
  return count;
}

void RefinementSettings::setInsertionBudget(long insertions)
{
  constexpr long most = std::numeric_limits<long>::max();
  this->maxInsertions = insertions;
  this->maxIterations =
    insertions > most / IterationsPerInsertion ? most : IterationsPerInsertion * insertions;
}

namespace
{
// The working triangulation's side of refineDelaunay: segments are the pieces; bad
// triangles are queued with their corners, so that a queued id whose triangle was since
// replaced is recognised as stale; every visit counts against the iteration budget, every
// split or insertion against the insertion budget.
class WorkingTriangulationRefiner
{
public:
  using Piece = SegmentId;

  WorkingTriangulationRefiner(LogicalTriangulation& lt, const RefinementSettings& settings)
    : Lt(lt)
    , Settings(settings)
  {
    for (std::size_t s = 0; s < lt.segments().size(); ++s)
    {
      if (lt.segments()[s].alive)
      {
        this->Segments.push_back(static_cast<SegmentId>(s));
      }
    }
    for (std::size_t t = 0; t < lt.triangles().size(); ++t)
    {
      this->enqueue(static_cast<TriangleId>(t));
    }
  }

  RefinementReport Report;
  long Insertions = 0;

  bool keepGoing()
  {
    if (!this->budgetLeft() || (this->Segments.empty() && this->Triangles.empty()))
    {
      return false;
    }
    ++this->Report.iterations;
    return true;
  }

  std::optional<SegmentId> nextPiece()
  {
    if (this->Segments.empty())
    {
      return std::nullopt;
    }
    const SegmentId s = this->Segments.front();
    this->Segments.pop_front();
    return s;
  }

  void refinePiece(SegmentId s)
  {
    if (!this->Lt.segments()[s].alive || !segmentNeedsSplit(this->Lt, s, this->Settings, true))
    {
      return;
    }
    Touched touched;
    if (splitAndQueue(this->Lt, s, this->Segments, &touched, this->Report.boundarySplits) != NoId)
    {
      ++this->Insertions;
      this->enqueueTouched(touched);
    }
  }

  std::optional<TriangleId> nextTriangle()
  {
    if (this->Triangles.empty())
    {
      return std::nullopt;
    }
    const auto [t, corners] = this->Triangles.front();
    this->Triangles.pop_front();
    this->Corners = corners;
    return t;
  }

  bool needsCircumcentre(TriangleId t) const
  {
    const Triangle& tri = this->Lt.triangles()[t];
    bool inputAngle = false;
    return tri.alive && tri.v == this->Corners && isBad(this->Lt, t, this->Settings, inputAngle);
  }

  Point2 circumcentre(TriangleId t) const
  {
    const Triangle& tri = this->Lt.triangles()[t];
    const auto& vertices = this->Lt.vertices();
    return bezmesh::circumcentre(vertices[tri.v[0]].position, vertices[tri.v[1]].position,
      vertices[tri.v[2]].position);
  }

  RefinementWalk<SegmentId> walkTowards(TriangleId t, const Point2& c) const
  {
    RefinementWalk<SegmentId> walk;
    const Located where = this->Lt.walkTowards(t, c, walk.blocking);
    if (walk.blocking == NoId &&
      (where.where == Location::InTriangle || where.where == Location::OnEdge))
    {
      walk.host = where.triangle;
    }
    return walk;
  }

  std::vector<SegmentId> encroachedPieces(TriangleId host, const Point2& c) const
  {
    std::vector<SegmentId> encroached;
    for (const SegmentId s : cavitySegments(this->Lt, host, c))
    {
      if (this->Lt.encroaches(s, c))
      {
        encroached.push_back(s);
      }
    }
    return encroached;
  }

  // Splits the segments (within the budget), and visits t again if it is still there.
  void splitInstead(TriangleId t, const std::vector<SegmentId>& segments)
  {
    Touched touched;
    for (const SegmentId s : segments)
    {
      if (this->Lt.segments()[s].alive && this->budgetLeft() &&
        splitAndQueue(this->Lt, s, this->Segments, &touched, this->Report.boundarySplits) != NoId)
      {
        ++this->Insertions;
      }
    }
    this->enqueueTouched(touched);
    const Triangle& tri = this->Lt.triangles()[t];
    if (tri.alive && tri.v == this->Corners)
    {
      this->Triangles.push_back({ t, this->Corners });
    }
  }

  // After classifyRegions a walk always ends in a triangle or at a segment: nothing to do.
  void noPlaceFor(TriangleId) {}

  void insertCircumcentre(TriangleId, TriangleId host, const Point2& c)
  {
    Touched touched;
    if (this->Lt.insertPoint(c, host, &touched) != NoId)
    {
      ++this->Insertions;
      ++this->Report.circumcentres;
      this->enqueueTouched(touched);
    }
  }

private:
  LogicalTriangulation& Lt;
  const RefinementSettings& Settings;
  std::deque<SegmentId> Segments;
  std::deque<std::pair<TriangleId, std::array<VertexId, 3>>> Triangles;
  std::array<VertexId, 3> Corners{ { NoId, NoId, NoId } }; // of the triangle visited

  bool budgetLeft()
  {
    if (this->Insertions >= this->Settings.maxInsertions ||
      this->Report.iterations >= this->Settings.maxIterations)
    {
      this->Report.budgetHit = true;
      return false;
    }
    return true;
  }

  void enqueue(TriangleId t)
  {
    const Triangle& tri = this->Lt.triangles()[t];
    bool inputAngle = false;
    if (tri.alive && isBad(this->Lt, t, this->Settings, inputAngle))
    {
      this->Triangles.push_back({ t, tri.v });
    }
  }

  void enqueueTouched(const Touched& touched)
  {
    for (const TriangleId t : touched.triangles)
    {
      this->enqueue(t);
    }
  }
};
} // namespace

RefinementReport refine(LogicalTriangulation& lt, const RefinementSettings& settings)
{
  WorkingTriangulationRefiner refiner(lt, settings);
  refineDelaunay(refiner);
  RefinementReport report = refiner.Report;
  report.skippedInputAngle = inputAngleTriangles(lt, settings);
  if (report.budgetHit)
  {
    report.status = Status::error(StatusCode::BudgetExhausted,
      "refine: budget exhausted after " + std::to_string(refiner.Insertions) +
        " insertions and " + std::to_string(report.iterations) +
        " iterations; the mesh is consistent but may keep triangles below the quality bound");
  }
  return report;
}

} // namespace bezmesh
