// SPDX-License-Identifier: BSD-3-Clause
// Built-in shapes against their analytic forms, copies, the two-curve intersection search,
// and checkBoundary on valid and invalid boundaries.
#include "Geometry/Shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace
{
using namespace bezmesh;
constexpr double Pi = 3.14159265358979323846;

// Max of |f(point)| over 400 points per piece, including both ends (s = 0) and the middle
// (s = 1/2) of every piece, where the circle construction has its extreme radii.
template <typename F>
double maxOverCurve(const QuadraticBSpline& spline, const F& f)
{
  double worst = 0.0;
  for (int i = 0; i < spline.pieceCount(); ++i)
  {
    const BezierCurve piece = spline.bezierPiece(i);
    for (int k = 0; k <= 400; ++k)
    {
      worst = std::max(worst, std::abs(f(piece.evaluate(k / 400.0))));
    }
  }
  return worst;
}

double circleError(const QuadraticBSpline& s, const Point2& centre, double radius)
{
  return maxOverCurve(s, [&](const Point2& p) { return (p - centre).norm() - radius; });
}

// ---------------------------------------------------------------------------------------
TEST(Circle, RadialErrorIsTheMinimaxBoundAndFallsAsNToTheMinusFour)
{
  const Point2 centre(3.0, -1.0);
  const double radius = 2.5;
  std::map<int, double> errors;
  std::printf("circle: N, max radial error / R\n");
  for (int n : { 6, 8, 12, 16, 24, 32, 64, 128 })
  {
    const QuadraticBSpline s = circleSpline(centre, radius, n);
    EXPECT_TRUE(s.isClosed());
    EXPECT_EQ(s.deBoorPointCount(), n);
    const double error = circleError(s, centre, radius);
    const double bound = circleMaxRadialError(radius, n);
    std::printf("  %4d  %.3e\n", n, error / radius);
    // The bound is attained at the knot points and piece middles, which are sampled; the
    // slack covers rounding of coordinates of size ~5 (a few ulps).
    EXPECT_LE(error, bound + 1e-14);
    EXPECT_GE(error, bound * (1.0 - 1e-6) - 1e-14);
    // Minimax: the knot points are inside by the bound, the piece middles outside by it.
    EXPECT_NEAR((s.knotPoint(0) - centre).norm(), radius - bound, 1e-14);
    EXPECT_NEAR((s.bezierPiece(0).evaluate(0.5) - centre).norm(), radius + bound, 1e-14);
    errors[n] = error;
    // Counter-clockwise; the area lies between those of the circles R -+ bound.
    EXPECT_GT(s.signedArea(), Pi * (radius - bound) * (radius - bound));
    EXPECT_LT(s.signedArea(), Pi * (radius + bound) * (radius + bound));
  }
  // R pi^4 / (16 N^4) (1 + O(N^-2)): doubling N divides the error by 16 asymptotically
  // (16.6 from N = 8, 16.2 from N = 16).
  for (int n : { 8, 16, 32, 64 })
  {
    EXPECT_NEAR(errors[n] / errors[2 * n], 16.0, 8.0 / n) << "N = " << n;
  }
}

TEST(Circle, BadInputThrows)
{
  EXPECT_THROW(circleSpline(Point2::Zero(), 1.0, 2), InputError);
  EXPECT_THROW(circleSpline(Point2::Zero(), 0.0, 8), InputError);
  EXPECT_THROW(circleSpline(Point2::Zero(), -1.0, 8), InputError);
  EXPECT_THROW(circleSpline(Point2::Zero(), std::nan(""), 8), InputError);
  EXPECT_THROW(circleSpline(Point2(std::numeric_limits<double>::infinity(), 0), 1.0, 8),
    InputError);
}

TEST(Ellipse, ImplicitErrorWithinTheCircleBoundInTheRotatedFrame)
{
  const Point2 centre(-2.0, 4.0);
  const double a = 3.0;
  const double b = 0.75;
  const double rotation = 0.6;
  for (int n : { 8, 16, 32 })
  {
    const QuadraticBSpline s = ellipseSpline(centre, a, b, rotation, n);
    const double bound = circleMaxRadialError(1.0, n);
    const double c = std::cos(rotation);
    const double sn = std::sin(rotation);
    // The affine image of the unit construction: (x'/a)^2 + (y'/b)^2 = radius^2 of the
    // unit-circle curve, so the implicit error is the unit circle's radial error.
    const double error = maxOverCurve(s, [&](const Point2& p) {
      const Point2 d = p - centre;
      const double x = (c * d.x() + sn * d.y()) / a;
      const double y = (-sn * d.x() + c * d.y()) / b;
      return std::sqrt(x * x + y * y) - 1.0;
    });
    EXPECT_LE(error, bound + 1e-14);
    EXPECT_GE(error, bound * (1.0 - 1e-6));
    // Area pi a b to within the same relative band.
    EXPECT_NEAR(s.signedArea(), Pi * a * b, Pi * a * b * (2.0 * bound + bound * bound));
  }
  // The major axis points along the rotation: de Boor point 0 sits on it.
  const QuadraticBSpline s = ellipseSpline(Point2::Zero(), 2.0, 1.0, Pi / 2, 8);
  EXPECT_NEAR(s.deBoorPoint(0).x(), 0.0, 1e-15);
  EXPECT_GT(s.deBoorPoint(0).y(), 2.0);
  EXPECT_THROW(ellipseSpline(Point2::Zero(), 0.0, 1.0, 0.0, 8), InputError);
  EXPECT_THROW(ellipseSpline(Point2::Zero(), 1.0, 1.0, std::nan(""), 8), InputError);
}

// ---------------------------------------------------------------------------------------
// Distance from p to the true Evans-Fung outline, computed independently of the library:
// the outline as the graph y = +-T(x)/2, nearest point by a grid over x = R0 sin(t) then
// golden-section refinement.
double distanceToTrueOutline(const EvansFung& e, const Point2& p)
{
  auto point = [&](double t, double side) {
    const double x = e.R0 * std::sin(t);
    return Point2(x, side * 0.5 * e.thickness(x));
  };
  double best = std::numeric_limits<double>::infinity();
  for (double side : { 1.0, -1.0 })
  {
    const int grid = 4000;
    int at = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= grid; ++k)
    {
      const double d = (point(-Pi / 2 + Pi * k / grid, side) - p).norm();
      if (d < nearest)
      {
        nearest = d;
        at = k;
      }
    }
    double lo = -Pi / 2 + Pi * std::max(at - 1, 0) / grid;
    double hi = -Pi / 2 + Pi * std::min(at + 1, grid) / grid;
    for (int it = 0; it < 100; ++it)
    {
      const double m1 = lo + (hi - lo) / 3.0;
      const double m2 = hi - (hi - lo) / 3.0;
      if ((point(m1, side) - p).norm() < (point(m2, side) - p).norm())
      {
        hi = m2;
      }
      else
      {
        lo = m1;
      }
    }
    best = std::min({ best, nearest, (point(0.5 * (lo + hi), side) - p).norm() });
  }
  return best;
}

