// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Smoothing.h"

#include "Predicates/ExactPredicates.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

// Which NLopt algorithm, and why.
// Phase 1: LN_COBYLA. Every measure is affine in the control point, so COBYLA's linear
// models are exact and it walks straight into the feasible region from far away (a few
// evaluations; the search stops at the first certified point, so no gradient-based
// convergence is needed), and it copes with starts that violate every constraint.
// Phase 2: LD_SLSQP with analytic gradients (tau's is closed-form; areas and det J
// coefficients are affine, their gradient one unit difference). COBYLA alone stalled on
// mirror-symmetric stars: mirror pairs of tau constraints are equal there, its linear
// models degenerate and it crawled along the kink for hundreds of evaluations, while
// SLSQP's quadratic model reaches the minimax optimum in about ten. COBYLA stays as the
// fallback when SLSQP's answer is refused (e.g. a line-search failure).

namespace bezmesh
{

namespace
{

const double kHuge = std::numeric_limits<double>::infinity();

int cornerOf(int slot, int k)
{
  return (slot + k) % 3;
}

int edgePointOf(int slot, int k)
{
  return 3 + (slot + k) % 3;
}

// The far sides (a, b) of the three control-net sub-triangles (x, a, b) incident to the
// control point of edge `slot`: (E2, C0), (C1, E1), (E1, E2), see Smoothing.h.
void appendIncidentSides(
  const QuadraticTriangle& p, int slot, std::vector<std::array<Point2, 2>>& sides)
{
  sides.push_back({ p[edgePointOf(slot, 2)], p[cornerOf(slot, 0)] });
  sides.push_back({ p[cornerOf(slot, 1)], p[edgePointOf(slot, 1)] });
  sides.push_back({ p[edgePointOf(slot, 1)], p[edgePointOf(slot, 2)] });
}

std::vector<std::array<Point2, 2>> incidentSides(const ControlPointStar& star)
{
  std::vector<std::array<Point2, 2>> sides;
  for (std::size_t t = 0; t < star.triangles.size(); ++t)
  {
    appendIncidentSides(star.triangles[t], star.slots[t], sides);
  }
  return sides;
}

void requireValidOptions(const SmoothingOptions& options, const char* where)
{
  const std::string name(where);
  if (options.validity.maxSubTriangles < 1)
  {
    throw InputError(name + ": validity.maxSubTriangles must be >= 1");
  }
  if (!std::isfinite(options.validity.relativeTolerance) ||
    options.validity.relativeTolerance < 0.0)
  {
    throw InputError(name + ": validity.relativeTolerance must be finite and >= 0");
  }
  if (options.maxEvaluations < 1)
  {
    throw InputError(name + ": maxEvaluations must be >= 1");
  }
  if (!std::isfinite(options.positionTolerance) || options.positionTolerance <= 0.0)
  {
    throw InputError(name + ": positionTolerance must be finite and > 0");
  }
  if (options.maxBacktracks < 0)
  {
    throw InputError(name + ": maxBacktracks must be >= 0");
  }
  if (!std::isfinite(options.curvatureThreshold) || options.curvatureThreshold <= 0.0)
  {
    throw InputError(name + ": curvatureThreshold must be finite and > 0");
  }
}

// Local coordinates y = (x - center) / scale in which the fixed points lie in the unit
// disc, so that tolerances, steps and measures are independent of the star's size.
struct Frame
{
  Point2 center = Point2::Zero();
  double scale = 0.0;

  Point2 toWorld(double y0, double y1) const { return this->center + this->scale * Point2(y0, y1); }
  Point2 toLocal(const Point2& x) const { return (x - this->center) / this->scale; }
};

Frame frameOfFixedPoints(const ControlPointStar& star)
{
  PointList fixed;
  for (std::size_t t = 0; t < star.triangles.size(); ++t)
  {
    for (int k = 0; k < 6; ++k)
    {
      if (k != 3 + star.slots[t])
      {
        fixed.push_back(star.triangles[t][k]);
      }
    }
  }
  Frame frame;
  for (const Point2& p : fixed)
  {
    frame.center += p;
  }
  frame.center /= static_cast<double>(fixed.size());
  for (const Point2& p : fixed)
  {
    frame.scale = std::max(frame.scale, (p - frame.center).norm());
  }
  return frame;
}

// A working copy of the star whose control point the optimiser moves, with the measures
// of both phases at the current position.
class MovingStar
{
public:
  MovingStar(const ControlPointStar& star, const Frame& frame)
    : Star(star)
    , Sides(incidentSides(star))
    , Place(frame)
  {
  }

