// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Maintenance.h"

#include "OperationsTestSupport.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/FieldTransfer.h"
#include "Operations/VertexDeletion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
using test::expectSound;

// x -> A x: control points map to control points (a Bezier triangle's map is affine
// invariant), so the boundary stays a B-spline and det J is scaled by det A.
void applyLinearMap(CurvedMesh& mesh, const Eigen::Matrix2d& A)
{
  for (const VertexId v : mesh.vertexIds())
  {
    CurvedMeshBuilder(mesh).setVertexPosition(v, A * mesh.position(v));
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    CurvedMeshBuilder(mesh).setEdgeControlPoint(e, A * mesh.controlPoint(e));
  }
}

Eigen::Matrix2d shearMatrix(double s)
{
  Eigen::Matrix2d A;
  A << 1.0, s, 0.0, 1.0;
  return A;
}

// Points of every boundary curve at fixed parameters (knot insertion changes none).
std::vector<Point2> boundarySamples(const CurvedMesh& mesh)
{
  std::vector<Point2> samples;
  for (int loop = 0; loop < mesh.loopCount(); ++loop)
  {
    for (int curve = 0; curve < mesh.curveCount(loop); ++curve)
    {
      const QuadraticBSpline spline = mesh.boundaryCurve(loop, curve);
      const double u0 = spline.knots().front();
      const double u1 = spline.knots().back();
      for (int k = 0; k <= 64; ++k)
      {
        samples.push_back(spline.evaluate(u0 + (u1 - u0) * k / 64.0));
      }
    }
  }
  return samples;
}

TEST(Maintenance, FreshTriangulationNeedsNothing)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  const int triangles = mesh.triangleCount();
  const MaintenanceReport report = maintainMesh(mesh, MaintenanceSettings());
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_EQ(report.flips, 0);
  EXPECT_EQ(report.circumcentres, 0);
  EXPECT_EQ(report.boundarySplits, 0);
  EXPECT_EQ(mesh.triangleCount(), triangles);
}

// A shear of 1.5 spoils the angles; maintenance restores the Delaunay property and the
// 0.45 rad bound by flips and insertions, without changing the boundary curve or the area
// (insertion and knot insertion do not change the geometry; flips move interior edges only).
TEST(Maintenance, RestoresAnglesAfterShear)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  applyLinearMap(mesh, shearMatrix(1.5));
  const double areaBefore = mesh.totalArea();
  const std::vector<Point2> curveBefore = boundarySamples(mesh);
  const double angleBefore = smallestLogicalAngle(mesh);
  ASSERT_LT(angleBefore, 0.45);

  const MaintenanceReport report = maintainMesh(mesh, MaintenanceSettings());
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_GT(report.flips, 0);
  EXPECT_GT(report.circumcentres + report.boundarySplits, 0);
  EXPECT_EQ(report.refusedInsertions, 0);
  EXPECT_TRUE(mesh.isValid(true)); // Delaunay included
  EXPECT_GE(smallestLogicalAngle(mesh), 0.45);
  EXPECT_NEAR(mesh.totalArea(), areaBefore, 1e-12 * areaBefore);
  const std::vector<Point2> curveAfter = boundarySamples(mesh);
  ASSERT_EQ(curveAfter.size(), curveBefore.size());
  for (std::size_t i = 0; i < curveAfter.size(); ++i)
  {
    EXPECT_LT((curveAfter[i] - curveBefore[i]).norm(), 1e-13);
  }
  std::cout << "shear 1.5: min angle " << angleBefore << " -> " << smallestLogicalAngle(mesh)
            << " rad, flips " << report.flips << ", circumcentres " << report.circumcentres
            << ", boundary splits " << report.boundarySplits << ", smoothings "
            << report.smoothings << ", triangles " << mesh.triangleCount() << "\n";
}