// Largest distance from each piece to the true outline, at 32 points per piece.
std::vector<double> pieceDistancesToTrueOutline(const EvansFung& e, const QuadraticBSpline& s)
{
  std::vector<double> distances(s.pieceCount(), 0.0);
  for (int i = 0; i < s.pieceCount(); ++i)
  {
    for (int k = 0; k < 32; ++k)
    {
      const Point2 p = s.bezierPiece(i).evaluate((k + 0.5) / 32);
      distances[i] = std::max(distances[i], distanceToTrueOutline(e, p));
    }
  }
  return distances;
}

double maxOf(const std::vector<double>& values)
{
  return *std::max_element(values.begin(), values.end());
}

// Farthest a de Boor point's mirror image, across the x or the y axis, lies from the
// nearest de Boor point.
double mirrorAsymmetry(const QuadraticBSpline& s)
{
  double worst = 0.0;
  for (const Point2& p : s.deBoorPoints())
  {
    double toMirrorX = 1e300;
    double toMirrorY = 1e300;
    for (const Point2& q : s.deBoorPoints())
    {
      toMirrorX = std::min(toMirrorX, (q - Point2(p.x(), -p.y())).norm());
      toMirrorY = std::min(toMirrorY, (q - Point2(-p.x(), p.y())).norm());
    }
    worst = std::max({ worst, toMirrorX, toMirrorY });
  }
  return worst;
}

double analyticCrossSectionArea(const EvansFung& e)
{
  // Area = integral of T(r) over [-R0, R0]; with r = R0 sin(t) the integrand
  // T(R0 sin t) R0 cos t is smooth and periodic-like, and the midpoint rule converges fast.
  const int m = 20000;
  double sum = 0.0;
  for (int k = 0; k < m; ++k)
  {
    const double t = -Pi / 2 + (k + 0.5) * Pi / m;
    sum += e.thickness(e.R0 * std::sin(t)) * e.R0 * std::cos(t);
  }
  return sum * Pi / m;
}

double maxThickness(const EvansFung& e)
{
  double lo = 0.0;
  double hi = e.R0;
  // T is unimodal on [0, R0] for the Evans-Fung constants (one rim maximum).
  for (int it = 0; it < 200; ++it)
  {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    (e.thickness(m1) < e.thickness(m2) ? lo : hi) = e.thickness(m1) < e.thickness(m2) ? m1 : m2;
  }
  return e.thickness(0.5 * (lo + hi));
}

TEST(EvansFung, ThicknessAndOutlineParametrisation)
{
  const EvansFung e;
  EXPECT_DOUBLE_EQ(e.thickness(0.0), 0.81);
  EXPECT_EQ(e.thickness(e.R0), 0.0);
  EXPECT_EQ(e.thickness(-5.0), 0.0);
  // T(R0 / 2) = sqrt(3/4) (C0 + C2 / 4 + C4 / 16).
  EXPECT_NEAR(e.thickness(e.R0 / 2), std::sqrt(0.75) * (0.81 + 7.83 / 4 - 4.39 / 16), 1e-15);
  for (int k = 0; k < 64; ++k)
  {
    const double phi = 2 * Pi * (k + 0.3) / 64;
    const Point2 p = e.outlinePoint(phi);
    EXPECT_NEAR(std::abs(p.y()), 0.5 * e.thickness(p.x()), 1e-14);
  }
  EXPECT_NEAR(e.outlinePoint(0).x(), e.R0, 0);
}

