// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/QuadraticBSpline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <utility>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// A non-convex closed loop with strongly non-uniform knots.
QuadraticBSpline closedSample()
{
  PointList d{ { 0.0, 0.0 }, { 3.0, -0.5 }, { 4.0, 1.5 }, { 2.5, 2.0 }, { 2.0, 3.5 },
    { -0.5, 3.0 }, { -1.0, 1.0 } };
  return QuadraticBSpline(d, { 0.0, 0.7, 1.1, 2.5, 3.0, 4.2, 4.5, 6.0 }, true);
}

QuadraticBSpline openSample()
{
  PointList d{ { 0.0, 0.0 }, { 1.0, 2.0 }, { 3.0, 2.5 }, { 4.0, 0.5 }, { 5.5, 1.0 },
    { 6.0, 3.0 } };
  return QuadraticBSpline(d, { 0.0, 0.3, 1.5, 2.0, 3.7 }, false);
}

// Independent reference: the Cox-de Boor recurrence on the full knot vector (periodic
// loops unrolled into an open, unclamped spline).
struct FullSpline
{
  std::vector<double> Tau;
  PointList Control;

  double basis(int j, int p, double t) const
  {
    if (p == 0)
    {
      return (this->Tau[j] <= t && t < this->Tau[j + 1]) ? 1.0 : 0.0;
    }
    double value = 0.0;
    const double left = this->Tau[j + p] - this->Tau[j];
    const double right = this->Tau[j + p + 1] - this->Tau[j + 1];
    if (left > 0.0)
    {
      value += (t - this->Tau[j]) / left * this->basis(j, p - 1, t);
    }
    if (right > 0.0)
    {
      value += (this->Tau[j + p + 1] - t) / right * this->basis(j + 1, p - 1, t);
    }
    return value;
  }

  Point2 evaluate(double t) const
  {
    Point2 sum = Point2::Zero();
    for (int j = 0; j < static_cast<int>(this->Control.size()); ++j)
    {
      sum += this->basis(j, 2, t) * this->Control[j];
    }
    return sum;
  }
};

FullSpline unrolled(const QuadraticBSpline& s)
{
  FullSpline full;
  const std::vector<double>& u = s.knots();
  const int n = s.deBoorPointCount();
  if (s.isClosed())
  {
    const double period = u.back() - u.front();
    auto periodic = [&](int j) {
      const int r = ((j % n) + n) % n;
      return u[r] + period * std::floor(static_cast<double>(j) / n);
    };
    for (int j = 0; j <= n + 4; ++j)
    {
      full.Tau.push_back(periodic(j - 2));
    }
    for (int j = 0; j <= n + 1; ++j)
    {
      full.Control.push_back(s.deBoorPoint(((j - 1) % n + n) % n));
    }
  }
  else
  {
    full.Tau = { u.front(), u.front() };
    full.Tau.insert(full.Tau.end(), u.begin(), u.end());
    full.Tau.push_back(u.back());
    full.Tau.push_back(u.back());
    full.Control = s.deBoorPoints();
  }
  return full;
}

std::vector<double> parameterGrid(const QuadraticBSpline& s, int count)
{
  // Half-open [u_0, u_m): the reference's indicator functions are half-open.
  std::vector<double> t;
  for (int k = 0; k < count; ++k)
  {
    t.push_back(s.firstParameter() + (s.lastParameter() - s.firstParameter()) * k / count);
  }
  return t;
}

// Coordinates are O(5) and every algorithm here is a short chain of convex combinations:
// a few ulps of 5 (~1e-15) each; 1e-14 absolute is the "1e-14 relative" of the brief.
constexpr double CurveTolerance = 1e-14 * 5.0;

TEST(QuadraticBSpline, EvaluationMatchesCoxDeBoor)
{
  for (const QuadraticBSpline& s : { closedSample(), openSample() })
  {
    const FullSpline reference = unrolled(s);
    for (double t : parameterGrid(s, 500))
    {
      EXPECT_LT((s.evaluate(t) - reference.evaluate(t)).norm(), CurveTolerance) << t;
    }
  }
}

TEST(QuadraticBSpline, BasisIsPartitionOfUnityAndReproducesEvaluation)
{
  for (const QuadraticBSpline& s : { closedSample(), openSample() })
  {
    for (double t : parameterGrid(s, 300))
    {
      const BSplineBasis b = s.basis(t);
      double sum = 0.0;
      Point2 p = Point2::Zero();
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_GE(b.weights[k], 0.0);
        sum += b.weights[k];
        p += b.weights[k] * s.deBoorPoint(b.indices[k]);
      }
      EXPECT_NEAR(sum, 1.0, 4e-16) << t;
      EXPECT_LT((p - s.evaluate(t)).norm(), CurveTolerance);
    }
  }
}