TEST(Maintenance, SizeBoundOnEveryEdge)
{
  CurvedMesh mesh = test::circleMesh(0.0, 16);
  MaintenanceSettings settings;
  settings.maxSize = 0.2;
  const MaintenanceReport report = maintainMesh(mesh, settings);
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  expectSound(mesh);
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    EXPECT_LE((mesh.position(edge.vertices[0]) - mesh.position(edge.vertices[1])).norm(), 0.2);
  }
  EXPECT_GE(smallestLogicalAngle(mesh), 0.45);
}

TEST(Maintenance, BoundaryPiecesTurningTooMuchAreSplit)
{
  CurvedMesh mesh = test::circleMesh(0.0, 16);
  // Stretching by 4 along x makes the pieces at the ends of the ellipse turn more.
  Eigen::Matrix2d A;
  A << 4.0, 0.0, 0.0, 1.0;
  applyLinearMap(mesh, A);
  MaintenanceSettings settings;
  settings.maxBoundaryTurn = 0.2;
  const MaintenanceReport report = maintainMesh(mesh, settings);
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_GT(report.boundarySplits, 0);
  expectSound(mesh);
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    if (edge.boundary.isTagged())
    {
      EXPECT_LE(pieceTurn(mesh.position(edge.vertices[0]), edge.controlPoint,
                  mesh.position(edge.vertices[1])),
        0.2);
    }
  }
}

TEST(Maintenance, InsertionBudgetEndsTheLoop)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  applyLinearMap(mesh, shearMatrix(2.0));
  MaintenanceSettings settings;
  settings.maxInsertions = 3;
  const MaintenanceReport report = maintainMesh(mesh, settings);
  EXPECT_EQ(report.status.code(), StatusCode::BudgetExhausted);
  EXPECT_EQ(report.circumcentres + report.boundarySplits, 3);
  expectSound(mesh);
}

TEST(Maintenance, FlipAndSmoothDoesNotInsert)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  applyLinearMap(mesh, shearMatrix(1.5));
  const int vertices = mesh.vertexCount();
  const MaintenanceReport report = flipAndSmooth(mesh, MaintenanceSettings());
  EXPECT_GT(report.flips, 0);
  EXPECT_EQ(report.circumcentres + report.boundarySplits, 0);
  EXPECT_EQ(mesh.vertexCount(), vertices);
  EXPECT_TRUE(mesh.isValid(true));
}

// A linear field is carried exactly through flips, insertions and knot insertions: the
// nodes' values are interpolated in the old curved elements, where the quadratic
// interpolant of a linear function of x is exact (f o B is quadratic in the parameters).
TEST(Maintenance, CarriesLinearFieldExactly)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  applyLinearMap(mesh, shearMatrix(1.5));
  NodeFields fields;
  const int f = fields.addField("f", 1);
  auto linear = [](const Point2& p) { return std::vector<double>{ 2.0 * p.x() - 3.0 * p.y() + 0.5 }; };
  fields.setFromFunction(mesh, f, linear);
  const MaintenanceReport report = maintainMesh(mesh, MaintenanceSettings(), &fields);
  ASSERT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_GT(report.fieldNodesInterpolated, 0);
  double worst = 0.0;
  for (const VertexId v : mesh.vertexIds())
  {
    worst = std::max(worst, std::abs(fields.vertexValues(f, v)[0] - linear(mesh.position(v))[0]));
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    const Point2 node = 0.25 * (mesh.position(edge.vertices[0]) + mesh.position(edge.vertices[1])) +
      0.5 * edge.controlPoint;
    worst = std::max(worst, std::abs(fields.edgeValues(f, e)[0] - linear(node)[0]));
  }
  // Values of size ~5; interpolation chains of a few operations lose a few ulps each.
  EXPECT_LT(worst, 1e-12);
}

