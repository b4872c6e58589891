// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BoundaryMarkers.h"

namespace bezmesh
{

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