TEST(QuadraticBSpline, KnotPointConventionOfTheHeader)
{
  // q_i = (h_i d_{i-1} + h_{i-1} d_i) / (h_{i-1} + h_i), computed by hand for closed knot 3.
  const QuadraticBSpline s = closedSample();
  const double hBefore = 2.5 - 1.1;
  const double hAfter = 3.0 - 2.5;
  const Point2 expected =
    (hAfter * s.deBoorPoint(2) + hBefore * s.deBoorPoint(3)) / (hBefore + hAfter);
  EXPECT_LT((s.knotPoint(3) - expected).norm(), CurveTolerance);
  EXPECT_LT((s.evaluate(2.5) - expected).norm(), CurveTolerance);
  // Knot 0 of the loop wraps: legs d_6 d_0, intervals h_6 = 1.5, h_0 = 0.7.
  const Point2 wrapped = (0.7 * s.deBoorPoint(6) + 1.5 * s.deBoorPoint(0)) / 2.2;
  EXPECT_LT((s.knotPoint(0) - wrapped).norm(), CurveTolerance);
  // Open: clamped ends interpolate the end de Boor points exactly.
  const QuadraticBSpline o = openSample();
  EXPECT_EQ(o.knotPoint(0), o.deBoorPoint(0));
  EXPECT_EQ(o.knotPoint(o.pieceCount()), o.deBoorPoint(o.deBoorPointCount() - 1));
  EXPECT_EQ(static_cast<int>(s.knotPoints().size()), 7);
  EXPECT_EQ(static_cast<int>(o.knotPoints().size()), 5);
  EXPECT_EQ(o.pieceCount(), 4);
  EXPECT_EQ(o.middlePointIndex(0), 1);
}

TEST(QuadraticBSpline, ContinuousWithContinuousDerivativeAtKnots)
{
  for (const QuadraticBSpline& s : { closedSample(), openSample() })
  {
    const int count = s.pieceCount();
    const int last = s.isClosed() ? count : count - 1;
    for (int i = 1; i <= last; ++i)
    {
      const int right = i % count;
      const double u = s.knot(i);
      // At knot m of a loop, piece 0 is evaluated one period back.
      const double uRight = (s.isClosed() && i == count) ? s.knot(0) : u;
      const Point2 leftValue = s.evaluateOnPiece(i - 1, u);
      const Point2 rightValue = s.evaluateOnPiece(right, uRight);
      EXPECT_LT((leftValue - rightValue).norm(), CurveTolerance) << i;
      const Point2 leftSlope = s.derivativeOnPiece(i - 1, u);
      const Point2 rightSlope = s.derivativeOnPiece(right, uRight);
      // Derivatives divide by interval lengths >= 0.3: a few ulps of 5 / 0.3.
      EXPECT_LT((leftSlope - rightSlope).norm(), 1e-13 * leftSlope.norm() + 1e-13) << i;
    }
  }
}

TEST(QuadraticBSpline, DerivativeMatchesCentralDifference)
{
  // A central difference is exact for quadratics; only rounding remains, ~ eps * 5 / h.
  const double h = 1e-5;
  for (const QuadraticBSpline& s : { closedSample(), openSample() })
  {
    for (int i = 0; i < s.pieceCount(); ++i)
    {
      const auto [a, b] = s.pieceRange(i);
      for (double f : { 0.2, 0.5, 0.8 })
      {
        const double t = a + f * (b - a);
        const Point2 difference = (s.evaluate(t + h) - s.evaluate(t - h)) / (2 * h);
        EXPECT_LT((s.derivative(t) - difference).norm(), 1e-9) << t;
      }
    }
  }
}

TEST(QuadraticBSpline, ClosedLoopIsPeriodic)
{
  const QuadraticBSpline s = closedSample();
  for (double t : { 0.0, 0.3, 2.7, 5.99 })
  {
    EXPECT_LT((s.evaluate(t + 6.0) - s.evaluate(t)).norm(), 1e-13);
    EXPECT_LT((s.evaluate(t - 18.0) - s.evaluate(t)).norm(), 1e-13);
  }
  EXPECT_EQ(s.evaluate(6.0), s.evaluate(0.0));
  EXPECT_EQ(s.pieceAt(6.0), 0);
}

TEST(QuadraticBSpline, BezierPiecesAreTheSpline)
{
  for (const QuadraticBSpline& s : { closedSample(), openSample() })
  {
    for (int i = 0; i < s.pieceCount(); ++i)
    {
      const BezierCurve piece = s.bezierPiece(i);
      ASSERT_EQ(piece.degree(), 2);
      EXPECT_EQ(piece.controlPoint(1), s.deBoorPoint(s.middlePointIndex(i)));
      EXPECT_EQ(piece.startPoint(), s.knotPoint(i));
      const auto [a, b] = s.pieceRange(i);
      for (int k = 0; k <= 20; ++k)
      {
        const double f = k / 20.0;
        EXPECT_LT((piece.evaluate(f) - s.evaluateOnPiece(i, a + f * (b - a))).norm(),
          CurveTolerance);
      }
      // Mesh edges share their vertices bit for bit, also across the seam of a loop.
      if (i + 1 < s.pieceCount())
      {
        EXPECT_EQ(piece.endPoint(), s.bezierPiece(i + 1).startPoint());
      }
      else if (s.isClosed())
      {
        EXPECT_EQ(piece.endPoint(), s.bezierPiece(0).startPoint());
      }
    }
  }
}

void expectSameCurve(const QuadraticBSpline& before, const QuadraticBSpline& after)
{
  for (double t : parameterGrid(before, 1000))
  {
    EXPECT_LT((before.evaluate(t) - after.evaluate(t)).norm(), CurveTolerance) << t;
  }
}

TEST(QuadraticBSpline, KnotInsertionChangesNoPoint)
{
  for (const QuadraticBSpline& original : { closedSample(), openSample() })
  {
    QuadraticBSpline s = original;
    // One in the first, one in a middle, one in the last interval.
    const double first = original.firstParameter();
    const double last = original.lastParameter();
    int count = s.deBoorPointCount();
    for (double t : { first + 0.01, 0.5 * (first + last) + 0.013, last - 0.02 })
    {
      const int index = s.insertKnot(t);
      ++count;
      EXPECT_EQ(s.deBoorPointCount(), count);
      EXPECT_EQ(s.pieceCount(), original.pieceCount() + (count - original.deBoorPointCount()));
      EXPECT_EQ(s.knot(index), t);
      expectSameCurve(original, s);
    }
    // Ten more, at irrational-looking places.
    for (int k = 1; k <= 10; ++k)
    {
      s.insertKnot(first + (last - first) * std::fmod(k * 0.6180339887, 1.0));
    }
    EXPECT_EQ(s.deBoorPointCount(), count + 10);
    expectSameCurve(original, s);
  }
}

