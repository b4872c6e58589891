// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Triangulate.h"

#include "Geometry/Constants.h"
#include "Geometry/MortonOrder.h"
#include "Geometry/Shapes.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/Smoothing.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace bezmesh
{
namespace
{
struct PieceBox
{
  std::array<Point2, 3> points;
  Point2 low;
  Point2 high;
  int loop;
  int curve;
  int piece;
};

void setBox(PieceBox& box)
{
  box.low = box.points[0].cwiseMin(box.points[1]).cwiseMin(box.points[2]);
  box.high = box.points[0].cwiseMax(box.points[1]).cwiseMax(box.points[2]);
}

bool boxesMeet(const PieceBox& a, const PieceBox& b)
{
  return a.low.x() <= b.high.x() && b.low.x() <= a.high.x() && a.low.y() <= b.high.y() &&
    b.low.y() <= a.high.y();
}

std::array<PieceBox, 2> halves(const PieceBox& box)
{
  const Point2 m01 = 0.5 * (box.points[0] + box.points[1]);
  const Point2 m12 = 0.5 * (box.points[1] + box.points[2]);
  const Point2 m = 0.5 * (m01 + m12);
  PieceBox first = box;
  first.points = { { box.points[0], m01, m } };
  PieceBox second = box;
  second.points = { { m, m12, box.points[2] } };
  setBox(first);
  setBox(second);
  return { { first, second } };
}

// Do two quadratic pieces come closer than resolution? Bounding boxes of de Casteljau halves
// (each piece lies in its control points' box), the larger piece split first.
bool piecesMeet(const PieceBox& a, const PieceBox& b, double resolution, int& budget)
{
  if (!boxesMeet(a, b))
  {
    return false;
  }
  if (--budget < 0)
  {
    return true; // undecided counts as meeting: the caller refuses the input
  }
  const double sa = (a.high - a.low).maxCoeff();
  const double sb = (b.high - b.low).maxCoeff();
  if (std::max(sa, sb) < resolution)
  {
    return true;
  }
  if (sa >= sb)
  {
    for (const PieceBox& h : halves(a))
    {
      if (piecesMeet(h, b, resolution, budget))
      {
        return true;
      }
    }
    return false;
  }
  for (const PieceBox& h : halves(b))
  {
    if (piecesMeet(a, h, resolution, budget))
    {
      return true;
    }
  }
  return false;
}

std::string where(std::size_t loop, std::size_t curve)
{
  return "loop " + std::to_string(loop) + " curve " + std::to_string(curve);
}

double loopArea(const BoundaryLoop& loop)
{
  double area = 0.0;
  for (const QuadraticBSpline& s : loop.curves)
  {
    for (int i = 0; i < s.pieceCount(); ++i)
    {
      const Point2 p0 = s.knotPoint(i);
      const Point2 p2 = s.knotPoint(i + 1);
      const Point2 p1 = s.deBoorPoint(s.middlePointIndex(i));
      area += 0.5 * cross(p0, p2) + (2.0 / 3.0) * 0.5 * cross(p1 - p0, p2 - p0);
    }
  }
  return area;
}

Status checkSettings(const TriangulationSettings& settings)
{
  const RefinementSettings& r = settings.refinement;
  auto bad = [](const std::string& message)
  { return Status::error(StatusCode::InvalidInput, "triangulate: " + message); };
  if (!(r.minAngle > 0.0 && r.minAngle <= maxTerminatingMinAngle))
  {
    return bad("minAngle " + std::to_string(r.minAngle) +
      " rad is outside (0, 0.6]: Delaunay refinement does not terminate above about 34 degrees");
  }
  if (!(std::isfinite(r.maxSize) && r.maxSize >= 0.0))
  {
    return bad("maxSize must be finite and >= 0");
  }
  if (!(r.maxBoundaryTurn > 0.0 && r.maxBoundaryTurn <= 0.25 * Pi + 1e-12))
  {
    return bad("maxBoundaryTurn must lie in (0, pi/4]");
  }
  if (r.maxInsertions < 1 || r.maxIterations < 1 || settings.maxValidityRounds < 0)
  {
    return bad("budgets must be positive");
  }
  if (settings.certification.maxSubTriangles < 1)
  {
    return bad("certification.maxSubTriangles must be >= 1");
  }
  return Status::ok();
}
} // namespace

Status checkTriangulationInput(const Boundary& boundary, const TriangulationSettings& settings)
{
  const Status settingsStatus = checkSettings(settings);
  if (!settingsStatus.isOk())
  {
    return settingsStatus;
  }
  auto bad = [](const std::string& message)
  { return Status::error(StatusCode::InvalidInput, "triangulate: " + message); };
  if (boundary.empty())
  {
    return bad("the boundary has no loop");
  }
  const Status shapes = checkBoundary(boundary);
  if (!shapes.isOk())
  {
    return Status::error(StatusCode::InvalidInput, "triangulate: " + shapes.message());
  }
  Point2 low(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Point2 high = -low;
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const BoundaryLoop& loop = boundary[l];
    if (loop.curves.empty())
    {
      return bad("loop " + std::to_string(l) + " has no curve");
    }
    const bool closed = loop.curves.front().isClosed();
    if (closed && loop.curves.size() != 1)
    {
      return bad("loop " + std::to_string(l) +
        " mixes a closed curve with others (a loop is one closed curve or a chain of open ones)");
    }
    for (std::size_t c = 0; c < loop.curves.size(); ++c)
    {
      const QuadraticBSpline& s = loop.curves[c];
      if (s.isClosed() != closed)
      {
        return bad(where(l, c) + " is closed inside a chain of open curves");
      }
      if (!closed)
      {
        const QuadraticBSpline& next = loop.curves[(c + 1) % loop.curves.size()];
        if (s.knotPoint(s.pieceCount()) != next.knotPoint(0))
        {
          return bad(where(l, c) + " does not end exactly where the next curve of the loop starts");
        }
      }
      for (const Point2& p : s.deBoorPoints())
      {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
    }
  }
  const double extent = (high - low).maxCoeff();
  if (!(extent > 0.0))
  {
    return bad("the boundary has zero extent");
  }
  // Knot points: distinct (to 1e-12 of the extent), corners shared only along a chain.
  struct Knot
  {
    Point2 p;
    std::size_t loop;
    std::size_t curve;
  };
  std::vector<Knot> knots;
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    for (std::size_t c = 0; c < boundary[l].curves.size(); ++c)
    {
      const QuadraticBSpline& s = boundary[l].curves[c];
      const PointList points = s.knotPoints();
      // Open curves: leave out the end point, the next curve's start.
      const std::size_t count = s.isClosed() ? points.size() : points.size() - 1;
      for (std::size_t k = 0; k < count; ++k)
      {
        knots.push_back({ points[k], l, c });
      }
    }
  }
  std::sort(knots.begin(), knots.end(),
    [](const Knot& a, const Knot& b) { return a.p.x() < b.p.x(); });
  const double duplicateDistance = 1e-12 * extent;
  for (std::size_t i = 0; i < knots.size(); ++i)
  {
    for (std::size_t j = i + 1; j < knots.size() && knots[j].p.x() - knots[i].p.x() <= duplicateDistance; ++j)
    {
      if ((knots[j].p - knots[i].p).norm() <= duplicateDistance)
      {
        return bad("duplicate points: " + where(knots[i].loop, knots[i].curve) + " and " +
          where(knots[j].loop, knots[j].curve) + " have knot points closer than 1e-12 of the extent");
      }
    }
  }
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const double area = loopArea(boundary[l]);
    if (!(std::abs(area) > 1e-12 * extent * extent))
    {
      return bad("loop " + std::to_string(l) + " is degenerate (zero area)");
    }
    // A loop of one open curve (a teardrop) meets itself at its corner by construction;
    // findSelfIntersection would report that, so such a curve is left to checkBoundary
    // above, which tests its two halves and their meeting.
    const bool teardrop = boundary[l].curves.size() == 1 && !boundary[l].curves[0].isClosed();
    for (std::size_t c = 0; c < boundary[l].curves.size() && !teardrop; ++c)
    {
      const SelfIntersection self = boundary[l].curves[c].findSelfIntersection();
      if (!self.status.isOk() || self.found)
      {
        return bad(where(l, c) + " intersects itself (pieces " + std::to_string(self.pieceA) +
          " and " + std::to_string(self.pieceB) + ")");
      }
    }
  }
  // Pieces of different curves: none may meet, except consecutive curves of a chain at
  // their shared corner (such pairs are skipped).
  std::vector<PieceBox> pieces;
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    for (std::size_t c = 0; c < boundary[l].curves.size(); ++c)
    {
      const QuadraticBSpline& s = boundary[l].curves[c];
      for (int i = 0; i < s.pieceCount(); ++i)
      {
        PieceBox box;
        box.points = { { s.knotPoint(i), s.deBoorPoint(s.middlePointIndex(i)), s.knotPoint(i + 1) } };
        box.loop = static_cast<int>(l);
        box.curve = static_cast<int>(c);
        box.piece = i;
        setBox(box);
        pieces.push_back(box);
      }
    }
  }
  std::sort(pieces.begin(), pieces.end(),
    [](const PieceBox& a, const PieceBox& b) { return a.low.x() < b.low.x(); });
  const double resolution = 1e-10 * extent;
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    for (std::size_t j = i + 1; j < pieces.size() && pieces[j].low.x() <= pieces[i].high.x(); ++j)
    {
      const PieceBox& a = pieces[i];
      const PieceBox& b = pieces[j];
      if (a.loop == b.loop && a.curve == b.curve)
      {
        continue; // findSelfIntersection covered it
      }
      const bool shareEnd = a.points[0] == b.points[0] || a.points[0] == b.points[2] ||
        a.points[2] == b.points[0] || a.points[2] == b.points[2];
      if (shareEnd && a.loop == b.loop)
      {
        continue;
      }
      int budget = 20000;
      if (piecesMeet(a, b, resolution, budget))
      {
        return bad(where(a.loop, a.curve) + " meets " + where(b.loop, b.curve) +
          (a.loop == b.loop ? "" : ": loops overlap or touch"));
      }
    }
  }
  return Status::ok();
}

