#include "Geometry/BoundaryMarkers.h"

#include <algorithm>
#include <array>

namespace bezmesh
{
namespace
{

// The cubic through (x[k], y[k]), k < 4, at x0 (Lagrange form; distinct x).
Point2 cubicThrough(const std::array<double, 4>& x, const std::array<Point2, 4>& y, double x0)
{
  Point2 value = Point2::Zero();
  for (int k = 0; k < 4; ++k)
  {
    double weight = 1.0;
    for (int j = 0; j < 4; ++j)
    {
      if (j != k)
      {
        weight *= (x0 - x[j]) / (x[k] - x[j]);
      }
    }
    value += weight * y[k];
  }
  return value;
}

} // namespace

std::vector<double> markerParameters(const QuadraticBSpline& spline)
{
  std::vector<double> parameters;
  parameters.reserve(static_cast<std::size_t>(spline.deBoorPointCount()));
  if (!spline.isClosed())
  {
    parameters.push_back(spline.firstParameter());
  }
  for (int i = 0; i < spline.pieceCount(); ++i)
  {
    const auto range = spline.pieceRange(i);
    parameters.push_back(0.5 * (range.first + range.second));
  }
  if (!spline.isClosed())
  {
    parameters.push_back(spline.lastParameter());
  }
  return parameters;
}

std::vector<double> knotSmoothnessErrors(const QuadraticBSpline& spline)
{
  const int pieces = spline.pieceCount();
  // The markers as (parameter, point), in order; a closed curve's extended periodically
  // by two on each side so that every knot has two on each side.
  std::vector<double> x;
  std::vector<Point2> y;
  const std::vector<double> parameters = markerParameters(spline);
  const double period = spline.lastParameter() - spline.firstParameter();
  auto add = [&](double u, double shift)
  {
    x.push_back(u + shift);
    y.push_back(spline.evaluate(u));
  };
  const int count = static_cast<int>(parameters.size());
  if (spline.isClosed())
  {
    for (int k = count - 2; k < count; ++k)
    {
      add(parameters[(k + count) % count], -period);
    }
  }
  for (const double u : parameters)
  {
    add(u, 0.0);
  }
  if (spline.isClosed())
  {
    for (int k = 0; k < 2; ++k)
    {
      add(parameters[k % count], period);
    }
  }

  const int knots = spline.isClosed() ? pieces : pieces + 1;
  std::vector<double> errors(static_cast<std::size_t>(knots), 0.0);
  const int markers = static_cast<int>(x.size());
  for (int i = 0; i < knots; ++i)
  {
    if (!spline.isClosed() && (i == 0 || i == pieces))
    {
      continue; // the ends are markers
    }
    // The first marker after knot i: the middle of piece i, at index i + 2 (closed, two
    // shifted markers first) or i + 1 (open, the start first).
    const int after = spline.isClosed() ? i + 2 : i + 1;
    const int first = std::clamp(after - 2, 0, std::max(0, markers - 4));
    if (markers < 4)
    {
      continue;
    }
    std::array<double, 4> xs{};
    std::array<Point2, 4> ys;
    for (int k = 0; k < 4; ++k)
    {
      xs[k] = x[first + k];
      ys[k] = y[first + k];
    }
    errors[i] = (spline.knotPoint(i) - cubicThrough(xs, ys, spline.knot(i))).norm();
  }
  return errors;
}

std::vector<double> checkParameters(const QuadraticBSpline& spline)
{
  std::vector<double> parameters;
  parameters.reserve(static_cast<std::size_t>(spline.pieceCount() * checkPointsPerPiece));
  for (int i = 0; i < spline.pieceCount(); ++i)
  {
    const auto range = spline.pieceRange(i);
    const double h = range.second - range.first;
    parameters.push_back(range.first + 0.25 * h);
    parameters.push_back(range.first + 0.75 * h);
  }
  return parameters;
}

double curveSize(const QuadraticBSpline& spline)
{
  return boundingBox(spline.deBoorPoints()).diagonal().norm();
}

} // namespace bezmesh
