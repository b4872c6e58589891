// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/KnotSliding.h"

#include "Geometry/BezierTriangle.h"
#include "Geometry/Constants.h"
#include "Geometry/QuadraticBSpline.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/TriangleValidity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
// Boundary vertex v as knot `knot` of curve (loop, curve): the curve rebuilt from the
// mesh and its tagged edges in curve order (edge k starts at knot k).
struct KnotOfVertex
{
  int loop = -1;
  int curve = -1;
  int knot = -1;
  std::vector<EdgeId> edges;
  std::optional<QuadraticBSpline> spline;
};

std::string vertexName(const char* where, VertexId v)
{
  return std::string(where) + ": vertex " + std::to_string(v);
}

// Throws InputError unless v is a slidable knot (see slideBoundaryKnot).
KnotOfVertex locateKnot(const CurvedMesh& mesh, VertexId v, const char* where)
{
  const MeshVertex& record = mesh.vertex(v);
  const VertexBoundaryTag& tag = record.boundary;
  if (!tag.isBoundary())
  {
    throw InputError(vertexName(where, v) + " is an interior vertex, not a knot");
  }
  if (record.corner)
  {
    throw InputError(vertexName(where, v) + " is a corner: its knot ends a curve and is fixed");
  }
  KnotOfVertex result;
  result.loop = tag.loop;
  result.curve = tag.curve;
  result.edges = mesh.boundaryEdges(tag.loop, tag.curve);
  result.spline.emplace(mesh.boundaryCurve(tag.loop, tag.curve));
  for (std::size_t k = 0; k < result.edges.size(); ++k)
  {
    if (mesh.edge(result.edges[k]).vertices[0] == v)
    {
      result.knot = static_cast<int>(k);
      break;
    }
  }
  if (result.knot < 0 || (!result.spline->isClosed() && result.knot == 0))
  {
    throw InputError(vertexName(where, v) + " is an end of open curve " +
      std::to_string(tag.curve) + " of loop " + std::to_string(tag.loop) + "; ends are fixed");
  }
  if (result.spline->knot(result.knot) != tag.parameter)
  {
    throw InputError(vertexName(where, v) + ": its tag's parameter " +
      std::to_string(tag.parameter) + " is not knot " + std::to_string(result.knot) +
      " of its curve (" + std::to_string(result.spline->knot(result.knot)) + ")");
  }
  return result;
}

// The open interval the knot may move in: its neighbours, one period back for knot 0 of a
// closed curve.
std::pair<double, double> knotRange(const QuadraticBSpline& spline, int knot)
{
  const int m = spline.pieceCount();
  const double lower = knot > 0
    ? spline.knot(knot - 1)
    : spline.knot(m - 1) - (spline.knot(m) - spline.knot(0));
  return { lower, spline.knot(knot + 1) };
}

KnotSlideResult refused(KnotSlideResult result, Refusal refusal, const std::string& message)
{
  result.refusal = refusal;
  result.status = Status::error(
    refusal == Refusal::UndecidedElement ? StatusCode::BudgetExhausted : StatusCode::Degenerate,
    message);
  return result;
}

// Knot indices whose points move when knot k slides: k-1, k, k+1, wrapped on a closed
// curve; the fixed ends of an open curve are left out (slot NoId stays -1).
std::array<int, 3> movingKnots(const QuadraticBSpline& spline, int k)
{
  const int m = spline.pieceCount();
  std::array<int, 3> knots{ { -1, -1, -1 } };
  for (int d = -1; d <= 1; ++d)
  {
    int j = k + d;
    if (spline.isClosed())
    {
      j = (j + m) % m;
    }
    else if (j <= 0 || j >= m)
    {
      continue;
    }
    knots[d + 1] = j;
  }
  return knots;
}

