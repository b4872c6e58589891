// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/BoundaryDeletion.h"

#include "Geometry/Constants.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/EarClipping.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/TriangleValidity.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{

namespace
{

constexpr int SamplesPerPiece = 16;

using Triple = std::array<VertexId, 3>;

// A curve as the lists the knot removal edits: knots u_0..u_m, de Boor points, and the
// vertex at each knot (vertices[m] == vertices[0] when closed).
struct CurveLists
{
  bool closed = true;
  std::vector<double> knots;
  PointList points;
  std::vector<VertexId> vertices;
};

CurveLists curveLists(const CurvedMesh& mesh, const QuadraticBSpline& spline,
  const std::vector<EdgeId>& edges)
{
  CurveLists lists;
  lists.closed = spline.isClosed();
  lists.knots = spline.knots();
  lists.points = spline.deBoorPoints();
  for (const EdgeId e : edges)
  {
    lists.vertices.push_back(mesh.edge(e).vertices[0]);
  }
  lists.vertices.push_back(mesh.edge(edges.back()).vertices[1]);
  return lists;
}

// The same closed curve started at knot 1: the seam moves from vertex 0 to vertex 1.
CurveLists rotatedByOne(const CurveLists& lists)
{
  const std::size_t m = lists.knots.size() - 1;
  const double period = lists.knots[m] - lists.knots[0];
  CurveLists result;
  result.closed = true;
  result.knots.assign(lists.knots.begin() + 1, lists.knots.end());
  result.knots.push_back(lists.knots[1] + period);
  result.points.assign(lists.points.begin() + 1, lists.points.end());
  result.points.push_back(lists.points[0]);
  result.vertices.assign(lists.vertices.begin() + 1, lists.vertices.end());
  result.vertices.push_back(lists.vertices[1]);
  return result;
}

// Knot j of the lists, extended periodically (closed) or clamped to the ends (open).
double extendedKnot(const CurveLists& lists, int j)
{
  const int m = static_cast<int>(lists.knots.size()) - 1;
  if (!lists.closed)
  {
    return lists.knots[std::clamp(j, 0, m)];
  }
  const double period = lists.knots[m] - lists.knots[0];
  double shift = 0.0;
  while (j < 0)
  {
    j += m;
    shift -= period;
  }
  while (j > m)
  {
    j -= m;
    shift += period;
  }
  return lists.knots[j] + shift;
}

// Parameters of the samples: SamplesPerPiece + 1 per old piece of the support of the new
// de Boor point, [u_{i-2}, u_{i+2}] (clamped for an open curve).
std::vector<double> sampleParameters(const CurveLists& lists, int i)
{
  std::vector<double> parameters;
  for (int j = i - 2; j < i + 2; ++j)
  {
    const double t0 = extendedKnot(lists, j);
    const double t1 = extendedKnot(lists, j + 1);
    if (!(t1 > t0))
    {
      continue; // beyond a clamped end
    }
    for (int k = 0; k <= SamplesPerPiece; ++k)
    {
      parameters.push_back(t0 + (t1 - t0) * k / SamplesPerPiece);
    }
  }
  return parameters;
}

// Least squares for the one free de Boor point (index `free` of `spline`), the others
// fixed: minimises sum |F_k + w_k d - p_k|^2, so d = sum w_k (p_k - F_k) / sum w_k^2.
Point2 fitFreePoint(const QuadraticBSpline& spline, int free, const PointList& samples,
  const std::vector<double>& parameters)
{
  Point2 numerator = Point2::Zero();
  double denominator = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    const BSplineBasis basis = spline.basis(parameters[k]);
    double w = 0.0;
    Point2 fixed = Point2::Zero();
    for (int j = 0; j < 3; ++j)
    {
      if (basis.indices[j] == free)
      {
        w += basis.weights[j];
      }
      else
      {
        fixed += basis.weights[j] * spline.deBoorPoint(basis.indices[j]);
      }
    }
    numerator += w * (samples[k] - fixed);
    denominator += w * w;
  }
  return numerator / denominator;
}

