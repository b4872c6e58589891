// SPDX-License-Identifier: BSD-3-Clause
// Meshes shared by the operations tests.
#ifndef bezmesh_OperationsTestSupport_h
#define bezmesh_OperationsTestSupport_h

#include "Geometry/Shapes.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Triangulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace test
{

// The boundary triangulated with the size bound (0: none).
inline CurvedMesh meshOf(const Boundary& boundary, double maxSize)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(boundary, settings);
  EXPECT_TRUE(result.status.isOk()) << result.status.message();
  return std::move(result.mesh);
}

// The unit circle (controlPoints de Boor points) triangulated with the size bound.
inline CurvedMesh circleMesh(double maxSize, int controlPoints)
{
  BoundaryLoop loop;
  loop.curves.push_back(bezmesh::circleSpline(Point2::Zero(), 1.0, controlPoints));
  return meshOf(Boundary{ loop }, maxSize);
}

// The unit circle around a hole: a circle of `pieces` de Boor points (radius
// holeRadius, centre holeCentre) run clockwise.
inline Boundary circleWithHole(double holeRadius, int pieces, const Point2& holeCentre = Point2::Zero())
{
  BoundaryLoop outer;
  outer.curves.push_back(bezmesh::circleSpline(Point2::Zero(), 1.0, pieces));
  const QuadraticBSpline hole = bezmesh::circleSpline(holeCentre, holeRadius, pieces);
  const PointList reversed(hole.deBoorPoints().rbegin(), hole.deBoorPoints().rend());
  BoundaryLoop inner;
  inner.curves.push_back(QuadraticBSpline::uniformClosed(reversed));
  return Boundary{ outer, inner };
}

// Every invariant but the Delaunay one (a moved mesh is Delaunay only after maintenance,
// and refused flips may leave an edge).
inline void expectSound(const CurvedMesh& mesh)
{
  MeshCheckOptions options;
  options.checkDelaunay = false;
  const MeshCheckReport report = mesh.check(options);
  EXPECT_TRUE(report.valid) << (report.messages.empty() ? "" : report.messages.front());
}

// An open circular arc from p to q turning 2 phi, as a quadratic spline of `pieces` pieces
// with knots 0..pieces (the triangulator tests' lens arcs).
inline QuadraticBSpline lensArc(const Point2& p, const Point2& q, double phi, int pieces)
{
  const Point2 u = (q - p).normalized();
  const Point2 left(-u.y(), u.x());
  const double half = 0.5 * (q - p).norm();
  const double radius = half / std::sin(phi);
  const Point2 centre = 0.5 * (p + q) + left * (half / std::tan(phi));
  const double start = std::atan2((p - centre).y(), (p - centre).x());
  const double alpha = 2.0 * phi / pieces;
  PointList points{ p };
  std::vector<double> knots{ 0.0 };
  for (int j = 0; j < pieces; ++j)
  {
    const double a = start + (j + 0.5) * alpha;
    points.push_back(
      centre + radius / std::cos(0.5 * alpha) * Point2(std::cos(a), std::sin(a)));
    knots.push_back(j + 1.0);
  }
  points.push_back(q);
  return QuadraticBSpline(points, knots, false);
}

// The lens between two circular arcs from A = (0, 0) to B = (1, 0), corners of
// phi1 + phi2 at A and B; the arcs have 3 and 4 pieces, so their chords differ.
inline Boundary lens(double phi1, double phi2)
{
  BoundaryLoop loop;
  loop.curves = { lensArc(Point2(0, 0), Point2(1, 0), phi1, 3),
    lensArc(Point2(1, 0), Point2(0, 0), phi2, 4) };
  return { loop };
}

} // namespace test
} // namespace bezmesh

#endif