TEST(QuadraticBSpline, KnotInsertionWrapsOnLoops)
{
  const QuadraticBSpline original = closedSample();
  QuadraticBSpline s = original;
  const int index = s.insertKnot(6.0 + 5.5); // = 5.5, in the last interval
  EXPECT_EQ(index, 7);
  EXPECT_EQ(s.knot(7), 5.5);
  EXPECT_EQ(s.knots().back(), 6.0);
  expectSameCurve(original, s);
}

TEST(QuadraticBSpline, KnotInsertionRejectsBadParameters)
{
  QuadraticBSpline s = closedSample();
  EXPECT_THROW(s.insertKnot(2.5), InputError);        // existing knot
  EXPECT_THROW(s.insertKnot(8.5), InputError);        // 2.5 one period on
  EXPECT_THROW(s.insertKnot(std::nan("")), InputError);
  QuadraticBSpline o = openSample();
  EXPECT_THROW(o.insertKnot(-0.1), InputError);
  EXPECT_THROW(o.insertKnot(3.8), InputError);
  EXPECT_EQ(o.deBoorPointCount(), 6);
}

TEST(QuadraticBSpline, ConstructorRejectsMalformedInput)
{
  const PointList three{ { 0, 0 }, { 1, 0 }, { 0, 1 } };
  EXPECT_NO_THROW(QuadraticBSpline(three, { 0, 1, 2, 3 }, true));
  EXPECT_THROW(QuadraticBSpline(PointList{ { 0, 0 }, { 1, 0 } }, { 0, 1, 2 }, true), InputError);
  EXPECT_THROW(QuadraticBSpline(three, { 0, 1, 2 }, true), InputError);       // count
  EXPECT_THROW(QuadraticBSpline(three, { 0, 1, 2, 3 }, false), InputError);   // count
  EXPECT_THROW(QuadraticBSpline(three, { 0, 1, 1, 3 }, true), InputError);    // zero interval
  EXPECT_THROW(QuadraticBSpline(three, { 0, 2, 1, 3 }, true), InputError);    // decreasing
  EXPECT_THROW(QuadraticBSpline(three, { 1, 1 }, false), InputError);         // zero interval
  EXPECT_THROW(QuadraticBSpline(three, { 0, std::nan(""), 2, 3 }, true), InputError);
  const PointList bad{ { 0, 0 }, { std::numeric_limits<double>::infinity(), 0 }, { 0, 1 } };
  EXPECT_THROW(QuadraticBSpline(bad, { 0, 1, 2, 3 }, true), InputError);
  try
  {
    QuadraticBSpline(three, { 0, 1, 1, 3 }, true);
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------
std::vector<double> samplesPerInterval(const QuadraticBSpline& s, int perInterval)
{
  std::vector<double> t;
  for (int i = 0; i < s.pieceCount(); ++i)
  {
    const auto [a, b] = s.pieceRange(i);
    for (int k = 0; k < perInterval; ++k)
    {
      t.push_back(a + (b - a) * (k + 0.5) / perInterval);
    }
  }
  return t;
}

TEST(QuadraticBSpline, FitReproducesASplineWithTheSameKnots)
{
  for (const QuadraticBSpline& target : { closedSample(), openSample() })
  {
    const std::vector<double> t = samplesPerInterval(target, 4);
    PointList samples;
    for (double u : t)
    {
      samples.push_back(target.evaluate(u));
    }
    // Start from other de Boor points: the fit depends only on knots and samples.
    PointList start(target.deBoorPointCount(), Point2(7.0, -3.0));
    const QuadraticBSpline frame(start, target.knots(), target.isClosed());
    const ControlPointFit fit = frame.fitControlPoints(samples, t);
    ASSERT_TRUE(fit.status.isOk()) << fit.status.message();
    for (int j = 0; j < target.deBoorPointCount(); ++j)
    {
      // The design matrix is well conditioned (4 samples per interval): cond ~ 10.
      EXPECT_LT((fit.spline.deBoorPoint(j) - target.deBoorPoint(j)).norm(), 1e-12) << j;
    }
    EXPECT_LT(fit.maxResidual, 1e-12);
    EXPECT_LE(fit.rmsResidual, fit.maxResidual);
  }
}

TEST(QuadraticBSpline, FitResidualIsOrthogonalToTheBasis)
{
  // Least squares optimality: sum_k N_j(t_k) (C(t_k) - p_k) = 0 for every basis function j.
  const QuadraticBSpline frame = closedSample();
  std::vector<double> t = samplesPerInterval(frame, 5);
  PointList samples;
  for (double u : t)
  {
    samples.push_back(Point2(std::cos(u), 0.5 * std::sin(2.0 * u) + 0.1 * u));
  }
  const ControlPointFit fit = frame.fitControlPoints(samples, t);
  ASSERT_TRUE(fit.status.isOk());
  EXPECT_GT(fit.maxResidual, 1e-3); // genuinely approximate
  std::vector<Point2> normal(frame.deBoorPointCount(), Point2::Zero());
  double largest = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k)
  {
    const BSplineBasis b = fit.spline.basis(t[k]);
    const Point2 r = fit.spline.evaluate(t[k]) - samples[k];
    largest = std::max(largest, r.norm());
    for (int j = 0; j < 3; ++j)
    {
      normal[b.indices[j]] += b.weights[j] * r;
    }
  }
  for (const Point2& g : normal)
  {
    EXPECT_LT(g.norm(), 1e-13);
  }
  // The reported residual is the largest |C(t_k) - p_k| (up to rounding).
  EXPECT_NEAR(fit.maxResidual, largest, 1e-14);
}

TEST(QuadraticBSpline, FitReportsUndeterminedPointsAndRejectsBadInput)
{
  const QuadraticBSpline frame = closedSample();
  // Eight samples all in the first interval: only three basis functions are seen.
  std::vector<double> t;
  PointList samples;
  for (int k = 0; k < 8; ++k)
  {
    t.push_back(0.05 + 0.08 * k);
    samples.push_back(Point2(k, k * k));
  }
  const ControlPointFit fit = frame.fitControlPoints(samples, t);
  EXPECT_EQ(fit.status.code(), StatusCode::Degenerate);
  EXPECT_EQ(fit.spline.deBoorPoints(), frame.deBoorPoints());

  EXPECT_THROW(frame.fitControlPoints(samples, std::vector<double>(7, 0.1)), InputError);
  EXPECT_THROW(frame.fitControlPoints(PointList(3, Point2(0, 0)), { 0.1, 0.2, 0.3 }), InputError);
  PointList withNaN = samples;
  withNaN[2].x() = std::nan("");
  EXPECT_THROW(frame.fitControlPoints(withNaN, t), InputError);
  std::vector<double> badT = t;
  badT[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(frame.fitControlPoints(samples, badT), InputError);
  const QuadraticBSpline open = openSample();
  std::vector<double> outside = samplesPerInterval(open, 3);
  PointList openSamples(outside.size(), Point2(1, 1));
  outside[0] = -0.5;
  EXPECT_THROW(open.fitControlPoints(openSamples, outside), InputError);
}

// One fitter serves every set of samples at its parameters, exactly as fitControlPoints:
// its factorisation depends on the knots, the closedness and the parameters only.
TEST(QuadraticBSpline, FitterGivesFitControlPointsBitForBit)
{
  for (const QuadraticBSpline& frame : { closedSample(), openSample() })
  {
    const std::vector<double> t = samplesPerInterval(frame, 4);
    const ControlPointFitter fitter(frame, t);
    EXPECT_TRUE(fitter.fits(frame, t));
    for (int round = 0; round < 3; ++round)
    {
      PointList samples;
      for (double u : t)
      {
        samples.push_back(Point2(std::cos(u + round), std::sin(2.0 * u) * (1 + round)));
      }
      // Other de Boor points, the same knots: the fit does not depend on them.
      const QuadraticBSpline other(PointList(frame.deBoorPointCount(), Point2(round, 1.0)),
        frame.knots(), frame.isClosed());
      const ControlPointFit direct = other.fitControlPoints(samples, t);
      const ControlPointFit reused = fitter.fit(samples);
      ASSERT_TRUE(reused.status.isOk());
      EXPECT_EQ(reused.spline.deBoorPoints(), direct.spline.deBoorPoints());
      EXPECT_EQ(reused.spline.knots(), direct.spline.knots());
      EXPECT_EQ(reused.maxResidual, direct.maxResidual);
      EXPECT_EQ(reused.rmsResidual, direct.rmsResidual);
      EXPECT_TRUE(fitter.fits(other, t));
    }
    EXPECT_THROW(fitter.fit(PointList(t.size() - 1, Point2(0, 0))), InputError);
  }
}

// A fitter is for its knots, closedness and parameters only.
TEST(QuadraticBSpline, FitterFitsOnlyItsKnotsAndParameters)
{
  const QuadraticBSpline frame = closedSample();
  const std::vector<double> t = samplesPerInterval(frame, 4);
  const ControlPointFitter fitter(frame, t);
  QuadraticBSpline refined = frame;
  refined.insertKnot(0.5 * (frame.knots()[0] + frame.knots()[1]));
  EXPECT_FALSE(fitter.fits(refined, t));
  std::vector<double> moved = t;
  moved[3] = std::nextafter(moved[3], 10.0);
  EXPECT_FALSE(fitter.fits(frame, moved));
  EXPECT_FALSE(fitter.fits(frame, std::vector<double>(t.begin(), t.end() - 1)));
  PointList openPoints;
  for (std::size_t i = 0; i <= frame.knots().size(); ++i)
  {
    openPoints.push_back(Point2(static_cast<double>(i), 0.5 * static_cast<double>(i * i)));
  }
  const QuadraticBSpline open(openPoints, frame.knots(), false); // the same knots, open
  EXPECT_FALSE(fitter.fits(open, t));
  // Singular parameters: the fit reports it, with the frame's de Boor points.
  const std::vector<double> crowded(8, 0.1);
  const ControlPointFitter singular(frame, crowded);
  EXPECT_EQ(singular.fit(PointList(8, Point2(1, 2))).status.code(), StatusCode::Degenerate);
  EXPECT_EQ(singular.fit(PointList(8, Point2(1, 2))).spline.deBoorPoints(), frame.deBoorPoints());
}

// ---------------------------------------------------------------------------------------
double distanceToLine(const Point2& p, const Point2& a, const Point2& b)
{
  return std::abs(cross(b - a, p - a)) / (b - a).norm();
}

TEST(QuadraticBSpline, KnotSlidingMovesKnotPointsAlongTheirLegs)
{
  for (const QuadraticBSpline& original : { closedSample(), openSample() })
  {
    const int i = 2;
    QuadraticBSpline s = original;
    const double lower = s.knot(i - 1);
    const double upper = s.knot(i + 1);
    const double newKnot = lower + 0.3 * (upper - lower);
    s.slideKnot(i, newKnot);
    EXPECT_EQ(s.deBoorPoints(), original.deBoorPoints());
    EXPECT_EQ(s.knot(i), newKnot);
    EXPECT_NEAR(s.knotFraction(i), 0.3, 1e-15);
    const auto [a, b] = s.knotLeg(i);
    EXPECT_EQ(a, s.deBoorPoint(s.middlePointIndex(i) - 1));
    EXPECT_EQ(b, s.deBoorPoint(s.middlePointIndex(i)));
    // q_i = (1 - f) d_{i-1} + f d_i with f = (u_i - u_{i-1}) / (u_{i+1} - u_{i-1}).
    EXPECT_LT((s.knotPoint(i) - (0.7 * a + 0.3 * b)).norm(), CurveTolerance);
    EXPECT_LT((s.evaluate(newKnot) - (0.7 * a + 0.3 * b)).norm(), CurveTolerance);
    // The neighbouring knot points moved too, each along its own leg.
    for (int j : { i - 1, i + 1 })
    {
      const auto [c, d] = s.knotLeg(j);
      EXPECT_LT(distanceToLine(s.knotPoint(j), c, d), 1e-14);
      EXPECT_GT((s.knotPoint(j) - original.knotPoint(j)).norm(), 1e-3);
    }
    // Still C1 at every interior knot.
    for (int j = 1; j < s.pieceCount(); ++j)
    {
      const double u = s.knot(j);
      EXPECT_LT((s.evaluateOnPiece(j - 1, u) - s.evaluateOnPiece(j, u)).norm(), CurveTolerance);
      EXPECT_LT((s.derivativeOnPiece(j - 1, u) - s.derivativeOnPiece(j, u)).norm(), 1e-12);
    }
  }
}

TEST(QuadraticBSpline, SlidingKnotZeroOfALoopKeepsThePeriod)
{
  const QuadraticBSpline original = closedSample();
  QuadraticBSpline s = original;
  s.slideKnot(0, -0.5); // between u_6 - T = -1.5 and u_1 = 0.7
  EXPECT_EQ(s.knot(0), -0.5);
  EXPECT_EQ(s.knots().back(), 5.5);
  EXPECT_NEAR(s.knotFraction(0), 1.0 / 2.2, 1e-15);
  const auto [a, b] = s.knotLeg(0);
  EXPECT_EQ(a, s.deBoorPoint(6));
  EXPECT_EQ(b, s.deBoorPoint(0));
  EXPECT_LT((s.knotPoint(0) - (a + (b - a) / 2.2)).norm(), CurveTolerance);
  // Pieces away from knot 0 (pieces 2..4 use knots 1..6 only) are unchanged.
  for (double t : { 1.5, 2.7, 3.9 })
  {
    EXPECT_LT((s.evaluate(t) - original.evaluate(t)).norm(), CurveTolerance);
  }
}

TEST(QuadraticBSpline, SlideKnotToFractionAndTowardATarget)
{
  QuadraticBSpline s = closedSample();
  s.slideKnotToFraction(4, 0.25);
  EXPECT_NEAR(s.knotFraction(4), 0.25, 1e-15);
  const auto [a, b] = s.knotLeg(4);
  EXPECT_LT((s.knotPoint(4) - (a + 0.25 * (b - a))).norm(), CurveTolerance);

  // A target off the leg: q_4 goes to its projection.
  const Point2 leg = b - a;
  const Point2 normal(-leg.y(), leg.x());
  const KnotSlide slide = s.slideKnotToward(4, a + 0.6 * leg + 0.1 * normal);
  ASSERT_TRUE(slide.status.isOk());
  EXPECT_NEAR(slide.fraction, 0.6, 1e-15);
  EXPECT_NEAR(slide.distanceToLeg, 0.1 * leg.norm(), 1e-14);
  EXPECT_LT((s.knotPoint(4) - (a + 0.6 * leg)).norm(), CurveTolerance);

  // Beyond the leg: refused, nothing changes.
  const std::vector<double> knots = s.knots();
  const KnotSlide refused = s.slideKnotToward(4, a + 1.2 * leg);
  EXPECT_EQ(refused.status.code(), StatusCode::Degenerate);
  EXPECT_NEAR(refused.fraction, 1.2, 1e-14);
  EXPECT_EQ(s.knots(), knots);
}

TEST(QuadraticBSpline, KnotSlidingRejectsBadRequests)
{
  QuadraticBSpline s = closedSample();
  EXPECT_THROW(s.slideKnot(2, 0.7), InputError);  // onto the neighbour
  EXPECT_THROW(s.slideKnot(2, 2.6), InputError);  // beyond the neighbour
  EXPECT_THROW(s.slideKnot(7, 5.0), InputError);  // no knot 7 to slide on a 7-loop
  EXPECT_THROW(s.slideKnot(-1, 5.0), InputError);
  EXPECT_THROW(s.slideKnot(2, std::nan("")), InputError);
  EXPECT_THROW(s.slideKnotToFraction(2, 0.0), InputError);
  EXPECT_THROW(s.slideKnotToFraction(2, 1.0), InputError);
  EXPECT_THROW(s.slideKnotToward(2, Point2(std::nan(""), 0)), InputError);
  QuadraticBSpline o = openSample();
  EXPECT_THROW(o.slideKnot(0, -0.1), InputError); // clamped end knots stay
  EXPECT_THROW(o.slideKnot(4, 3.0), InputError);
  EXPECT_EQ(s.knots(), closedSample().knots());
}

// ---------------------------------------------------------------------------------------
TEST(DouglasPeucker, OpenPolylineKeepsCornersAndDropsCollinearPoints)
{
  const PointList p{ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 1 }, { 4, 2 }, { 5, 2 } };
  EXPECT_EQ(douglasPeucker(p, 0.1, false), (std::vector<int>{ 0, 2, 4, 5 }));
  EXPECT_EQ(douglasPeucker(p, 0.0, false), (std::vector<int>{ 0, 2, 4, 5 }));
  // Chord (0,0)-(5,2): the farthest point (2,0) is 4/sqrt(29) = 0.743 away.
  EXPECT_EQ(douglasPeucker(p, 0.75, false), (std::vector<int>{ 0, 5 }));
  EXPECT_EQ(douglasPeucker(p, 0.74, false), (std::vector<int>{ 0, 2, 5 }));
}

TEST(DouglasPeucker, ClosedPolygonStartsFromTheFarthestPair)
{
  // A square with edge midpoints: the corners stay.
  const PointList square{ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 1 }, { 2, 2 }, { 1, 2 }, { 0, 2 },
    { 0, 1 } };
  EXPECT_EQ(douglasPeucker(square, 0.01, true), (std::vector<int>{ 0, 2, 4, 6 }));
  EXPECT_EQ(douglasPeucker(square, 1.5, true), (std::vector<int>{ 0, 4 }));
  // A slightly bent edge point: dropped under a larger tolerance, kept under a smaller one.
  PointList bent = square;
  bent[1] = Point2(1.0, 0.005);
  EXPECT_EQ(douglasPeucker(bent, 0.01, true), (std::vector<int>{ 0, 2, 4, 6 }));
  EXPECT_EQ(douglasPeucker(bent, 0.001, true), (std::vector<int>{ 0, 1, 2, 4, 6 }));
  // The same square started elsewhere keeps the same points.
  PointList rotated(square.begin() + 3, square.end());
  rotated.insert(rotated.end(), square.begin(), square.begin() + 3);
  EXPECT_EQ(douglasPeucker(rotated, 0.01, true), (std::vector<int>{ 1, 3, 5, 7 }));
  // Through the spline.
  EXPECT_EQ(QuadraticBSpline::uniformClosed(square).simplifiedControlPolygon(0.01),
    (std::vector<int>{ 0, 2, 4, 6 }));
}

