// SPDX-License-Identifier: BSD-3-Clause
// MeshFigures: the triangulator's figures for the record. For one Evans-Fung cell at three
// sizes, 100 cells and an annulus it prints triangles, vertices, the smallest logical
// angle, the certified smallest det J, the boundary error against the true outline and
// the wall time (median of several runs). Exits non-zero if any mesh fails.
//
// Usage: MeshFigures [repetitions]   (default 5)
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
struct Case
{
  std::string name;
  bezmesh::Boundary boundary;
  double maxSize = 0.0;
  double boundaryError = 0.0; // of the input B-splines against the true outline
};

bezmesh::RedBloodCellFit fittedCell()
{
  bezmesh::RedBloodCellFit fit = bezmesh::redBloodCell();
  if (!fit.status.isOk())
  {
    std::fprintf(stderr, "MeshFigures: the Evans-Fung fit failed: %s\n", fit.status.message().c_str());
    std::exit(EXIT_FAILURE);
  }
  return fit;
}

std::vector<Case> cases()
{
  const bezmesh::RedBloodCellFit fit = fittedCell();
  const bezmesh::BoundaryLoop cell{ { *fit.spline } };
  std::vector<Case> all;
  for (double size : { 0.0, 1.0, 0.25 })
  {
    all.push_back({ size == 0 ? std::string("1 cell, no size bound")
                              : "1 cell, max edge " + std::to_string(size).substr(0, 4) + " um",
      { cell }, size, fit.maxError });
  }
  bezmesh::CopyLayout grid;
  grid.columns = 10;
  grid.rows = 10;
  grid.spacing = bezmesh::Point2(9.0, 4.0);
  all.push_back({ "100 cells (10 x 10)", bezmesh::copyLoop(cell, grid), 0.0, fit.maxError });

  const bezmesh::Point2 origin = bezmesh::Point2::Zero();
  bezmesh::Boundary annulus = { { { bezmesh::circleSpline(origin, 2.0, 32) } },
    { { bezmesh::circleSpline(origin, 1.0, 16) } } };
  all.push_back({ "annulus R 2 / 1", annulus, 0.0,
    std::max(bezmesh::circleMaxRadialError(2.0, 32), bezmesh::circleMaxRadialError(1.0, 16)) });
  return all;
}
}

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("| case | triangles | vertices | min angle (deg) | certified min det J | "
              "boundary error | time (ms) |\n|---|---|---|---|---|---|---|\n");
  bool allOk = true;
  for (const Case& c : cases())
  {
    bezmesh::TriangulationSettings settings;
    settings.refinement.maxSize = c.maxSize;
    std::vector<double> times;
    bezmesh::TriangulationResult result;
    for (int r = 0; r < repetitions; ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      result = bezmesh::triangulate(c.boundary, settings);
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    const bool ok = result.status.isOk() && result.mesh.isValid();
    allOk &= ok;
    std::printf("| %s | %d | %d | %.2f | %.3g | %.2g | %.2f |%s\n", c.name.c_str(),
      result.report.triangles, result.report.vertices, result.report.minAngle * 180 / M_PI,
      result.report.minJacobianLower, c.boundaryError, times[times.size() / 2],
      ok ? "" : (" FAILED: " + result.status.message()).c_str());
  }
  std::printf("\nThe mesh boundary is the input B-spline exactly (knot insertion only), so its\n"
              "error against the true outline is the B-spline's: the fit error for the cells,\n"
              "the construction's radial error for the circles.\n");
  return allOk ? EXIT_SUCCESS : EXIT_FAILURE;
}
