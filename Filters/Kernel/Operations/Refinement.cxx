#include "Operations/Refinement.h"

#include "Geometry/Constants.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/IdMarks.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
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

RefinementReport refine(LogicalTriangulation& lt, const RefinementSettings& settings)
{
  RefinementReport report;
  const auto& triangles = lt.triangles();
  const auto& vertices = lt.vertices();
  std::deque<SegmentId> segmentQueue;
  for (std::size_t s = 0; s < lt.segments().size(); ++s)
  {
    if (lt.segments()[s].alive)
    {
      segmentQueue.push_back(static_cast<SegmentId>(s));
    }
  }
  // Bad triangles are queued with their corners, so a queued id whose triangle was since
  // replaced is recognised as stale.
  std::deque<std::pair<TriangleId, std::array<VertexId, 3>>> triangleQueue;
  auto enqueue = [&](TriangleId t)
  {
    bool inputAngle = false;
    if (triangles[t].alive && isBad(lt, t, settings, inputAngle))
    {
      triangleQueue.push_back({ t, triangles[t].v });
    }
  };
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    enqueue(static_cast<TriangleId>(t));
  }
  long insertions = 0;
  auto budgetLeft = [&]()
  {
    if (insertions >= settings.maxInsertions || report.iterations >= settings.maxIterations)
    {
      report.budgetHit = true;
      return false;
    }
    return true;
  };
  auto touchedToQueue = [&](const Touched& touched)
  {
    for (const TriangleId t : touched.triangles)
    {
      enqueue(t);
    }
  };
  while (budgetLeft() && (!segmentQueue.empty() || !triangleQueue.empty()))
  {
    ++report.iterations;
    if (!segmentQueue.empty())
    {
      const SegmentId s = segmentQueue.front();
      segmentQueue.pop_front();
      if (!lt.segments()[s].alive || !segmentNeedsSplit(lt, s, settings, true))
      {
        continue;
      }
      Touched touched;
      if (splitAndQueue(lt, s, segmentQueue, &touched, report.boundarySplits) != NoId)
      {
        ++insertions;
        touchedToQueue(touched);
      }
      continue;
    }
    const auto [t, corners] = triangleQueue.front();
    triangleQueue.pop_front();
    const Triangle& tri = triangles[t];
    bool inputAngle = false;
    if (!tri.alive || tri.v != corners || !isBad(lt, t, settings, inputAngle))
    {
      continue;
    }
    const Point2 c = circumcentre(vertices[tri.v[0]].position, vertices[tri.v[1]].position,
      vertices[tri.v[2]].position);
    SegmentId hit = NoId;
    const Located where = lt.walkTowards(t, c, hit);
    std::vector<SegmentId> encroached;
    if (hit != NoId)
    {
      encroached.push_back(hit);
    }
    else if (where.where == Location::InTriangle || where.where == Location::OnEdge)
    {
      for (const SegmentId s : cavitySegments(lt, where.triangle, c))
      {
        if (lt.encroaches(s, c))
        {
          encroached.push_back(s);
        }
      }
    }
    else
    {
      continue; // outside without a segment (cannot happen after classifyRegions) or on a vertex
    }
    if (!encroached.empty())
    {
      Touched touched;
      for (const SegmentId s : encroached)
      {
        if (lt.segments()[s].alive && budgetLeft())
        {
          if (splitAndQueue(lt, s, segmentQueue, &touched, report.boundarySplits) != NoId)
          {
            ++insertions;
          }
        }
      }
      touchedToQueue(touched);
      if (triangles[t].alive && triangles[t].v == corners)
      {
        triangleQueue.push_back({ t, corners });
      }
      continue;
    }
    Touched touched;
    if (lt.insertPoint(c, where.triangle, &touched) != NoId)
    {
      ++insertions;
      ++report.circumcentres;
      touchedToQueue(touched);
    }
  }
  report.skippedInputAngle = inputAngleTriangles(lt, settings);
  if (report.budgetHit)
  {
    report.status = Status::error(StatusCode::BudgetExhausted,
      "refine: budget exhausted after " + std::to_string(insertions) + " insertions and " +
        std::to_string(report.iterations) + " iterations; the mesh is consistent but may "
        "keep triangles below the quality bound");
  }
  return report;
}

} // namespace bezmesh