using SavedEdge = CurvedMeshBuilder::EdgeData;

bool certified(const CurvedMesh& mesh, TriangleId t)
{
  const auto corners = mesh.logicalTriangle(t);
  return orient2d(corners[0], corners[1], corners[2]) == Sign::Positive &&
    mesh.isCertifiedValid(t);
}

// The pieces of the curve without the knot whose shape depends on d* (de Boor point
// `free`): those whose middle de Boor point is free - 1, free or free + 1.
std::pair<int, int> changedPieces(const QuadraticBSpline& curve, int free)
{
  if (curve.isClosed())
  {
    return { free - 1, free + 1 }; // the middle point of piece k is k
  }
  return { std::max(0, free - 2), std::min(curve.pieceCount() - 1, free) }; // it is k + 1
}

// The box of the changed pieces: they lie in the hull of de Boor points free - 2..free + 2.
Eigen::AlignedBox2d changedBox(const QuadraticBSpline& curve, int free)
{
  const int n = curve.deBoorPointCount();
  Eigen::AlignedBox2d box;
  for (int j = free - 2; j <= free + 2; ++j)
  {
    box.extend(curve.deBoorPoint(curve.isClosed() ? ((j % n) + n) % n : std::clamp(j, 0, n - 1)));
  }
  return box;
}

// The new curve meets itself or another boundary curve (undecided counts as meeting).
bool curveCrosses(const CurvedMesh& mesh, const QuadraticBSpline& curve, int loop, int index,
  int free, const BoundaryCurveIndex& curves)
{
  const std::pair<int, int> changed = changedPieces(curve, free);
  const SelfIntersection self = curve.findSelfIntersection(1e-10, changed.first, changed.second);
  if (!self.status.isOk() || self.found)
  {
    return true;
  }
  const Eigen::AlignedBox2d box = changedBox(curve, free);
  for (const BoundaryCurveIndex::Curve& other : curves.curves)
  {
    const bool sameLoop = other.loop == loop;
    if ((sameLoop && other.curve == index) || !box.intersects(other.box))
    {
      continue; // the changed pieces meet no curve outside their box
    }
    const std::vector<EdgeId> edges =
      mesh.boundaryEdgesThrough(other.vertex, other.loop, other.curve);
    const CurveIntersection meet =
      findCurveIntersection(curve, mesh.boundaryCurve(other.loop, other.curve, edges), sameLoop);
    if (!meet.status.isOk() || meet.found)
    {
      return true;
    }
  }
  return false;
}

DeletionRefusal baseRefusal(BoundaryRefusal refusal)
{
  switch (refusal)
  {
    case BoundaryRefusal::Corner:
    case BoundaryRefusal::TooFewPieces:
      return DeletionRefusal::BoundaryVertex;
    case BoundaryRefusal::InvalidElement:
    case BoundaryRefusal::Crossing:
      return DeletionRefusal::InvalidElement;
    case BoundaryRefusal::Deviation:
    case BoundaryRefusal::Blocked:
      return DeletionRefusal::Blocked;
    case BoundaryRefusal::AngleBound:
      return DeletionRefusal::AngleBound;
    case BoundaryRefusal::None:
      break;
  }
  return DeletionRefusal::None;
}

BoundaryDeletionResult refuse(BoundaryDeletionResult result, BoundaryRefusal refusal,
  const std::string& why)
{
  result.boundaryRefusal = refusal;
  result.refusal = baseRefusal(refusal);
  result.status = Status::error(StatusCode::Degenerate, "removeBoundaryVertex: " + why);
  return result;
}

} // namespace

