// SPDX-License-Identifier: BSD-3-Clause
// ReversedVortex: LeVeque's reversed single vortex (period T = 8), the standard test of an
// interface-tracking method. A disc of radius 0.15 at (0.5, 0.75), a closed quadratic
// B-spline of N de Boor points (circleSpline), is meshed, wound into a spiral until T/2 and
// unwound by T with the default maintenance; the flow map at T is the identity, so the
// boundary at T should be the boundary at t = 0.
//
// Usage: ReversedVortex N H DT [TOLERANCE [END-TIME]]
//   N          de Boor points of the circle (>= 3)
//   H          size bound of the triangulation and the maintenance (0: none)
//   DT         time step
//   TOLERANCE  the boundary tolerance, relative to the object's size (default: the
//              maintenance's)
//   END-TIME   default T = 8
//
// Prints one line of key=value figures:
//   status        ok, or the failing step's message
//   reached       the time reached
//   steps         steps taken
//   peak          the largest triangle count after a step
//   fresh_half    the triangles of a fresh triangulation of the mesh's boundary at T/2 with
//                 the same settings
//   min_angle     the smallest logical angle after any step (degrees)
//   below         steps after which the smallest logical angle is below the bound
//   area_change   |area(T) - area(0)| / area(0), the area the loop encloses
//   radial        the largest radial distance of the boundary at the end from the
//                 boundary at t = 0 (absolute), over dense samples
//   circle        the same from the exact circle
//   residual      the largest boundary tracking error estimate of any step (relative)
//   seconds       wall time of the run
// Exits 1 when the run fails or leaves the angle bound after some step.
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
using namespace bezmesh;
constexpr double Pi = 3.14159265358979323846;

const Point2 Centre(0.5, 0.75);
constexpr double Radius = 0.15;

// The radius of a closed curve around Centre in the direction of angle theta, for a curve
// that is star-shaped about Centre: the angle is monotone along it, so bisection on the
// piece that spans theta finds the point.
double radiusAt(const QuadraticBSpline& spline, double theta)
{
  auto angleOf = [&](double u)
  {
    const Point2 d = spline.evaluate(u) - Centre;
    return std::atan2(d.y(), d.x());
  };
  auto turn = [](double a, double b) // angle from a to b in (-pi, pi]
  {
    double d = b - a;
    while (d <= -Pi)
    {
      d += 2.0 * Pi;
    }
    while (d > Pi)
    {
      d -= 2.0 * Pi;
    }
    return d;
  };
  for (int piece = 0; piece < spline.pieceCount(); ++piece)
  {
    const auto [u0, u1] = spline.pieceRange(piece);
    const double a0 = turn(theta, angleOf(u0));
    const double a1 = turn(theta, angleOf(u1));
    if (a0 <= 0.0 && a1 >= 0.0 && a1 - a0 < Pi)
    {
      double lo = u0;
      double hi = u1;
      for (int k = 0; k < 200 && hi - lo > 0.0; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi)
        {
          break;
        }
        (turn(theta, angleOf(mid)) <= 0.0 ? lo : hi) = mid;
      }
      return (spline.evaluate(0.5 * (lo + hi)) - Centre).norm();
    }
  }
  return std::nan("");
}

struct ShapeErrors
{
  double fromStart = 0.0;
  double fromCircle = 0.0;
};

ShapeErrors shapeErrors(const QuadraticBSpline& end, const QuadraticBSpline& start)
{
  ShapeErrors errors;
  const int perPiece = 64;
  for (int piece = 0; piece < end.pieceCount(); ++piece)
  {
    const auto [u0, u1] = end.pieceRange(piece);
    for (int k = 0; k < perPiece; ++k)
    {
      const Point2 p = end.evaluateOnPiece(piece, u0 + (u1 - u0) * k / perPiece);
      const Point2 d = p - Centre;
      const double r = d.norm();
      const double reference = radiusAt(start, std::atan2(d.y(), d.x()));
      errors.fromStart = std::max(errors.fromStart, std::abs(r - reference));
      errors.fromCircle = std::max(errors.fromCircle, std::abs(r - Radius));
    }
  }
  return errors;
}