TEST(RedBloodCell, FitOfTwentyFourPointsAgainstTheTrueOutline)
{
  const EvansFung e;
  RedBloodCellOptions options;
  ASSERT_EQ(options.controlPoints, 24);
  const RedBloodCellFit fit = redBloodCell(options);
  ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
  const QuadraticBSpline& s = *fit.spline;
  EXPECT_EQ(s.deBoorPointCount(), 24);

  // Curve to outline, measured here independently: 32 points per piece.
  const double curveToOutline = maxOf(pieceDistancesToTrueOutline(e, s));
  // Outline to curve: outline points at phi not among the fitted samples.
  double outlineToCurve = 0.0;
  for (int k = 0; k < 997; ++k)
  {
    const Point2 p = e.outlinePoint(2 * Pi * (k + 0.5) / 997);
    outlineToCurve = std::max(outlineToCurve, projectOntoSpline(s, p).distance);
  }
  const double area = s.signedArea();
  const double exactArea = analyticCrossSectionArea(e);
  double maxY = 0.0;
  double minY = 0.0;
  for (int i = 0; i < s.pieceCount(); ++i)
  {
    for (int k = 0; k <= 2000; ++k)
    {
      const double y = s.bezierPiece(i).evaluate(k / 2000.0).y();
      maxY = std::max(maxY, y);
      minY = std::min(minY, y);
    }
  }
  const double tMax = maxThickness(e);
  std::printf("RBC N=24: reported max error %.3e um, measured curve->outline %.3e, "
              "outline->curve %.3e; area %.9f vs %.9f (rel %.1e); max thickness %.6f vs "
              "%.6f\n",
    fit.maxError, curveToOutline, outlineToCurve, area, exactArea,
    (area - exactArea) / exactArea, maxY - minY, tMax);

  // Stated bound for N = 24: 7e-3 um (0.18 % of R0); measured 6.1e-3.
  EXPECT_LT(fit.maxError, 7e-3);
  EXPECT_LT(curveToOutline, 7e-3);
  EXPECT_LT(outlineToCurve, 7e-3);
  // The reported error is honest: not below what is measured here (to the accuracy of the
  // two nearest-point searches).
  EXPECT_GE(fit.maxError, std::max(curveToOutline, outlineToCurve) - 1e-6);
  // The curve lies in a band of half-width maxError around the outline, whose area is at
  // most the perimeter (< 20 um) times 2 maxError; the signed errors cancel far better
  // (measured 2e-7 relative), which 1e-5 guards.
  EXPECT_NEAR(area, exactArea, 20.0 * 2.0 * fit.maxError);
  EXPECT_NEAR(area, exactArea, 1e-5 * exactArea);
  EXPECT_NEAR(analyticCrossSectionArea(e), 13.6271490, 1e-6); // the quadrature converged
  // Each surface is within maxError of the true one.
  EXPECT_NEAR(maxY - minY, tMax, 2.0 * fit.maxError);
  EXPECT_NEAR(maxY, -minY, 1e-12);

  // Symmetric about both axes: reflected de Boor points are de Boor points (rounding only).
  EXPECT_LT(mirrorAsymmetry(s), 1e-12 * e.R0);
  EXPECT_TRUE(checkBoundary({ BoundaryLoop{ { s } } }).isOk());
}

TEST(RedBloodCell, ErrorFallsWithNAndPlacementMapsTheFit)
{
  std::printf("RBC: N, max error (um), relative area error\n");
  const double exactArea = analyticCrossSectionArea(EvansFung());
  double previous = 0.0;
  for (int n : { 12, 24, 48 })
  {
    RedBloodCellOptions options;
    options.controlPoints = n;
    const RedBloodCellFit fit = redBloodCell(options);
    ASSERT_TRUE(fit.status.isOk());
    std::printf("  %3d  %.3e  %.1e\n", n, fit.maxError,
      (fit.spline->signedArea() - exactArea) / exactArea);
    if (previous > 0.0)
    {
      // O(h^3) for a quadratic fit would divide by 8 per doubling; measured 5 and 10.
      EXPECT_GT(previous / fit.maxError, 4.0);
    }
    previous = fit.maxError;
  }
  RedBloodCellOptions placed;
  placed.placement.centre = Point2(10.0, 5.0);
  placed.placement.rotation = Pi / 2;
  placed.placement.scale = 2.0;
  const RedBloodCellFit a = redBloodCell();
  const RedBloodCellFit b = redBloodCell(placed);
  ASSERT_TRUE(b.status.isOk());
  EXPECT_NEAR(b.maxError, 2.0 * a.maxError, 1e-15);
  for (int i = 0; i < 24; ++i)
  {
    const Point2 p = a.spline->deBoorPoint(i);
    // Rotation by pi/2 maps (x, y) to (-y, x).
    const Point2 expected = Point2(10.0, 5.0) + 2.0 * Point2(-p.y(), p.x());
    EXPECT_NEAR((b.spline->deBoorPoint(i) - expected).norm(), 0.0, 1e-13);
  }
  EXPECT_EQ(b.spline->knots(), a.spline->knots());

  RedBloodCellOptions bad;
  bad.controlPoints = 2;
  EXPECT_THROW(redBloodCell(bad), InputError);
  bad = RedBloodCellOptions();
  bad.placement.scale = 0.0;
  EXPECT_THROW(redBloodCell(bad), InputError);
  bad = RedBloodCellOptions();
  bad.shape.C2 = std::nan("");
  EXPECT_THROW(redBloodCell(bad), InputError);
  bad = RedBloodCellOptions();
  bad.samplesPerControlPoint = 0;
  EXPECT_THROW(redBloodCell(bad), InputError);
}