const char* boundaryRefusalName(BoundaryRefusal refusal)
{
  switch (refusal)
  {
    case BoundaryRefusal::None:
      return "None";
    case BoundaryRefusal::Corner:
      return "Corner";
    case BoundaryRefusal::TooFewPieces:
      return "TooFewPieces";
    case BoundaryRefusal::Deviation:
      return "Deviation";
    case BoundaryRefusal::Blocked:
      return "Blocked";
    case BoundaryRefusal::InvalidElement:
      return "InvalidElement";
    case BoundaryRefusal::Crossing:
      return "Crossing";
    case BoundaryRefusal::AngleBound:
      return "AngleBound";
  }
  return "Unknown";
}

BoundaryCurveIndex::BoundaryCurveIndex(const CurvedMesh& mesh)
{
  const CurvedMesh::CurveEdges all = mesh.allBoundaryEdges();
  for (std::size_t l = 0; l < all.size(); ++l)
  {
    for (std::size_t c = 0; c < all[l].size(); ++c)
    {
      if (all[l][c].empty())
      {
        continue;
      }
      Curve entry;
      entry.loop = static_cast<int>(l);
      entry.curve = static_cast<int>(c);
      entry.vertex = mesh.edge(all[l][c].front()).vertices[0];
      entry.box =
        boundingBox(mesh.boundaryCurve(entry.loop, entry.curve, all[l][c]).deBoorPoints());
      this->curves.push_back(entry);
    }
  }
}

BoundaryDeletionResult removeBoundaryVertex(
  CurvedMesh& mesh, VertexId v, const BoundaryDeletionOptions& options)
{
  BoundaryCurveIndex curves(mesh);
  return removeBoundaryVertex(mesh, v, options, curves);
}