TEST(DouglasPeucker, RejectsBadInput)
{
  const PointList p{ { 0, 0 }, { 1, 0 }, { 2, 1 } };
  EXPECT_THROW(douglasPeucker(p, -1.0, false), InputError);
  EXPECT_THROW(douglasPeucker(p, std::nan(""), true), InputError);
  EXPECT_THROW(douglasPeucker({ { 0, 0 }, { std::nan(""), 0 }, { 1, 1 } }, 0.1, true), InputError);
  EXPECT_EQ(douglasPeucker({ { 1, 1 }, { 1, 1 }, { 1, 1 } }, 0.1, true), (std::vector<int>{ 0 }));
  EXPECT_EQ(douglasPeucker({}, 0.1, true), (std::vector<int>{}));
}

// ---------------------------------------------------------------------------------------
QuadraticBSpline regularLoop(int n, double radius)
{
  PointList d;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2.0 * Pi * k / n;
    d.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return QuadraticBSpline::uniformClosed(d);
}

// An hourglass whose waist pieces come closest at (+-gap/2, 0) (by symmetry their extreme
// points are at the middle of pieces 2 and 5): x = (2 + 3 w) / 4 there.
QuadraticBSpline hourglass(double gap)
{
  const double w = (2.0 * gap - 2.0) / 3.0;
  return QuadraticBSpline::uniformClosed(
    { { -2, -2 }, { 2, -2 }, { w, 0 }, { 2, 2 }, { -2, 2 }, { -w, 0 } });
}