TEST(RedBloodCell, EqualErrorKnotsMeetAnErrorWithFewerControlPoints)
{
  const EvansFung e;
  const double eps = 1e-3 * 2.0 * e.R0;
  auto fitOf = [](int controlPoints, RedBloodCellKnots knots)
  {
    RedBloodCellOptions options;
    options.controlPoints = controlPoints;
    options.knots = knots;
    const RedBloodCellFit fit = redBloodCell(options);
    EXPECT_TRUE(fit.status.isOk()) << fit.status.message();
    return fit;
  };
  // Uniform in phi, the cell needs 22 control points for eps (measured 21: 1.04e-3 of the
  // diameter, 22: 0.98e-3); equal-error knots need 18 (measured 0.42e-3).
  EXPECT_GT(fitOf(21, RedBloodCellKnots::UniformInPhi).maxError, eps);
  EXPECT_LE(fitOf(22, RedBloodCellKnots::UniformInPhi).maxError, eps);
  const RedBloodCellFit uniform = fitOf(18, RedBloodCellKnots::UniformInPhi);
  const RedBloodCellFit equal = fitOf(18, RedBloodCellKnots::EqualError);
  EXPECT_GT(uniform.maxError, eps);
  EXPECT_LE(equal.maxError, 0.5 * eps);
  const QuadraticBSpline& s = *equal.spline;
  EXPECT_EQ(s.deBoorPointCount(), 18);

  // The reported error is what is measured here, and the pieces' errors are more even:
  // uniform in phi the worst piece's error is 3.6 times the best's, with equal-error knots
  // 1.7 times (measured).
  const std::vector<double> pieces = pieceDistancesToTrueOutline(e, s);
  const std::vector<double> uniformPieces = pieceDistancesToTrueOutline(e, *uniform.spline);
  auto spread = [](const std::vector<double>& d)
  { return maxOf(d) / *std::min_element(d.begin(), d.end()); };
  std::printf("RBC N=18: max error %.3e (equal-error knots) vs %.3e (uniform in phi); piece "
              "error spread %.1f vs %.1f\n",
    equal.maxError, uniform.maxError, spread(pieces), spread(uniformPieces));
  EXPECT_GE(equal.maxError, maxOf(pieces) - 1e-6);
  EXPECT_LT(spread(pieces), 0.5 * spread(uniformPieces));
  EXPECT_NEAR(s.signedArea(), analyticCrossSectionArea(e), 20.0 * 2.0 * equal.maxError);
  // The density is averaged over the mirror images, so an even N keeps the symmetry.
  EXPECT_LT(mirrorAsymmetry(s), 1e-9 * e.R0);
  EXPECT_TRUE(checkBoundary({ BoundaryLoop{ { s } } }).isOk());

  RedBloodCellOptions bad;
  bad.knots = RedBloodCellKnots::EqualError;
  bad.equalErrorRounds = -1;
  EXPECT_THROW(redBloodCell(bad), InputError);
  bad.equalErrorRounds = 1001;
  EXPECT_THROW(redBloodCell(bad), InputError);
}

// ---------------------------------------------------------------------------------------
TEST(Rectangle, ExactCornersStraightSidesEvenKnots)
{
  const Point2 lo(-1.5, 0.25);
  const Point2 hi(2.0, 1.75);
  const BoundaryLoop loop = rectangleLoop(lo, hi, 5, 3);
  ASSERT_EQ(loop.curves.size(), 4u);
  const Point2 corners[4] = { lo, Point2(hi.x(), lo.y()), hi, Point2(lo.x(), hi.y()) };
  const int pieces[4] = { 5, 3, 5, 3 };
  for (int side = 0; side < 4; ++side)
  {
    const QuadraticBSpline& c = loop.curves[side];
    const Point2& a = corners[side];
    const Point2& b = corners[(side + 1) % 4];
    EXPECT_FALSE(c.isClosed());
    EXPECT_EQ(c.pieceCount(), pieces[side]);
    EXPECT_EQ(c.knotPoint(0), a);
    EXPECT_EQ(c.knotPoint(c.pieceCount()), b);
    // Consecutive sides share the corner bit for bit.
    EXPECT_EQ(c.knotPoint(c.pieceCount()), loop.curves[(side + 1) % 4].knotPoint(0));
    const bool horizontal = side % 2 == 0;
    for (const Point2& p : c.deBoorPoints())
    {
      // Straight: the constant coordinate is exactly that of the side.
      EXPECT_EQ(horizontal ? p.y() : p.x(), horizontal ? a.y() : a.x());
    }
    // C(t) = a + t / k (b - a): even knot points, straight and uniformly parametrised.
    for (int i = 0; i <= c.pieceCount(); ++i)
    {
      const Point2 expected = a + (double(i) / pieces[side]) * (b - a);
      EXPECT_NEAR((c.knotPoint(i) - expected).norm(), 0.0, 1e-15);
    }
    for (double t : { 0.3, 1.7, 2.5 })
    {
      const Point2 expected = a + (t / pieces[side]) * (b - a);
      EXPECT_NEAR((c.evaluate(t) - expected).norm(), 0.0, 1e-15);
    }
  }
  EXPECT_NEAR(loopSignedArea(loop), 3.5 * 1.5, 1e-14);
  EXPECT_TRUE(checkBoundary({ loop }).isOk());
  // One piece per side: de Boor points corner, midpoint, corner.
  const BoundaryLoop unit = rectangleLoop(Point2(0, 0), Point2(1, 1), 1, 1);
  EXPECT_EQ(unit.curves[0].deBoorPoint(1), Point2(0.5, 0.0));
  EXPECT_TRUE(checkBoundary({ unit }).isOk());

  EXPECT_THROW(rectangleLoop(lo, hi, 0, 3), InputError);
  EXPECT_THROW(rectangleLoop(hi, lo, 1, 1), InputError);
  EXPECT_THROW(rectangleLoop(lo, Point2(hi.x(), lo.y()), 1, 1), InputError);
  EXPECT_THROW(rectangleLoop(Point2(std::nan(""), 0), hi, 1, 1), InputError);
}

