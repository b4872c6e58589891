// SPDX-License-Identifier: BSD-3-Clause
#include "Predicates/TriangleValidity.h"

#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{

// dB/du and dB/dv as linear Bezier triangles: coefficients of u, v, w (see the header).
struct JacobianFactors
{
  std::array<Point2, 3> A;
  std::array<Point2, 3> B;
};

JacobianFactors jacobianFactors(const QuadraticTriangle& p)
{
  JacobianFactors f;
  f.A = { 2.0 * (p[0] - p[5]), 2.0 * (p[3] - p[4]), 2.0 * (p[5] - p[2]) };
  f.B = { 2.0 * (p[3] - p[5]), 2.0 * (p[1] - p[4]), 2.0 * (p[4] - p[2]) };
  return f;
}

// requireFinite's check and message, without copying the points into a list (this runs
// for every certification).
void requireFiniteControlPoints(const QuadraticTriangle& controlPoints, const char* where)
{
  for (std::size_t i = 0; i < controlPoints.size(); ++i)
  {
    if (!isFinite(controlPoints[i]))
    {
      throw InputError(std::string(where) + ": point " + std::to_string(i) +
        " has a NaN or infinite coordinate");
    }
  }
}

void requireValidOptions(const SubdivisionOptions& options, const char* where)
{
  if (options.maxSubTriangles < 1)
  {
    throw InputError(std::string(where) + ": maxSubTriangles must be >= 1, got " +
      std::to_string(options.maxSubTriangles));
  }
  if (!std::isfinite(options.relativeTolerance) || options.relativeTolerance < 0.0)
  {
    throw InputError(std::string(where) + ": relativeTolerance must be finite and >= 0");
  }
}

template <typename Coefficients>
void requireFiniteCoefficients(const Coefficients& coefficients, const char* where)
{
  for (double c : coefficients)
  {
    if (!std::isfinite(c))
    {
      throw InputError(std::string(where) + ": a coefficient is NaN or infinite");
    }
  }
}

template <typename Coefficients>
double largestMagnitude(const Coefficients& coefficients)
{
  double largest = 0.0;
  for (double c : coefficients)
  {
    largest = std::max(largest, std::abs(c));
  }
  return largest;
}

Barycentric midpoint(const Barycentric& a, const Barycentric& b)
{
  return { 0.5 * (a.u + b.u), 0.5 * (a.v + b.v), 0.5 * (a.w + b.w) };
}

Barycentric centroid(const std::array<Barycentric, 3>& c)
{
  return { (c[0].u + c[1].u + c[2].u) / 3.0, (c[0].v + c[1].v + c[2].v) / 3.0,
    (c[0].w + c[1].w + c[2].w) / 3.0 };
}

using Corners = std::array<Barycentric, 3>;

// Corners of the children, in the order and orientation of BezierTriangle::subdivideFour:
// the child at corner k keeps corner k and puts the midpoints of the edges from corner k
// at its other two corners; the middle child has corners m12, m20, m01.
std::array<Corners, 4> childCorners(const Corners& c)
{
  const Barycentric m01 = midpoint(c[0], c[1]);
  const Barycentric m12 = midpoint(c[1], c[2]);
  const Barycentric m20 = midpoint(c[2], c[0]);
  return { { { c[0], m01, m20 }, { m01, c[1], m12 }, { m20, m12, c[2] }, { m12, m20, m01 } } };
}

// How far a floating-point value of the search may be from the exact value it stands for:
// atRoot for the root's coefficients and an attained value computed from them, plus
// perLevel for each midpoint subdivision, plus an allowance for underflow. Each sub-triangle
// is judged against the margin of its own depth.
struct RoundingModel
{
  double atRoot = 0.0;
  double perLevel = 0.0;

  double margin(int depth) const
  {
    if (this->atRoot == 0.0 && this->perLevel == 0.0)
    {
      return 0.0;
    }
    // Below the normal range every rounding may add half the smallest subnormal; the
    // search makes fewer than 32 roundings at the root and 4 per level. The allowance
    // counts each as the smallest normal number instead, which keeps subnormal operands
    // (slow on common hardware) out of the margin's arithmetic.
    const double underflow = (32.0 + 4.0 * depth) * std::numeric_limits<double>::min();
    return this->atRoot + this->perLevel * depth + underflow;
  }
};

