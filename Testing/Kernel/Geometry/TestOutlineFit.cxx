// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/OutlineFit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Uniform in the ellipse's angle parameter, hence not uniform in arc length (denser at
// the ends of the major axis... of the minor one: spacing ~ sqrt(a^2 sin^2 + b^2 cos^2)).
PointList ellipse(double a, double b, int count)
{
  PointList p;
  for (int k = 0; k < count; ++k)
  {
    const double t = 2.0 * Pi * k / count;
    p.emplace_back(a * std::cos(t), b * std::sin(t));
  }
  return p;
}

TEST(ProjectOntoSpline, AgreesWithDenseSampling)
{
  const QuadraticBSpline s = QuadraticBSpline(
    { { 0, 0 }, { 3, -0.5 }, { 4, 1.5 }, { 2.5, 2 }, { 2, 3.5 }, { -0.5, 3 }, { -1, 1 } },
    { 0, 0.7, 1.1, 2.5, 3, 4.2, 4.5, 6 }, true);
  PointList dense;
  const int count = 60000;
  for (int k = 0; k < count; ++k)
  {
    dense.push_back(s.evaluate(6.0 * k / count));
  }
  for (const Point2& p : { Point2(1.0, 1.0), Point2(5.0, 0.0), Point2(2.6, 2.1),
         Point2(-3.0, 4.0), Point2(1.5, 1.8) })
  {
    const CurveProjection projection = projectOntoSpline(s, p);
    double best = std::numeric_limits<double>::infinity();
    for (const Point2& q : dense)
    {
      best = std::min(best, (q - p).norm());
    }
    // The projection is a true curve point, so it is never nearer than the true distance;
    // dense points are at most half a spacing (~2e-4) from it, which changes the distance
    // by at most spacing^2 * curvature ~ 1e-7.
    EXPECT_LE(projection.distance, best + 1e-12);
    EXPECT_GE(projection.distance, best - 1e-6);
    EXPECT_LT((projection.point - s.evaluate(projection.parameter)).norm(), 1e-14 * 5);
    EXPECT_NEAR((projection.point - p).norm(), projection.distance, 1e-15 * 10);
  }
  EXPECT_THROW(projectOntoSpline(s, Point2(std::nan(""), 0.0)), InputError);
}

TEST(OutlineFit, EllipseErrorDecreasesLikeHCubed)
{
  // Quadratic splines approximate a smooth curve to O(h^3): a factor 8 per doubling of N,
  // asserted as 6. With uniform knots (h = L / N, L = 9.69) that rate appears once h is
  // well below the radius of curvature at the ends of the major axis, b^2 / a = 0.5, i.e.
  // from N = 32 on (h_8 = 1.2, h_16 = 0.6). Balanced knots follow the samples, which are
  // uniform in the ellipse angle and so twice as dense at those ends: shorter pieces where
  // the curvature is, and the asymptotic rate from N = 8 on.
  const PointList samples = ellipse(2.0, 1.0, 2000);
  const std::vector<int> counts{ 8, 16, 32, 64, 128 };
  for (OutlineKnotPlacement placement :
    { OutlineKnotPlacement::Balanced, OutlineKnotPlacement::Uniform })
  {
    const bool balanced = placement == OutlineKnotPlacement::Balanced;
    std::cout << "ellipse a=2 b=1, 2000 samples, chord length, "
              << (balanced ? "balanced" : "uniform") << " knots:\n";
    std::vector<double> errors;
    for (int n : counts)
    {
      OutlineFitOptions plain;
      plain.knotPlacement = placement;
      plain.maxCorrectionRounds = 0;
      OutlineFitOptions corrected = plain;
      corrected.maxCorrectionRounds = 10;
      const OutlineFitResult first = fitClosedOutline(samples, n, plain);
      const OutlineFitResult fit = fitClosedOutline(samples, n, corrected);
      ASSERT_TRUE(first.status.isOk());
      ASSERT_TRUE(fit.status.isOk());
      ASSERT_TRUE(fit.spline.has_value());
      EXPECT_EQ(fit.spline->deBoorPointCount(), n);
      EXPECT_LE(fit.rmsError, fit.maxError);
      // Correction minimises the sum of squared distances, not the largest one: it may
      // raise the maximum a little once the first fit is already good (seen: +1.3%).
      EXPECT_LE(fit.maxError, first.maxError * 1.05);
      EXPECT_LE(fit.rmsError, first.rmsError * 1.0001);
      std::cout << "  N=" << n << ": max " << first.maxError << " rms " << first.rmsError
                << " | after " << fit.correctionRounds << " corrections: max "
                << fit.maxError << " rms " << fit.rmsError << "\n";
      errors.push_back(fit.maxError);
    }
    for (std::size_t k = 0; k + 1 < errors.size(); ++k)
    {
      EXPECT_LT(errors[k + 1], errors[k] / 3.0) << counts[k];
      if (balanced || counts[k] >= 32)
      {
        EXPECT_LT(errors[k + 1], errors[k] / 6.0) << counts[k];
      }
    }
    EXPECT_LT(errors[2], balanced ? 5e-4 : 1e-3); // N = 32 on an ellipse of size 2
  }
}

