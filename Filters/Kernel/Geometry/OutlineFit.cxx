// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/OutlineFit.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace bezmesh
{
namespace
{
struct Cubic
{
  double C0, C1, C2, C3;
  double operator()(double s) const
  {
    return ((this->C3 * s + this->C2) * s + this->C1) * s + this->C0;
  }
};

// Roots in (0, 1) of a x^2 + b x + c (any coefficients may vanish).
std::vector<double> quadraticRootsInUnit(double a, double b, double c)
{
  std::vector<double> roots;
  const double scale = std::max({ std::abs(a), std::abs(b), std::abs(c) });
  if (scale == 0.0)
  {
    return roots;
  }
  if (std::abs(a) <= 1e-14 * scale)
  {
    if (b != 0.0)
    {
      roots.push_back(-c / b);
    }
  }
  else
  {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0)
    {
      // The cancellation-free pair of formulas.
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      roots.push_back(q / a);
      if (q != 0.0)
      {
        roots.push_back(c / q);
      }
    }
  }
  roots.erase(std::remove_if(roots.begin(), roots.end(),
                [](double r) { return !(r > 0.0 && r < 1.0); }),
    roots.end());
  std::sort(roots.begin(), roots.end());
  return roots;
}

double bisectRoot(const Cubic& f, double lo, double hi)
{
  double flo = f(lo);
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-16; ++iteration)
  {
    const double mid = 0.5 * (lo + hi);
    const double fmid = f(mid);
    if ((fmid < 0.0) == (flo < 0.0))
    {
      lo = mid;
      flo = fmid;
    }
    else
    {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

std::vector<double> chordParameters(const PointList& samples, OutlineParametrisation kind,
  double& total)
{
  const std::size_t m = samples.size();
  std::vector<double> t(m, 0.0);
  total = 0.0;
  for (std::size_t k = 0; k < m; ++k)
  {
    const double chord = (samples[(k + 1) % m] - samples[k]).norm();
    const double step = kind == OutlineParametrisation::Centripetal ? std::sqrt(chord) : chord;
    if (k + 1 < m)
    {
      t[k + 1] = total + step;
    }
    total += step;
  }
  return t;
}

std::vector<double> placeKnots(const std::vector<double>& t, double total, int count,
  OutlineKnotPlacement placement)
{
  std::vector<double> knots(count + 1);
  const double m = static_cast<double>(t.size());
  for (int j = 0; j <= count; ++j)
  {
    if (placement == OutlineKnotPlacement::Uniform)
    {
      knots[j] = total * j / count;
      continue;
    }
    const double position = m * j / count;
    const std::size_t k = std::min(static_cast<std::size_t>(position), t.size());
    const double next = k + 1 < t.size() ? t[k + 1] : total;
    const double here = k < t.size() ? t[k] : total;
    knots[j] = here + (position - static_cast<double>(k)) * (next - here);
  }
  knots.front() = 0.0;
  knots.back() = total;
  return knots;
}

// Nearest point among the sample's own piece and its two neighbours.
double correctedParameter(const QuadraticBSpline& spline, const Point2& p, double t)
{
  const int count = spline.pieceCount();
  const int own = spline.pieceAt(t);
  CurveProjection best = projectOntoPiece(spline, own, p);
  for (int offset : { -1, 1 })
  {
    const int piece = ((own + offset) % count + count) % count;
    const CurveProjection candidate = projectOntoPiece(spline, piece, p);
    if (candidate.distance < best.distance)
    {
      best = candidate;
    }
  }
  return best.parameter;
}
} // namespace

CurveProjection projectOntoPiece(const QuadraticBSpline& spline, int piece, const Point2& p)
{
  const BezierCurve curve = spline.bezierPiece(piece);
  const Point2& p0 = curve.controlPoint(0);
  const Point2 a = curve.controlPoint(1) - p0;
  const Point2 b = p0 - 2.0 * curve.controlPoint(1) + curve.controlPoint(2);
  const Point2 w = p0 - p;
  // B(s) = p0 + 2 s a + s^2 b; (B(s) - p) . B'(s) / 2 is this cubic.
  const Cubic f{ w.dot(a), w.dot(b) + 2.0 * a.dot(a), 3.0 * a.dot(b), b.dot(b) };
  std::vector<double> breaks{ 0.0 };
  for (double r : quadraticRootsInUnit(3.0 * f.C3, 2.0 * f.C2, f.C1))
  {
    breaks.push_back(r);
  }
  breaks.push_back(1.0);
  std::vector<double> candidates{ 0.0, 1.0 };
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
  {
    const double lo = breaks[k];
    const double hi = breaks[k + 1];
    if ((f(lo) <= 0.0) != (f(hi) <= 0.0) || f(lo) == 0.0 || f(hi) == 0.0)
    {
      candidates.push_back(bisectRoot(f, lo, hi));
    }
  }
  const auto [start, end] = spline.pieceRange(piece);
  CurveProjection best;
  best.distance = -1.0;
  for (double s : candidates)
  {
    const Point2 point = p0 + s * (2.0 * a + s * b);
    const double distance = (point - p).norm();
    if (best.distance < 0.0 || distance < best.distance)
    {
      best.piece = piece;
      best.parameter = start + s * (end - start);
      best.point = point;
      best.distance = distance;
    }
  }
  return best;
}

CurveProjection projectOntoSpline(const QuadraticBSpline& spline, const Point2& p)
{
  if (!isFinite(p))
  {
    throw InputError("projectOntoSpline: point is NaN or infinite");
  }
  CurveProjection best = projectOntoPiece(spline, 0, p);
  for (int piece = 1; piece < spline.pieceCount(); ++piece)
  {
    const CurveProjection candidate = projectOntoPiece(spline, piece, p);
    if (candidate.distance < best.distance)
    {
      best = candidate;
    }
  }
  return best;
}

OutlineFitResult fitClosedOutline(
  const PointList& outline, int deBoorCount, const OutlineFitOptions& options)
{
  const char* where = "fitClosedOutline";
  if (deBoorCount < 3)
  {
    throw InputError(std::string(where) +
      ": a closed spline needs at least 3 de Boor points, got " + std::to_string(deBoorCount));
  }
  if (options.maxCorrectionRounds < 0 || !std::isfinite(options.parameterTolerance) ||
    options.parameterTolerance < 0.0)
  {
    throw InputError(std::string(where) +
      ": MaxCorrectionRounds and ParameterTolerance must be finite and >= 0");
  }
  requireFinite(outline, where);

  OutlineFitResult result;
  for (const Point2& p : outline)
  {
    if (!result.samples.empty() && p == result.samples.back())
    {
      ++result.duplicatesRemoved;
      continue;
    }
    result.samples.push_back(p);
  }
  while (result.samples.size() > 1 && result.samples.back() == result.samples.front())
  {
    result.samples.pop_back();
    ++result.duplicatesRemoved;
  }
  const int m = static_cast<int>(result.samples.size());
  if (m < deBoorCount)
  {
    throw InputError(std::string(where) + ": needs at least " + std::to_string(deBoorCount) +
      " distinct samples for " + std::to_string(deBoorCount) + " de Boor points, got " +
      std::to_string(m) + " (after removing " + std::to_string(result.duplicatesRemoved) +
      " consecutive duplicates)");
  }

  double total = 0.0;
  result.parameters = chordParameters(result.samples, options.parametrisation, total);
  const std::vector<double> knots =
    placeKnots(result.parameters, total, deBoorCount, options.knotPlacement);
  // The initial de Boor points do not matter to the fit; only knots and closedness do.
  const QuadraticBSpline frame(PointList(deBoorCount, Point2::Zero()), knots, true);

  ControlPointFit fit = frame.fitControlPoints(result.samples, result.parameters);
  if (!fit.status.isOk())
  {
    result.status = fit.status;
    return result;
  }
  for (int round = 0; round < options.maxCorrectionRounds; ++round)
  {
    double largestMove = 0.0;
    std::vector<double> corrected(m);
    for (int k = 0; k < m; ++k)
    {
      corrected[k] = correctedParameter(fit.spline, result.samples[k], result.parameters[k]);
      // Compare on the circle of parameters: a sample at the seam may wrap.
      double move = std::abs(corrected[k] - result.parameters[k]);
      move = std::min(move, total - move);
      largestMove = std::max(largestMove, move);
    }
    ControlPointFit refit = frame.fitControlPoints(result.samples, corrected);
    if (!refit.status.isOk())
    {
      break; // keep the last good fit
    }
    fit = std::move(refit);
    result.parameters = std::move(corrected);
    result.correctionRounds = round + 1;
    if (largestMove <= options.parameterTolerance * total)
    {
      break;
    }
  }

  double sum2 = 0.0;
  for (const Point2& p : result.samples)
  {
    const double d = projectOntoSpline(fit.spline, p).distance;
    result.maxError = std::max(result.maxError, d);
    sum2 += d * d;
  }
  result.rmsError = std::sqrt(sum2 / m);
  result.spline = std::move(fit.spline);
  result.status = Status::ok();
  return result;
}

} // namespace bezmesh