struct SubTriangle
{
  BezierTriangle<double> Patch;
  Corners Where;   // its corners in the root's barycentric coordinates
  double Lowest;   // its smallest coefficient less the margin of its depth: a lower bound
  int Depth;
};

struct LowestOnTop
{
  bool operator()(const SubTriangle& a, const SubTriangle& b) const
  {
    return a.Lowest > b.Lowest;
  }
};

// Worst-first refinement of the minimum of a scalar Bezier triangle. The lower bound is
// the smallest over the unrefined sub-triangles of their smallest coefficient (convex hull
// property) less their margin, the upper bound the smallest value seen at a sub-triangle
// corner or centroid plus its margin. With a zero RoundingModel the bounds are those of
// the floating-point values themselves.
class WorstFirstSearch
{
public:
  WorstFirstSearch(const BezierTriangle<double>& f, const RoundingModel& rounding)
    : Rounding(rounding)
  {
    const Corners root = { { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } } };
    this->push(f, root, 0);
    this->Examined = 1;
  }

  double lowerBound() const { return this->Queue.top().Lowest; }
  double upperBound() const { return this->BestValue; }
  const Barycentric& bestCoords() const { return this->BestCoords; }
  int deepest() const { return this->Deepest; }
  int subdivisions() const { return this->Subdivisions; }
  int examined() const { return this->Examined; }
  bool canRefine(int budget) const { return this->Examined + 4 <= budget; }

  void refineWorst()
  {
    const SubTriangle worst = this->Queue.top();
    this->Queue.pop();
    const std::array<BezierTriangle<double>, 4> children = worst.Patch.subdivideFour();
    const std::array<Corners, 4> where = childCorners(worst.Where);
    for (int k = 0; k < 4; ++k)
    {
      this->push(children[k], where[k], worst.Depth + 1);
    }
    ++this->Subdivisions;
    this->Examined += 4;
  }

private:
  static double lowestCoefficient(const BezierTriangle<double>& f)
  {
    const std::vector<double>& c = f.controlPoints();
    return *std::min_element(c.begin(), c.end());
  }

  void push(const BezierTriangle<double>& patch, const Corners& where, int depth)
  {
    const double margin = this->Rounding.margin(depth);
    const int n = patch.degree();
    this->recordAttained(patch.at(n, 0) + margin, where[0]);
    this->recordAttained(patch.at(0, n) + margin, where[1]);
    this->recordAttained(patch.at(0, 0) + margin, where[2]);
    const double third = 1.0 / 3.0;
    this->recordAttained(
      patch.evaluate(Barycentric{ third, third, third }) + margin, centroid(where));
    this->Deepest = std::max(this->Deepest, depth);
    this->Queue.push(SubTriangle{ patch, where, lowestCoefficient(patch) - margin, depth });
  }

  void recordAttained(double value, const Barycentric& where)
  {
    if (value < this->BestValue)
    {
      this->BestValue = value;
      this->BestCoords = where;
    }
  }

  RoundingModel Rounding;
  std::priority_queue<SubTriangle, std::vector<SubTriangle>, LowestOnTop> Queue;
  double BestValue = std::numeric_limits<double>::infinity();
  Barycentric BestCoords;
  int Deepest = 0;
  int Subdivisions = 0;
  int Examined = 0;
};

BezierTriangle<double> negated(const BezierTriangle<double>& f)
{
  std::vector<double> c = f.controlPoints();
  for (double& x : c)
  {
    x = -x;
  }
  return BezierTriangle<double>(f.degree(), std::move(c));
}

// S = max over l, m of |A_l| |B_m|, the scale of det J's rounding errors.
double jacobianErrorScale(const JacobianFactors& f)
{
  double scale = 0.0;
  for (const Point2& a : f.A)
  {
    for (const Point2& b : f.B)
    {
      scale = std::max(scale, a.norm() * b.norm());
    }
  }
  return scale;
}

