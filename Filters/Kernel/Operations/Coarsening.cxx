#include "Operations/Coarsening.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace bezmesh
{

namespace
{

double meanEdgeLength(const CurvedMesh& mesh, VertexId v)
{
  if (mesh.vertex(v).triangle == NoId)
  {
    return 0.0;
  }
  const std::vector<VertexId> around = mesh.verticesAround(v);
  double sum = 0.0;
  for (const VertexId w : around)
  {
    sum += (mesh.position(w) - mesh.position(v)).norm();
  }
  return around.empty() ? 0.0 : sum / static_cast<double>(around.size());
}

double nearestDistance(const Point2& p, const std::vector<Point2>& points)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Point2& q : points)
  {
    best = std::min(best, (q - p).squaredNorm());
  }
  return std::sqrt(best);
}

std::vector<Point2> boundaryPositions(const CurvedMesh& mesh)
{
  std::vector<Point2> result;
  for (const VertexId v : mesh.vertexIds())
  {
    if (isBoundaryVertex(mesh, v))
    {
      result.push_back(mesh.position(v));
    }
  }
  return result;
}

// Selection order: boundary vertices Douglas-Peucker keeps, boundary candidates, interior.
enum class BallKind
{
  KeptBoundary,
  BoundaryCandidate,
  Interior
};

struct Ball
{
  VertexId vertex = NoId;
  Point2 centre = Point2::Zero();
  double radius = 0.0;
  BallKind kind = BallKind::Interior;
};

double boxDiagonal(const PointList& points)
{
  Point2 low = points.front();
  Point2 high = points.front();
  for (const Point2& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return (high - low).norm();
}

// The candidates of one curve: knots whose de Boor leg lost both ends.
void curveCandidates(const CurvedMesh& mesh, int loop, int curve,
  const std::vector<EdgeId>& edges, double tolerance, std::vector<VertexId>& out)
{
  const QuadraticBSpline spline = mesh.boundaryCurve(loop, curve, edges);
  const VertexId first = mesh.edge(edges.front()).vertices[0];
  if (!spline.isClosed() && mesh.edge(edges.back()).vertices[1] == first)
  {
    return; // a teardrop: removeBoundaryVertex refuses it
  }
  const PointList& points = spline.deBoorPoints();
  const int n = spline.deBoorPointCount();
  std::vector<char> kept(points.size(), 0);
  for (const int i : douglasPeucker(points, tolerance * boxDiagonal(points), spline.isClosed()))
  {
    kept[i] = 1;
  }
  for (int i = spline.isClosed() ? 0 : 1; i < spline.pieceCount(); ++i)
  {
    const int end = spline.middlePointIndex(i);
    const int start = (end + n - 1) % n;
    const VertexId v = mesh.edge(edges[i]).vertices[0];
    if (!kept[start] && !kept[end] && !mesh.vertex(v).corner)
    {
      out.push_back(v);
    }
  }
}

bool meetsAny(const Ball& ball, const std::vector<Ball>& kept)
{
  for (const Ball& other : kept)
  {
    const double reach = ball.radius + other.radius;
    if ((ball.centre - other.centre).squaredNorm() < reach * reach)
    {
      return true;
    }
  }
  return false;
}

} // namespace

std::vector<VertexId> boundaryCandidates(const CurvedMesh& mesh, double tolerance)
{
  if (!std::isfinite(tolerance) || tolerance < 0.0)
  {
    throw InputError("boundaryCandidates: the tolerance must be finite and >= 0");
  }
  std::vector<VertexId> result;
  if (tolerance == 0.0)
  {
    return result; // even exactly collinear de Boor points stay
  }
  const CurvedMesh::CurveEdges curves = mesh.allBoundaryEdges();
  for (std::size_t l = 0; l < curves.size(); ++l)
  {
    for (std::size_t c = 0; c < curves[l].size(); ++c)
    {
      if (!curves[l][c].empty())
      {
        curveCandidates(mesh, static_cast<int>(l), static_cast<int>(c), curves[l][c], tolerance, result);
      }
    }
  }
  std::sort(result.begin(), result.end());
  return result;
}

VertexDeletionResult removeVertex(CurvedMesh& mesh, VertexId v, const CoarseningOptions& options)
{
  if (v >= 0 && v < mesh.vertexIdEnd() && mesh.isVertexAlive(v) &&
    mesh.vertex(v).boundary.isBoundary() && mesh.vertex(v).triangle != NoId)
  {
    return removeBoundaryVertex(mesh, v, options.boundaryDeletion);
  }
  return deleteVertex(mesh, v, options.deletion);
}

double defaultSpacing(const CurvedMesh& mesh, VertexId v, double grading)
{
  const double mean = meanEdgeLength(mesh, v);
  if (isBoundaryVertex(mesh, v))
  {
    return mean;
  }
  return std::max(mean, grading * nearestDistance(mesh.position(v), boundaryPositions(mesh)));
}