// Figure 13(b): a shear u = (y, 0) for t = 0.3 lengthens the secant above the axis at each
// corner of a 15 deg lens and shortens the one below, so the lopped corners are no longer
// isosceles; maintenance snaps both back by knot sliding (section 7), keeping the mesh
// valid.
TEST(Maintenance, SnapsCornerSecantsAfterShear)
{
  constexpr double Degree = 3.14159265358979323846 / 180.0;
  TriangulationResult lens = triangulate(test::lens(5 * Degree, 10 * Degree));
  ASSERT_TRUE(lens.status.isOk()) << lens.status.message();
  CurvedMesh mesh = std::move(lens.mesh);
  applyLinearMap(mesh, shearMatrix(0.3));
  const MaintenanceReport report = maintainMesh(mesh, MaintenanceSettings());
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_EQ(report.knotSlides, 2);
  expectSound(mesh);
  for (const VertexId c : mesh.vertexIds())
  {
    if (!mesh.vertex(c).corner)
    {
      continue;
    }
    std::vector<double> secants;
    for (const EdgeId e : mesh.edgesAround(c))
    {
      if (mesh.edge(e).boundary.isTagged())
      {
        const MeshEdge& edge = mesh.edge(e);
        secants.push_back((mesh.position(edge.vertices[0]) - mesh.position(edge.vertices[1])).norm());
      }
    }
    ASSERT_EQ(secants.size(), 2u);
    EXPECT_NEAR(secants[0], secants[1], 1e-12 * secants[0]) << "corner " << c;
  }
}

TEST(Maintenance, BadSettingsThrow)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  MaintenanceSettings settings;
  settings.minAngle = 0.7;
  EXPECT_THROW(maintainMesh(mesh, settings), InputError);
  settings = MaintenanceSettings();
  settings.minAngle = std::nan("");
  EXPECT_THROW(maintainMesh(mesh, settings), InputError);
  settings = MaintenanceSettings();
  settings.maxSize = -1.0;
  EXPECT_THROW(maintainMesh(mesh, settings), InputError);
  settings = MaintenanceSettings();
  settings.maxBoundaryTurn = 1.0;
  EXPECT_THROW(maintainMesh(mesh, settings), InputError);
  settings = MaintenanceSettings();
  settings.maxInsertions = -1;
  EXPECT_THROW(maintainMesh(mesh, settings), InputError);
}

// Every tagged boundary edge with the same residual per displacement, ascending ids.
std::vector<PieceResidual> residualsOfAllPieces(const CurvedMesh& mesh, double residual)
{
  std::vector<PieceResidual> residuals;
  for (const EdgeId e : mesh.edgeIds())
  {
    if (mesh.edge(e).boundary.isTagged())
    {
      residuals.push_back({ e, residual, mesh.edge(e).vertices });
    }
  }
  return residuals;
}

// The tagged pieces of curve (0, 0) whose knot interval lies in [u0, u1].
int piecesWithin(const CurvedMesh& mesh, double u0, double u1)
{
  int count = 0;
  for (const EdgeId e : mesh.boundaryEdges(0, 0))
  {
    const EdgeBoundaryTag& tag = mesh.edge(e).boundary;
    count += tag.startParameter >= u0 && tag.endParameter <= u1 ? 1 : 0;
  }
  return count;
}