TEST(SelfIntersection, CircleLikeLoopIsSimple)
{
  for (int n : { 3, 4, 12, 50 })
  {
    const SelfIntersection s = regularLoop(n, 1.0).findSelfIntersection();
    ASSERT_TRUE(s.status.isOk()) << s.status.message();
    EXPECT_FALSE(s.found) << n;
  }
  EXPECT_FALSE(closedSample().isSelfIntersecting());
  EXPECT_FALSE(openSample().isSelfIntersecting());
}

TEST(SelfIntersection, FigureEightIsFound)
{
  PointList d;
  for (int k = 0; k < 12; ++k)
  {
    const double a = 2.0 * Pi * k / 12 + 0.1;
    d.emplace_back(2.0 * std::cos(a), std::sin(2.0 * a));
  }
  const SelfIntersection s = QuadraticBSpline::uniformClosed(d).findSelfIntersection();
  ASSERT_TRUE(s.status.isOk());
  ASSERT_TRUE(s.found);
  EXPECT_NE(s.pieceA, s.pieceB);
  EXPECT_LT(s.location.norm(), 0.05); // the crossing is at the origin by symmetry
}

TEST(SelfIntersection, NearTouchIsNotAnIntersection)
{
  const QuadraticBSpline near = hourglass(1e-6);
  // The waist really is 1e-6 wide: piece 2's middle is at x = gap / 2.
  EXPECT_NEAR(near.bezierPiece(2).evaluate(0.5).x(), 0.5e-6, 1e-15);
  const SelfIntersection s = near.findSelfIntersection();
  ASSERT_TRUE(s.status.isOk()) << s.status.message();
  EXPECT_FALSE(s.found);
  // Overlapping by the same amount: found, at the waist, between the two waist pieces.
  const SelfIntersection crossing = hourglass(-1e-6).findSelfIntersection();
  ASSERT_TRUE(crossing.status.isOk());
  ASSERT_TRUE(crossing.found);
  EXPECT_EQ(std::min(crossing.pieceA, crossing.pieceB), 2);
  EXPECT_EQ(std::max(crossing.pieceA, crossing.pieceB), 5);
  EXPECT_LT(crossing.location.norm(), 1e-3);
}