TEST(Copies, GridOffsetsRotationsAndExactFirstCopy)
{
  const BoundaryLoop cell{ { circleSpline(Point2(1.0, 2.0), 0.5, 8) } };
  CopyLayout layout;
  layout.columns = 3;
  layout.rows = 2;
  layout.spacing = Point2(2.0, 3.0);
  layout.rotationPerCopy = 0.25;
  layout.pivot = Point2(1.0, 2.0);
  const Boundary copies = copyLoop(cell, layout);
  ASSERT_EQ(copies.size(), 6u);
  EXPECT_EQ(copies[0].curves[0].deBoorPoints(), cell.curves[0].deBoorPoints());
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int k = j * 3 + i;
      const QuadraticBSpline& c = copies[k].curves[0];
      EXPECT_EQ(c.knots(), cell.curves[0].knots());
      const double angle = 0.25 * k;
      for (int p = 0; p < 8; ++p)
      {
        const Point2 d = cell.curves[0].deBoorPoint(p) - layout.pivot;
        const Point2 rotated(std::cos(angle) * d.x() - std::sin(angle) * d.y(),
          std::sin(angle) * d.x() + std::cos(angle) * d.y());
        const Point2 expected = layout.pivot + rotated + Point2(2.0 * i, 3.0 * j);
        EXPECT_NEAR((c.deBoorPoint(p) - expected).norm(), 0.0, 1e-14);
      }
    }
  }
  EXPECT_TRUE(checkBoundary(copies).isOk());
  // A rectangle rotated in copies keeps its corners shared bit for bit.
  CopyLayout turned;
  turned.columns = 2;
  turned.spacing = Point2(5.0, 0.0);
  turned.rotationPerCopy = 0.7;
  const Boundary boxes = copyLoop(rectangleLoop(Point2(-1, -1), Point2(1, 1), 2, 2), turned);
  EXPECT_TRUE(checkBoundary(boxes).isOk()) << checkBoundary(boxes).message();

  CopyLayout bad;
  bad.rows = 0;
  EXPECT_THROW(copyLoop(cell, bad), InputError);
  bad = CopyLayout();
  bad.spacing = Point2(std::nan(""), 1.0);
  EXPECT_THROW(copyLoop(cell, bad), InputError);
}

TEST(Placement, IdentityIsExactAndBadPlacementThrows)
{
  const BoundaryLoop loop{ { circleSpline(Point2(0.1, 0.2), 0.3, 7) } };
  EXPECT_EQ(placeLoop(loop, Placement()).curves[0].deBoorPoints(), loop.curves[0].deBoorPoints());
  Placement bad;
  bad.scale = -1.0;
  EXPECT_THROW(placeLoop(loop, bad), InputError);
  bad = Placement();
  bad.rotation = std::numeric_limits<double>::infinity();
  EXPECT_THROW(placeLoop(loop, bad), InputError);
}

// ---------------------------------------------------------------------------------------
QuadraticBSpline segment(const Point2& a, const Point2& b)
{
  return QuadraticBSpline::uniformOpen({ a, 0.5 * (a + b), b });
}