// Step 3a: a piece whose last refit residual per displacement is 8.5 times the tolerance
// is halved twice (each halving lowers it about 8 times), one at half the tolerance not
// at all; the curve does not change.
TEST(Maintenance, TrackingSplitsFollowTheRefitResiduals)
{
  CurvedMesh mesh = test::circleMesh(0.3, 16);
  const MaintenanceSettings settings;
  const std::vector<EdgeId> pieces = mesh.boundaryEdges(0, 0);
  const EdgeBoundaryTag high = mesh.edge(pieces[3]).boundary;
  const EdgeBoundaryTag low = mesh.edge(pieces[9]).boundary;
  std::vector<PieceResidual> residuals = residualsOfAllPieces(mesh, 0.0);
  for (PieceResidual& piece : residuals)
  {
    piece.residualPerDisplacement = piece.edge == pieces[3] ? 8.5 * settings.boundaryTolerance
      : piece.edge == pieces[9]                              ? 0.5 * settings.boundaryTolerance
                                                             : 0.0;
  }
  const std::vector<Point2> curveBefore = boundarySamples(mesh);
  const MaintenanceReport report = maintainMesh(mesh, settings, nullptr, &residuals);
  ASSERT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_EQ(piecesWithin(mesh, high.startParameter, high.endParameter), 4);
  EXPECT_EQ(piecesWithin(mesh, low.startParameter, low.endParameter), 1);
  EXPECT_GE(report.boundarySplits, 3);
  const std::vector<Point2> curveAfter = boundarySamples(mesh);
  ASSERT_EQ(curveAfter.size(), curveBefore.size());
  for (std::size_t k = 0; k < curveAfter.size(); ++k)
  {
    EXPECT_LT((curveAfter[k] - curveBefore[k]).norm(), 1e-14);
  }
  expectSound(mesh);

  // Tolerance 0: no splits for tracking.
  CurvedMesh untouched = test::circleMesh(0.3, 16);
  MaintenanceSettings off;
  off.boundaryTolerance = 0.0;
  EXPECT_EQ(maintainMesh(untouched, off, nullptr, &residuals).boundarySplits, 0);

  // A residual names its piece by the edge and its vertices: an edge id that now joins
  // other vertices (ids are reused) is not that piece, and is not split for it.
  CurvedMesh renamed = test::circleMesh(0.3, 16);
  std::vector<PieceResidual> stale = residuals;
  for (PieceResidual& piece : stale)
  {
    piece.ends = { { piece.ends[1], piece.ends[0] } };
  }
  const std::vector<Point2> unsplit = boundarySamples(renamed);
  const MaintenanceReport ignored = maintainMesh(renamed, settings, nullptr, &stale);
  EXPECT_EQ(piecesWithin(renamed, high.startParameter, high.endParameter), 1);
  EXPECT_EQ(findPieceResidual(stale, renamed, pieces[3]), nullptr);
  EXPECT_EQ(findPieceResidual(residuals, test::circleMesh(0.3, 16), pieces[3])->edge, pieces[3]);
  EXPECT_LT(ignored.boundarySplits, report.boundarySplits);
  EXPECT_EQ(boundarySamples(renamed).size(), unsplit.size());
}

// A boundary vertex a converging flow has brought next to another (a knot 1% into its
// piece) is thinned by the maintenance itself, not left to the next coarsening: its knot
// goes (the curve unchanged, as the knot insertion that made it), the mesh stays sound.
TEST(Maintenance, CrowdedBoundaryKnotsAreThinnedAtEveryMaintenance)
{
  CurvedMesh mesh = test::circleMesh(0.3, 32);
  const MaintenanceSettings settings;
  maintainMesh(mesh, settings); // settled: a second maintenance changes nothing there
  const std::vector<EdgeId> pieces = mesh.boundaryEdges(0, 0);
  const std::vector<Point2> curveBefore = boundarySamples(mesh);
  ASSERT_TRUE(mesh.splitEdge(pieces[5], 0.01).done());
  ASSERT_EQ(mesh.boundaryEdges(0, 0).size(), pieces.size() + 1);
  const MaintenanceReport report = maintainMesh(mesh, settings);
  ASSERT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_EQ(report.boundaryDeletions, 1);
  EXPECT_EQ(mesh.boundaryEdges(0, 0).size(), pieces.size());
  const std::vector<Point2> curveAfter = boundarySamples(mesh);
  ASSERT_EQ(curveAfter.size(), curveBefore.size());
  for (std::size_t k = 0; k < curveAfter.size(); ++k)
  {
    EXPECT_LT((curveAfter[k] - curveBefore[k]).norm(), 1e-12);
  }
  expectSound(mesh);

  // Tolerance 0 keeps every boundary vertex: the crowded knot stays, and refinement splits
  // the pieces around it (the cascade the thinning prevents).
  CurvedMesh kept = test::circleMesh(0.3, 32);
  MaintenanceSettings off;
  off.boundaryTolerance = 0.0;
  maintainMesh(kept, off);
  const std::size_t settled = kept.boundaryEdges(0, 0).size();
  ASSERT_TRUE(kept.splitEdge(kept.boundaryEdges(0, 0)[5], 0.01).done());
  EXPECT_EQ(maintainMesh(kept, off).boundaryDeletions, 0);
  EXPECT_GT(kept.boundaryEdges(0, 0).size(), settled + 1);
}