// The rounding of det J's values in the search, u = DBL_EPSILON / 2 the unit roundoff.
// Root: A_l and B_m are rounded differences (relative error u each coordinate), a cross
// product adds three roundings, so |C_lm error| <= 4u |A_l| |B_m| (1 + O(u)); the edge
// coefficients add one rounding of the sum: at most 5u S. Centroid value: the weights
// (1/3 rounded, squared) are off by 3u, the products and the five sums add 6 roundings,
// and (t, t, t) with t = fl(1/3) is the centroid scaled by (3t)^2 = 1 + 2u: at most
// 11u times the largest coefficient, itself <= S (1 + 5u). Each midpoint subdivision: two
// de Casteljau levels with weights 0, 1/2 and 1, one rounding each, of convex
// combinations bounded by S (1 + O(u)): at most 2u S. Total at depth d: (16 + 2d) u S
// (1 + O(u)); the margin doubles the per-level term and rounds the root term up.
RoundingModel jacobianRounding(const JacobianFactors& f)
{
  const double epsilon = std::numeric_limits<double>::epsilon(); // 2u
  const double scale = jacobianErrorScale(f);
  return RoundingModel{ 12.0 * epsilon * scale, 2.0 * epsilon * scale };
}

double twiceSignedArea(const Point2& a, const Point2& b, const Point2& c)
{
  return cross(b - a, c - a);
}

// Interior angle at `at` between the edges to p and q; 0 when an edge has zero length.
double angleAt(const Point2& at, const Point2& p, const Point2& q)
{
  const Point2 e1 = p - at;
  const Point2 e2 = q - at;
  if (e1.squaredNorm() == 0.0 || e2.squaredNorm() == 0.0)
  {
    return 0.0;
  }
  return std::atan2(std::abs(cross(e1, e2)), e1.dot(e2));
}

// det J's six Bezier coefficients, in BezierTriangle<double>'s order for degree 2.
std::array<double, 6> jacobianCoefficients(const JacobianFactors& f)
{
  const auto C = [&f](int l, int m) { return cross(f.A[l], f.B[m]); };
  std::array<double, 6> d{};
  d[BezierTriangle<double>::index(2, 2, 0)] = C(0, 0);
  d[BezierTriangle<double>::index(2, 0, 2)] = C(1, 1);
  d[BezierTriangle<double>::index(2, 0, 0)] = C(2, 2);
  d[BezierTriangle<double>::index(2, 1, 1)] = 0.5 * (C(0, 1) + C(1, 0));
  d[BezierTriangle<double>::index(2, 0, 1)] = 0.5 * (C(1, 2) + C(2, 1));
  d[BezierTriangle<double>::index(2, 1, 0)] = 0.5 * (C(0, 2) + C(2, 0));
  return d;
}

// The exact signs of det J at the three corners: those of the control net's corner
// triangles.
std::array<Sign, 3> cornerSigns(const QuadraticTriangle& p)
{
  return { orient2d(p[0], p[3], p[5]), orient2d(p[3], p[1], p[4]), orient2d(p[5], p[4], p[2]) };
}
} // namespace

BezierTriangle<double> jacobianDeterminant(const QuadraticTriangle& controlPoints)
{
  requireFiniteControlPoints(controlPoints, "jacobianDeterminant");
  const std::array<double, 6> d = jacobianCoefficients(jacobianFactors(controlPoints));
  if (!std::all_of(d.begin(), d.end(), [](double c) { return std::isfinite(c); }))
  {
    throw InputError("jacobianDeterminant: det J overflows (coordinates too far apart for "
                     "double precision)");
  }
  return BezierTriangle<double>(2, std::vector<double>(d.begin(), d.end()));
}

CoefficientBounds coefficientBounds(const BezierTriangle<double>& f)
{
  const std::vector<double>& c = f.controlPoints();
  const auto range = std::minmax_element(c.begin(), c.end());
  return { *range.first, *range.second };
}

