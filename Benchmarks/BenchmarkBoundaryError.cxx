// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkBoundaryError: triangles needed for equal boundary error, our curved
// mesh against a linear Delaunay-refined mesh of the same outline, at eps / size = 1e-3 and
// 1e-4 (size: the object's diameter).
//
// Shapes (true outlines): the Evans-Fung red-blood-cell cross-section
// (EvansFung::outlinePoint, diameter 2 R0 = 7.82 um) and the unit circle (diameter 2).
//
// Curved: the smallest number N of de Boor points whose B-spline meets eps (redBloodCell
//   with controlPoints = N, equal-error knots, and its maxError, the larger of the
//   sample-to-curve and curve-to-outline distances; circleSpline with circleMaxRadialError,
//   the exact radial error), triangulated by `triangulate` (min angle 0.45 rad, no size
//   bound) twice: with the default boundary turn bound (0.25 rad between a piece's chord and
//   its end tangents) and with the loosest it accepts (pi/4). The turn bound is a shape
//   bound on curved elements, not an accuracy bound: both meshes have the same boundary
//   error and angle bound and every element certified valid, so the fewer triangles, at
//   pi/4, are the count needed. The triangulator splits pieces further (turn above the
//   bound, encroachment) by knot insertion, which leaves the curve and so the error
//   unchanged.
// Linear: a polygon inscribed in the true outline with as few vertices as eps allows: from
//   the rim (phi = 0) each side is as long as it can be with the outline's distance to it
//   at most eps (bisection on the end parameter), so sides adapt to the curvature and the
//   count is the fewest up to the choice of the start (one vertex at most). Triangulated by
//   the same `triangulate`, the loop being a chain of open straight curves (straightSpline,
//   one per side, corners at the vertices). Sides the refinement splits stay straight, so
//   the linear mesh's boundary error is the polygon's chordal error.
// Counters: curved_triangles (at turn pi/4), linear_triangles,
// triangle_ratio_linear_over_curved, the same at the default turn bound
// (curved_triangles_default_turn, triangle_ratio_at_default_turn), curved_error_over_size
// and linear_error_over_size (achieved), curved_control_points, linear_polygon_vertices,
// the boundary edges and smallest logical angle of each mesh. The time is the three
// triangulations together.
#include "Geometry/BoundaryLoop.h"
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace bezmesh;
constexpr double Pi = 3.14159265358979323846;
// The largest boundary turn bound the triangulator accepts (Refinement.h: the lens
// arguments need the control triangle inside the chord's diametral disk).
constexpr double LoosestBoundaryTurn = 0.25 * Pi;

// --- The shapes -----------------------------------------------------------------------------

// A B-spline fit of a shape with N de Boor points and its distance to the true outline.
struct CurvedFit
{
  std::optional<QuadraticBSpline> spline;
  double error = 0.0;
};

struct Shape
{
  std::string name;
  std::function<Point2(double)> outline; // counter-clockwise, period 2 pi
  double size = 0.0;                     // diameter
  std::function<CurvedFit(int)> fit;
  int fewestControlPoints = 3;           // where the search for N starts
};

Shape redBloodCellShape()
{
  const EvansFung cell;
  Shape shape;
  shape.name = "RedBloodCell";
  shape.outline = [cell](double phi) { return cell.outlinePoint(phi); };
  shape.size = 2.0 * cell.R0;
  shape.fit = [](int controlPoints)
  {
    RedBloodCellOptions options;
    options.controlPoints = controlPoints;
    // As the polygon's sides adapt to the outline, so do the pieces.
    options.knots = RedBloodCellKnots::EqualError;
    const RedBloodCellFit fit = redBloodCell(options);
    return CurvedFit{ fit.spline, fit.maxError };
  };
  shape.fewestControlPoints = 6; // below this the fit cannot follow the dimple
  return shape;
}

Shape circleShape()
{
  Shape shape;
  shape.name = "Circle";
  shape.outline = [](double phi) { return Point2(std::cos(phi), std::sin(phi)); };
  shape.size = 2.0;
  shape.fit = [](int controlPoints)
  {
    return CurvedFit{ circleSpline(Point2::Zero(), 1.0, controlPoints),
      circleMaxRadialError(1.0, controlPoints) };
  };
  return shape;
}

// --- Curved -------------------------------------------------------------------------------

struct CurvedChoice
{
  QuadraticBSpline spline;
  int controlPoints = 0;
  double error = 0.0;
};

// The smallest N whose fit meets eps, by a scan upward (the fit error need not fall
// monotonically with N, so no bisection).
CurvedChoice fewestControlPoints(const Shape& shape, double eps)
{
  for (int n = shape.fewestControlPoints; n <= 1000; ++n)
  {
    const CurvedFit fit = shape.fit(n);
    if (fit.spline && fit.error <= eps)
    {
      return CurvedChoice{ *fit.spline, n, fit.error };
    }
  }
  throw std::runtime_error(shape.name + ": no fit up to 1000 de Boor points meets eps");
}

// --- Linear -------------------------------------------------------------------------------

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b)
{
  const Point2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Largest distance from the outline over [phiA, phiB] to the chord between its ends: the
// best of 32 samples, refined by golden-section search around it (the distance is smooth
// and, at eps-sized chords, has one hump per convex or concave stretch).
double chordDeviation(const Shape& shape, double phiA, double phiB)
{
  const Point2 a = shape.outline(phiA);
  const Point2 b = shape.outline(phiB);
  auto deviation = [&](double phi) { return distanceToSegment(shape.outline(phi), a, b); };
  const int samples = 32;
  const double step = (phiB - phiA) / samples;
  int best = 0;
  for (int k = 1; k < samples; ++k)
  {
    if (deviation(phiA + k * step) > deviation(phiA + best * step))
    {
      best = k;
    }
  }
  double lo = phiA + std::max(0, best - 1) * step;
  double hi = phiA + std::min(samples, best + 1) * step;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int round = 0; round < 60; ++round)
  {
    const double x1 = hi - golden * (hi - lo);
    const double x2 = lo + golden * (hi - lo);
    if (deviation(x1) < deviation(x2))
    {
      lo = x1;
    }
    else
    {
      hi = x2;
    }
  }
  return std::max(deviation(0.5 * (lo + hi)), deviation(phiA + best * step));
}