// Coarsening removes a boundary knot only where both pieces' last refit residuals were
// below a sixteenth of the tolerance (merged, they would not be split again); without
// residuals, where the merged piece keeps the chord and turn bounds.
TEST(Maintenance, CoarseningKeepsKnotsWhereTheRefitResidualIsHigh)
{
  const MaintenanceSettings settings;
  CurvedMesh quiet = test::circleMesh(0.05, 16);
  const std::vector<PieceResidual> none = residualsOfAllPieces(quiet, 0.0);
  EXPECT_GT(coarsenMesh(quiet, settings, nullptr, &none).boundaryDeletions, 0);
  expectSound(quiet);

  CurvedMesh busy = test::circleMesh(0.05, 16);
  const std::vector<PieceResidual> high =
    residualsOfAllPieces(busy, settings.boundaryTolerance / 8.0);
  EXPECT_EQ(coarsenMesh(busy, settings, nullptr, &high).boundaryDeletions, 0);

  CurvedMesh given = test::circleMesh(0.05, 16);
  EXPECT_GT(coarsenMesh(given, settings).boundaryDeletions, 0);
}

// Coarsening a finely refined disc keeps it valid, removes vertices, and maintenance
// restores the angle bound afterwards.
TEST(Maintenance, CoarsenThenRepair)
{
  CurvedMesh mesh = test::circleMesh(0.08, 16);
  const int before = mesh.vertexCount();
  const MaintenanceReport report = coarsenMesh(mesh, MaintenanceSettings());
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  EXPECT_GT(report.deletions, 0);
  EXPECT_LT(mesh.vertexCount(), before);
  expectSound(mesh);
  EXPECT_GE(smallestLogicalAngle(mesh), 0.45);
  std::cout << "coarsen: " << before << " -> " << mesh.vertexCount() << " vertices ("
            << report.deletions << " deleted, " << report.boundaryDeletions
            << " on the boundary), then " << report.circumcentres << " circumcentres\n";
}

