// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BoundaryMarkers.h"

#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bezmesh
{
namespace
{

// Closed: one marker in the middle of every knot interval, as many as de Boor points;
// check points at a quarter and three quarters of every interval.
TEST(BoundaryMarkers, ClosedCurveMarkersAndCheckPoints)
{
  const QuadraticBSpline spline(
    { Point2(0, 0), Point2(2, 0), Point2(2, 1), Point2(0, 1) }, { 0.0, 1.0, 3.0, 4.0, 8.0 }, true);
  EXPECT_EQ(markerParameters(spline), (std::vector<double>{ 0.5, 2.0, 3.5, 6.0 }));
  EXPECT_EQ(checkParameters(spline),
    (std::vector<double>{ 0.25, 0.75, 1.5, 2.5, 3.25, 3.75, 5.0, 7.0 }));
  EXPECT_EQ(static_cast<int>(checkParameters(spline).size()),
    checkPointsPerPiece * spline.pieceCount());
  EXPECT_DOUBLE_EQ(curveSize(spline), std::sqrt(5.0));
}

// Open: the two ends (the corners) as well, again as many as de Boor points.
TEST(BoundaryMarkers, OpenCurveMarkersIncludeTheEnds)
{
  const QuadraticBSpline spline = QuadraticBSpline::uniformOpen(
    { Point2(0, 0), Point2(1, 1), Point2(2, 0), Point2(3, 1), Point2(4, 0) });
  ASSERT_EQ(spline.pieceCount(), 3);
  EXPECT_EQ(markerParameters(spline), (std::vector<double>{ 0.0, 0.5, 1.5, 2.5, 3.0 }));
  EXPECT_EQ(static_cast<int>(markerParameters(spline).size()), spline.deBoorPointCount());
}

// The interpolation at the markers is well posed: refitting a spline to its own markers
// gives it back (closed and open, non-uniform knots).
TEST(BoundaryMarkers, ASplineIsTheInterpolantOfItsMarkers)
{
  const QuadraticBSpline closed(
    { Point2(0, 0), Point2(2, -0.5), Point2(3, 1), Point2(1, 2), Point2(-1, 1) },
    { 0.0, 0.3, 1.5, 2.0, 4.0, 4.2 }, true);
  const QuadraticBSpline open = QuadraticBSpline::uniformOpen(
    { Point2(0, 0), Point2(1, 2), Point2(2, -1), Point2(3, 1), Point2(4, 0), Point2(5, 1) });
  for (const QuadraticBSpline& spline : { closed, open, circleSpline(Point2(1, 2), 0.5, 10) })
  {
    const std::vector<double> markers = markerParameters(spline);
    PointList samples;
    for (const double u : markers)
    {
      samples.push_back(spline.evaluate(u));
    }
    const ControlPointFit fit = spline.fitControlPoints(samples, markers);
    ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
    for (int i = 0; i < spline.deBoorPointCount(); ++i)
    {
      EXPECT_LT((fit.spline.deBoorPoint(i) - spline.deBoorPoint(i)).norm(), 1e-13);
    }
    EXPECT_LT(fit.maxResidual, 1e-14);
  }
}

} // namespace
} // namespace bezmesh
