// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/Shapes.h"

#include "Geometry/Constants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
void requireFiniteValue(double value, const char* where, const char* what)
{
  if (!std::isfinite(value))
  {
    throw InputError(std::string(where) + ": " + what + " is NaN or infinite");
  }
}

void requirePlacement(const Placement& placement, const char* where)
{
  if (!isFinite(placement.centre) || !std::isfinite(placement.rotation))
  {
    throw InputError(std::string(where) + ": placement centre or rotation is NaN or infinite");
  }
  if (!std::isfinite(placement.scale) || placement.scale <= 0.0)
  {
    throw InputError(std::string(where) + ": placement scale must be finite and > 0");
  }
}

bool isIdentity(const Placement& placement)
{
  return placement.centre == Point2::Zero() && placement.rotation == 0.0 &&
    placement.scale == 1.0;
}

std::string describe(const Point2& p)
{
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

// Maps every de Boor point of every curve; knots and closedness are kept.
template <typename Map>
BoundaryLoop mapLoop(const BoundaryLoop& loop, const Map& map)
{
  BoundaryLoop mapped;
  mapped.curves.reserve(loop.curves.size());
  for (const QuadraticBSpline& curve : loop.curves)
  {
    PointList points;
    points.reserve(curve.deBoorPoints().size());
    for (const Point2& p : curve.deBoorPoints())
    {
      points.push_back(map(p));
    }
    mapped.curves.emplace_back(std::move(points), curve.knots(), curve.isClosed());
  }
  return mapped;
}

Eigen::AlignedBox2d controlBox(const BoundaryLoop& loop)
{
  Eigen::AlignedBox2d box;
  for (const QuadraticBSpline& curve : loop.curves)
  {
    for (const Point2& p : curve.deBoorPoints())
    {
      box.extend(p);
    }
  }
  return box;
}

std::vector<std::pair<double, Point2>> outlinePolyline(const EvansFung& shape, int count)
{
  std::vector<std::pair<double, Point2>> polyline;
  polyline.reserve(count);
  for (int k = 0; k < count; ++k)
  {
    const double phi = 2.0 * Pi * k / count;
    polyline.emplace_back(phi, shape.outlinePoint(phi));
  }
  return polyline;
}

// Distance from p to the true outline: nearest vertex of a polyline of 8192 points (steps
// of at most 2 pi * 4 / 8192 = 3e-3 against a smallest radius of curvature of 1.15 at the
// rim), then golden-section search on phi over the four intervals around it, where the
// squared distance of a point near the outline is unimodal.
std::size_t nearestPolylineVertex(
  const std::vector<std::pair<double, Point2>>& polyline, const Point2& p)
{
  std::size_t nearest = 0;
  double best = (polyline[0].second - p).squaredNorm();
  for (std::size_t k = 1; k < polyline.size(); ++k)
  {
    const double d = (polyline[k].second - p).squaredNorm();
    if (d < best)
    {
      best = d;
      nearest = k;
    }
  }
  return nearest;
}

double distanceToOutline(const EvansFung& shape,
  const std::vector<std::pair<double, Point2>>& polyline, const Point2& p)
{
  const std::size_t nearest = nearestPolylineVertex(polyline, p);
  const double best = (polyline[nearest].second - p).squaredNorm();
  const double step = 2.0 * Pi / static_cast<double>(polyline.size());
  double lo = polyline[nearest].first - 2.0 * step;
  double hi = polyline[nearest].first + 2.0 * step;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  auto f = [&](double phi) { return (shape.outlinePoint(phi) - p).squaredNorm(); };
  double x1 = hi - ratio * (hi - lo);
  double x2 = lo + ratio * (hi - lo);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    if (f1 < f2)
    {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = f(x1);
    }
    else
    {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::sqrt(std::min({ best, f1, f2 }));
}

// Vertices of the polyline the distances to the true outline start from (see
// distanceToOutline); the equal-error knots work on its cells too.
constexpr int OutlinePolylineVertices = 8192;

std::vector<double> uniformPhis(int count)
{
  std::vector<double> phis(count);
  for (int k = 0; k < count; ++k)
  {
    phis[k] = 2.0 * Pi * k / count;
  }
  return phis;
}

// Largest distance from each piece to the true outline, at 16 points per piece.
std::vector<double> pieceDistancesToOutline(const EvansFung& shape,
  const std::vector<std::pair<double, Point2>>& polyline, const QuadraticBSpline& spline)
{
  std::vector<double> distances(spline.pieceCount(), 0.0);
  for (int i = 0; i < spline.pieceCount(); ++i)
  {
    const BezierCurve piece = spline.bezierPiece(i);
    for (int k = 0; k < 16; ++k)
    {
      const Point2 p = piece.evaluate((k + 0.5) / 16.0);
      distances[i] = std::max(distances[i], distanceToOutline(shape, polyline, p));
    }
  }
  return distances;
}

// The fit of the outline sampled at `phis`, in the cell's own frame (no placement), with
// its maxError and the spline's piece distances to the outline.
struct UnplacedFit
{
  RedBloodCellFit fit;
  std::vector<double> pieceDistances;
};

UnplacedFit fitAtPhis(const EvansFung& shape,
  const std::vector<std::pair<double, Point2>>& polyline, const std::vector<double>& phis,
  const RedBloodCellOptions& options)
{
  PointList outline;
  outline.reserve(phis.size());
  for (double phi : phis)
  {
    outline.push_back(shape.outlinePoint(phi));
  }
  UnplacedFit result;
  const OutlineFitResult fit = fitClosedOutline(outline, options.controlPoints, options.fit);
  if (!fit.status.isOk())
  {
    result.fit.status = fit.status;
    return result;
  }
  result.pieceDistances = pieceDistancesToOutline(shape, polyline, *fit.spline);
  const double curveToOutline =
    *std::max_element(result.pieceDistances.begin(), result.pieceDistances.end());
  result.fit.spline = fit.spline;
  result.fit.maxError = std::max(fit.maxError, curveToOutline);
  result.fit.status = Status::ok();
  return result;
}

// `count` phis equally spaced in the measure density[i] * (length of polyline cell i),
// from phi = 0 (cell i runs from polyline vertex i to the next).
std::vector<double> phisOfEqualMeasure(const std::vector<std::pair<double, Point2>>& polyline,
  const std::vector<double>& density, int count)
{
  const std::size_t cells = polyline.size();
  std::vector<double> cumulative(cells + 1, 0.0);
  for (std::size_t i = 0; i < cells; ++i)
  {
    const double length = (polyline[(i + 1) % cells].second - polyline[i].second).norm();
    cumulative[i + 1] = cumulative[i] + density[i] * length;
  }
  std::vector<double> phis(count);
  std::size_t cell = 0;
  for (int k = 0; k < count; ++k)
  {
    const double target = cumulative[cells] * k / count;
    while (cell + 1 < cells && cumulative[cell + 1] <= target)
    {
      ++cell;
    }
    const double within = (target - cumulative[cell]) / (cumulative[cell + 1] - cumulative[cell]);
    phis[k] = 2.0 * Pi * (static_cast<double>(cell) + within) / static_cast<double>(cells);
  }
  return phis;
}

// Multiplies the density along each piece by (its distance / the geometric mean)^(1/3);
// piece i covers the cells from the polyline vertex nearest its start to the one nearest
// the next piece's start.
void equaliseDensity(const std::vector<std::pair<double, Point2>>& polyline,
  const QuadraticBSpline& spline, const std::vector<double>& pieceDistances,
  std::vector<double>& density)
{
  const int pieces = spline.pieceCount();
  double meanLog = 0.0;
  for (double d : pieceDistances)
  {
    meanLog += std::log(std::max(d, 1e-300));
  }
  meanLog /= pieces;
  std::vector<std::size_t> starts(pieces);
  for (int i = 0; i < pieces; ++i)
  {
    starts[i] = nearestPolylineVertex(polyline, spline.bezierPiece(i).evaluate(0.0));
  }
  const std::size_t cells = polyline.size();
  for (int i = 0; i < pieces; ++i)
  {
    const double factor =
      std::exp((std::log(std::max(pieceDistances[i], 1e-300)) - meanLog) / 3.0);
    for (std::size_t c = starts[i]; c != starts[(i + 1) % pieces]; c = (c + 1) % cells)
    {
      density[c] *= factor;
    }
  }
}

// Averages the density over the outline's mirror images (phi -> -phi, pi - phi, pi + phi;
// cells, 4 | cell count) so that the samples keep its symmetry.
void symmetriseDensity(std::vector<double>& density)
{
  const std::size_t cells = density.size();
  std::vector<double> mean(cells);
  for (std::size_t i = 0; i < cells; ++i)
  {
    const std::size_t acrossX = cells - 1 - i;
    const std::size_t acrossY = (cells / 2 + cells - 1 - i) % cells;
    const std::size_t acrossBoth = (i + cells / 2) % cells;
    mean[i] = 0.25 * (density[i] + density[acrossX] + density[acrossY] + density[acrossBoth]);
  }
  density = std::move(mean);
}

RedBloodCellFit fitWithEqualErrorKnots(const EvansFung& shape,
  const std::vector<std::pair<double, Point2>>& polyline, int samples,
  const RedBloodCellOptions& options)
{
  std::vector<double> density(polyline.size(), 1.0);
  RedBloodCellFit best;
  for (int round = 0; round <= options.equalErrorRounds; ++round)
  {
    UnplacedFit current =
      fitAtPhis(shape, polyline, phisOfEqualMeasure(polyline, density, samples), options);
    if (!current.fit.status.isOk())
    {
      return best.spline ? best : current.fit;
    }
    if (!best.spline || current.fit.maxError < best.maxError)
    {
      best = current.fit;
    }
    equaliseDensity(polyline, *current.fit.spline, current.pieceDistances, density);
    symmetriseDensity(density);
  }
  return best;
}

// A chain of one open curve meets itself at its corner; split it at a middle knot into two
// chained curves so that the chain tests apply (same pieces, same shared points).
std::vector<QuadraticBSpline> splitAtMiddleKnot(const QuadraticBSpline& curve)
{
  const int k = curve.pieceCount() / 2;
  const PointList& d = curve.deBoorPoints();
  const Point2 split = curve.knotPoint(k);
  PointList left(d.begin(), d.begin() + k + 1);
  left.push_back(split);
  PointList right{ split };
  right.insert(right.end(), d.begin() + k + 1, d.end());
  const std::vector<double>& u = curve.knots();
  return { QuadraticBSpline(std::move(left), std::vector<double>(u.begin(), u.begin() + k + 1), false),
    QuadraticBSpline(std::move(right), std::vector<double>(u.begin() + k, u.end()), false) };
}

Status invalid(const std::string& message)
{
  return Status::error(StatusCode::InvalidInput, "checkBoundary: " + message);
}

std::string loopName(std::size_t l)
{
  return "loop " + std::to_string(l);
}

std::string curveName(std::size_t l, std::size_t c)
{
  return "loop " + std::to_string(l) + " curve " + std::to_string(c);
}

Status checkCurvePoints(const QuadraticBSpline& curve, std::size_t l, std::size_t c)
{
  const PointList& d = curve.deBoorPoints();
  const std::size_t n = d.size();
  const std::size_t legs = curve.isClosed() ? n : n - 1;
  for (std::size_t i = 0; i < legs; ++i)
  {
    if (d[i] == d[(i + 1) % n])
    {
      return invalid(curveName(l, c) + ": de Boor points " + std::to_string(i) + " and " +
        std::to_string((i + 1) % n) + " coincide at " + describe(d[i]));
    }
  }
  for (int i = 0; i < curve.pieceCount(); ++i)
  {
    if (curve.knotPoint(i) == curve.knotPoint(i + 1))
    {
      return invalid(curveName(l, c) + ": piece " + std::to_string(i) +
        " has zero length (its ends coincide at " + describe(curve.knotPoint(i)) + ")");
    }
  }
  return Status::ok();
}

Status intersectionStatus(const Status& search, const std::string& what)
{
  return Status::error(search.code(), "checkBoundary: " + what + ": " + search.message());
}

Status checkLoop(const BoundaryLoop& loop, std::size_t l, double relativeResolution)
{
  const std::size_t m = loop.curves.size();
  if (m == 0)
  {
    return invalid(loopName(l) + " has no curves");
  }
  for (std::size_t c = 0; c < m; ++c)
  {
    if (loop.curves[c].isClosed() && m > 1)
    {
      return invalid(curveName(l, c) + " is closed but not alone in its loop (" +
        std::to_string(m) + " curves)");
    }
    const Status points = checkCurvePoints(loop.curves[c], l, c);
    if (!points.isOk())
    {
      return points;
    }
  }
  if (!loop.curves[0].isClosed())
  {
    for (std::size_t c = 0; c < m; ++c)
    {
      const QuadraticBSpline& curve = loop.curves[c];
      const QuadraticBSpline& next = loop.curves[(c + 1) % m];
      const Point2 end = curve.knotPoint(curve.pieceCount());
      if (end != next.knotPoint(0))
      {
        return invalid(curveName(l, c) + " ends at " + describe(end) + " but curve " +
          std::to_string((c + 1) % m) + " starts at " + describe(next.knotPoint(0)) +
          ": the chain is not closed");
      }
    }
  }
  const double diameter = controlBox(loop).diagonal().norm();
  const double area = loopSignedArea(loop);
  if (!(std::abs(area) > 1e-12 * diameter * diameter))
  {
    return Status::error(StatusCode::Degenerate,
      "checkBoundary: " + loopName(l) + " encloses (near) zero area");
  }

  const std::vector<QuadraticBSpline> chain =
    (m == 1 && !loop.curves[0].isClosed()) ? splitAtMiddleKnot(loop.curves[0]) : loop.curves;
  const std::size_t count = chain.size();
  // Curve indices reported as given (the split halves are both curve 0).
  auto given = [&](std::size_t c) { return m == 1 ? 0 : c; };
  for (std::size_t c = 0; c < count; ++c)
  {
    const SelfIntersection self = chain[c].findSelfIntersection(relativeResolution);
    if (!self.status.isOk())
    {
      return intersectionStatus(self.status, curveName(l, given(c)));
    }
    if (self.found)
    {
      return invalid(curveName(l, given(c)) + " intersects itself near " +
        describe(self.location) + " (pieces " + std::to_string(self.pieceA) + " and " +
        std::to_string(self.pieceB) + ")");
    }
  }
  for (std::size_t a = 0; a < count; ++a)
  {
    for (std::size_t b = a + 1; b < count; ++b)
    {
      const bool neighbours = b == a + 1 || (a == 0 && b == count - 1);
      const CurveIntersection meet =
        findCurveIntersection(chain[a], chain[b], neighbours, relativeResolution);
      if (!meet.status.isOk())
      {
        return intersectionStatus(meet.status, loopName(l));
      }
      if (meet.found)
      {
        return invalid(loopName(l) + " intersects itself near " + describe(meet.location) +
          " (curves " + std::to_string(given(a)) + " and " + std::to_string(given(b)) + ")");
      }
    }
  }
  return Status::ok();
}
} // namespace

// ---------------------------------------------------------------------------------------
BoundaryLoop placeLoop(const BoundaryLoop& loop, const Placement& placement)
{
  requirePlacement(placement, "placeLoop");
  if (isIdentity(placement))
  {
    return loop;
  }
  const Eigen::Matrix2d map =
    placement.scale * Eigen::Rotation2Dd(placement.rotation).toRotationMatrix();
  return mapLoop(loop, [&](const Point2& p) -> Point2 { return placement.centre + map * p; });
}

double circleMaxRadialError(double radius, int controlPoints)
{
  const double c = std::cos(Pi / controlPoints);
  const double ratio = (1.0 - c) / (1.0 + c);
  return radius * ratio * ratio;
}

QuadraticBSpline circleSpline(const Point2& centre, double radius, int controlPoints)
{
  const char* where = "circleSpline";
  if (!isFinite(centre))
  {
    throw InputError(std::string(where) + ": centre is NaN or infinite");
  }
  if (!std::isfinite(radius) || radius <= 0.0)
  {
    throw InputError(std::string(where) + ": radius must be finite and > 0");
  }
  if (controlPoints < 3)
  {
    throw InputError(std::string(where) + ": at least 3 control points are needed");
  }
  const double c = std::cos(Pi / controlPoints);
  const double rho = 4.0 * radius / ((1.0 + c) * (1.0 + c));
  PointList points;
  points.reserve(controlPoints);
  for (int i = 0; i < controlPoints; ++i)
  {
    const double theta = 2.0 * Pi * i / controlPoints;
    points.push_back(centre + rho * Point2(std::cos(theta), std::sin(theta)));
  }
  return QuadraticBSpline::uniformClosed(std::move(points));
}

QuadraticBSpline ellipseSpline(
  const Point2& centre, double semiAxisA, double semiAxisB, double rotation, int controlPoints)
{
  const char* where = "ellipseSpline";
  if (!isFinite(centre) || !std::isfinite(rotation))
  {
    throw InputError(std::string(where) + ": centre or rotation is NaN or infinite");
  }
  if (!std::isfinite(semiAxisA) || !std::isfinite(semiAxisB) || semiAxisA <= 0.0 ||
    semiAxisB <= 0.0)
  {
    throw InputError(std::string(where) + ": semi-axes must be finite and > 0");
  }
  const QuadraticBSpline unit = circleSpline(Point2::Zero(), 1.0, controlPoints);
  const Eigen::Matrix2d map = Eigen::Rotation2Dd(rotation).toRotationMatrix() *
    Eigen::Vector2d(semiAxisA, semiAxisB).asDiagonal();
  PointList points;
  points.reserve(unit.deBoorPoints().size());
  for (const Point2& p : unit.deBoorPoints())
  {
    points.push_back(centre + map * p);
  }
  return QuadraticBSpline(std::move(points), unit.knots(), true);
}

// ---------------------------------------------------------------------------------------
double EvansFung::thickness(double r) const
{
  const double s = r / this->R0;
  const double s2 = s * s;
  if (s2 >= 1.0)
  {
    return 0.0;
  }
  return std::sqrt(1.0 - s2) * (this->C0 + this->C2 * s2 + this->C4 * s2 * s2);
}

Point2 EvansFung::outlinePoint(double phi) const
{
  const double c = std::cos(phi);
  const double c2 = c * c;
  return Point2(
    this->R0 * c, 0.5 * std::sin(phi) * (this->C0 + this->C2 * c2 + this->C4 * c2 * c2));
}

RedBloodCellFit redBloodCell(const RedBloodCellOptions& options)
{
  const char* where = "redBloodCell";
  const EvansFung& shape = options.shape;
  for (double value : { shape.R0, shape.C0, shape.C2, shape.C4 })
  {
    requireFiniteValue(value, where, "an Evans-Fung constant");
  }
  if (shape.R0 <= 0.0)
  {
    throw InputError(std::string(where) + ": R0 must be > 0");
  }
  if (options.controlPoints < 3 || options.controlPoints > 100000)
  {
    throw InputError(std::string(where) + ": at least 3 control points are needed");
  }
  if (options.samplesPerControlPoint < 1 || options.samplesPerControlPoint > 100000)
  {
    throw InputError(std::string(where) + ": samples per control point must be in [1, 1e5]");
  }
  if (options.equalErrorRounds < 0 || options.equalErrorRounds > 1000)
  {
    throw InputError(std::string(where) + ": equal-error rounds must be in [0, 1000]");
  }
  requirePlacement(options.placement, where);

  const int samples = options.samplesPerControlPoint * options.controlPoints;
  const auto polyline = outlinePolyline(shape, OutlinePolylineVertices);
  RedBloodCellFit result = options.knots == RedBloodCellKnots::UniformInPhi
    ? fitAtPhis(shape, polyline, uniformPhis(samples), options).fit
    : fitWithEqualErrorKnots(shape, polyline, samples, options);
  if (!result.status.isOk())
  {
    result.status = Status::error(result.status.code(), std::string(where) + ": " +
      result.status.message());
    return result;
  }
  result.maxError *= options.placement.scale;
  result.spline = placeLoop(BoundaryLoop{ { *result.spline } }, options.placement).curves[0];
  return result;
}

// ---------------------------------------------------------------------------------------
BoundaryLoop rectangleLoop(
  const Point2& lowerLeft, const Point2& upperRight, int piecesAlongX, int piecesAlongY)
{
  const char* where = "rectangleLoop";
  if (!isFinite(lowerLeft) || !isFinite(upperRight))
  {
    throw InputError(std::string(where) + ": a corner is NaN or infinite");
  }
  if (!(upperRight.x() > lowerLeft.x()) || !(upperRight.y() > lowerLeft.y()))
  {
    throw InputError(std::string(where) + ": the upper-right corner must lie above and to "
      "the right of the lower-left corner");
  }
  if (piecesAlongX < 1 || piecesAlongY < 1)
  {
    throw InputError(std::string(where) + ": each side needs at least one piece");
  }
  const Point2 corners[4] = { lowerLeft, Point2(upperRight.x(), lowerLeft.y()), upperRight,
    Point2(lowerLeft.x(), upperRight.y()) };
  BoundaryLoop loop;
  for (int side = 0; side < 4; ++side)
  {
    const Point2& a = corners[side];
    const Point2& b = corners[(side + 1) % 4];
    loop.curves.push_back(straightSpline(a, b, side % 2 == 0 ? piecesAlongX : piecesAlongY));
  }
  return loop;
}

QuadraticBSpline straightSpline(const Point2& a, const Point2& b, int pieces)
{
  const char* where = "straightSpline";
  if (!isFinite(a) || !isFinite(b))
  {
    throw InputError(std::string(where) + ": an end point is NaN or infinite");
  }
  if (pieces < 1)
  {
    throw InputError(std::string(where) + ": at least one piece is needed");
  }
  PointList points{ a };
  std::vector<double> knots{ 0.0 };
  for (int j = 1; j <= pieces; ++j)
  {
    const double f = (j - 0.5) / pieces;
    // Along an axis the constant coordinate is copied, so the side is exactly straight.
    points.emplace_back(a.x() == b.x() ? a.x() : a.x() + f * (b.x() - a.x()),
      a.y() == b.y() ? a.y() : a.y() + f * (b.y() - a.y()));
    knots.push_back(j);
  }
  points.push_back(b);
  return QuadraticBSpline(std::move(points), std::move(knots), false);
}

Boundary copyLoop(const BoundaryLoop& loop, const CopyLayout& layout)
{
  const char* where = "copyLoop";
  if (layout.columns < 1 || layout.rows < 1)
  {
    throw InputError(std::string(where) + ": columns and rows must be >= 1");
  }
  if (!isFinite(layout.spacing) || !std::isfinite(layout.rotationPerCopy) ||
    !isFinite(layout.pivot))
  {
    throw InputError(std::string(where) + ": spacing, rotation or pivot is NaN or infinite");
  }
  Boundary boundary;
  boundary.reserve(static_cast<std::size_t>(layout.columns) * layout.rows);
  for (int j = 0; j < layout.rows; ++j)
  {
    for (int i = 0; i < layout.columns; ++i)
    {
      const int k = j * layout.columns + i;
      const double angle = k * layout.rotationPerCopy;
      const Point2 offset(i * layout.spacing.x(), j * layout.spacing.y());
      if (angle == 0.0 && offset == Point2::Zero())
      {
        boundary.push_back(loop);
        continue;
      }
      const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
      boundary.push_back(mapLoop(loop, [&](const Point2& p) -> Point2 {
        return layout.pivot + rotation * (p - layout.pivot) + offset;
      }));
    }
  }
  return boundary;
}

// ---------------------------------------------------------------------------------------
double loopSignedArea(const BoundaryLoop& loop)
{
  if (loop.curves.empty())
  {
    return 0.0;
  }
  // Relative to one point of the loop: the area does not depend on the origin, and small
  // terms keep the sum accurate far from it.
  const Point2 origin = loop.curves[0].knotPoint(0);
  double twiceFan = 0.0;
  double twiceTriangles = 0.0;
  for (const QuadraticBSpline& curve : loop.curves)
  {
    for (int i = 0; i < curve.pieceCount(); ++i)
    {
      const BezierCurve piece = curve.bezierPiece(i);
      const Point2 a = piece.controlPoint(0) - origin;
      const Point2 d = piece.controlPoint(1) - origin;
      const Point2 b = piece.controlPoint(2) - origin;
      twiceFan += cross(a, b);
      twiceTriangles += cross(d - a, b - a);
    }
  }
  return 0.5 * twiceFan + twiceTriangles / 3.0;
}

namespace
{
void requireResolution(const char* where, double relativeResolution)
{
  if (!std::isfinite(relativeResolution) || relativeResolution <= 0.0)
  {
    throw InputError(std::string(where) + ": relative resolution must be finite and > 0");
  }
}

} // namespace

Status checkBoundaryLoop(const BoundaryLoop& loop, std::size_t index, double relativeResolution)
{
  requireResolution("checkBoundaryLoop", relativeResolution);
  return checkLoop(loop, index, relativeResolution);
}

std::vector<Eigen::AlignedBox2d> controlBoxes(const Boundary& boundary)
{
  std::vector<Eigen::AlignedBox2d> boxes;
  boxes.reserve(boundary.size());
  for (const BoundaryLoop& loop : boundary)
  {
    boxes.push_back(controlBox(loop));
  }
  return boxes;
}

// A sweep over the boxes sorted by their left sides, instead of testing all pairs.
std::vector<std::pair<std::size_t, std::size_t>> pairsOfMeetingBoxes(
  const std::vector<Eigen::AlignedBox2d>& boxes)
{
  std::vector<std::size_t> byLeft(boxes.size());
  for (std::size_t l = 0; l < byLeft.size(); ++l)
  {
    byLeft[l] = l;
  }
  auto left = [&](std::size_t l) { return boxes[l].min().x(); };
  std::sort(byLeft.begin(), byLeft.end(), [&](std::size_t a, std::size_t b)
    { return left(a) < left(b) || (left(a) == left(b) && a < b); });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < byLeft.size(); ++i)
  {
    const Eigen::AlignedBox2d& box = boxes[byLeft[i]];
    for (std::size_t j = i + 1; j < byLeft.size() && left(byLeft[j]) <= box.max().x(); ++j)
    {
      if (box.intersects(boxes[byLeft[j]]))
      {
        pairs.emplace_back(std::min(byLeft[i], byLeft[j]), std::max(byLeft[i], byLeft[j]));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}
Status checkLoopsApart(const Boundary& boundary, double relativeResolution)
{
  return checkLoopsApart(controlBoxes(boundary),
    [&](std::size_t l) -> const BoundaryLoop& { return boundary[l]; }, relativeResolution);
}

Status checkLoopsApart(const std::vector<Eigen::AlignedBox2d>& boxes,
  const std::function<const BoundaryLoop&(std::size_t)>& loop, double relativeResolution)
{
  requireResolution("checkLoopsApart", relativeResolution);
  // Loops whose control boxes are disjoint cannot meet; touching boxes are still tested.
  for (const auto& [l, k] : pairsOfMeetingBoxes(boxes))
  {
    const BoundaryLoop& first = loop(l);
    const BoundaryLoop& second = loop(k);
    const std::string pair = loopName(l) + " and " + loopName(k);
    for (std::size_t a = 0; a < first.curves.size(); ++a)
    {
      for (std::size_t b = 0; b < second.curves.size(); ++b)
      {
        const CurveIntersection meet =
          findCurveIntersection(first.curves[a], second.curves[b], false, relativeResolution);
        if (!meet.status.isOk())
        {
          return intersectionStatus(meet.status, pair);
        }
        if (meet.found)
        {
          return invalid(pair + " cross or touch near " + describe(meet.location) + " (" +
            curveName(l, a) + " piece " + std::to_string(meet.pieceA) + ", " +
            curveName(k, b) + " piece " + std::to_string(meet.pieceB) + ")");
        }
      }
    }
  }
  return Status::ok();
}

Status checkBoundary(const Boundary& boundary, double relativeResolution)
{
  requireResolution("checkBoundary", relativeResolution);
  if (boundary.empty())
  {
    return invalid("the boundary has no loops");
  }
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const Status loop = checkLoop(boundary[l], l, relativeResolution);
    if (!loop.isOk())
    {
      return loop;
    }
  }
  return checkLoopsApart(boundary, relativeResolution);
}

} // namespace bezmesh