// The search restricted to some pieces finds a crossing exactly when one of its pieces
// takes part (waist pieces 2 and 5 of the overlapping hourglass), around the seam too.
TEST(SelfIntersection, SearchOverSomePiecesSeesOnlyTheirCrossings)
{
  const QuadraticBSpline crossing = hourglass(-1e-6);
  for (const std::pair<int, int>& range : { std::pair<int, int>{ 2, 2 }, { 5, 5 }, { 1, 3 }, { 4, 6 },
         { -1, 0 }, { 5, 7 } })
  {
    const SelfIntersection s = crossing.findSelfIntersection(1e-10, range.first, range.second);
    ASSERT_TRUE(s.status.isOk());
    const bool withWaist = (range.first <= 2 && 2 <= range.second) ||
      (range.first <= 5 && 5 <= range.second) || (range.first <= -1 && -1 <= range.second);
    EXPECT_EQ(s.found, withWaist) << range.first << ".." << range.second;
    if (s.found)
    {
      EXPECT_EQ(std::min(s.pieceA, s.pieceB), 2);
      EXPECT_EQ(std::max(s.pieceA, s.pieceB), 5);
    }
  }
  EXPECT_FALSE(crossing.findSelfIntersection(1e-10, 0, 1).found);
  EXPECT_FALSE(crossing.findSelfIntersection(1e-10, 3, 4).found);
  EXPECT_FALSE(hourglass(1e-6).findSelfIntersection(1e-10, 0, 5).found);
  EXPECT_THROW(crossing.findSelfIntersection(1e-10, 3, 2), InputError);
  // An open curve clamps the range to its pieces: the curl's two crossing pieces are
  // found from either one, or from a range past both ends.
  const QuadraticBSpline curl = QuadraticBSpline::uniformOpen(
    { { 1, 1 }, { 0, 0 }, { 4, 0 }, { -3, 1.5 } });
  for (const std::pair<int, int>& range : { std::pair<int, int>{ 0, 0 }, { 1, 1 }, { -3, 5 } })
  {
    const SelfIntersection s = curl.findSelfIntersection(1e-10, range.first, range.second);
    ASSERT_TRUE(s.status.isOk());
    EXPECT_TRUE(s.found) << range.first << ".." << range.second;
  }
}