ExtremumBounds boundMinimum(const BezierTriangle<double>& f, const SubdivisionOptions& options)
{
  requireValidOptions(options, "boundMinimum");
  requireFiniteCoefficients(f.controlPoints(), "boundMinimum");
  const double tolerance = options.relativeTolerance * largestMagnitude(f.controlPoints());
  WorstFirstSearch search(f, RoundingModel{});
  while (search.upperBound() - search.lowerBound() > tolerance &&
    search.canRefine(options.maxSubTriangles))
  {
    search.refineWorst();
  }
  ExtremumBounds result;
  result.lower = search.lowerBound();
  result.upper = search.upperBound();
  result.coords = search.bestCoords();
  result.subdivisions = search.subdivisions();
  result.subTrianglesExamined = search.examined();
  if (result.upper - result.lower > tolerance)
  {
    result.status = Status::error(StatusCode::BudgetExhausted,
      "boundMinimum: " + std::to_string(options.maxSubTriangles) +
        " sub-triangles did not bring the bounds within the tolerance");
  }
  return result;
}

ExtremumBounds boundMaximum(const BezierTriangle<double>& f, const SubdivisionOptions& options)
{
  requireValidOptions(options, "boundMaximum");
  requireFiniteCoefficients(f.controlPoints(), "boundMaximum");
  ExtremumBounds result = boundMinimum(negated(f), options);
  const double lower = -result.upper;
  result.upper = -result.lower;
  result.lower = lower;
  return result;
}

namespace
{
// certifyValidity's first test, on the element itself: when det J's lowest coefficient
// less the rounding margin of depth 0 is positive, the three corners are positive and no
// tolerance asks for more, the certificate is Valid with that difference as its lower
// bound. That bound, or nothing when the test does not decide.
std::optional<double> lowerBoundWhenValidAtDepthZero(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options)
{
  if (options.relativeTolerance != 0.0)
  {
    return std::nullopt;
  }
  const JacobianFactors f = jacobianFactors(controlPoints);
  const std::array<double, 6> coefficients = jacobianCoefficients(f);
  bool finite = true;
  for (const double c : coefficients)
  {
    finite = finite && std::isfinite(c);
  }
  const double lower = *std::min_element(coefficients.begin(), coefficients.end()) -
    jacobianRounding(f).margin(0);
  const std::array<Sign, 3> corners = cornerSigns(controlPoints);
  if (finite && lower > 0.0 &&
    std::all_of(corners.begin(), corners.end(), [](Sign s) { return s == Sign::Positive; }))
  {
    return lower;
  }
  return std::nullopt;
}
} // namespace

bool isCertifiedValid(const QuadraticTriangle& controlPoints, const SubdivisionOptions& options)
{
  requireFiniteControlPoints(controlPoints, "isCertifiedValid");
  requireValidOptions(options, "isCertifiedValid");
  return lowerBoundWhenValidAtDepthZero(controlPoints, options).has_value() ||
    certifyValidity(controlPoints, options).validity == Validity::Valid;
}

ValidityBound certifiedLowerBound(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options)
{
  requireFiniteControlPoints(controlPoints, "certifiedLowerBound");
  requireValidOptions(options, "certifiedLowerBound");
  if (const std::optional<double> lowest = lowerBoundWhenValidAtDepthZero(controlPoints, options))
  {
    return { Validity::Valid, *lowest };
  }
  const ValidityCertificate certificate = certifyValidity(controlPoints, options);
  return { certificate.validity, certificate.lowerBound };
}