namespace
{
QuadraticTriangle controlTriangle(const LogicalTriangulation& lt, int t)
{
  const LogicalTriangulation::Triangle& tri = lt.triangles()[t];
  QuadraticTriangle q;
  for (int i = 0; i < 3; ++i)
  {
    q[i] = lt.vertices()[tri.v[i]].position;
  }
  // VTK edge k joins corners k and k+1, as side k does.
  for (int k = 0; k < 3; ++k)
  {
    const SegmentId s = tri.segment[k];
    q[3 + k] = s != NoId ? lt.segmentControlPoint(s) : 0.5 * (q[k] + q[nextSlot(k)]);
  }
  return q;
}

TriangulationResult failure(Status status)
{
  TriangulationResult result;
  result.status = std::move(status);
  return result;
}

// The alive logical triangles along a Morton curve through their centroids: refinement
// reuses dead slots anywhere, so the slot order scatters neighbours over the mesh's arrays.
std::vector<int> trianglesInMortonOrder(const LogicalTriangulation& lt)
{
  const auto& vertices = lt.vertices();
  const auto& triangles = lt.triangles();
  std::vector<int> alive;
  PointList centroids;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    if (triangles[t].alive)
    {
      const auto& v = triangles[t].v;
      alive.push_back(static_cast<int>(t));
      centroids.push_back(
        (vertices[v[0]].position + vertices[v[1]].position + vertices[v[2]].position) / 3.0);
    }
  }
  return inMortonOrder(alive, centroids);
}