CoarseningResult coarsen(CurvedMesh& mesh, const CoarseningOptions& options)
{
  if (!std::isfinite(options.spacingScale) || options.spacingScale <= 0.0)
  {
    throw InputError("coarsen: spacingScale must be finite and > 0");
  }
  if (!std::isfinite(options.grading) || options.grading < 0.0)
  {
    throw InputError("coarsen: grading must be finite and >= 0");
  }
  if (options.maxDeletions < 0)
  {
    throw InputError("coarsen: maxDeletions must be >= 0");
  }
  if (!std::isfinite(options.boundaryTolerance) || options.boundaryTolerance < 0.0)
  {
    throw InputError("coarsen: boundaryTolerance must be finite and >= 0");
  }
  CoarseningResult result;
  result.verticesBefore = mesh.vertexCount();

  const std::vector<Point2> boundary = boundaryPositions(mesh);
  const std::vector<VertexId> candidates = boundaryCandidates(mesh, options.boundaryTolerance);
  result.boundaryCandidates = static_cast<int>(candidates.size());
  std::vector<Ball> balls;
  for (const VertexId v : mesh.vertexIds())
  {
    Ball ball;
    ball.vertex = v;
    ball.centre = mesh.position(v);
    const bool onBoundary = isBoundaryVertex(mesh, v);
    result.boundaryVertices += onBoundary ? 1 : 0;
    ball.kind = !onBoundary ? BallKind::Interior
      : (std::binary_search(candidates.begin(), candidates.end(), v) ? BallKind::BoundaryCandidate
                                                                   : BallKind::KeptBoundary);
    double f = 0.0;
    if (options.spacing)
    {
      f = options.spacing(ball.centre);
      if (!std::isfinite(f) || f <= 0.0)
      {
        throw InputError("coarsen: the spacing function returned " + std::to_string(f) +
          " at vertex " + std::to_string(v) + " (must be finite and > 0)");
      }
    }
    else
    {
      f = meanEdgeLength(mesh, v);
      if (!onBoundary)
      {
        f = std::max(f, options.grading * nearestDistance(ball.centre, boundary));
      }
    }
    ball.radius = 0.5 * options.spacingScale * f;
    balls.push_back(ball);
  }
  std::stable_sort(balls.begin(), balls.end(),
    [](const Ball& x, const Ball& y)
    {
      if (x.kind != y.kind)
      {
        return x.kind < y.kind;
      }
      return x.radius < y.radius;
    });

  std::vector<Ball> kept;
  std::vector<VertexId> doomedBoundary;
  std::vector<VertexId> doomed;
  for (const Ball& ball : balls)
  {
    if (ball.kind == BallKind::KeptBoundary || !meetsAny(ball, kept))
    {
      kept.push_back(ball);
    }
    else
    {
      (ball.kind == BallKind::Interior ? doomed : doomedBoundary).push_back(ball.vertex);
    }
  }
  result.selected = static_cast<int>(kept.size());
  std::sort(doomedBoundary.begin(), doomedBoundary.end());
  std::sort(doomed.begin(), doomed.end());
  const std::size_t boundaryCount = doomedBoundary.size();
  doomed.insert(doomed.begin(), doomedBoundary.begin(), doomedBoundary.end());

  // Built once for the pass: a boundary removal would otherwise scan the mesh for the
  // curves its new curve might meet.
  std::optional<BoundaryCurveIndex> curves;
  if (boundaryCount > 0 && !options.remove)
  {
    curves.emplace(mesh);
  }
  int attempts = 0;
  for (std::size_t k = 0; k < doomed.size(); ++k)
  {
    const VertexId v = doomed[k];
    const bool onBoundary = k < boundaryCount;
    if (attempts == options.maxDeletions)
    {
      result.status = Status::error(StatusCode::BudgetExhausted,
        "coarsen: maxDeletions (" + std::to_string(options.maxDeletions) + ") reached");
      break;
    }
    ++attempts;
    bool done = false;
    if (options.remove)
    {
      done = options.remove(mesh, v);
    }
    else if (onBoundary)
    {
      const BoundaryDeletionResult removal =
        removeBoundaryVertex(mesh, v, options.boundaryDeletion, *curves);
      done = removal.done();
      result.maxDeviation = done ? std::max(result.maxDeviation, removal.relativeDeviation)
                                 : result.maxDeviation;
    }
    else
    {
      done = deleteVertex(mesh, v, options.deletion).done();
    }
    result.removed += done ? 1 : 0;
    result.refused += done ? 0 : 1;
    result.boundaryRemoved += done && onBoundary ? 1 : 0;
    result.boundaryRefused += !done && onBoundary ? 1 : 0;
  }
  result.verticesAfter = mesh.vertexCount();
  return result;
}

} // namespace bezmesh