TEST(OutlineFit, SamplesOfASplineWithTheSameCountAreReproduced)
{
  // A regular de Boor polygon with uniform knots: its pieces are congruent, so chord
  // length over the samples puts the uniform knots exactly at its knot points (samples
  // 0, K, 2K, ...), and the curve lies in the fitted spline space. The chord-length
  // parameters inside a piece are not the spline's own; parameter correction finds them.
  const int n = 10;
  const int perPiece = 6;
  PointList d;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2.0 * Pi * k / n;
    d.emplace_back(3.0 + 2.0 * std::cos(a), -1.0 + 2.0 * std::sin(a));
  }
  const QuadraticBSpline original = QuadraticBSpline::uniformClosed(d);
  PointList samples;
  for (int k = 0; k < n * perPiece; ++k)
  {
    samples.push_back(original.evaluate(static_cast<double>(k) / perPiece));
  }
  for (OutlineKnotPlacement placement :
    { OutlineKnotPlacement::Balanced, OutlineKnotPlacement::Uniform })
  {
  OutlineFitOptions options;
  options.knotPlacement = placement;
  options.maxCorrectionRounds = 50;
  const OutlineFitResult fit = fitClosedOutline(samples, n, options);
  ASSERT_TRUE(fit.status.isOk());
  std::cout << "spline samples: max error " << fit.maxError << " after " << fit.correctionRounds
            << " corrections\n";
  EXPECT_LT(fit.maxError, 1e-10);
  for (int j = 0; j < n; ++j)
  {
    EXPECT_LT((fit.spline->deBoorPoint(j) - original.deBoorPoint(j)).norm(), 1e-9) << j;
  }
  // Without correction the parameters are off and so is the fit (the test would notice).
  OutlineFitOptions plain = options;
  plain.maxCorrectionRounds = 0;
  EXPECT_GT(fitClosedOutline(samples, n, plain).maxError, 1e-6);
  }
}

TEST(OutlineFit, BalancedKnotsHandleUnevenSampling)
{
  // A unit square sampled densely on three sides and only at the corners on the fourth:
  // uniform knots leave ten empty intervals there, and some de Boor points are unseen.
  PointList samples;
  const int perSide = 50;
  for (int k = 0; k < perSide; ++k)
  {
    samples.emplace_back(static_cast<double>(k) / perSide, 0.0);
  }
  for (int k = 0; k < perSide; ++k)
  {
    samples.emplace_back(1.0, static_cast<double>(k) / perSide);
  }
  for (int k = 0; k < perSide; ++k)
  {
    samples.emplace_back(1.0 - static_cast<double>(k) / perSide, 1.0);
  }
  samples.emplace_back(0.0, 1.0);
  OutlineFitOptions uniformKnots;
  uniformKnots.knotPlacement = OutlineKnotPlacement::Uniform;
  const OutlineFitResult uniform = fitClosedOutline(samples, 40, uniformKnots);
  EXPECT_EQ(uniform.status.code(), StatusCode::Degenerate);
  EXPECT_FALSE(uniform.spline.has_value());

  const OutlineFitOptions balanced; // the default
  const OutlineFitResult fit = fitClosedOutline(samples, 40, balanced);
  ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
  // A C1 curve cannot follow the corners exactly; the samples near them bound the error.
  EXPECT_LT(fit.maxError, 0.05);

  OutlineFitOptions centripetal = balanced;
  centripetal.parametrisation = OutlineParametrisation::Centripetal;
  const OutlineFitResult fitC = fitClosedOutline(samples, 40, centripetal);
  ASSERT_TRUE(fitC.status.isOk()) << fitC.status.message();
  EXPECT_LT(fitC.maxError, 0.05);
  std::cout << "uneven square, N=40 balanced: chord max " << fit.maxError << ", centripetal max "
            << fitC.maxError << "\n";
}