// The mesh of the alive triangles: interior edges straight, boundary edges the pieces;
// triangles in Morton order, vertices in the order the triangles first reach them.
// sourceTriangle[t] is the logical triangle of mesh triangle t (fromTriangles numbers the
// triangles in input order).
CurvedMesh buildMesh(const LogicalTriangulation& lt, std::vector<int>& sourceTriangle)
{
  sourceTriangle.clear();
  const auto& vertices = lt.vertices();
  const auto& triangles = lt.triangles();
  const auto& segments = lt.segments();
  std::vector<VertexId> newId(vertices.size(), NoId);
  MeshInput input;
  for (const int t : trianglesInMortonOrder(lt))
  {
    std::array<VertexId, 3> ids{};
    for (int i = 0; i < 3; ++i)
    {
      const int v = triangles[t].v[i];
      if (newId[v] == NoId)
      {
        newId[v] = static_cast<VertexId>(input.vertices.size());
        input.vertices.push_back(vertices[v].position);
        input.corners.push_back(vertices[v].corner ? 1 : 0);
      }
      ids[i] = newId[v];
    }
    input.triangles.push_back(ids);
    sourceTriangle.push_back(static_cast<int>(t));
    const QuadraticTriangle q = controlTriangle(lt, static_cast<int>(t));
    input.edgeControlPoints.push_back({ { q[3], q[4], q[5] } });
    input.objectIds.push_back(triangles[t].objectId);
  }
  input.vertexBoundary.resize(input.vertices.size());
  for (const LogicalTriangulation::Segment& seg : segments)
  {
    if (!seg.alive || newId[seg.a] == NoId || newId[seg.b] == NoId)
    {
      continue;
    }
    const QuadraticBSpline& spline = lt.boundary()[seg.loop].curves[seg.curve];
    VertexBoundaryTag& start = input.vertexBoundary[newId[seg.a]];
    start.loop = seg.loop;
    start.curve = seg.curve;
    start.parameter = seg.t0;
    if (seg.t1 == spline.lastParameter())
    {
      VertexBoundaryTag& end = input.vertexBoundary[newId[seg.b]];
      end.loop = seg.loop;
      end.endingCurve = seg.curve;
      end.endingParameter = seg.t1;
    }
  }
  CurvedMesh mesh = CurvedMesh::fromTriangles(input);
  // Tag every piece explicitly (fromTriangles derives tags for edges with one triangle only;
  // under AllEnclosed a loop between two meshed regions has triangles on both sides).
  for (const LogicalTriangulation::Segment& seg : segments)
  {
    if (!seg.alive || newId[seg.a] == NoId || newId[seg.b] == NoId)
    {
      continue;
    }
    const QuadraticBSpline& spline = lt.boundary()[seg.loop].curves[seg.curve];
    EdgeBoundaryTag tag;
    tag.loop = seg.loop;
    tag.curve = seg.curve;
    tag.piece = spline.pieceAt(0.5 * (seg.t0 + seg.t1));
    tag.startParameter = seg.t0;
    tag.endParameter = seg.t1;
    const EdgeId e = mesh.edgeBetween(newId[seg.a], newId[seg.b]);
    CurvedMeshBuilder(mesh).setEdgeBoundary(e, tag, newId[seg.a]);
  }
  return mesh;
}