ValidityCertificate certifyValidity(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options)
{
  requireFiniteControlPoints(controlPoints, "certifyValidity");
  requireValidOptions(options, "certifyValidity");
  const QuadraticTriangle& p = controlPoints;
  const BezierTriangle<double> detJ = jacobianDeterminant(p);
  const RoundingModel rounding = jacobianRounding(jacobianFactors(p));
  const double tolerance = options.relativeTolerance * largestMagnitude(detJ.controlPoints());

  // The corner values have the exact sign of their control-net corner triangles, so a
  // corner where det J is zero (or negative) is found exactly, whatever the rounding.
  const std::array<Sign, 3> corners = cornerSigns(p);
  int badCorner = -1;
  for (int k = 0; k < 3 && badCorner < 0; ++k)
  {
    if (corners[k] != Sign::Positive)
    {
      badCorner = k;
    }
  }

  // The search's bounds hold for the exact det J: each sub-triangle carries the margin of
  // its own depth.
  WorstFirstSearch search(detJ, rounding);
  bool valid = false;
  bool invalid = false;
  while (true)
  {
    const double lower = search.lowerBound();
    const double upper = search.upperBound();
    valid = badCorner < 0 && lower > 0.0;
    invalid = badCorner >= 0 || upper <= 0.0;
    const bool located = options.relativeTolerance == 0.0 || upper - lower <= tolerance;
    if (((valid || invalid) && located) || !search.canRefine(options.maxSubTriangles))
    {
      break;
    }
    search.refineWorst();
  }

  ValidityCertificate result;
  result.validity = valid ? Validity::Valid : (invalid ? Validity::Invalid : Validity::Undecided);
  if (result.validity == Validity::Undecided)
  {
    result.status = Status::error(StatusCode::BudgetExhausted,
      "certifyValidity: the sign of det J is undecided after " +
        std::to_string(search.examined()) + " sub-triangles");
  }
  result.lowerBound = search.lowerBound();
  result.upperBound = search.upperBound();
  result.minimumCoords = search.bestCoords();
  if (badCorner >= 0 && result.upperBound > 0.0)
  {
    // The corner's exact sign is not positive though its margin left the bound above
    // zero: report the exact witness instead.
    const Barycentric corner[3] = { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } };
    result.minimumCoords = corner[badCorner];
    result.upperBound = 0.0;
  }
  result.minimumPoint = toBezierTriangle(p).evaluate(result.minimumCoords);
  result.subdivisions = search.subdivisions();
  result.subTrianglesExamined = search.examined();
  result.roundingMargin = rounding.margin(search.deepest());
  return result;
}

CurvatureQuality curvatureQuality(
  const QuadraticTriangle& controlPoints, const SubdivisionOptions& options)
{
  requireFiniteControlPoints(controlPoints, "curvatureQuality");
  requireValidOptions(options, "curvatureQuality");
  CurvatureQuality result;
  result.area = signedArea(controlPoints);
  if (!(result.area > 0.0))
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    result.status = Status::error(StatusCode::Degenerate,
      "curvatureQuality: the curved triangle's signed area is not positive");
    result.minRatioLower = result.minRatioUpper = nan;
    result.maxRatioLower = result.maxRatioUpper = nan;
    result.deviation = std::numeric_limits<double>::infinity();
    return result;
  }
  const BezierTriangle<double> detJ = jacobianDeterminant(controlPoints);
  const ExtremumBounds lowest = boundMinimum(detJ, options);
  const ExtremumBounds highest = boundMaximum(detJ, options);
  const double twiceArea = 2.0 * result.area;
  result.minRatioLower = lowest.lower / twiceArea;
  result.minRatioUpper = lowest.upper / twiceArea;
  result.maxRatioLower = highest.lower / twiceArea;
  result.maxRatioUpper = highest.upper / twiceArea;
  result.deviation = std::max(1.0 - result.minRatioLower, result.maxRatioUpper - 1.0);
  if (!lowest.status.isOk() || !highest.status.isOk())
  {
    result.status = Status::error(StatusCode::BudgetExhausted,
      "curvatureQuality: the bounds on det J / (2 A) did not reach the tolerance");
  }
  return result;
}

namespace
{
// The bounds on the minimum of sign f (f quadratic, its coefficients in controlPoints()
// order; sign = 1 or -1, an exact negation) that WorstFirstSearch starts from without a
// rounding allowance: the lowest coefficient, and the lowest of the values at the corners
// and the centroid.
std::pair<double, double> unrefinedBounds(const std::array<double, 6>& f, double sign)
{
  double lowest = std::numeric_limits<double>::infinity();
  for (const double c : f)
  {
    lowest = std::min(lowest, sign * c);
  }
  using Quadratic = BezierTriangle<double>;
  const double third = 1.0 / 3.0;
  const double attained = std::min({ sign * f[Quadratic::index(2, 2, 0)],
    sign * f[Quadratic::index(2, 0, 2)], sign * f[Quadratic::index(2, 0, 0)],
    sign * Quadratic::evaluateQuadratic(f.data(), Barycentric{ third, third, third }) });
  return { lowest, attained };
}

// boundMinimum's search on sign f, stopped early once decided(lower, upper) holds: its
// bounds then. Most elements are decided before any refinement, so the search (which
// allocates) is built only when they are not.
template <typename Decided>
std::pair<double, double> searchMinimumUntil(const std::array<double, 6>& coefficients,
  double sign, const SubdivisionOptions& options, Decided decided)
{
  const double tolerance = options.relativeTolerance * largestMagnitude(coefficients);
  const std::pair<double, double> unrefined = unrefinedBounds(coefficients, sign);
  if (decided(unrefined.first, unrefined.second) ||
    !(unrefined.second - unrefined.first > tolerance))
  {
    return unrefined;
  }
  const BezierTriangle<double> f(2, std::vector<double>(coefficients.begin(), coefficients.end()));
  WorstFirstSearch search(sign > 0.0 ? f : negated(f), RoundingModel{});
  while (!decided(search.lowerBound(), search.upperBound()) &&
    search.upperBound() - search.lowerBound() > tolerance &&
    search.canRefine(options.maxSubTriangles))
  {
    search.refineWorst();
  }
  return { search.lowerBound(), search.upperBound() };
}
} // namespace