TEST(OutlineFit, FittedLoopKeepsTheOutlineOrientation)
{
  PointList samples = ellipse(2.0, 1.0, 200);
  const OutlineFitResult ccw = fitClosedOutline(samples, 16);
  ASSERT_TRUE(ccw.status.isOk());
  EXPECT_EQ(ccw.spline->orientation(), Sign::Positive);
  // Ellipse area pi a b; quadratic fits with 16 pieces are accurate to ~1e-5 in position.
  EXPECT_NEAR(ccw.spline->signedArea(), 2.0 * Pi, 1e-3);
  PointList reversed(samples.rbegin(), samples.rend());
  const OutlineFitResult cw = fitClosedOutline(reversed, 16);
  ASSERT_TRUE(cw.status.isOk());
  EXPECT_EQ(cw.spline->orientation(), Sign::Negative);
  EXPECT_FALSE(ccw.spline->isSelfIntersecting());
}

TEST(OutlineFit, DuplicatesAreRemovedAndCounted)
{
  PointList samples = ellipse(2.0, 1.0, 64);
  PointList withDuplicates;
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    withDuplicates.push_back(samples[k]);
    if (k % 8 == 3)
    {
      withDuplicates.push_back(samples[k]);
    }
  }
  withDuplicates.push_back(samples.front()); // closing copy of the first point
  const OutlineFitResult fit = fitClosedOutline(withDuplicates, 8);
  ASSERT_TRUE(fit.status.isOk());
  EXPECT_EQ(fit.duplicatesRemoved, 9);
  EXPECT_EQ(fit.samples, samples);
  const OutlineFitResult clean = fitClosedOutline(samples, 8);
  EXPECT_NEAR(fit.maxError, clean.maxError, 1e-15);
}

TEST(OutlineFit, RejectsBadInput)
{
  const PointList samples = ellipse(2.0, 1.0, 20);
  EXPECT_THROW(fitClosedOutline(samples, 2), InputError);
  EXPECT_THROW(fitClosedOutline(samples, 21), InputError);
  EXPECT_NO_THROW(fitClosedOutline(samples, 20));
  PointList withNaN = samples;
  withNaN[5].y() = std::nan("");
  EXPECT_THROW(fitClosedOutline(withNaN, 8), InputError);
  PointList withInf = samples;
  withInf[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(fitClosedOutline(withInf, 8), InputError);
  // Twenty copies of three points are three distinct samples.
  PointList repeated;
  for (int k = 0; k < 20; ++k)
  {
    repeated.push_back(samples[k / 7]);
  }
  EXPECT_THROW(fitClosedOutline(repeated, 4), InputError);
  OutlineFitOptions bad;
  bad.maxCorrectionRounds = -1;
  EXPECT_THROW(fitClosedOutline(samples, 8, bad), InputError);
  bad.maxCorrectionRounds = 2;
  bad.parameterTolerance = std::nan("");
  EXPECT_THROW(fitClosedOutline(samples, 8, bad), InputError);
  try
  {
    fitClosedOutline(samples, 21);
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("fitClosedOutline"), std::string::npos);
  }
}

} // namespace
} // namespace bezmesh