struct CertifiedMesh
{
  CurvedMesh mesh;
  int smoothedEdges = 0;             // interior edges whose control point moved
  std::vector<int> segmentsToSplit;  // pieces next to triangles still not certified valid
  double minLower = std::numeric_limits<double>::infinity();
  bool flatTriangle = false;         // an uncertified triangle without a curved piece
};

bool smoothable(const CurvedMesh& mesh, EdgeId e)
{
  const MeshEdge& edge = mesh.edge(e);
  return !edge.boundary.isTagged() && edge.triangles[0] != NoId && edge.triangles[1] != NoId;
}

// Step 6: curving, smoothing and certification. Control-point smoothing (Smoothing.h) runs
// on the interior edges of the triangles that are not certified valid only, one control
// point at a time; smoothEdge accepts a position only when the whole star is certified
// valid, so no triangle gets worse. A sweep repeats while it moved something: a star may
// become smoothable once its other triangle was repaired through another edge.
CertifiedMesh curveAndCertify(const LogicalTriangulation& lt, const SubdivisionOptions& certification)
{
  CertifiedMesh out;
  std::vector<int> source;
  out.mesh = buildMesh(lt, source);
  CurvedMesh& mesh = out.mesh;
  mesh.setValidityOptions(certification);
  std::vector<ValidityCertificate> certificates(static_cast<std::size_t>(mesh.triangleIdEnd()));
  std::vector<TriangleId> uncertified;
  for (TriangleId t : mesh.triangleIds())
  {
    certificates[t] = mesh.certify(t);
    if (certificates[t].validity != Validity::Valid)
    {
      uncertified.push_back(t);
    }
  }
  auto isCertified = [&](TriangleId t) { return certificates[t].validity == Validity::Valid; };
  SmoothingOptions smoothing;
  smoothing.validity = certification;
  std::vector<char> moved(static_cast<std::size_t>(mesh.edgeIdEnd()), 0);
  constexpr int maxSweeps = 3;
  for (int sweep = 0, progress = 1; sweep < maxSweeps && progress > 0; ++sweep)
  {
    progress = 0;
    for (TriangleId t : uncertified)
    {
      for (int i = 0; i < 3 && !isCertified(t); ++i)
      {
        const EdgeId e = mesh.triangle(t).e[i];
        if (!smoothable(mesh, e) || !smoothEdge(mesh, e, smoothing).moved)
        {
          continue;
        }
        moved[e] = 1;
        ++progress;
        for (TriangleId u : mesh.edge(e).triangles)
        {
          certificates[u] = mesh.certify(u);
        }
      }
    }
  }
  out.smoothedEdges = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  for (TriangleId t : mesh.triangleIds())
  {
    if (isCertified(t))
    {
      out.minLower = std::min(out.minLower, certificates[t].lowerBound);
      continue;
    }
    bool curvedPiece = false;
    for (int s : lt.triangles()[source[t]].segment)
    {
      if (s >= 0)
      {
        out.segmentsToSplit.push_back(s);
        curvedPiece = true;
      }
    }
    out.flatTriangle = out.flatTriangle || !curvedPiece;
  }
  std::sort(out.segmentsToSplit.begin(), out.segmentsToSplit.end());
  out.segmentsToSplit.erase(
    std::unique(out.segmentsToSplit.begin(), out.segmentsToSplit.end()), out.segmentsToSplit.end());
  return out;
}
} // namespace