TEST(CurveIntersection, CrossingTouchingNearMissAndChainedCorners)
{
  const QuadraticBSpline circle = circleSpline(Point2::Zero(), 1.0, 12);
  // Crossing.
  const CurveIntersection cross = findCurveIntersection(
    circle, circleSpline(Point2(1.5, 0.0), 1.0, 12));
  ASSERT_TRUE(cross.status.isOk());
  EXPECT_TRUE(cross.found);
  EXPECT_NEAR(cross.location.x(), 0.75, 0.05);
  // Touching: a vertical segment through the circle spline's rightmost point, the middle of
  // piece 0 (its de Boor point lies on the x axis, so the piece is symmetric about it).
  const double right = circle.bezierPiece(0).evaluate(0.5).x();
  const CurveIntersection touch =
    findCurveIntersection(circle, segment(Point2(right, -1.0), Point2(right, 1.0)));
  ASSERT_TRUE(touch.status.isOk());
  EXPECT_TRUE(touch.found);
  EXPECT_EQ(touch.pieceA, 0);
  EXPECT_NEAR(touch.location.x(), right, 1e-6);
  // Apart by 1e-6 of the size, far above the resolution 4e-10 * diameter: not found.
  const CurveIntersection apart = findCurveIntersection(
    circle, segment(Point2(right + 1e-6, -1.0), Point2(right + 1e-6, 1.0)));
  ASSERT_TRUE(apart.status.isOk());
  EXPECT_FALSE(apart.found);
  // Two sides of a corner: meeting at the shared end is a corner when chained, a touch when
  // not; a second curve through the corner is a meeting either way.
  const QuadraticBSpline first = segment(Point2(0, 0), Point2(1, 0));
  const QuadraticBSpline second = segment(Point2(1, 0), Point2(1, 1));
  EXPECT_FALSE(findCurveIntersection(first, second, true).found);
  EXPECT_FALSE(findCurveIntersection(second, first, true).found);
  EXPECT_TRUE(findCurveIntersection(first, second, false).found);
  EXPECT_TRUE(findCurveIntersection(first, segment(Point2(1, 0), Point2(0.5, 0)), true).found);
  // Chained with a sharp but non-zero corner (1e-3 rad): still separated exactly.
  const QuadraticBSpline sharp = segment(Point2(1, 0), Point2(0, 1e-3));
  const CurveIntersection corner = findCurveIntersection(first, sharp, true);
  ASSERT_TRUE(corner.status.isOk());
  EXPECT_FALSE(corner.found);
  EXPECT_THROW(findCurveIntersection(first, second, true, 0.0), InputError);
  EXPECT_THROW(findCurveIntersection(first, second, true, std::nan("")), InputError);
}

// ---------------------------------------------------------------------------------------
bool failsWith(const Status& status, const std::string& text)
{
  return !status.isOk() && status.message().find(text) != std::string::npos;
}

TEST(CheckBoundary, CatchesSelfIntersectionOverlapAndTouching)
{
  // Figure eight: a closed spline whose control polygon crosses itself.
  const QuadraticBSpline eight = QuadraticBSpline::uniformClosed(
    { Point2(0, 0), Point2(2, 1), Point2(2, -1), Point2(0, 0.1), Point2(-2, 1), Point2(-2, -1) });
  Status s = checkBoundary({ BoundaryLoop{ { eight } } });
  EXPECT_TRUE(failsWith(s, "loop 0 curve 0 intersects itself")) << s.message();

  const BoundaryLoop a{ { circleSpline(Point2(0, 0), 1.0, 16) } };
  const BoundaryLoop b{ { circleSpline(Point2(1.5, 0.2), 1.0, 16) } };
  s = checkBoundary({ a, b });
  EXPECT_TRUE(failsWith(s, "loop 0 and loop 1 cross or touch")) << s.message();
  EXPECT_EQ(s.code(), StatusCode::InvalidInput);

  // Squares sharing a side, or only a corner: touching.
  const BoundaryLoop left = rectangleLoop(Point2(0, 0), Point2(1, 1), 2, 2);
  const BoundaryLoop side = rectangleLoop(Point2(1, 0), Point2(2, 1), 2, 2);
  const BoundaryLoop diagonal = rectangleLoop(Point2(1, 1), Point2(2, 2), 1, 1);
  EXPECT_TRUE(failsWith(checkBoundary({ left, side }), "cross or touch"));
  EXPECT_TRUE(failsWith(checkBoundary({ left, diagonal }), "cross or touch"));
  // A circle touching a square's side at one point, and the same 1e-6 away.
  const QuadraticBSpline& circle = a.curves[0];
  const double right = circle.bezierPiece(0).evaluate(0.5).x();
  const BoundaryLoop touching = rectangleLoop(Point2(right, -1), Point2(right + 1, 1), 1, 1);
  const BoundaryLoop near = rectangleLoop(Point2(right + 1e-6, -1), Point2(right + 1, 1), 1, 1);
  EXPECT_TRUE(failsWith(checkBoundary({ a, touching }), "loop 0 and loop 1 cross or touch"));
  EXPECT_TRUE(checkBoundary({ a, near }).isOk());
  // Nested loops do not meet: a cell in a channel is fine.
  const BoundaryLoop channel = rectangleLoop(Point2(-3, -2), Point2(3, 2), 6, 4);
  EXPECT_TRUE(checkBoundary({ channel, a }).isOk());
}