// Certifies every triangle around the moved vertices with their new positions, without
// changing the mesh. Refusal::None when all are counter-clockwise and certified Valid.
Refusal certifyMoved(const CurvedMesh& mesh, const std::map<VertexId, Point2>& moved,
  int& triangleCount, std::string& why)
{
  std::set<TriangleId> triangles;
  for (const auto& entry : moved)
  {
    for (const TriangleId t : mesh.trianglesAround(entry.first))
    {
      triangles.insert(t);
    }
  }
  triangleCount = static_cast<int>(triangles.size());
  for (const TriangleId t : triangles)
  {
    QuadraticTriangle q = mesh.bezierTriangle(t);
    const MeshTriangle& record = mesh.triangle(t);
    for (int s = 0; s < 3; ++s)
    {
      const auto found = moved.find(record.v[s]);
      if (found != moved.end())
      {
        q[s] = found->second;
      }
    }
    if (orient2d(q[0], q[1], q[2]) != Sign::Positive)
    {
      why = "triangle " + std::to_string(t) + " would not be counter-clockwise";
      return Refusal::InvalidElement;
    }
    const ValidityCertificate certificate = certifyValidity(q, mesh.validityOptions());
    if (certificate.validity == Validity::Invalid)
    {
      why = "triangle " + std::to_string(t) + " would have det J <= 0";
      return Refusal::InvalidElement;
    }
    if (certificate.validity == Validity::Undecided)
    {
      why = "triangle " + std::to_string(t) + " would not be certified within the budget";
      return Refusal::UndecidedElement;
    }
  }
  return Refusal::None;
}

void setEdgeKnots(CurvedMesh& mesh, EdgeId e, const double* start, const double* end)
{
  const MeshEdge& record = mesh.edge(e);
  EdgeBoundaryTag tag = record.boundary;
  if (start)
  {
    tag.startParameter = *start;
  }
  if (end)
  {
    tag.endParameter = *end;
  }
  CurvedMeshBuilder(mesh).setEdgeBoundary(e, tag, record.vertices[0]);
}

// The slide itself, the parameter already checked against knotRange.
KnotSlideResult slideLocatedKnot(CurvedMesh& mesh, VertexId v, const KnotOfVertex& located,
  double newParameter, const KnotSlideOptions& options, const char* where)
{
  const QuadraticBSpline& spline = *located.spline;
  const int k = located.knot;
  const int m = spline.pieceCount();
  KnotSlideResult result;
  result.vertex = v;
  result.loop = located.loop;
  result.curve = located.curve;
  result.knot = k;
  result.oldParameter = spline.knot(k);
  result.newParameter = newParameter;

  QuadraticBSpline slid = spline;
  try
  {
    slid.slideKnot(k, newParameter);
  }
  catch (const InputError& error)
  {
    // Only rounding can get here (the range was checked): the knot would meet a neighbour.
    return refused(result, Refusal::Degenerate, std::string(where) + ": " + error.what());
  }

  const std::array<int, 3> knots = movingKnots(spline, k);
  std::map<VertexId, Point2> moved;
  for (int slot = 0; slot < 3; ++slot)
  {
    if (knots[slot] < 0)
    {
      continue;
    }
    const VertexId u = mesh.edge(located.edges[knots[slot]]).vertices[0];
    const Point2 p = slid.knotPoint(knots[slot]);
    result.moved[slot] = u;
    result.displacement[slot] = (p - mesh.position(u)).norm();
    moved[u] = p;
  }
  std::string why;
  const Refusal refusal = certifyMoved(mesh, moved, result.triangleCount, why);
  if (refusal != Refusal::None)
  {
    return refused(result, refusal, std::string(where) + ": " + why);
  }

  for (const auto& entry : moved)
  {
    CurvedMeshBuilder(mesh).setVertexPosition(entry.first, entry.second);
  }
  const double u = slid.knot(k);
  VertexBoundaryTag tag = mesh.vertex(v).boundary;
  tag.parameter = u;
  if (spline.isClosed() && k == 0)
  {
    // The seam also records the curve's last knot, one period on.
    tag.endingParameter = slid.knot(m);
  }
  CurvedMeshBuilder(mesh).setVertexBoundary(v, tag);
  setEdgeKnots(mesh, located.edges[k], &u, nullptr);
  if (k > 0)
  {
    setEdgeKnots(mesh, located.edges[k - 1], nullptr, &u);
  }
  else
  {
    const double last = slid.knot(m);
    setEdgeKnots(mesh, located.edges[m - 1], nullptr, &last);
  }
  result.slid = newParameter != result.oldParameter;
  result.maxDisplacement =
    *std::max_element(result.displacement.begin(), result.displacement.end());

  if (options.restoreDelaunay)
  {
    DelaunayOptions delaunay;
    for (const auto& entry : moved)
    {
      for (const EdgeId e : mesh.edgesAround(entry.first))
      {
        delaunay.seeds.push_back(e);
      }
    }
    result.flips = mesh.restoreDelaunay(delaunay).flips;
  }
  return result;
}