TriangulationResult triangulate(const Boundary& boundary, const TriangulationSettings& settings)
{
  const Status input = checkTriangulationInput(boundary, settings);
  if (!input.isOk())
  {
    return failure(input);
  }
  TriangulationReport report;
  LogicalTriangulation lt(boundary);
  long insertions = 0;
  long splits = 0;
  const Status recovered = recoverBoundary(lt, settings.refinement, insertions, splits);
  if (!recovered.isOk())
  {
    return failure(recovered);
  }
  report.boundarySplits += splits;
  lt.classifyRegions(settings.regionRule == RegionRule::AllEnclosed);
  if (lt.aliveTriangleCount() == 0)
  {
    return failure(Status::error(StatusCode::Degenerate,
      "triangulate: no region is meshed under the region rule"));
  }
  RefinementSettings refinement = settings.refinement;
  refinement.maxInsertions = std::max(1L, refinement.maxInsertions - insertions);
  Status status;
  CurvedMesh mesh;
  for (int round = 0;; ++round)
  {
    // Once a budget is hit, later rounds only split the pieces next to uncertified
    // triangles, without refining again.
    const RefinementReport refined = report.budgetHit ? RefinementReport() : refine(lt, refinement);
    report.circumcentres += refined.circumcentres;
    report.boundarySplits += refined.boundarySplits;
    refinement.maxInsertions =
      std::max(1L, refinement.maxInsertions - refined.circumcentres - refined.boundarySplits);
    if (refined.budgetHit)
    {
      report.budgetHit = true;
      status = refined.status;
    }
    if (refined.budgetHit && round == 0)
    {
      // The size or quality loop ended early; elements next to curved pieces may be left
      // too thin to be valid. A repair pass with the quality bound only (no size bound,
      // which is what drives the refinement far), on the default budgets (quality refinement
      // alone terminates: Ruppert), makes them valid.
      RefinementSettings repair = settings.refinement;
      repair.maxSize = 0.0;
      repair.sizing = nullptr;
      repair.maxInsertions = RefinementSettings().maxInsertions;
      repair.maxIterations = RefinementSettings().maxIterations;
      const RefinementReport repaired = refine(lt, repair);
      report.circumcentres += repaired.circumcentres;
      report.boundarySplits += repaired.boundarySplits;
      if (repaired.budgetHit)
      {
        return failure(Status::error(StatusCode::BudgetExhausted,
          "triangulate: the budget ran out twice (refinement, then the validity repair); "
          "no valid mesh"));
      }
    }
    // Curve and certify: the mesh with straight interior edges; the interior control
    // points of triangles not certified valid are smoothed; the curved pieces of those
    // that stay uncertified are split, and the next round refines again.
    CertifiedMesh curved = curveAndCertify(lt, settings.certification);
    report.validityRounds = round;
    if (curved.flatTriangle)
    {
      return failure(Status::error(StatusCode::Degenerate,
        "triangulate: a straight triangle is not valid (flat logical triangle)"));
    }
    if (curved.segmentsToSplit.empty())
    {
      mesh = std::move(curved.mesh);
      report.minJacobianLower = curved.minLower;
      report.smoothedEdges = curved.smoothedEdges;
      break;
    }
    if (round >= settings.maxValidityRounds)
    {
      return failure(Status::error(StatusCode::Degenerate,
        "triangulate: " + std::to_string(curved.segmentsToSplit.size()) +
          " boundary pieces still border triangles not certified valid after " +
          std::to_string(round) + " rounds of smoothing and splitting"));
    }
    for (int s : curved.segmentsToSplit)
    {
      if (lt.segments()[s].alive && lt.splitSegment(s) >= 0)
      {
        ++report.boundarySplits;
      }
    }
  }

  TriangulationResult result;
  result.mesh = std::move(mesh);
  result.status = status;
  report.triangles = result.mesh.triangleCount();
  report.vertices = result.mesh.vertexCount();
  report.minAngle = std::numeric_limits<double>::infinity();
  for (TriangleId t : result.mesh.triangleIds())
  {
    report.minAngle = std::min(report.minAngle, logicalMinAngle(result.mesh.bezierTriangle(t)));
  }
  report.skippedInputAngle = inputAngleTriangles(lt, settings.refinement);
  for (const LogicalTriangulation::Segment& seg : lt.segments())
  {
    if (seg.alive)
    {
      ++report.boundaryPieces;
      report.maxBoundaryChord = std::max(report.maxBoundaryChord,
        (lt.vertices()[seg.b].position - lt.vertices()[seg.a].position).norm());
    }
  }
  result.report = report;
  return result;
}

} // namespace bezmesh
