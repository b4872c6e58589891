// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Coarsening.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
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

// A uniform grid of square cells over a box, each cell listing the items registered on it
// (indices into the caller's array). Coordinates outside the box fall in its border
// cells, which keeps the cell ranges of overlapping shapes overlapping.
class CellGrid
{
public:
  // Cells of side about `side`, at most about maxCells of them.
  CellGrid(const Eigen::AlignedBox2d& box, double side, std::size_t maxCells)
    : Origin(box.min())
  {
    const Point2 extent = box.sizes().cwiseMax(1e-300);
    const double cells = static_cast<double>(std::max<std::size_t>(1, maxCells));
    const double fewest = std::sqrt(extent.x() * extent.y() / cells);
    this->Side = std::max({ side, fewest, 1e-300 });
    this->Columns = std::max(1, static_cast<int>(std::min(extent.x() / this->Side, 1e6)) + 1);
    this->Rows = std::max(1, static_cast<int>(std::min(extent.y() / this->Side, 1e6)) + 1);
    this->Cells.resize(static_cast<std::size_t>(this->Columns) * this->Rows);
  }
  int column(double x) const
  {
    return clampedCell((x - this->Origin.x()) / this->Side, this->Columns);
  }
  int row(double y) const { return clampedCell((y - this->Origin.y()) / this->Side, this->Rows); }
  int columns() const { return this->Columns; }
  int rows() const { return this->Rows; }
  double side() const { return this->Side; }
  std::vector<int>& cell(int i, int j) { return this->Cells[this->index(i, j)]; }
  const std::vector<int>& cell(int i, int j) const { return this->Cells[this->index(i, j)]; }

private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * this->Columns + i; }
  static int clampedCell(double t, int count)
  {
    return t < 0.0 ? 0 : (t >= count - 1 ? count - 1 : static_cast<int>(t));
  }
  Point2 Origin;
  double Side = 1.0;
  int Columns = 1;
  int Rows = 1;
  std::vector<std::vector<int>> Cells;
};

// nearestDistance to a fixed set of points, by rings of grid cells around the query: the
// same minimum of the same squared distances, without a pass over all points per query.
class NearestPoint
{
public:
  explicit NearestPoint(const std::vector<Point2>& points)
    : Points(points)
    , Grid(boundingBox(points), 0.0, points.size())
  {
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      const Point2& p = points[k];
      this->Grid.cell(this->Grid.column(p.x()), this->Grid.row(p.y())).push_back(static_cast<int>(k));
    }
  }

  double distance(const Point2& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (this->Points.empty())
    {
      return std::sqrt(best);
    }
    const int i0 = this->Grid.column(p.x());
    const int j0 = this->Grid.row(p.y());
    const int rings = std::max(this->Grid.columns(), this->Grid.rows());
    for (int ring = 0; ring <= rings; ++ring)
    {
      // Points in this ring and beyond lie at least (ring - 1) sides away, and (ring - 2)
      // allows for a point that rounding put in the next cell.
      const double reach = (ring - 2) * this->Grid.side();
      if (ring > 2 && best < reach * reach)
      {
        break;
      }
      // The ring's cells: its top and bottom rows whole, then the two sides between them.
      for (int j = j0 - ring; j <= j0 + ring; ++j)
      {
        const bool edgeRow = j == j0 - ring || j == j0 + ring;
        for (int i = i0 - ring; i <= i0 + ring; i += edgeRow ? 1 : std::max(1, 2 * ring))
        {
          this->visit(i, j, p, best);
        }
      }
    }
    return std::sqrt(best);
  }

private:
  void visit(int i, int j, const Point2& p, double& best) const
  {
    if (i < 0 || j < 0 || i >= this->Grid.columns() || j >= this->Grid.rows())
    {
      return;
    }
    for (const int k : this->Grid.cell(i, j))
    {
      best = std::min(best, (this->Points[k] - p).squaredNorm());
    }
  }

  const std::vector<Point2>& Points;
  CellGrid Grid;
};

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
  const double size = boundingBox(points).diagonal().norm();
  for (const int i : douglasPeucker(points, tolerance * size, spline.isClosed()))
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

bool meet(const Ball& ball, const Ball& other)
{
  const double reach = ball.radius + other.radius;
  return (ball.centre - other.centre).squaredNorm() < reach * reach;
}

// The balls kept so far, each registered on the grid cells its bounding square covers
// (one cell more on every side, for rounding): two balls that meet share a point, and so
// a cell. Kept balls are disjoint but for the boundary ones, so they cover the domain
// about once and the registrations are about one per cell.
class KeptBalls
{
public:
  KeptBalls(const std::vector<Ball>& balls, const Eigen::AlignedBox2d& box)
    : Grid(box, 2.0 * medianRadius(balls), 4 * balls.size() + 16)
  {
  }