// The fraction f in (0, 1) of the segment a + f (b - a) at distance r from c, nearest to
// `preferred` when both roots qualify.
std::optional<double> pointOfLegAtDistance(
  const Point2& a, const Point2& b, const Point2& c, double r, double preferred)
{
  const Point2 leg = b - a;
  const Point2 w = a - c;
  const double qa = leg.squaredNorm();
  const double qb = 2.0 * w.dot(leg);
  const double qc = w.squaredNorm() - r * r;
  const double discriminant = qb * qb - 4.0 * qa * qc;
  if (!(qa > 0.0) || discriminant < 0.0)
  {
    return std::nullopt;
  }
  // The stable pair of roots: no cancellation in either.
  const double s = -0.5 * (qb + std::copysign(std::sqrt(discriminant), qb));
  std::vector<double> roots{ s / qa };
  if (s != 0.0)
  {
    roots.push_back(qc / s);
  }
  std::optional<double> best;
  for (const double f : roots)
  {
    if (0.0 < f && f < 1.0 &&
      (!best || std::abs(f - preferred) < std::abs(*best - preferred)))
    {
      best = f;
    }
  }
  return best;
}

// The logical angle of triangle t at its vertex v.
double angleAtVertex(const CurvedMesh& mesh, TriangleId t, VertexId v)
{
  const MeshTriangle& record = mesh.triangle(t);
  const int s = mesh.vertexSlot(t, v);
  const Point2& p = mesh.position(v);
  const Point2 u = mesh.position(record.v[nextSlot(s)]) - p;
  const Point2 w = mesh.position(record.v[previousSlot(s)]) - p;
  return std::atan2(std::abs(cross(u, w)), u.dot(w));
}

// The far vertices of the two pieces at a corner: x ends the piece that starts there, y
// starts the piece that ends there.
std::pair<VertexId, VertexId> cornerNeighbours(
  const CurvedMesh& mesh, VertexId corner, const char* where)
{
  const MeshVertex& record = mesh.vertex(corner);
  const VertexBoundaryTag& tag = record.boundary;
  if (!record.corner || !tag.isBoundary() || tag.endingCurve < 0)
  {
    throw InputError(vertexName(where, corner) +
      " is not a corner (two boundary curves meeting, tagged on both)");
  }
  const EdgeId first = mesh.boundaryEdges(tag.loop, tag.curve).front();
  const EdgeId last = mesh.boundaryEdges(tag.loop, tag.endingCurve).back();
  if (mesh.edge(first).vertices[0] != corner || mesh.edge(last).vertices[1] != corner)
  {
    throw InputError(vertexName(where, corner) +
      ": its tags do not name the curves that start and end there");
  }
  return { mesh.edge(first).vertices[1], mesh.edge(last).vertices[0] };
}

} // namespace

KnotSlideResult slideBoundaryKnot(
  CurvedMesh& mesh, VertexId v, double newParameter, const KnotSlideOptions& options)
{
  const char* where = "slideBoundaryKnot";
  const KnotOfVertex located = locateKnot(mesh, v, where);
  if (!std::isfinite(newParameter))
  {
    throw InputError(std::string(where) + ": the new parameter is NaN or infinite");
  }
  const auto [lower, upper] = knotRange(*located.spline, located.knot);
  if (!(lower < newParameter && newParameter < upper))
  {
    throw InputError(vertexName(where, v) + ": the new parameter " +
      std::to_string(newParameter) + " is not strictly between the neighbouring knots " +
      std::to_string(lower) + " and " + std::to_string(upper));
  }
  return slideLocatedKnot(mesh, v, located, newParameter, options, where);
}