// Among many loops the first pair in (l, k) order that meets is named, as a test of every
// pair would find it: the sweep over the boxes sorted by their left sides misses none
// (pairs whose boxes only touch, one box inside another, equal left sides).
TEST(CheckBoundary, FirstMeetingPairAmongManyLoops)
{
  Boundary loops;
  for (int k = 0; k < 60; ++k)
  {
    // A row of unit circles 2.5 apart, listed right to left, so ids and the sweep order
    // disagree.
    loops.push_back(BoundaryLoop{ { circleSpline(Point2(2.5 * (59 - k), 0.0), 1.0, 12) } });
  }
  EXPECT_TRUE(checkLoopsApart(loops).isOk());
  EXPECT_TRUE(checkBoundary(loops).isOk());
  // Loop 60 overlaps loops 10 and 11 (centres 122.5 and 120); loop 61 lies inside loop 40's
  // box and crosses it; loop 62 shares loop 5's left side and crosses it.
  loops.push_back(BoundaryLoop{ { circleSpline(Point2(121.25, 0.0), 1.0, 12) } });
  loops.push_back(BoundaryLoop{ { circleSpline(Point2(47.5, 0.9), 0.2, 12) } });
  loops.push_back(BoundaryLoop{ { circleSpline(Point2(135.0, 0.5), 1.0, 12) } });
  const Status s = checkLoopsApart(loops);
  EXPECT_TRUE(failsWith(s, "loop 5 and loop 62 cross or touch")) << s.message();
  EXPECT_EQ(checkBoundary(loops).message(), s.message());
  loops[62] = BoundaryLoop{ { circleSpline(Point2(300.0, 0.0), 1.0, 12) } };
  EXPECT_TRUE(failsWith(checkLoopsApart(loops), "loop 10 and loop 60 cross or touch"));
  loops[60] = BoundaryLoop{ { circleSpline(Point2(-300.0, 0.0), 1.0, 12) } };
  EXPECT_TRUE(failsWith(checkLoopsApart(loops), "loop 40 and loop 61 cross or touch"));
}

// Given the loops' control boxes, checkLoopsApart asks for the curves of the loops whose
// boxes meet and of no other, and finds what it finds from the loops themselves.
TEST(CheckBoundary, LoopsApartFromTheirBoxes)
{
  Boundary loops;
  for (int k = 0; k < 10; ++k)
  {
    loops.push_back(BoundaryLoop{ { circleSpline(Point2(2.5 * k, 0.0), 1.0, 12) } });
  }
  // Overlaps loops 2 and 3 (centres 5 and 7.5): (2, 10) is the first pair that meets.
  loops.push_back(BoundaryLoop{ { circleSpline(Point2(6.25, 0.0), 1.0, 12) } });
  std::vector<Eigen::AlignedBox2d> boxes = controlBoxes(loops);
  std::set<std::size_t> asked;
  auto loopAt = [&](std::size_t l) -> const BoundaryLoop&
  {
    asked.insert(l);
    return loops[l];
  };
  const Status s = checkLoopsApart(boxes, loopAt);
  EXPECT_TRUE(failsWith(s, "loop 2 and loop 10 cross or touch")) << s.message();
  EXPECT_EQ(s.message(), checkLoopsApart(loops).message());
  EXPECT_EQ(asked, (std::set<std::size_t>{ 2, 10 }));
  asked.clear();
  boxes.pop_back(); // without loop 10 no boxes meet
  EXPECT_TRUE(checkLoopsApart(boxes, loopAt).isOk());
  EXPECT_TRUE(asked.empty());
  EXPECT_THROW(checkLoopsApart(boxes, loopAt, 0.0), InputError);
}

// checkBoundary's own-loop half names the loop by the index it is given.
TEST(CheckBoundary, OneLoopAloneNamedByItsIndex)
{
  const QuadraticBSpline eight = QuadraticBSpline::uniformClosed(
    { Point2(0, 0), Point2(2, 1), Point2(2, -1), Point2(0, 0.1), Point2(-2, 1), Point2(-2, -1) });
  const Status s = checkBoundaryLoop(BoundaryLoop{ { eight } }, 7);
  EXPECT_TRUE(failsWith(s, "loop 7 curve 0 intersects itself")) << s.message();
  EXPECT_TRUE(checkBoundaryLoop(BoundaryLoop{ { circleSpline(Point2(0, 0), 1.0, 8) } }, 3).isOk());
  EXPECT_THROW(checkBoundaryLoop(BoundaryLoop{ { eight } }, 0, 0.0), InputError);
  EXPECT_THROW(checkLoopsApart({}, -1.0), InputError);
}