  void moveTo(const Point2& x)
  {
    this->Position = x;
    for (std::size_t t = 0; t < this->Star.triangles.size(); ++t)
    {
      this->Star.triangles[t][3 + this->Star.slots[t]] = x;
    }
  }
  void moveToLocal(const double* y) { this->moveTo(this->Place.toWorld(y[0], y[1])); }

  const Point2& position() const { return this->Position; }
  const ControlPointStar& star() const { return this->Star; }
  const Frame& frame() const { return this->Place; }
  const std::vector<std::array<Point2, 2>>& sides() const { return this->Sides; }

  // Twice the signed areas of the incident sub-triangles, over scale^2.
  void appendKernelAreas(std::vector<double>& out) const
  {
    const double s2 = this->Place.scale * this->Place.scale;
    for (const auto& side : this->Sides)
    {
      out.push_back(cross(side[0] - this->Position, side[1] - this->Position) / s2);
    }
  }

  // det J Bezier coefficients of every triangle, over scale^2 (the corner coefficient is
  // 8 times a sub-triangle's area: comparable with 4 times appendKernelAreas).
  void appendJacobianCoefficients(std::vector<double>& out) const
  {
    const double s2 = this->Place.scale * this->Place.scale;
    for (const QuadraticTriangle& t : this->Star.triangles)
    {
      const BezierTriangle<double> detJ = jacobianDeterminant(t);
      for (double c : detJ.controlPoints())
      {
        out.push_back(c / s2);
      }
    }
  }