  bool meetsAny(const Ball& ball) const
  {
    const std::array<int, 4> range = this->cellsOf(ball);
    for (int j = range[2]; j <= range[3]; ++j)
    {
      for (int i = range[0]; i <= range[1]; ++i)
      {
        for (const int k : this->Grid.cell(i, j))
        {
          if (meet(ball, this->Kept[k]))
          {
            return true;
          }
        }
      }
    }
    return false;
  }

  void add(const Ball& ball)
  {
    const std::array<int, 4> range = this->cellsOf(ball);
    for (int j = range[2]; j <= range[3]; ++j)
    {
      for (int i = range[0]; i <= range[1]; ++i)
      {
        this->Grid.cell(i, j).push_back(static_cast<int>(this->Kept.size()));
      }
    }
    this->Kept.push_back(ball);
  }

  std::size_t size() const { return this->Kept.size(); }

private:
  static double medianRadius(std::vector<Ball> balls)
  {
    if (balls.empty())
    {
      return 0.0;
    }
    std::nth_element(balls.begin(), balls.begin() + balls.size() / 2, balls.end(),
      [](const Ball& x, const Ball& y) { return x.radius < y.radius; });
    return balls[balls.size() / 2].radius;
  }

  // Columns first..last, rows first..last.
  std::array<int, 4> cellsOf(const Ball& ball) const
  {
    const int lastColumn = this->Grid.columns() - 1;
    const int lastRow = this->Grid.rows() - 1;
    return { { std::max(0, this->Grid.column(ball.centre.x() - ball.radius) - 1),
      std::min(lastColumn, this->Grid.column(ball.centre.x() + ball.radius) + 1),
      std::max(0, this->Grid.row(ball.centre.y() - ball.radius) - 1),
      std::min(lastRow, this->Grid.row(ball.centre.y() + ball.radius) + 1) } };
  }

  CellGrid Grid;
  std::vector<Ball> Kept;
};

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
  if (!std::isfinite(options.maxSpacing) || options.maxSpacing < 0.0)
  {
    throw InputError("coarsen: maxSpacing must be finite and >= 0");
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
  const NearestPoint nearestBoundary(boundary);
  std::vector<VertexId> candidates;
  if (options.boundaryCandidate)
  {
    for (const VertexId v : mesh.vertexIds())
    {
      const MeshVertex& vertex = mesh.vertex(v);
      if (vertex.boundary.isBoundary() && vertex.boundary.curve >= 0 && !vertex.corner &&
        options.boundaryCandidate(mesh, v))
      {
        candidates.push_back(v);
      }
    }
  }
  else
  {
    candidates = boundaryCandidates(mesh, options.boundaryTolerance);
  }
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
      if (!onBoundary && options.grading > 0.0) // grading 0: f is the mean, whatever the distance
      {
        f = std::max(f, options.grading * nearestBoundary.distance(ball.centre));
      }
    }
    if (options.maxSpacing > 0.0)
    {
      f = std::min(f, options.maxSpacing);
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

  Eigen::AlignedBox2d box;
  for (const Ball& ball : balls)
  {
    box.extend(ball.centre);
  }
  KeptBalls kept(balls, box);
  std::vector<VertexId> doomedBoundary;
  std::vector<VertexId> doomed;
  for (const Ball& ball : balls)
  {
    if (ball.kind == BallKind::KeptBoundary || !kept.meetsAny(ball))
    {
      kept.add(ball);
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
    DeletionRefusal refusal = DeletionRefusal::None;
    if (options.remove)
    {
      done = options.remove(mesh, v);
    }
    else if (onBoundary)
    {
      const BoundaryDeletionResult removal =
        removeBoundaryVertex(mesh, v, options.boundaryDeletion, *curves);
      done = removal.done();
      refusal = removal.refusal;
      result.maxDeviation = done ? std::max(result.maxDeviation, removal.relativeDeviation)
                                 : result.maxDeviation;
    }
    else
    {
      const VertexDeletionResult deletion = deleteVertex(mesh, v, options.deletion);
      done = deletion.done();
      refusal = deletion.refusal;
    }
    result.angleRefused += refusal == DeletionRefusal::AngleBound ? 1 : 0;
    result.removed += done ? 1 : 0;
    result.refused += done ? 0 : 1;
    result.boundaryRemoved += done && onBoundary ? 1 : 0;
    result.boundaryRefused += !done && onBoundary ? 1 : 0;
  }
  result.verticesAfter = mesh.vertexCount();
  return result;
}

} // namespace bezmesh