TEST(CheckBoundary, StructuralErrors)
{
  EXPECT_TRUE(failsWith(checkBoundary({}), "no loops"));
  EXPECT_TRUE(failsWith(checkBoundary({ BoundaryLoop{} }), "loop 0 has no curves"));
  const QuadraticBSpline circle = circleSpline(Point2(0, 0), 1.0, 8);
  BoundaryLoop mixed = rectangleLoop(Point2(5, 5), Point2(6, 6), 1, 1);
  mixed.curves.push_back(circle);
  EXPECT_TRUE(failsWith(checkBoundary({ mixed }), "curve 4 is closed but not alone"));
  // A side moved off the corner: the chain is open.
  BoundaryLoop gap = rectangleLoop(Point2(0, 0), Point2(1, 1), 1, 1);
  gap.curves[2] = segment(Point2(1, 1), Point2(0, 1 + 1e-15));
  EXPECT_TRUE(failsWith(checkBoundary({ gap }), "loop 0 curve 2 ends at")) <<
    checkBoundary({ gap }).message();
  // Duplicate consecutive de Boor points, and a zero-length piece.
  const QuadraticBSpline duplicate = QuadraticBSpline::uniformClosed(
    { Point2(0, 0), Point2(1, 0), Point2(1, 0), Point2(0, 1) });
  EXPECT_TRUE(failsWith(checkBoundary({ BoundaryLoop{ { duplicate } } }),
    "de Boor points 1 and 2 coincide"));
  const QuadraticBSpline wrapDuplicate = QuadraticBSpline::uniformClosed(
    { Point2(0, 0), Point2(1, 0), Point2(0, 1), Point2(0, 0) });
  EXPECT_TRUE(failsWith(checkBoundary({ BoundaryLoop{ { wrapDuplicate } } }),
    "de Boor points 3 and 0 coincide"));
  BoundaryLoop zeroPiece = rectangleLoop(Point2(0, 0), Point2(1, 1), 1, 1);
  zeroPiece.curves.insert(zeroPiece.curves.begin() + 1,
    QuadraticBSpline::uniformOpen({ Point2(1, 0), Point2(2, 0), Point2(1, 0) }));
  EXPECT_TRUE(failsWith(checkBoundary({ zeroPiece }), "piece 0 has zero length"));
  // Collinear de Boor points: zero area.
  const QuadraticBSpline flat = QuadraticBSpline::uniformClosed(
    { Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(3, 0) });
  const Status f = checkBoundary({ BoundaryLoop{ { flat } } });
  EXPECT_TRUE(failsWith(f, "zero area")) << f.message();
  EXPECT_EQ(f.code(), StatusCode::Degenerate);
  EXPECT_THROW(checkBoundary({ BoundaryLoop{ { circle } } }, 0.0), InputError);
}

TEST(CheckBoundary, ChainsOfOneAndTwoCurves)
{
  // A teardrop: one open curve that ends where it starts (one corner).
  const QuadraticBSpline drop(
    { Point2(0, 0), Point2(2, -1), Point2(3, 0), Point2(2, 1), Point2(0, 0) },
    { 0.0, 1.0, 2.5, 3.0 }, false);
  const Status s = checkBoundary({ BoundaryLoop{ { drop } } });
  EXPECT_TRUE(s.isOk()) << s.message();
  // A lens: two open arcs sharing both ends.
  const QuadraticBSpline upper = QuadraticBSpline::uniformOpen(
    { Point2(1, 0), Point2(1, 1), Point2(-1, 1), Point2(-1, 0) });
  const QuadraticBSpline lower = QuadraticBSpline::uniformOpen(
    { Point2(-1, 0), Point2(-1, -1), Point2(1, -1), Point2(1, 0) });
  EXPECT_TRUE(checkBoundary({ BoundaryLoop{ { upper, lower } } }).isOk());
  // The same lens pinched: the lower arc crosses the upper one.
  const QuadraticBSpline crossing = QuadraticBSpline::uniformOpen(
    { Point2(-1, 0), Point2(-1, 2), Point2(1, 2), Point2(1, 0) });
  EXPECT_TRUE(failsWith(checkBoundary({ BoundaryLoop{ { upper, crossing } } }),
    "loop 0 intersects itself"));
}

TEST(CheckBoundary, HundredSeparatedCellsPassAndPackedCellsFail)
{
  const RedBloodCellFit cell = redBloodCell();
  ASSERT_TRUE(cell.status.isOk());
  CopyLayout layout;
  layout.columns = 10;
  layout.rows = 10;
  // Cells of radius R0 = 3.91 turned by 0.3 rad per copy in 8.2 um cells: gaps >= 0.38 um,
  // and neighbouring control boxes overlap, so the curve test runs.
  layout.spacing = Point2(8.2, 8.2);
  layout.rotationPerCopy = 0.3;
  const Boundary cells = copyLoop(BoundaryLoop{ { *cell.spline } }, layout);
  ASSERT_EQ(cells.size(), 100u);
  const Status ok = checkBoundary(cells);
  EXPECT_TRUE(ok.isOk()) << ok.message();
  layout.spacing = Point2(7.0, 7.0);
  EXPECT_TRUE(failsWith(checkBoundary(copyLoop(BoundaryLoop{ { *cell.spline } }, layout)),
    "cross or touch"));
}
} // namespace

// The segment as a spline: C(t) = a + t/k (b - a) on [0, k], knot points evenly spaced.
TEST(Shapes, StraightSplineIsTheSegment)
{
  const Point2 a(0.25, -1.0), b(2.0, 0.75);
  const QuadraticBSpline s = straightSpline(a, b, 4);
  EXPECT_EQ(s.pieceCount(), 4);
  EXPECT_EQ(s.knotPoint(0), a);
  EXPECT_EQ(s.knotPoint(4), b);
  for (int i = 0; i <= 40; ++i)
  {
    const double t = 0.1 * i;
    EXPECT_LT((s.evaluate(t) - (a + t / 4 * (b - a))).norm(), 1e-15);
  }
  EXPECT_THROW(straightSpline(a, b, 0), InputError);
  EXPECT_THROW(straightSpline(Point2(std::nan(""), 0), b, 2), InputError);
}
