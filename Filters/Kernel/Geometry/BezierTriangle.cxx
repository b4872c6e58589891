// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/BezierTriangle.h"

#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace bezmesh
{
namespace
{

// VTK edge e joins corners kEdgeStart[e] and kEdgeEnd[e]; its mid-edge point is 3 + e.
constexpr int kEdgeStart[3] = { 0, 1, 2 };
constexpr int kEdgeEnd[3] = { 1, 2, 0 };

// Lexicographic b_{ijk} position p holds VTK point kVTKOfLexicographic[p]:
// b200 = corner 0, b110 = edge (0,1), b101 = edge (2,0), b020 = corner 1, b011 = edge (1,2),
// b002 = corner 2.
constexpr int kVTKOfLexicographic[6] = { 0, 3, 5, 1, 4, 2 };

void requireFinite(const QuadraticTriangle& points, const char* where)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!isFinite(points[i]))
    {
      throw InputError(std::string(where) + ": point " + std::to_string(i) +
        " has a NaN or infinite coordinate");
    }
  }
}

double triangleSignedArea(const Point2& a, const Point2& b, const Point2& c)
{
  return 0.5 * cross(b - a, c - a);
}

// True when every control point lies on one line (or all coincide): the patch then maps
// into that line and its Jacobian vanishes identically.
bool allCollinear(const std::vector<Point2>& points)
{
  const Point2& first = points.front();
  auto distinct = std::find_if(
    points.begin(), points.end(), [&first](const Point2& q) { return q != first; });
  if (distinct == points.end())
  {
    return true;
  }
  return std::all_of(points.begin(), points.end(),
    [&](const Point2& q) { return orient2d(first, *distinct, q) == Sign::Zero; });
}

double largestCoordinate(const std::vector<Point2>& points, const Point2& p)
{
  double largest = p.cwiseAbs().maxCoeff();
  for (const Point2& q : points)
  {
    largest = std::max(largest, q.cwiseAbs().maxCoeff());
  }
  return largest;
}

struct NewtonRun
{
  bool converged = false;
  double u = 0.0;
  double v = 0.0;
  double residual = std::numeric_limits<double>::infinity();
  int iterations = 0;
};

Point2 residualAt(const BezierTriangle<Point2>& triangle, const Point2& p, double u, double v)
{
  return triangle.evaluate(Barycentric{ u, v, 1.0 - u - v }) - p;
}

// Damped Newton on F(u, v) = B(u, v, 1 - u - v) - p from (u, v): the full step is halved
// until |F| decreases, so the residual never grows and no iterate overflows. Stops on
// a step below `tolerance`, on a residual at rounding level, or when no step helps.
NewtonRun runNewton(const BezierTriangle<Point2>& triangle, const Point2& p, double u, double v,
  double tolerance, double roundingLevel, int maxIterations)
{
  NewtonRun run;
  run.u = u;
  run.v = v;
  Point2 f = residualAt(triangle, p, u, v);
  run.residual = f.norm();
  for (int it = 0; it < maxIterations; ++it)
  {
    if (run.residual <= roundingLevel)
    {
      run.converged = true;
      return run;
    }
    Point2 value, du, dv;
    triangle.evaluateWithDerivatives(Barycentric{ run.u, run.v, 1.0 - run.u - run.v }, value, du, dv);
    const double det = cross(du, dv);
    // Columns closer to parallel than 1e-14 rad: the step would be pure rounding noise.
    if (!(std::abs(det) > 1e-14 * du.norm() * dv.norm()))
    {
      return run;
    }
    // [du dv] (su, sv) = -f by Cramer's rule.
    const double su = cross(dv, f) / det;
    const double sv = cross(f, du) / det;
    if (!std::isfinite(su) || !std::isfinite(sv))
    {
      return run;
    }
    ++run.iterations;
    double scale = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5)
    {
      const double nu = run.u + scale * su;
      const double nv = run.v + scale * sv;
      const Point2 nf = residualAt(triangle, p, nu, nv);
      const double nr = nf.norm();
      if (nr < run.residual || (scale == 1.0 && nr <= roundingLevel))
      {
        run.u = nu;
        run.v = nv;
        f = nf;
        run.residual = nr;
        improved = true;
        break;
      }
    }
    // Only a full Newton step measures the distance to the root.
    if (improved && scale == 1.0 && std::hypot(su, sv) <= tolerance)
    {
      run.converged = true;
      return run;
    }
    if (!improved)
    {
      // At the rounding floor a full step can no longer reduce |F|: converged if the
      // step itself was already below tolerance, stuck otherwise.
      run.converged = std::hypot(su, sv) <= tolerance;
      return run;
    }
  }
  run.converged = run.residual <= roundingLevel;
  return run;
}

} // namespace