TEST(SelfIntersection, AdjacentPiecesThatCrossAreFound)
{
  // Two pieces only, sharing q_1 = (2, 0): piece 0 runs from (1, 1) towards (0, 0) and
  // on to q_1; piece 1 swings right and back to (-3, 1.5), crossing piece 0 between
  // y = 0.5 (piece 1 at x = 1.31, piece 0 at x = 0.67) and y = 1 (x = -0.73 against 1).
  const QuadraticBSpline curl = QuadraticBSpline::uniformOpen(
    { { 1, 1 }, { 0, 0 }, { 4, 0 }, { -3, 1.5 } });
  const SelfIntersection s = curl.findSelfIntersection();
  ASSERT_TRUE(s.status.isOk());
  EXPECT_TRUE(s.found);
  EXPECT_EQ(std::min(s.pieceA, s.pieceB), 0);
  EXPECT_EQ(std::max(s.pieceA, s.pieceB), 1);
  EXPECT_GT(s.location.y(), 0.5);
  EXPECT_LT(s.location.y(), 1.0);
  // Moving the end to the right removes the crossing; the two pieces only share q_1.
  const QuadraticBSpline hook = QuadraticBSpline::uniformOpen(
    { { 1, 1 }, { 0, 0 }, { 4, 0 }, { 1, 2 } });
  const SelfIntersection h = hook.findSelfIntersection();
  ASSERT_TRUE(h.status.isOk());
  EXPECT_FALSE(h.found);
  // A piece whose control points fold back on a line.
  const QuadraticBSpline folded =
    QuadraticBSpline::uniformOpen({ { 0, 0 }, { 2, 0 }, { 1, 0 } });
  const SelfIntersection f = folded.findSelfIntersection();
  EXPECT_TRUE(f.found);
  EXPECT_EQ(f.pieceA, 0);
  EXPECT_EQ(f.pieceB, 0);
}