KnotSlideResult snapCornerSecants(
  CurvedMesh& mesh, VertexId corner, const KnotSlideOptions& options)
{
  const char* where = "snapCornerSecants";
  const auto [x, y] = cornerNeighbours(mesh, corner, where);
  const Point2 c = mesh.position(corner);
  const std::array<double, 2> secants{ { (mesh.position(x) - c).norm(),
    (mesh.position(y) - c).norm() } };
  KnotSlideResult result;
  result.secantsBefore = secants;
  result.secantsAfter = secants;
  if (secants[0] == secants[1])
  {
    return result;
  }
  const bool xFarther = secants[0] > secants[1];
  const VertexId far = xFarther ? x : y;
  const double wanted = std::min(secants[0], secants[1]);
  result.vertex = far;
  if (mesh.vertex(far).corner)
  {
    return refused(result, Refusal::Degenerate, vertexName(where, far) +
        ", the far end of the longer piece at corner " + std::to_string(corner) +
        ", is a corner too: its knot cannot slide");
  }
  const KnotOfVertex located = locateKnot(mesh, far, where);
  const QuadraticBSpline& spline = *located.spline;
  const int k = located.knot;
  const auto [legStart, legEnd] = spline.knotLeg(k);
  const std::optional<double> fraction =
    pointOfLegAtDistance(legStart, legEnd, c, wanted, spline.knotFraction(k));
  if (!fraction)
  {
    return refused(result, Refusal::Degenerate, vertexName(where, far) +
        ": no point of its de Boor leg lies at the shorter secant " + std::to_string(wanted) +
        " from corner " + std::to_string(corner));
  }
  QuadraticBSpline target = spline;
  const KnotSlide toward =
    target.slideKnotToward(k, legStart + *fraction * (legEnd - legStart));
  const auto [lower, upper] = knotRange(spline, k);
  const double newParameter = target.knot(k);
  if (!toward.status.isOk() || !(lower < newParameter && newParameter < upper))
  {
    return refused(result, Refusal::Degenerate, std::string(where) + ": " +
        (toward.status.isOk() ? "the knot would meet a neighbour" : toward.status.message()));
  }
  KnotSlideResult slide = slideLocatedKnot(mesh, far, located, newParameter, options, where);
  slide.secantsBefore = secants;
  slide.secantsAfter = { { (mesh.position(x) - mesh.position(corner)).norm(),
    (mesh.position(y) - mesh.position(corner)).norm() } };
  return slide;
}

int snapSkinnyCorners(CurvedMesh& mesh, double minAngle, const KnotSlideOptions& options)
{
  if (!(0.0 < minAngle && minAngle < Pi))
  {
    throw InputError("snapSkinnyCorners: minAngle must lie in (0, pi), got " +
      std::to_string(minAngle));
  }
  int slides = 0;
  for (const VertexId v : mesh.vertexIds())
  {
    // Earlier slides may flip edges, never remove vertices: v stays alive.
    const MeshVertex& record = mesh.vertex(v);
    if (!record.corner || !record.boundary.isBoundary() || record.triangle == NoId)
    {
      continue;
    }
    bool skinny = false;
    for (const TriangleId t : mesh.trianglesAround(v))
    {
      skinny = skinny || angleAtVertex(mesh, t, v) < minAngle;
    }
    if (!skinny)
    {
      continue;
    }
    const auto [x, y] = cornerNeighbours(mesh, v, "snapSkinnyCorners");
    const double a = (mesh.position(x) - mesh.position(v)).norm();
    const double b = (mesh.position(y) - mesh.position(v)).norm();
    if (std::abs(a - b) <= SecantSnapTolerance * std::max(a, b))
    {
      continue;
    }
    const KnotSlideResult result = snapCornerSecants(mesh, v, options);
    if (result.done() && result.slid)
    {
      ++slides;
    }
  }
  return slides;
}

} // namespace bezmesh