QuadraticTriangle bezierFromLagrange(const QuadraticTriangle& nodes)
{
  requireFinite(nodes, "bezierFromLagrange");
  QuadraticTriangle control = nodes;
  for (int e = 0; e < 3; ++e)
  {
    const Point2& a = nodes[kEdgeStart[e]];
    const Point2& b = nodes[kEdgeEnd[e]];
    control[3 + e] = 2.0 * nodes[3 + e] - 0.5 * (a + b);
  }
  return control;
}

QuadraticTriangle lagrangeFromBezier(const QuadraticTriangle& controlPoints)
{
  requireFinite(controlPoints, "lagrangeFromBezier");
  QuadraticTriangle nodes = controlPoints;
  for (int e = 0; e < 3; ++e)
  {
    const Point2& a = controlPoints[kEdgeStart[e]];
    const Point2& b = controlPoints[kEdgeEnd[e]];
    // Written symmetric in a and b, so the two triangles sharing an edge compute the
    // bit-identical mid-edge node whichever way round they traverse it.
    nodes[3 + e] = 0.25 * (a + b) + 0.5 * controlPoints[3 + e];
  }
  return nodes;
}

BezierTriangle<Point2> toBezierTriangle(const QuadraticTriangle& controlPoints)
{
  requireFinite(controlPoints, "toBezierTriangle");
  std::vector<Point2> points(6);
  for (int p = 0; p < 6; ++p)
  {
    points[p] = controlPoints[kVTKOfLexicographic[p]];
  }
  return BezierTriangle<Point2>(2, std::move(points));
}

QuadraticTriangle toQuadraticTriangle(const BezierTriangle<Point2>& triangle)
{
  if (triangle.degree() != 2)
  {
    throw InputError("toQuadraticTriangle: degree " + std::to_string(triangle.degree()) +
      " is not 2");
  }
  QuadraticTriangle controlPoints;
  for (int p = 0; p < 6; ++p)
  {
    controlPoints[kVTKOfLexicographic[p]] = triangle.controlPoints()[p];
  }
  return controlPoints;
}

double signedArea(const QuadraticTriangle& controlPoints)
{
  requireFinite(controlPoints, "signedArea");
  const QuadraticTriangle& c = controlPoints;
  // A quadratic arc and its chord bound 2/3 of the triangle (start, control, end).
  double area = triangleSignedArea(c[0], c[1], c[2]);
  for (int e = 0; e < 3; ++e)
  {
    area += (2.0 / 3.0) * triangleSignedArea(c[kEdgeStart[e]], c[3 + e], c[kEdgeEnd[e]]);
  }
  return area;
}

InversionResult invert(
  const BezierTriangle<Point2>& triangle, const Point2& p, double tolerance, int maxIterations)
{
  if (!isFinite(p))
  {
    throw InputError("invert: the point has a NaN or infinite coordinate");
  }
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
  {
    throw InputError("invert: tolerance must be positive and finite");
  }
  if (maxIterations < 1)
  {
    throw InputError("invert: maxIterations must be at least 1");
  }

  InversionResult result;
  const double third = 1.0 / 3.0;
  result.coords = Barycentric{ third, third, third };
  if (allCollinear(triangle.controlPoints()))
  {
    result.residual = residualAt(triangle, p, third, third).norm();
    result.status = Status::error(
      StatusCode::Degenerate, "invert: the control points are collinear (zero Jacobian)");
    return result;
  }

  // Rounding error of one evaluation is a few ulps of the largest coordinate involved.
  const double roundingLevel =
    8.0 * std::numeric_limits<double>::epsilon() * largestCoordinate(triangle.controlPoints(), p);

  // Centroid first; then near the corners and at the edge midpoints.
  const double starts[7][2] = { { third, third }, { 0.8, 0.1 }, { 0.1, 0.8 }, { 0.1, 0.1 },
    { 0.5, 0.5 }, { 0.0, 0.5 }, { 0.5, 0.0 } };
  // Outside the reference triangle the polynomial map may fold over, so p can have extra
  // preimages there: a root inside (up to rounding) is preferred; the first root found
  // outside is kept in case no start finds one inside.
  const double insideSlack = 1e-9;
  NewtonRun best;
  int totalIterations = 0;
  for (const auto& start : starts)
  {
    NewtonRun run = runNewton(triangle, p, start[0], start[1], tolerance, roundingLevel,
      maxIterations);
    totalIterations += run.iterations;
    const bool improves =
      !best.converged && (run.converged || run.residual < best.residual);
    if (improves)
    {
      best = run;
    }
    const bool inside = std::min({ run.u, run.v, 1.0 - run.u - run.v }) >= -insideSlack;
    if (run.converged && inside)
    {
      best = run;
      break;
    }
  }

  result.coords = Barycentric{ best.u, best.v, 1.0 - best.u - best.v };
  result.iterations = totalIterations;
  result.residual = residualAt(triangle, p, best.u, best.v).norm();
  if (!best.converged)
  {
    result.status = Status::error(StatusCode::NotConverged,
      "invert: Newton did not converge from any start (residual " +
        std::to_string(result.residual) + ")");
  }
  return result;
}

} // namespace bezmesh