double number(const char* text, const char* what)
{
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value))
  {
    std::fprintf(stderr, "ReversedVortex: %s must be a number (got '%s')\n", what, text);
    std::exit(2);
  }
  return value;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 4 || argc > 6)
  {
    std::fprintf(stderr, "usage: ReversedVortex N H DT [TOLERANCE [END-TIME]]\n");
    return 2;
  }
  const int n = static_cast<int>(number(argv[1], "N"));
  const double h = number(argv[2], "H");
  const double dt = number(argv[3], "DT");
  const double period = 8.0;
  const double endTime = argc > 5 ? number(argv[5], "END-TIME") : period;
  if (n < 3 || h < 0.0 || dt <= 0.0 || endTime <= 0.0)
  {
    std::fprintf(stderr, "ReversedVortex: need N >= 3, H >= 0, DT > 0, END-TIME > 0\n");
    return 2;
  }

  SimulationSettings settings;
  settings.dt = dt;
  settings.maintenance.maxSize = h;
  if (argc > 4)
  {
    settings.maintenance.boundaryTolerance = number(argv[4], "TOLERANCE");
  }
  TriangulationSettings triangulation;
  triangulation.refinement.maxSize = h;
  triangulation.refinement.minAngle = settings.maintenance.minAngle;

  const QuadraticBSpline start = circleSpline(Centre, Radius, n);
  TriangulationResult first = triangulate(Boundary{ BoundaryLoop{ { start } } }, triangulation);
  if (!first.status.isOk())
  {
    std::printf("status=\"triangulation: %s\"\n", first.status.message().c_str());
    return 1;
  }
  const auto began = std::chrono::steady_clock::now();
  MeshSimulation simulation(std::move(first.mesh), settings);
  const double startArea = start.signedArea();
  const double bound = settings.maintenance.minAngle;

  int peak = simulation.mesh().triangleCount();
  int freshHalf = 0;
  int below = 0;
  double minAngle = Pi;
  double residual = 0.0;
  bool halfSeen = false;
  const MeshSimulation::RunReport run = simulation.runTo(ReversedVortexField(period), endTime,
    [&](const StepReport& step)
    {
      const MeshStatistics& s = step.statistics;
      peak = std::max(peak, s.triangles);
      minAngle = std::min(minAngle, s.minAngle);
      below += s.minAngle < bound ? 1 : 0;
      residual = std::max(residual, step.advection.maxRefitResidual);
      if (!halfSeen && step.time >= 0.5 * period - 1e-9)
      {
        halfSeen = true;
        const TriangulationResult fresh = triangulate(simulation.mesh().boundary(), triangulation);
        freshHalf = fresh.mesh.triangleCount();
      }
      return true;
    });
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  const QuadraticBSpline end = simulation.mesh().boundaryCurve(0, 0);
  const ShapeErrors errors = shapeErrors(end, start);
  const double areaChange = std::abs(end.signedArea() - startArea) / std::abs(startArea);
  std::string status = run.status.isOk() ? "ok" : run.status.message();
  std::replace(status.begin(), status.end(), '"', '\'');
  std::printf("N=%d H=%g DT=%g status=\"%s\" reached=%.6g steps=%d peak=%d fresh_half=%d "
              "min_angle=%.4g below=%d area_change=%.3e radial=%.3e circle=%.3e "
              "residual=%.3e seconds=%.2f\n",
    n, h, dt, status.c_str(), simulation.time(), simulation.step(), peak, freshHalf,
    minAngle * 180.0 / Pi, below, areaChange, errors.fromStart, errors.fromCircle, residual,
    seconds);
  return run.status.isOk() && below == 0 ? 0 : 1;
}