BoundaryDeletionResult removeBoundaryVertex(CurvedMesh& mesh, VertexId v,
  const BoundaryDeletionOptions& options, BoundaryCurveIndex& curves)
{
  if (v < 0 || v >= mesh.vertexIdEnd() || !mesh.isVertexAlive(v))
  {
    throw InputError(
      "removeBoundaryVertex: vertex " + std::to_string(v) + " is dead or out of range");
  }
  if (!std::isfinite(options.maxDeviation) || options.maxDeviation < 0.0)
  {
    throw InputError("removeBoundaryVertex: maxDeviation must be finite and >= 0");
  }
  if (!(options.minAngle >= 0.0 && options.minAngle <= Pi / 3.0))
  {
    throw InputError("removeBoundaryVertex: minAngle must be in [0, pi / 3]");
  }
  const MeshVertex& record = mesh.vertex(v);
  if (!record.boundary.isBoundary() || record.triangle == NoId)
  {
    throw InputError("removeBoundaryVertex: vertex " + std::to_string(v) +
      " is not tagged on a boundary curve (or has no triangle)");
  }
  const std::string name = "vertex " + std::to_string(v);
  BoundaryDeletionResult result;
  result.loop = record.boundary.loop;
  result.curve = record.boundary.curve;
  if (record.corner)
  {
    return refuse(result, BoundaryRefusal::Corner, name + " is a corner");
  }
  const std::vector<EdgeId> edges = mesh.boundaryEdgesThrough(v, result.loop, result.curve);
  const QuadraticBSpline old = mesh.boundaryCurve(result.loop, result.curve, edges);
  CurveLists lists = curveLists(mesh, old, edges);
  const int m = old.pieceCount();
  if (!lists.closed && lists.vertices.front() == lists.vertices.back())
  {
    return refuse(result, BoundaryRefusal::Corner, name + " is on a teardrop curve");
  }
  int i = -1;
  for (int k = lists.closed ? 0 : 1; k < m && i < 0; ++k)
  {
    i = lists.vertices[k] == v ? k : -1;
  }
  if (i < 0)
  {
    return refuse(result, BoundaryRefusal::Corner, name + " is an end of its open curve");
  }
  if ((lists.closed && m - 1 < 3) || (!lists.closed && old.deBoorPointCount() - 1 < 3))
  {
    return refuse(result, BoundaryRefusal::TooFewPieces,
      "the curve of " + name + " would drop below 3 pieces / de Boor points");
  }
  if (lists.closed && i == 0)
  {
    lists = rotatedByOne(lists); // v is the seam: b becomes the new seam
    i = m - 1;
  }

  // Knot removal: pieces i - 1 and i merge; their middle points become one point d*
  // (index `free`), every other de Boor point stays.
  const int free = lists.closed ? i - 1 : i;
  CurveLists merged = lists;
  merged.knots.erase(merged.knots.begin() + i);
  merged.vertices.erase(merged.vertices.begin() + i);
  merged.points[free] = 0.5 * (lists.points[free] + lists.points[free + 1]);
  merged.points.erase(merged.points.begin() + free + 1);
  const std::vector<double> parameters = sampleParameters(lists, i);
  PointList samples;
  for (const double t : parameters)
  {
    samples.push_back(old.evaluate(t));
  }
  merged.points[free] = fitFreePoint(
    QuadraticBSpline(merged.points, merged.knots, merged.closed), free, samples, parameters);
  const QuadraticBSpline fresh(merged.points, merged.knots, merged.closed);
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    result.deviation = std::max(result.deviation, (fresh.evaluate(parameters[k]) - samples[k]).norm());
  }
  const double size = boundingBox(old.deBoorPoints()).diagonal().norm();
  result.relativeDeviation = size > 0.0 ? result.deviation / size : 0.0;
  result.deBoorPoint = merged.points[free];
  result.a = lists.vertices[i - 1];
  result.b = lists.vertices[i + 1];
  const VertexId a = result.a;
  const VertexId b = result.b;
  if (!(result.deviation <= options.maxDeviation * size))
  {
    return refuse(result, BoundaryRefusal::Deviation,
      "the new curve deviates by " + std::to_string(result.relativeDeviation) +
        " (relative) at " + name);
  }

  const std::vector<VertexId> link = mesh.verticesAround(v);
  const std::vector<TriangleId> star = mesh.trianglesAround(v);
  result.degree = static_cast<int>(link.size());
  if (link.front() != b || link.back() != a)
  {
    return refuse(result, BoundaryRefusal::Blocked,
      "the star of " + name + " does not run between its curve neighbours");
  }
  const EdgeId existing = mesh.edgeBetween(a, b);
  if (star.size() == 1 ? mesh.isBoundaryEdge(existing) : existing != NoId)
  {
    return refuse(result, BoundaryRefusal::Blocked,
      "the neighbours of " + name + " are already joined by an edge");
  }
  std::vector<Triple> triangles;
  if (link.size() > 2 && !clipEars(mesh, link, triangles))
  {
    return refuse(result, BoundaryRefusal::Blocked, "the star of " + name +
      " could not be re-triangulated");
  }
  CurvedMeshBuilder build(mesh);
  std::vector<SavedEdge> saved;
  for (std::size_t j = 0; j + 1 < link.size(); ++j)
  {
    if (!(link[j] == b && link[j + 1] == a))
    {
      saved.push_back(build.saveEdge(link[j], link[j + 1]));
    }
  }
  double angleFloor = 0.0; // the smallest angle the changed triangles may have
  if (options.minAngle > 0.0)
  {
    std::vector<TriangleId> around = star;
    for (const VertexId w : { a, b })
    {
      const std::vector<TriangleId> more = mesh.trianglesAround(w);
      around.insert(around.end(), more.begin(), more.end());
    }
    angleFloor = std::min(options.minAngle, smallestLogicalAngle(mesh, around));
  }
  // From here the mesh changes; a refusal rolls it back (a copy of the whole mesh would
  // cost what the mesh costs, for every boundary vertex coarsening tries).
  const CurvedMesh::Checkpoint before = build.checkpointStar(v, lists.vertices, edges);
  auto refuseAndRollBack = [&](BoundaryRefusal refusal, const std::string& why)
  {
    build.rollBack(before);
    return refuse(result, refusal, why);
  };
  const int objectId = mesh.triangle(star.front()).objectId;
  build.removeTrianglesAround(v);
  build.removeIsolatedVertex(v);
  std::vector<TriangleId> created;
  for (const Triple& triple : triangles)
  {
    created.push_back(build.addTriangle(triple[0], triple[1], triple[2], objectId));
  }
  for (const SavedEdge& edge : saved)
  {
    build.restoreEdge(edge);
  }

  // Retag the whole curve (pieces renumbered, the seam moved) and move a and b to their
  // knot points; far edges get back the de Boor points they had, bit for bit.
  const int pieces = fresh.pieceCount();
  for (int k = 0; k < pieces; ++k)
  {
    EdgeBoundaryTag tag;
    tag.loop = result.loop;
    tag.curve = result.curve;
    tag.piece = k;
    tag.startParameter = merged.knots[k];
    tag.endParameter = merged.knots[k + 1];
    const EdgeId e = mesh.edgeBetween(merged.vertices[k], merged.vertices[k + 1]);
    build.setEdgeBoundary(e, tag, merged.vertices[k]);
    build.setEdgeControlPoint(e, fresh.deBoorPoint(fresh.middlePointIndex(k)));
  }
  if (merged.closed)
  {
    VertexBoundaryTag seam = mesh.vertex(merged.vertices[0]).boundary;
    seam.parameter = merged.knots.front();
    seam.endingCurve = result.curve;
    seam.endingParameter = merged.knots.back();
    build.setVertexBoundary(merged.vertices[0], seam);
  }
  const int indexA = i - 1;
  const int indexB = i;
  if (merged.closed || indexA > 0)
  {
    build.setVertexPosition(a, fresh.knotPoint(indexA));
  }
  if (merged.closed || indexB < pieces)
  {
    build.setVertexPosition(b, fresh.knotPoint(indexB));
  }

  std::set<TriangleId> changed(created.begin(), created.end());
  for (const VertexId w : { a, b })
  {
    for (const TriangleId t : mesh.trianglesAround(w))
    {
      changed.insert(t);
    }
  }
  for (const TriangleId t : changed)
  {
    if (!certified(mesh, t))
    {
      return refuseAndRollBack(BoundaryRefusal::InvalidElement,
        "triangle " + std::to_string(t) + " would not be certified valid after removing " + name);
    }
  }
  const double changedAngle = angleFloor > 0.0
    ? smallestLogicalAngle(mesh, std::vector<TriangleId>(changed.begin(), changed.end()))
    : 0.0;
  if (changedAngle < angleFloor)
  {
    return refuseAndRollBack(BoundaryRefusal::AngleBound,
      "removing " + name + " would leave an angle of " + std::to_string(changedAngle) +
        " rad, below " + std::to_string(angleFloor));
  }
  if (curveCrosses(mesh, fresh, result.loop, result.curve, free, curves))
  {
    return refuseAndRollBack(BoundaryRefusal::Crossing,
      "the curve without " + name + " meets itself or another curve");
  }
  for (BoundaryCurveIndex::Curve& entry : curves.curves)
  {
    if (entry.loop == result.loop && entry.curve == result.curve)
    {
      entry.vertex = a;
      entry.box = boundingBox(fresh.deBoorPoints());
    }
  }

  DelaunayOptions delaunay;
  delaunay.policy = options.policy;
  for (const TriangleId t : changed)
  {
    for (const EdgeId e : mesh.triangle(t).e)
    {
      delaunay.seeds.push_back(e);
    }
  }
  result.delaunayFlips = options.restoreDelaunay ? mesh.restoreDelaunay(delaunay).flips : 0;
  result.clipped = triangles.size() > 1;
  result.triangle = created.empty() ? NoId : created.back();
  return result;
}

} // namespace bezmesh