// With a size bound, coarsenMesh spaces vertices at most maxSize / 2 apart: a disc refined
// to its bound keeps its vertices, instead of losing many that the refinement in the same
// call puts back (measured: none deleted, against 804 of 1326 deleted and 808 inserted).
TEST(Maintenance, CoarseningWithinTheSizeBoundKeepsAMeshAtItsBound)
{
  const double maxSize = 0.08;
  MaintenanceSettings settings;
  settings.maxSize = maxSize;
  settings.coarsening.grading = 0.0; // the mesh's own spacing everywhere
  EXPECT_EQ(coarseningWithinSizeBound(settings).maxSpacing, 0.5 * maxSize);
  MaintenanceSettings given = settings;
  given.coarsening.maxSpacing = 0.3;
  EXPECT_EQ(coarseningWithinSizeBound(given).maxSpacing, 0.3);
  EXPECT_EQ(coarseningWithinSizeBound(MaintenanceSettings()).maxSpacing, 0.0);

  const CurvedMesh atBound = test::circleMesh(maxSize, 16);
  CurvedMesh capped = atBound;
  const MaintenanceReport withCap = coarsenMesh(capped, settings);
  // The same coarsening with no cap (a spacing cap no mean edge reaches).
  CurvedMesh uncapped = atBound;
  settings.coarsening.maxSpacing = 1e6;
  const MaintenanceReport withoutCap = coarsenMesh(uncapped, settings);
  std::cout << "coarsen at the size bound: " << atBound.vertexCount() << " vertices; capped "
            << withCap.deletions << " deleted, " << withCap.circumcentres + withCap.boundarySplits
            << " inserted; uncapped " << withoutCap.deletions << " deleted, "
            << withoutCap.circumcentres + withoutCap.boundarySplits << " inserted\n";
  ASSERT_TRUE(withCap.status.isOk()) << withCap.status.message();
  ASSERT_TRUE(withoutCap.status.isOk()) << withoutCap.status.message();
  expectSound(capped);
  EXPECT_GE(smallestLogicalAngle(capped), 0.45);
  EXPECT_LT(withCap.deletions, withoutCap.deletions / 4);
  EXPECT_LT(withCap.circumcentres, withoutCap.circumcentres / 4);

  // Every vertex coarsen removes lies nearer than maxSpacing to a vertex it keeps (a cap
  // between the shorter and the longer edges: some vertices go, fewer than uncapped).
  CurvedMesh coarsened = atBound;
  CoarseningOptions options;
  options.grading = 0.0;
  options.maxSpacing = 0.6 * maxSize;
  const CoarseningResult result = coarsen(coarsened, options);
  ASSERT_TRUE(result.status.isOk());
  EXPECT_GT(result.removed, 0);
  EXPECT_LT(result.removed, withoutCap.deletions);
  std::cout << "coarsen with maxSpacing = 0.6 maxSize: " << result.removed << " removed\n";
  std::vector<Point2> kept;
  for (const VertexId v : coarsened.vertexIds())
  {
    kept.push_back(coarsened.position(v));
  }
  for (const VertexId v : atBound.vertexIds())
  {
    double nearest = 1e300;
    for (const Point2& p : kept)
    {
      nearest = std::min(nearest, (p - atBound.position(v)).norm());
    }
    EXPECT_LT(nearest, options.maxSpacing);
  }
  options.maxSpacing = -1.0;
  EXPECT_THROW(coarsen(coarsened, options), InputError);
}

// The smoothing after refinement visits only the stars refinement changed or the first
// pass left needing it, and must smooth what a whole pass would. A swirl bends a disc's
// mesh (interior vertices and control points turned by an angle growing towards the
// centre); maintenance then smooths 4, 12 and 31 control points at swirls 1.2, 1.5 and 2,
// as it does with a whole second pass (measured with one).
TEST(Maintenance, SmoothingAfterRefinementIsTheWholePass)
{
  const std::vector<std::pair<double, long>> expected = { { 1.2, 4 }, { 1.5, 12 },
    { 2.0, 31 } };
  for (const auto& [swirl, smoothings] : expected)
  {
    CurvedMesh mesh = test::circleMesh(0.3, 12);
    auto swirled = [swirl = swirl](const Point2& p)
    {
      const double angle = swirl * (1.0 - p.squaredNorm());
      return Point2(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
        std::sin(angle) * p.x() + std::cos(angle) * p.y());
    };
    for (const VertexId v : mesh.vertexIds())
    {
      if (!isBoundaryVertex(mesh, v))
      {
        CurvedMeshBuilder(mesh).setVertexPosition(v, swirled(mesh.position(v)));
      }
    }
    for (const EdgeId e : mesh.edgeIds())
    {
      if (!mesh.isBoundaryEdge(e))
      {
        CurvedMeshBuilder(mesh).setEdgeControlPoint(e, swirled(mesh.controlPoint(e)));
      }
    }
    MaintenanceSettings settings;
    settings.maxSize = 0.15;
    const MaintenanceReport report = maintainMesh(mesh, settings);
    ASSERT_TRUE(report.status.isOk()) << report.status.message();
    EXPECT_GT(report.circumcentres, 200);
    EXPECT_EQ(report.smoothings, smoothings) << "swirl " << swirl;
    expectSound(mesh);
  }
}

} // namespace
} // namespace bezmesh