// The farthest end phiB in (phiA, limit] whose chord from phiA deviates at most eps, by
// bisection (the deviation grows with the chord).
double farthestSideEnd(const Shape& shape, double phiA, double limit, double eps)
{
  if (chordDeviation(shape, phiA, limit) <= eps)
  {
    return limit;
  }
  double good = phiA;
  double bad = limit;
  for (int round = 0; round < 60 && bad - good > 1e-15 * (1.0 + limit); ++round)
  {
    const double mid = 0.5 * (good + bad);
    if (chordDeviation(shape, phiA, mid) <= eps)
    {
      good = mid;
    }
    else
    {
      bad = mid;
    }
  }
  if (good <= phiA)
  {
    throw std::runtime_error(shape.name + ": no polygon side meets eps");
  }
  return good;
}

struct Polygon
{
  PointList vertices;
  double error = 0.0; // largest chordal deviation over the sides
};

Polygon fewestSidesPolygon(const Shape& shape, double eps)
{
  Polygon polygon;
  double phi = 0.0;
  while (phi < 2.0 * Pi)
  {
    const double next = farthestSideEnd(shape, phi, 2.0 * Pi, eps);
    polygon.vertices.push_back(shape.outline(phi));
    polygon.error = std::max(polygon.error, chordDeviation(shape, phi, next));
    phi = next;
  }
  return polygon;
}

// The polygon as a chain of open straight curves, one per side: consecutive sides share
// their corner bit for bit (straightSpline's ends are its end points exactly).
BoundaryLoop polygonLoop(const PointList& vertices)
{
  BoundaryLoop loop;
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    loop.curves.push_back(straightSpline(vertices[k], vertices[(k + 1) % vertices.size()], 1));
  }
  return loop;
}

// --- The benchmark ------------------------------------------------------------------------

TriangulationResult triangulateOrThrow(const BoundaryLoop& loop, const char* what,
  double maxBoundaryTurn = RefinementSettings().maxBoundaryTurn)
{
  TriangulationSettings settings;
  settings.refinement.maxBoundaryTurn = maxBoundaryTurn;
  TriangulationResult result = triangulate(Boundary{ loop }, settings);
  if (!result.status.isOk())
  {
    throw std::runtime_error(std::string(what) + " triangulation: " + result.status.message());
  }
  return result;
}

void trianglesForEqualError(benchmark::State& state, const Shape& shape, double relativeEps)
{
  try
  {
    const double eps = relativeEps * shape.size;
    const CurvedChoice curved = fewestControlPoints(shape, eps);
    const Polygon polygon = fewestSidesPolygon(shape, eps);
    const BoundaryLoop curvedLoop{ { curved.spline } };
    const BoundaryLoop linearLoop = polygonLoop(polygon.vertices);
    TriangulationReport curvedMesh;
    TriangulationReport curvedMeshAtDefaultTurn;
    TriangulationReport linearMesh;
    for (auto _ : state)
    {
      curvedMesh = triangulateOrThrow(curvedLoop, "curved", LoosestBoundaryTurn).report;
      curvedMeshAtDefaultTurn = triangulateOrThrow(curvedLoop, "curved").report;
      linearMesh = triangulateOrThrow(linearLoop, "linear").report;
    }
    state.counters["curved_triangles"] = curvedMesh.triangles;
    state.counters["linear_triangles"] = linearMesh.triangles;
    state.counters["triangle_ratio_linear_over_curved"] =
      double(linearMesh.triangles) / curvedMesh.triangles;
    state.counters["curved_triangles_default_turn"] = curvedMeshAtDefaultTurn.triangles;
    state.counters["triangle_ratio_at_default_turn"] =
      double(linearMesh.triangles) / curvedMeshAtDefaultTurn.triangles;
    state.counters["curved_error_over_size"] = curved.error / shape.size;
    state.counters["linear_error_over_size"] = polygon.error / shape.size;
    state.counters["curved_control_points"] = curved.controlPoints;
    state.counters["linear_polygon_vertices"] = static_cast<double>(polygon.vertices.size());
    state.counters["curved_boundary_edges"] = curvedMesh.boundaryPieces;
    state.counters["linear_boundary_edges"] = linearMesh.boundaryPieces;
    // Both meshes are refined to the same angle bound; these show that they reach it.
    state.counters["curved_min_angle_deg"] = curvedMesh.minAngle * 180.0 / Pi;
    state.counters["linear_min_angle_deg"] = linearMesh.minAngle * 180.0 / Pi;
  }
  catch (const std::exception& error)
  {
    state.SkipWithError(error.what());
  }
}

void registerShape(const Shape& shape)
{
  for (const auto& [label, relativeEps] : { std::pair{ "1e-3", 1e-3 }, std::pair{ "1e-4", 1e-4 } })
  {
    const std::string name = "BoundaryError/" + shape.name + "/eps_over_size:" + label;
    benchmark::RegisterBenchmark(name.c_str(), trianglesForEqualError, shape, relativeEps)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  }
}
} // namespace

int main(int argc, char** argv)
{
  registerShape(redBloodCellShape());
  registerShape(circleShape());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