bool curvatureDeviationExceeds(
  const QuadraticTriangle& controlPoints, double threshold, const SubdivisionOptions& options)
{
  requireFiniteControlPoints(controlPoints, "curvatureDeviationExceeds");
  requireValidOptions(options, "curvatureDeviationExceeds");
  const double area = signedArea(controlPoints);
  if (!(area > 0.0))
  {
    return std::numeric_limits<double>::infinity() > threshold; // curvatureQuality's deviation
  }
  const std::array<double, 6> detJ = jacobianCoefficients(jacobianFactors(controlPoints));
  requireFiniteCoefficients(detJ, "curvatureDeviationExceeds");
  const double twiceArea = 2.0 * area;
  // The deviation is max(1 - L / 2A, U / 2A - 1), L the minimum search's final lower bound
  // and U the maximum's final upper bound. Lower bounds only rise and upper bounds only
  // fall as a search refines, and L <= the minimum search's current upper bound, so the
  // current bounds settle each half before the search ends.
  const std::pair<double, double> lowest = searchMinimumUntil(detJ, 1.0, options,
    [&](double lower, double upper)
    { return 1.0 - lower / twiceArea <= threshold || 1.0 - upper / twiceArea > threshold; });
  if (1.0 - lowest.first / twiceArea > threshold)
  {
    return true;
  }
  // The maximum of det J is minus the minimum of -det J (boundMaximum's way).
  const std::pair<double, double> highest = searchMinimumUntil(detJ, -1.0, options,
    [&](double lower, double upper)
    { return -lower / twiceArea - 1.0 <= threshold || -upper / twiceArea - 1.0 > threshold; });
  return -highest.first / twiceArea - 1.0 > threshold;
}

double tauQuality(const Point2& a, const Point2& b, const Point2& c)
{
  requireFinite({ a, b, c }, "tauQuality");
  const double sumOfSquares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  if (sumOfSquares == 0.0)
  {
    return 0.0;
  }
  // 4 sqrt(3) A with A = twiceSignedArea / 2.
  return 2.0 * std::sqrt(3.0) * twiceSignedArea(a, b, c) / sumOfSquares;
}

double logicalTau(const QuadraticTriangle& controlPoints)
{
  requireFiniteControlPoints(controlPoints, "logicalTau");
  return tauQuality(controlPoints[0], controlPoints[1], controlPoints[2]);
}

double controlNetTau(const QuadraticTriangle& controlPoints)
{
  requireFiniteControlPoints(controlPoints, "controlNetTau");
  const QuadraticTriangle& p = controlPoints;
  return std::min({ tauQuality(p[0], p[3], p[5]), tauQuality(p[3], p[1], p[4]),
    tauQuality(p[5], p[4], p[2]), tauQuality(p[3], p[4], p[5]) });
}

double logicalMinAngle(const QuadraticTriangle& controlPoints)
{
  requireFiniteControlPoints(controlPoints, "logicalMinAngle");
  const Point2& a = controlPoints[0];
  const Point2& b = controlPoints[1];
  const Point2& c = controlPoints[2];
  return std::min({ angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b) });
}

} // namespace bezmesh