  void appendTaus(std::vector<double>& out) const
  {
    for (const auto& side : this->Sides)
    {
      out.push_back(tauQuality(this->Position, side[0], side[1]));
    }
  }

private:
  ControlPointStar Star;
  std::vector<std::array<Point2, 2>> Sides;
  Frame Place;
  Point2 Position = Point2::Zero();
};

double minimumOf(const std::vector<double>& values)
{
  return *std::min_element(values.begin(), values.end());
}

// Phase 1 measures: det J coefficients, and (withKernel) 4 times twice the incident areas.
std::vector<double> untangleMeasures(const MovingStar& moving, bool withKernel)
{
  std::vector<double> m;
  moving.appendJacobianCoefficients(m);
  if (withKernel)
  {
    std::vector<double> areas;
    moving.appendKernelAreas(areas);
    for (double a : areas)
    {
      m.push_back(4.0 * a);
    }
  }
  return m;
}

struct SearchContext
{
  MovingStar* moving = nullptr;
  const SmoothingOptions* options = nullptr;
  int evaluations = 0;
  // Phase 1: stop at the first certified valid position.
  bool stopWhenValid = false;
  bool withKernel = true;
  bool found = false;
  Point2 foundPosition = Point2::Zero();
  // Phase 2: also bound the det J coefficients from below.
  bool keepCoefficientsPositive = false;
};

double maximiseZ(const std::vector<double>& x, std::vector<double>& grad, void* data)
{
  SearchContext& context = *static_cast<SearchContext*>(data);
  ++context.evaluations;
  if (!grad.empty())
  {
    grad = { 0.0, 0.0, 1.0 };
  }
  if (context.stopWhenValid)
  {
    context.moving->moveToLocal(x.data());
    if (starCertifiedValid(context.moving->star(), context.options->validity))
    {
      context.found = true;
      context.foundPosition = context.moving->position();
      throw nlopt::forced_stop();
    }
  }
  return x[2];
}

// z <= q_i(x) as z - q_i(x) <= 0.
void fillBelow(double z, const std::vector<double>& measures, double* result)
{
  for (std::size_t i = 0; i < measures.size(); ++i)
  {
    result[i] = z - measures[i];
  }
}

void untangleConstraints(
  unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* /*grad*/, void* data)
{
  SearchContext& context = *static_cast<SearchContext*>(data);
  context.moving->moveToLocal(x);
  fillBelow(x[2], untangleMeasures(*context.moving, context.withKernel), result);
}

// d tau(x, a, b) / dx for tau = 4 sqrt(3) A / S, 2 A = cross(a - x, b - x),
// S = |x - a|^2 + |x - b|^2 + |a - b|^2.
Point2 tauGradient(const Point2& x, const Point2& a, const Point2& b)
{
  const double twiceArea = cross(a - x, b - x);
  const double sum = (x - a).squaredNorm() + (x - b).squaredNorm() + (a - b).squaredNorm();
  const Point2 dTwiceArea(a.y() - b.y(), b.x() - a.x());
  const Point2 dSum = 2.0 * (x - a) + 2.0 * (x - b);
  return 2.0 * std::sqrt(3.0) * (dTwiceArea * sum - twiceArea * dSum) / (sum * sum);
}

void improveConstraints(
  unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* grad, void* data)
{
  SearchContext& context = *static_cast<SearchContext*>(data);
  MovingStar& moving = *context.moving;
  moving.moveToLocal(x);
  std::vector<double> taus;
  moving.appendTaus(taus);
  fillBelow(x[2], taus, result);
  std::vector<double> bounded;
  moving.appendKernelAreas(bounded);
  if (context.keepCoefficientsPositive)
  {
    moving.appendJacobianCoefficients(bounded);
  }
  // 0 <= area_i and 0 <= coefficient_k.
  fillBelow(0.0, bounded, result + taus.size());
  if (grad == nullptr)
  {
    return;
  }
  // Gradients in local coordinates: d/dy = scale d/dx.
  const double scale = moving.frame().scale;
  const Point2 position = moving.position();
  const std::vector<std::array<Point2, 2>>& sides = moving.sides();
  for (std::size_t i = 0; i < taus.size(); ++i)
  {
    const Point2 g = scale * tauGradient(position, sides[i][0], sides[i][1]);
    grad[3 * i + 0] = -g.x();
    grad[3 * i + 1] = -g.y();
    grad[3 * i + 2] = 1.0;
  }
  // Areas and coefficients are affine in y: a unit difference gives their gradient.
  std::vector<double> stepX, stepY;
  const double ex[3] = { x[0] + 1.0, x[1], x[2] };
  const double ey[3] = { x[0], x[1] + 1.0, x[2] };
  for (auto [shifted, out] : { std::make_pair(ex, &stepX), std::make_pair(ey, &stepY) })
  {
    moving.moveToLocal(shifted);
    moving.appendKernelAreas(*out);
    if (context.keepCoefficientsPositive)
    {
      moving.appendJacobianCoefficients(*out);
    }
  }
  moving.moveToLocal(x);
  for (std::size_t k = 0; k < bounded.size(); ++k)
  {
    const std::size_t i = taus.size() + k;
    grad[3 * i + 0] = -(stepX[k] - bounded[k]);
    grad[3 * i + 1] = -(stepY[k] - bounded[k]);
    grad[3 * i + 2] = 0.0;
  }
}

struct NloptRun
{
  int code = 0;
  std::vector<double> x;
};

// Maximises z over (y, z) in the box from `start`, catching every NLopt exception: a
// forced stop is how phase 1 reports success, and a failed run leaves the caller's checks
// to decide.
NloptRun runNlopt(nlopt::algorithm algorithm, std::vector<double> start,
  const std::vector<double>& lower, const std::vector<double>& upper, const std::vector<double>& step, unsigned constraints,
  nlopt::mfunc constraintFunction, SearchContext& context)
{
  nlopt::opt opt(algorithm, 3);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(maximiseZ, &context);
  opt.add_inequality_mconstraint(
    constraintFunction, &context, std::vector<double>(constraints, 1e-10));
  const double tol = context.options->positionTolerance;
  opt.set_xtol_abs(std::vector<double>{ tol, tol, tol });
  opt.set_maxeval(context.options->maxEvaluations);
  opt.set_initial_step(step);
  for (int k = 0; k < 3; ++k)
  {
    start[k] = std::min(std::max(start[k], lower[k]), upper[k]);
  }
  NloptRun run;
  run.x = start;
  double value = 0.0;
  try
  {
    run.code = static_cast<int>(opt.optimize(run.x, value));
  }
  catch (const nlopt::forced_stop&)
  {
    run.code = static_cast<int>(nlopt::FORCED_STOP);
  }
  catch (const nlopt::roundoff_limited&)
  {
    run.code = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
  }
  catch (const std::exception&)
  {
    run.code = static_cast<int>(nlopt::FAILURE);
    run.x = start;
  }
  return run;
}

// Box of the fixed points (the unit disc in local coordinates) and the start, with a
// margin of one star radius: the kernel and every sensible position lie inside it.
void localBox(const Point2& start, std::vector<double>& lower, std::vector<double>& upper)
{
  lower = { std::min(-1.0, start.x()) - 1.0, std::min(-1.0, start.y()) - 1.0, -kHuge };
  upper = { std::max(1.0, start.x()) + 1.0, std::max(1.0, start.y()) + 1.0, kHuge };
}

bool allFinite(const std::vector<double>& x)
{
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Phase 1 from `start` (world coordinates). Returns whether a certified valid position
// was found (then in context.foundPosition).
bool untangle(MovingStar& moving, const Point2& start, const SmoothingOptions& options,
  SmoothingResult& result)
{
  SearchContext context;
  context.moving = &moving;
  context.options = &options;
  context.stopWhenValid = true;
  Point2 y = moving.frame().toLocal(start);
  for (bool withKernel : { true, false })
  {
    context.withKernel = withKernel;
    moving.moveTo(moving.frame().toWorld(y.x(), y.y()));
    const std::vector<double> measures = untangleMeasures(moving, withKernel);
    const double z = minimumOf(measures);
    std::vector<double> lower, upper;
    localBox(y, lower, upper);
    // COBYLA's trust region only shrinks: start it as large as the way to the star.
    const double stepX = std::max(0.25, 0.5 * y.norm());
    const double stepZ = std::max(0.25, 0.5 * std::abs(z));
    const NloptRun run = runNlopt(nlopt::LN_COBYLA, { y.x(), y.y(), z }, lower, upper,
      { stepX, stepX, stepZ }, static_cast<unsigned>(measures.size()), untangleConstraints,
      context);
    result.nloptResult = run.code;
    if (context.found)
    {
      break;
    }
    if (allFinite(run.x))
    {
      y = Point2(run.x[0], run.x[1]);
    }
  }
  result.untangleEvaluations = context.evaluations;
  if (context.found)
  {
    moving.moveTo(context.foundPosition);
  }
  return context.found;
}

bool acceptable(const MovingStar& moving, const SmoothingOptions& options, double quality)
{
  return insideStarKernel(moving.star()) && starQuality(moving.star()) >= quality &&
    starCertifiedValid(moving.star(), options.validity);
}

// Moves `moving` to the candidate, or to the first point of the segment from the start
// towards it (step halved each time) that passes the checks; true when one did.
bool acceptAlongSegment(MovingStar& moving, const Point2& start, const Point2& candidate,
  double before, const SmoothingOptions& options)
{
  moving.moveTo(candidate);
  if (candidate == start || !(starQuality(moving.star()) > before))
  {
    return false;
  }
  // Quasi-concavity: from a start in the kernel, the segment stays at least as good.
  double t = 1.0;
  for (int k = 0; k <= options.maxBacktracks; ++k, t *= 0.5)
  {
    const Point2 x = start + t * (candidate - start);
    if (x == start)
    {
      break;
    }
    moving.moveTo(x);
    if (acceptable(moving, options, before))
    {
      return true;
    }
  }
  return false;
}

// Phase 2 from the current (valid) position of `moving`. Leaves `moving` at the accepted
// position, or at the start; returns whether it moved. SLSQP first (exact gradients, a
// dozen evaluations); COBYLA, derivative-free, only when SLSQP fails (negative code).
bool improve(MovingStar& moving, const SmoothingOptions& options, SmoothingResult& result)
{
  const Point2 start = moving.position();
  const double before = starQuality(moving.star());
  SearchContext context;
  context.moving = &moving;
  context.options = &options;
  std::vector<double> coefficients;
  moving.appendJacobianCoefficients(coefficients);
  // Positive coefficients are a sufficient condition for validity: when they hold at the
  // start, keep them, so that the optimum is certified at once.
  context.keepCoefficientsPositive = minimumOf(coefficients) > 0.0;

  const Point2 y = moving.frame().toLocal(start);
  std::vector<double> lower, upper;
  localBox(y, lower, upper);
  lower[2] = -1.0; // |tau| <= 1
  upper[2] = 1.0;
  const unsigned taus = static_cast<unsigned>(moving.sides().size());
  const unsigned constraints = 2 * taus +
    (context.keepCoefficientsPositive ? static_cast<unsigned>(coefficients.size()) : 0);
  const double z = std::max(-1.0, std::min(1.0, before));
  bool accepted = false;
  for (nlopt::algorithm algorithm : { nlopt::LD_SLSQP, nlopt::LN_COBYLA })
  {
    const NloptRun run = runNlopt(algorithm, { y.x(), y.y(), z }, lower, upper,
      { 0.25, 0.25, 0.1 }, constraints, improveConstraints, context);
    result.nloptResult = run.code;
    if (allFinite(run.x))
    {
      const Point2 candidate = moving.frame().toWorld(run.x[0], run.x[1]);
      accepted = acceptAlongSegment(moving, start, candidate, before, options);
    }
    // A converged SLSQP whose answer is no better: the start is (near) optimal already.
    if (accepted || run.code > 0)
    {
      break;
    }
  }
  result.improveEvaluations = context.evaluations;
  if (!accepted)
  {
    moving.moveTo(start);
  }
  return accepted;
}

} // namespace

Point2 ControlPointStar::controlPoint() const
{
  return this->triangles[0][3 + this->slots[0]];
}

void ControlPointStar::setControlPoint(const Point2& p)
{
  requireWellFormedStar(*this, "ControlPointStar::setControlPoint");
  if (!isFinite(p))
  {
    throw InputError("ControlPointStar::setControlPoint: the point is NaN or infinite");
  }
  for (std::size_t t = 0; t < this->triangles.size(); ++t)
  {
    this->triangles[t][3 + this->slots[t]] = p;
  }
}

void requireWellFormedStar(const ControlPointStar& star, const char* where)
{
  const std::string name(where);
  const std::size_t n = star.triangles.size();
  if (n < 1 || n > 2)
  {
    throw InputError(name + ": a star has 1 or 2 triangles, not " + std::to_string(n));
  }
  if (star.slots.size() != n)
  {
    throw InputError(name + ": " + std::to_string(star.slots.size()) + " slots for " +
      std::to_string(n) + " triangles");
  }
  for (std::size_t t = 0; t < n; ++t)
  {
    if (star.slots[t] < 0 || star.slots[t] > 2)
    {
      throw InputError(name + ": slot " + std::to_string(star.slots[t]) + " of triangle " +
        std::to_string(t) + " is not an edge 0..2");
    }
    const QuadraticTriangle& p = star.triangles[t];
    requireFinite(PointList(p.begin(), p.end()), where);
  }
  if (n == 2)
  {
    const QuadraticTriangle& a = star.triangles[0];
    const QuadraticTriangle& b = star.triangles[1];
    const int sa = star.slots[0];
    const int sb = star.slots[1];
    if (a[3 + sa] != b[3 + sb])
    {
      throw InputError(name + ": the two triangles have different control points on the edge");
    }
    if (a[cornerOf(sa, 0)] != b[cornerOf(sb, 1)] || a[cornerOf(sa, 1)] != b[cornerOf(sb, 0)])
    {
      throw InputError(
        name + ": the two triangles do not share the edge in opposite directions");
    }
  }
}

double starQuality(const ControlPointStar& star)
{
  requireWellFormedStar(star, "starQuality");
  const Point2 x = star.controlPoint();
  double quality = kHuge;
  for (const auto& side : incidentSides(star))
  {
    quality = std::min(quality, tauQuality(x, side[0], side[1]));
  }
  return quality;
}

bool insideStarKernel(const ControlPointStar& star)
{
  requireWellFormedStar(star, "insideStarKernel");
  const Point2 x = star.controlPoint();
  for (const auto& side : incidentSides(star))
  {
    if (orient2d(x, side[0], side[1]) != Sign::Positive)
    {
      return false;
    }
  }
  return true;
}

bool starCertifiedValid(const ControlPointStar& star, const SubdivisionOptions& options)
{
  requireWellFormedStar(star, "starCertifiedValid");
  for (const QuadraticTriangle& t : star.triangles)
  {
    if (!isCertifiedValid(t, options))
    {
      return false;
    }
  }
  return true;
}

// A trigger needs the deviation to a few digits (1e-6 of det J's largest coefficient), not
// to 1e-9.
const SubdivisionOptions TriggerSearch{ 1000, 1e-6 };

double triggerDeviation(const QuadraticTriangle& t)
{
  const CurvatureQuality q = curvatureQuality(t, TriggerSearch);
  return q.status.code() == StatusCode::Degenerate ? kHuge : q.deviation;
}

double starCurvatureDeviation(const ControlPointStar& star)
{
  requireWellFormedStar(star, "starCurvatureDeviation");
  double deviation = 0.0;
  for (const QuadraticTriangle& t : star.triangles)
  {
    deviation = std::max(deviation, triggerDeviation(t));
  }
  return deviation;
}

bool triangleNeedsSmoothing(const QuadraticTriangle& t, const SmoothingOptions& options)
{
  requireValidOptions(options, "triangleNeedsSmoothing");
  // triggerDeviation(t) > curvatureThreshold, decided without locating the deviation (a
  // degenerate element's deviation is infinite in both).
  return !isCertifiedValid(t, options.validity) ||
    curvatureDeviationExceeds(t, options.curvatureThreshold, TriggerSearch);
}

bool needsSmoothing(const ControlPointStar& star, const SmoothingOptions& options)
{
  requireWellFormedStar(star, "needsSmoothing");
  requireValidOptions(options, "needsSmoothing");
  for (const QuadraticTriangle& t : star.triangles)
  {
    if (triangleNeedsSmoothing(t, options))
    {
      return true;
    }
  }
  return false;
}

SmoothingResult smoothControlPoint(const ControlPointStar& star, const SmoothingOptions& options)
{
  requireWellFormedStar(star, "smoothControlPoint");
  requireValidOptions(options, "smoothControlPoint");
  SmoothingResult result;
  const Point2 start = star.controlPoint();
  result.position = start;
  result.qualityBefore = result.qualityAfter = starQuality(star);
  result.validBefore = result.validAfter = starCertifiedValid(star, options.validity);
  result.insideKernelBefore = result.insideKernelAfter = insideStarKernel(star);

  const Frame frame = frameOfFixedPoints(star);
  if (!(frame.scale > 0.0) || !std::isfinite(frame.scale))
  {
    result.status = Status::error(StatusCode::Degenerate,
      "smoothControlPoint: all fixed control points of the star coincide");
    return result;
  }
  MovingStar moving(star, frame);
  moving.moveTo(start);
  if (!result.validBefore)
  {
    if (!untangle(moving, start, options, result))
    {
      result.evaluations = result.untangleEvaluations;
      result.status = Status::error(StatusCode::NotConverged,
        "smoothControlPoint: no certified valid position found for the control point after " +
          std::to_string(result.untangleEvaluations) + " evaluations");
      return result;
    }
    result.untangled = true;
  }
  result.phase = SmoothingPhase::Valid;
  if (options.improve && improve(moving, options, result))
  {
    result.phase = SmoothingPhase::Improved;
  }
  result.evaluations = result.untangleEvaluations + result.improveEvaluations;
  result.position = moving.position();
  result.moved = result.position != start;
  result.qualityAfter = starQuality(moving.star());
  result.validAfter = starCertifiedValid(moving.star(), options.validity);
  result.insideKernelAfter = insideStarKernel(moving.star());
  return result;
}

ControlPointStar edgeStar(const CurvedMesh& mesh, EdgeId e)
{
  const MeshEdge& edge = mesh.edge(e);
  if (edge.boundary.isTagged())
  {
    throw InputError("edgeStar: edge " + std::to_string(e) +
      " is a tagged boundary edge; its control point is a B-spline de Boor point");
  }
  if (edge.triangles[0] == NoId || edge.triangles[1] == NoId)
  {
    throw InputError("edgeStar: edge " + std::to_string(e) +
      " lies on the domain's boundary; its control point never moves");
  }
  ControlPointStar star;
  for (const TriangleId t : edge.triangles)
  {
    star.triangles.push_back(mesh.bezierTriangle(t));
    star.slots.push_back(mesh.edgeSlot(t, e));
  }
  requireWellFormedStar(star, "edgeStar");
  return star;
}

SmoothingResult smoothEdge(CurvedMesh& mesh, EdgeId e, const SmoothingOptions& options)
{
  SmoothingOptions meshOptions = options;
  meshOptions.validity = mesh.validityOptions();
  SmoothingResult result = smoothControlPoint(edgeStar(mesh, e), meshOptions);
  if (!result.moved)
  {
    return result;
  }
  const MoveResult move = mesh.moveEdgeControlPoint(e, result.position);
  if (!move.done())
  {
    result.status = move.status;
    result.position = mesh.controlPoint(e);
    result.moved = false;
    result.phase = result.validBefore ? SmoothingPhase::Valid : SmoothingPhase::Tangled;
    result.untangled = false;
    result.qualityAfter = result.qualityBefore;
    result.validAfter = result.validBefore;
    result.insideKernelAfter = result.insideKernelBefore;
  }
  return result;
}

bool edgeNeedsSmoothing(const CurvedMesh& mesh, EdgeId e, const SmoothingOptions& options)
{
  SmoothingOptions meshOptions = options;
  meshOptions.validity = mesh.validityOptions();
  return needsSmoothing(edgeStar(mesh, e), meshOptions);
}

} // namespace bezmesh
