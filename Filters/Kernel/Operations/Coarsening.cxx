#include "Operations/Coarsening.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

struct Ball
{
  VertexId vertex = NoId;
  Point2 centre = Point2::Zero();
  double radius = 0.0;
  bool boundary = false;
};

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
  CoarseningResult result;
  result.verticesBefore = mesh.vertexCount();

  const std::vector<Point2> boundary = boundaryPositions(mesh);
  std::vector<Ball> balls;
  for (const VertexId v : mesh.vertexIds())
  {
    Ball ball;
    ball.vertex = v;
    ball.centre = mesh.position(v);
    ball.boundary = isBoundaryVertex(mesh, v);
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
      if (!ball.boundary)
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
      if (x.boundary != y.boundary)
      {
        return x.boundary;
      }
      return x.radius < y.radius;
    });

  std::vector<Ball> kept;
  std::vector<VertexId> doomed;
  for (const Ball& ball : balls)
  {
    if (ball.boundary)
    {
      ++result.boundaryVertices;
      kept.push_back(ball);
    }
    else if (!meetsAny(ball, kept))
    {
      kept.push_back(ball);
    }
    else
    {
      doomed.push_back(ball.vertex);
    }
  }
  result.selected = static_cast<int>(kept.size());
  std::sort(doomed.begin(), doomed.end());

  int attempts = 0;
  for (const VertexId v : doomed)
  {
    if (attempts == options.maxDeletions)
    {
      result.status = Status::error(StatusCode::BudgetExhausted,
        "coarsen: maxDeletions (" + std::to_string(options.maxDeletions) + ") reached");
      break;
    }
    ++attempts;
    const VertexDeletionResult deletion = deleteVertex(mesh, v, options.deletion);
    if (deletion.done())
    {
      ++result.removed;
    }
    else
    {
      ++result.refused;
    }
  }
  result.verticesAfter = mesh.vertexCount();
  return result;
}

} // namespace bezmesh