// Dense polyline check: do non-neighbouring segments cross (strictly)?
bool polylineCrosses(const QuadraticBSpline& s, int perPiece)
{
  PointList p;
  for (int i = 0; i < s.pieceCount(); ++i)
  {
    const BezierCurve c = s.bezierPiece(i);
    for (int k = 0; k < perPiece; ++k)
    {
      p.push_back(c.evaluate(static_cast<double>(k) / perPiece));
    }
  }
  if (!s.isClosed())
  {
    p.push_back(s.knotPoint(s.pieceCount()));
  }
  const int segments = s.isClosed() ? static_cast<int>(p.size()) : static_cast<int>(p.size()) - 1;
  const int n = static_cast<int>(p.size());
  for (int a = 0; a < segments; ++a)
  {
    for (int b = a + 2; b < segments; ++b)
    {
      if (s.isClosed() && a == 0 && b == segments - 1)
      {
        continue;
      }
      const Point2 &p0 = p[a], &p1 = p[(a + 1) % n], &p2 = p[b], &p3 = p[(b + 1) % n];
      const double o1 = cross(p1 - p0, p2 - p0), o2 = cross(p1 - p0, p3 - p0);
      const double o3 = cross(p3 - p2, p0 - p2), o4 = cross(p3 - p2, p1 - p2);
      if (o1 * o2 < 0 && o3 * o4 < 0)
      {
        return true;
      }
    }
  }
  return false;
}

TEST(SelfIntersection, AgreesWithADensePolylineOnRandomLoops)
{
  std::mt19937 random(20031);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  int found = 0;
  int simple = 0;
  for (int trial = 0; trial < 150; ++trial)
  {
    const int n = 3 + trial % 5;
    PointList d;
    for (int k = 0; k < n; ++k)
    {
      d.emplace_back(coordinate(random), coordinate(random));
    }
    const QuadraticBSpline s = QuadraticBSpline::uniformClosed(d);
    const SelfIntersection result = s.findSelfIntersection();
    ASSERT_TRUE(result.status.isOk()) << trial << " " << result.status.message();
    // A polyline crossing is a curve crossing up to the polyline's error (~1e-5 here);
    // random loops are not that close to tangency (the test would flag it).
    EXPECT_EQ(result.found, polylineCrosses(s, 200)) << "trial " << trial;
    (result.found ? found : simple)++;
  }
  std::cout << "random loops: " << found << " self-intersecting, " << simple << " simple\n";
  EXPECT_GT(found, 10);
  EXPECT_GT(simple, 10);
}

// ---------------------------------------------------------------------------------------
double gaussArea(const QuadraticBSpline& s)
{
  // (1/2) closed integral of x dy - y dx; the integrand is cubic on each piece, so
  // two-point Gauss-Legendre is exact.
  const double g = 0.5 / std::sqrt(3.0);
  double area = 0.0;
  for (int i = 0; i < s.pieceCount(); ++i)
  {
    const auto [a, b] = s.pieceRange(i);
    for (double x : { 0.5 - g, 0.5 + g })
    {
      const double t = a + x * (b - a);
      area += 0.5 * (b - a) * 0.5 * cross(s.evaluateOnPiece(i, t), s.derivativeOnPiece(i, t));
    }
  }
  return area;
}

TEST(SignedArea, MatchesGreenIntegralAndOrientation)
{
  const QuadraticBSpline s = closedSample();
  EXPECT_NEAR(s.signedArea(), gaussArea(s), 1e-13);
  EXPECT_GT(s.signedArea(), 0.0);
  EXPECT_EQ(s.orientation(), Sign::Positive);
  PointList reversed(s.deBoorPoints().rbegin(), s.deBoorPoints().rend());
  const QuadraticBSpline cw = QuadraticBSpline::uniformClosed(reversed);
  EXPECT_NEAR(cw.signedArea(), gaussArea(cw), 1e-13);
  EXPECT_EQ(cw.orientation(), Sign::Negative);
  // Uniform square de Boor polygon (side 2): the knot points are the edge midpoints, the
  // fan is the inner square (area 2) and each corner piece adds 2/3 of its triangle (1/2).
  const QuadraticBSpline square =
    QuadraticBSpline::uniformClosed({ { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } });
  EXPECT_NEAR(square.signedArea(), 2.0 + 4.0 * (2.0 / 3.0) * 0.5, 1e-15);
  EXPECT_THROW(openSample().signedArea(), InputError);
}

double circleAreaError(int n, double radius)
{
  // Samples uniform in angle, knots uniform: parameter t maps to angle 2 pi t / n.
  const QuadraticBSpline frame = regularLoop(n, 1.0);
  std::vector<double> t;
  PointList samples;
  for (int k = 0; k < 20 * n; ++k)
  {
    const double u = k / 20.0;
    t.push_back(u);
    samples.emplace_back(radius * std::cos(2 * Pi * u / n), radius * std::sin(2 * Pi * u / n));
  }
  const ControlPointFit fit = frame.fitControlPoints(samples, t);
  EXPECT_TRUE(fit.status.isOk());
  return std::abs(fit.spline.signedArea() - Pi * radius * radius);
}

TEST(SignedArea, FittedCircleConvergesToPiRSquared)
{
  const double radius = 1.5;
  std::cout << "circle area error:";
  std::vector<double> errors;
  for (int n : { 8, 16, 32, 64 })
  {
    errors.push_back(circleAreaError(n, radius));
    std::cout << " N=" << n << ": " << errors.back();
  }
  std::cout << "\n";
  for (std::size_t k = 0; k + 1 < errors.size(); ++k)
  {
    const double order = std::log2(errors[k] / errors[k + 1]);
    std::cout << "  observed order " << order << "\n";
    // Positions converge like h^3, but the area is an integral of the fit and its
    // oscillating error cancels: the observed order is 6.0-6.2 (N = 8..64).
    EXPECT_GT(order, 5.5);
  }
}

} // namespace
} // namespace bezmesh
