// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/BoundaryDeletion.h"

#include "../Mesh/MeshTestSupport.h"
#include "OperationsTestSupport.h"

#include "Geometry/Constants.h"
#include "Geometry/Shapes.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Triangulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

using namespace bezmesh;

namespace
{

void expectValid(const CurvedMesh& mesh)
{
  std::ostringstream out;
  EXPECT_TRUE(mesh.isValid(true, &out)) << out.str();
}

bool sameNumber(double p, double q)
{
  return (std::isnan(p) && std::isnan(q)) || p == q;
}

// Every record, alive or dead, by id, bit for bit.
void expectSameRecords(const CurvedMesh& before, const CurvedMesh& after)
{
  ASSERT_EQ(before.vertexIdEnd(), after.vertexIdEnd());
  ASSERT_EQ(before.edgeIdEnd(), after.edgeIdEnd());
  ASSERT_EQ(before.triangleIdEnd(), after.triangleIdEnd());
  for (VertexId v = 0; v < before.vertexIdEnd(); ++v)
  {
    ASSERT_EQ(before.isVertexAlive(v), after.isVertexAlive(v));
    if (before.isVertexAlive(v))
    {
      const MeshVertex& x = before.vertex(v);
      const MeshVertex& y = after.vertex(v);
      EXPECT_TRUE(x.position == y.position && x.triangle == y.triangle &&
        x.corner == y.corner && x.boundary.loop == y.boundary.loop &&
        x.boundary.curve == y.boundary.curve &&
        sameNumber(x.boundary.parameter, y.boundary.parameter) &&
        x.boundary.endingCurve == y.boundary.endingCurve &&
        sameNumber(x.boundary.endingParameter, y.boundary.endingParameter))
        << "vertex " << v;
    }
  }
  for (EdgeId e = 0; e < before.edgeIdEnd(); ++e)
  {
    ASSERT_EQ(before.isEdgeAlive(e), after.isEdgeAlive(e));
    if (before.isEdgeAlive(e))
    {
      const MeshEdge& x = before.edge(e);
      const MeshEdge& y = after.edge(e);
      EXPECT_TRUE(x.vertices == y.vertices && x.triangles == y.triangles &&
        x.controlPoint == y.controlPoint && x.constraint == y.constraint &&
        x.boundary.loop == y.boundary.loop && x.boundary.curve == y.boundary.curve &&
        x.boundary.piece == y.boundary.piece &&
        sameNumber(x.boundary.startParameter, y.boundary.startParameter) &&
        sameNumber(x.boundary.endParameter, y.boundary.endParameter))
        << "edge " << e;
    }
  }
  for (TriangleId t = 0; t < before.triangleIdEnd(); ++t)
  {
    ASSERT_EQ(before.isTriangleAlive(t), after.isTriangleAlive(t));
    if (before.isTriangleAlive(t))
    {
      const MeshTriangle& x = before.triangle(t);
      const MeshTriangle& y = after.triangle(t);
      EXPECT_TRUE(x.v == y.v && x.e == y.e && x.n == y.n && x.objectId == y.objectId)
        << "triangle " << t;
    }
  }
}

// max |a(t) - b(t)| at 64 parameters per piece of a over [first, last] of a (closed
// curves wrap, so two parameterisations of one period compare point by point).
double curveDistance(const QuadraticBSpline& a, const QuadraticBSpline& b)
{
  double result = 0.0;
  for (int i = 0; i < a.pieceCount(); ++i)
  {
    const auto [t0, t1] = a.pieceRange(i);
    for (int k = 0; k <= 64; ++k)
    {
      const double t = t0 + (t1 - t0) * k / 64.0;
      result = std::max(result, (a.evaluate(t) - b.evaluate(t)).norm());
    }
  }
  return result;
}

// The vertex tagged with the first knot of the curve's piece `piece`.
VertexId pieceStart(const CurvedMesh& mesh, int loop, int curve, int piece)
{
  return mesh.edge(mesh.boundaryEdges(loop, curve)[piece]).vertices[0];
}

CurvedMesh meshOf(const BoundaryLoop& loop, double maxSize)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult result = triangulate(Boundary{ loop }, settings);
  EXPECT_TRUE(result.status.isOk()) << result.status.message();
  return std::move(result.mesh);
}

// A fan of three triangles (centre, q_i, q_{i+1}) under a closed 3-piece spline.
CurvedMesh threePieceDisk()
{
  const QuadraticBSpline spline = circleSpline(Point2::Zero(), 1.0, 3);
  MeshInput input;
  input.vertices.push_back(Point2::Zero());
  input.vertexBoundary.emplace_back();
  for (int i = 0; i < 3; ++i)
  {
    input.vertices.push_back(spline.knotPoint(i));
    VertexBoundaryTag tag;
    tag.loop = 0;
    tag.curve = 0;
    tag.parameter = spline.knot(i);
    if (i == 0)
    {
      tag.endingCurve = 0;
      tag.endingParameter = spline.lastParameter();
    }
    input.vertexBoundary.push_back(tag);
  }
  for (int i = 0; i < 3; ++i)
  {
    const VertexId a = 1 + i;
    const VertexId b = 1 + (i + 1) % 3;
    input.triangles.push_back({ { 0, a, b } });
    input.edgeControlPoints.push_back({ { test::mid(input.vertices[0], input.vertices[a]),
      spline.deBoorPoint(spline.middlePointIndex(i)),
      test::mid(input.vertices[b], input.vertices[0]) } });
  }
  return CurvedMesh::fromTriangles(input);
}

} // namespace

// A knot inserted by splitEdge (Boehm) is removed again: the old curve lies in the space
// of the remaining knots, so the least-squares refit reproduces it. 1e-12: the fit and the
// evaluations are a few dozen flops on coordinates of size 1 (rounding ~1e-15 each).
TEST(BoundaryDeletion, InsertedKnotIsRemovedExactly)
{
  CurvedMesh mesh = test::circleMesh(0.4, 12);
  expectValid(mesh);
  const QuadraticBSpline original = mesh.boundaryCurve(0, 0);
  const int piecesBefore = original.pieceCount();
  for (const int piece : { 3, 0, piecesBefore - 1 })
  {
    CurvedMesh work = mesh;
    const EdgeId e = work.boundaryEdges(0, 0)[piece];
    const SplitEdgeResult split = work.splitEdge(e, 0.37);
    ASSERT_TRUE(split.done()) << split.status.message();
    EXPECT_EQ(work.boundaryCurve(0, 0).pieceCount(), piecesBefore + 1);
    const BoundaryDeletionResult removed = removeBoundaryVertex(work, split.vertex);
    ASSERT_TRUE(removed.done()) << removed.status.message();
    EXPECT_EQ(removed.boundaryRefusal, BoundaryRefusal::None);
    EXPECT_LT(removed.deviation, 1e-12);
    const QuadraticBSpline back = work.boundaryCurve(0, 0);
    EXPECT_EQ(back.knots(), original.knots()); // the other knots are untouched
    EXPECT_LT(curveDistance(original, back), 1e-12);
    for (int i = 0; i < original.deBoorPointCount(); ++i)
    {
      EXPECT_LT((back.deBoorPoint(i) - original.deBoorPoint(i)).norm(), 1e-12);
    }
    // The vertices are the knot points of the curve (a and b moved by rounding only).
    for (int i = 0; i < piecesBefore; ++i)
    {
      EXPECT_LT((work.position(pieceStart(work, 0, 0, i)) - original.knotPoint(i)).norm(), 1e-12);
    }
    EXPECT_EQ(work.vertexCount(), mesh.vertexCount());
    expectValid(work);
  }
}

// The seam of a closed curve: a knot inserted at u_0 + 0.5 of a curve rotated so that
// this knot is u_0. Removing the seam vertex gives back the unrotated curve (compared
// point by point, the period is kept) and the next vertex becomes the seam.
TEST(BoundaryDeletion, SeamKnotIsRemovedExactly)
{
  const QuadraticBSpline circle = circleSpline(Point2::Zero(), 1.0, 12);
  QuadraticBSpline inserted = circle;
  ASSERT_EQ(inserted.insertKnot(0.5), 1);
  std::vector<double> knots(inserted.knots().begin() + 1, inserted.knots().end());
  knots.push_back(inserted.knot(1) + 12.0);
  PointList points(inserted.deBoorPoints().begin() + 1, inserted.deBoorPoints().end());
  points.push_back(inserted.deBoorPoint(0));
  BoundaryLoop loop;
  loop.curves.push_back(QuadraticBSpline(points, knots, true));
  EXPECT_LT(curveDistance(circle, loop.curves[0]), 1e-15);
  CurvedMesh mesh = meshOf(loop, 0.4);
  const VertexId seam = pieceStart(mesh, 0, 0, 0);
  EXPECT_EQ(mesh.vertex(seam).boundary.parameter, 0.5);
  const BoundaryDeletionResult removed = removeBoundaryVertex(mesh, seam);
  ASSERT_TRUE(removed.done()) << removed.status.message();
  const QuadraticBSpline back = mesh.boundaryCurve(0, 0);
  EXPECT_EQ(back.knot(0), 1.0);
  EXPECT_EQ(back.lastParameter(), 13.0);
  EXPECT_LT(curveDistance(circle, back), 1e-12);
  EXPECT_EQ(mesh.vertex(removed.b).boundary.endingCurve, 0);
  EXPECT_EQ(mesh.vertex(removed.b).boundary.endingParameter, 13.0);
  expectValid(mesh);
}

// A straight side of a rectangle lies in every spline space: removing any of its inner
// knots keeps it exactly; its corners are refused, the mesh bit-identical.
TEST(BoundaryDeletion, StraightSideAndCorners)
{
  CurvedMesh mesh = meshOf(rectangleLoop(Point2(0, 0), Point2(2, 1), 4, 2), 0.3);
  expectValid(mesh);
  const QuadraticBSpline bottom = mesh.boundaryCurve(0, 0);
  ASSERT_GE(bottom.pieceCount(), 4);
  const int piecesBefore = bottom.pieceCount();
  // Corners and ends: refused.
  for (const VertexId v : mesh.vertexIds())
  {
    if (mesh.vertex(v).corner)
    {
      const CurvedMesh before = mesh;
      const BoundaryDeletionResult refused = removeBoundaryVertex(mesh, v);
      EXPECT_FALSE(refused.done());
      EXPECT_EQ(refused.boundaryRefusal, BoundaryRefusal::Corner);
      EXPECT_EQ(refused.refusal, DeletionRefusal::BoundaryVertex);
      expectSameRecords(before, mesh);
    }
  }
  // The first inner knot (its neighbour a is the corner, which stays), then the middle.
  const VertexId corner = pieceStart(mesh, 0, 0, 0);
  const Point2 cornerPosition = mesh.position(corner);
  const BoundaryDeletionResult first = removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1));
  ASSERT_TRUE(first.done()) << first.status.message();
  EXPECT_EQ(first.a, corner);
  EXPECT_EQ(mesh.position(corner), cornerPosition); // bit for bit: a de Boor point
  const BoundaryDeletionResult middle = removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1));
  ASSERT_TRUE(middle.done()) << middle.status.message();
  const QuadraticBSpline after = mesh.boundaryCurve(0, 0);
  EXPECT_EQ(after.pieceCount(), piecesBefore - 2);
  // C(t) = (t / 2, 0) on the bottom side (knots 0..4 over x in [0, 2]) before and after.
  EXPECT_LT(curveDistance(after, bottom), 1e-12);
  EXPECT_LT(first.deviation, 1e-12);
  EXPECT_LT(middle.deviation, 1e-12);
  expectValid(mesh);
}

// Refusals leave the mesh bit-identical: a deviation above the bound, too few pieces, a
// curve that would cross the other loop of a thin annulus.
TEST(BoundaryDeletion, RefusalsLeaveTheMeshUnchanged)
{
  {
    // Merging two pieces of a 12-piece circle moves the curve by 4.0e-3 (relative 1.4e-3).
    CurvedMesh mesh = test::circleMesh(0.4, 12);
    const CurvedMesh before = mesh;
    BoundaryDeletionOptions options;
    options.maxDeviation = 1e-6;
    const BoundaryDeletionResult refused =
      removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 2), options);
    EXPECT_EQ(refused.boundaryRefusal, BoundaryRefusal::Deviation);
    EXPECT_EQ(refused.refusal, DeletionRefusal::Blocked);
    EXPECT_EQ(refused.status.code(), StatusCode::Degenerate);
    EXPECT_GT(refused.relativeDeviation, 1e-6);
    std::printf("12-piece circle: merging two pieces deviates by %.3g (relative %.3g)\n",
      refused.deviation, refused.relativeDeviation);
    expectSameRecords(before, mesh);
    options.maxDeviation = 1.0;
    const BoundaryDeletionResult done =
      removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 2), options);
    EXPECT_TRUE(done.done()) << done.status.message();
    EXPECT_EQ(done.deviation, refused.deviation); // the same fit, decided by the bound
    expectValid(mesh);
  }
  {
    // Three pieces: a knot removal would leave two.
    CurvedMesh mesh = threePieceDisk();
    expectValid(mesh);
    ASSERT_EQ(mesh.boundaryCurve(0, 0).pieceCount(), 3);
    const CurvedMesh before = mesh;
    BoundaryDeletionOptions options;
    options.maxDeviation = 1.0;
    const BoundaryDeletionResult refused =
      removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1), options);
    EXPECT_EQ(refused.boundaryRefusal, BoundaryRefusal::TooFewPieces);
    expectSameRecords(before, mesh);
  }
  {
    // A thin annulus (radii 1 and 0.97): removing outer knots one after the other (no
    // deviation bound) flattens the outer curve until it would cut a triangle or the
    // inner loop; every removal before that leaves a valid mesh.
    TriangulationResult result = triangulate(test::circleWithHole(0.97, 8), TriangulationSettings());
    ASSERT_TRUE(result.status.isOk()) << result.status.message();
    CurvedMesh& mesh = result.mesh;
    expectValid(mesh);
    BoundaryDeletionOptions options;
    options.maxDeviation = 1.0;
    BoundaryDeletionResult refused;
    CurvedMesh before = mesh;
    int removals = 0;
    while (mesh.boundaryCurve(0, 0).pieceCount() > 3)
    {
      before = mesh;
      refused = removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1), options);
      if (!refused.done())
      {
        break;
      }
      ++removals;
      ASSERT_TRUE(mesh.isValid()) << "after " << removals << " removals";
    }
    std::printf("thin annulus: %d outer knots removed, then %s\n", removals,
      boundaryRefusalName(refused.boundaryRefusal));
    EXPECT_FALSE(refused.done());
    EXPECT_TRUE(refused.boundaryRefusal == BoundaryRefusal::InvalidElement ||
      refused.boundaryRefusal == BoundaryRefusal::Crossing)
      << boundaryRefusalName(refused.boundaryRefusal) << ": " << refused.status.message();
    expectSameRecords(before, mesh);
    // The refusal came after the star was replaced: the rollback also put back the edge
    // lookup and the free lists, so the mesh goes on working.
    expectValid(mesh);
    for (const EdgeId e : mesh.edgeIds())
    {
      EXPECT_EQ(mesh.edgeBetween(mesh.edge(e).vertices[0], mesh.edge(e).vertices[1]), e);
    }
    const BoundaryDeletionResult onInner = removeBoundaryVertex(mesh, pieceStart(mesh, 1, 0, 1), options);
    EXPECT_TRUE(onInner.done()) << onInner.status.message();
    expectValid(mesh);
  }
}

// One BoundaryCurveIndex kept up to date through many removals (as coarsening does)
// decides exactly as a fresh index for every call: on the thin annulus, outer and inner
// knots removed in turn until the outer curve would cut the inner one.
TEST(BoundaryDeletion, SharedCurveIndexDecidesAsAFreshOne)
{
  TriangulationResult result = triangulate(test::circleWithHole(0.97, 16), TriangulationSettings());
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  CurvedMesh fresh = result.mesh;
  CurvedMesh shared = result.mesh;
  BoundaryCurveIndex curves(shared);
  ASSERT_EQ(curves.curves.size(), 2u);
  BoundaryDeletionOptions options;
  options.maxDeviation = 1.0;
  int done = 0;
  int refused = 0;
  int crossings = 0;
  for (int k = 0; k < 24; ++k)
  {
    const int loop = k % 3 == 2 ? 1 : 0; // two outer removals for one inner
    if (fresh.boundaryCurve(loop, 0).pieceCount() <= 3)
    {
      continue;
    }
    const VertexId v = pieceStart(fresh, loop, 0, 1 + k % 2);
    const BoundaryDeletionResult one = removeBoundaryVertex(fresh, v, options);
    const BoundaryDeletionResult other = removeBoundaryVertex(shared, v, options, curves);
    ASSERT_EQ(one.boundaryRefusal, other.boundaryRefusal) << "removal " << k;
    expectSameRecords(fresh, shared);
    done += one.done() ? 1 : 0;
    refused += one.done() ? 0 : 1;
    crossings += one.boundaryRefusal == BoundaryRefusal::Crossing ? 1 : 0;
  }
  std::printf("thin annulus, shared index: %d removals done, %d refused (%d crossings)\n", done,
    refused, crossings);
  EXPECT_GT(done, 4);
  EXPECT_GT(refused, 0);
  const BoundaryCurveIndex rebuilt(shared);
  ASSERT_EQ(rebuilt.curves.size(), curves.curves.size());
  for (std::size_t c = 0; c < curves.curves.size(); ++c)
  {
    // The box kept up to date is the box of the curve as the mesh now has it, bit for bit.
    EXPECT_TRUE(rebuilt.curves[c].box.min() == curves.curves[c].box.min()) << "curve " << c;
    EXPECT_TRUE(rebuilt.curves[c].box.max() == curves.curves[c].box.max()) << "curve " << c;
  }
  expectValid(shared);
}

TEST(BoundaryDeletion, BadInput)
{
  CurvedMesh mesh = test::circleMesh(0.4, 12);
  const CurvedMesh before = mesh;
  EXPECT_THROW(removeBoundaryVertex(mesh, -1), InputError);
  EXPECT_THROW(removeBoundaryVertex(mesh, mesh.vertexIdEnd()), InputError);
  VertexId interior = NoId;
  for (const VertexId v : mesh.vertexIds())
  {
    interior = mesh.vertex(v).boundary.isBoundary() ? interior : v;
  }
  ASSERT_NE(interior, NoId);
  EXPECT_THROW(removeBoundaryVertex(mesh, interior), InputError);
  BoundaryDeletionOptions options;
  options.maxDeviation = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1), options), InputError);
  options.maxDeviation = -1.0;
  EXPECT_THROW(removeBoundaryVertex(mesh, pieceStart(mesh, 0, 0, 1), options), InputError);
  expectSameRecords(before, mesh);
  EXPECT_STREQ(boundaryRefusalName(BoundaryRefusal::Crossing), "Crossing");
}

// The inner loop of an annulus runs clockwise: the domain is concave there, so the new
// piece bulges into the domain and the re-triangulated star reaches past the old chord.
// A knot inserted there by splitEdge comes out again exactly, and coarse removals on a
// refined hole keep the mesh valid.
TEST(BoundaryDeletion, InnerLoopOfAnAnnulus)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = 0.1;
  TriangulationResult result = triangulate(test::circleWithHole(0.5, 12), settings);
  ASSERT_TRUE(result.status.isOk()) << result.status.message();
  CurvedMesh& mesh = result.mesh;
  expectValid(mesh);
  const QuadraticBSpline original = mesh.boundaryCurve(1, 0);
  const SplitEdgeResult split = mesh.splitEdge(mesh.boundaryEdges(1, 0)[2], 0.5);
  ASSERT_TRUE(split.done()) << split.status.message();
  const BoundaryDeletionResult back = removeBoundaryVertex(mesh, split.vertex);
  ASSERT_TRUE(back.done()) << back.status.message();
  EXPECT_LT(curveDistance(original, mesh.boundaryCurve(1, 0)), 1e-12);
  expectValid(mesh);
  // Every other knot of the hole, where the bound allows it.
  int removed = 0;
  const int pieces = original.pieceCount();
  for (int k = 1; k < pieces / 2; ++k)
  {
    removed += removeBoundaryVertex(mesh, pieceStart(mesh, 1, 0, k)).done() ? 1 : 0;
  }
  std::printf("annulus hole: %d of %d knots removed\n", removed, pieces / 2 - 1);
  EXPECT_GT(removed, 0);
  EXPECT_EQ(mesh.boundaryCurve(1, 0).pieceCount(), pieces - removed);
  expectValid(mesh);
}

// The angle test on every knot of a 16-piece ellipse (axes 1 and 0.5, size bound 0.3),
// minAngle 0.6 (10 of its knots pass, 6 do not): a removal that is done leaves every
// triangle around a and b at or above the floor (min(minAngle, the smallest angle around
// v, a and b before)); one that is refused is refused for the angle, the mesh left as it
// was, and the same removal without the test leaves an angle below the floor there.
TEST(BoundaryDeletion, RemovalBelowTheAngleFloorIsRefused)
{
  BoundaryLoop loop;
  loop.curves.push_back(ellipseSpline(Point2::Zero(), 1.0, 0.5, 0.0, 16));
  const CurvedMesh mesh = test::meshOf(Boundary{ loop }, 0.3);
  BoundaryDeletionOptions options;
  options.maxDeviation = 1.0;
  options.restoreDelaunay = false; // the triangles as the test sees them
  options.minAngle = 0.6;
  BoundaryDeletionOptions untested = options;
  untested.minAngle = 0.0;
  int refusals = 0;
  int removals = 0;
  for (int piece = 0; piece < 16; ++piece)
  {
    const VertexId v = pieceStart(mesh, 0, 0, piece);
    const std::vector<VertexId> link = mesh.verticesAround(v);
    std::vector<TriangleId> around = mesh.trianglesAround(v);
    for (const VertexId w : { link.front(), link.back() })
    {
      const std::vector<TriangleId> more = mesh.trianglesAround(w);
      around.insert(around.end(), more.begin(), more.end());
    }
    const double floor = std::min(options.minAngle, smallestLogicalAngle(mesh, around));
    CurvedMesh work = mesh;
    const BoundaryDeletionResult result = removeBoundaryVertex(work, v, options);
    CurvedMesh without = mesh;
    const BoundaryDeletionResult plain = removeBoundaryVertex(without, v, untested);
    ASSERT_TRUE(plain.done()) << plain.status.message();
    // The triangles around a and b after the removal, and those among v's old link (the
    // hole): every triangle the removal creates or changes, and possibly a few more.
    std::vector<TriangleId> changed = without.trianglesAround(plain.a);
    const std::vector<TriangleId> atB = without.trianglesAround(plain.b);
    changed.insert(changed.end(), atB.begin(), atB.end());
    for (const TriangleId t : without.triangleIds())
    {
      const std::array<VertexId, 3>& corners = without.triangle(t).v;
      if (std::all_of(corners.begin(), corners.end(), [&](VertexId c)
            { return std::find(link.begin(), link.end(), c) != link.end(); }))
      {
        changed.push_back(t);
      }
    }
    if (result.done())
    {
      ++removals;
      std::vector<TriangleId> atAB = work.trianglesAround(result.a);
      const std::vector<TriangleId> more = work.trianglesAround(result.b);
      atAB.insert(atAB.end(), more.begin(), more.end());
      EXPECT_GE(smallestLogicalAngle(work, atAB), floor) << "knot " << piece;
      expectValid(work);
    }
    else
    {
      ++refusals;
      EXPECT_EQ(result.boundaryRefusal, BoundaryRefusal::AngleBound)
        << boundaryRefusalName(result.boundaryRefusal) << ": " << result.status.message();
      EXPECT_EQ(result.refusal, DeletionRefusal::AngleBound);
      expectSameRecords(mesh, work);
      EXPECT_LT(smallestLogicalAngle(without, changed), floor) << "knot " << piece;
    }
  }
  std::printf("16-piece ellipse, minAngle %g: %d knots removed, %d refused\n",
    options.minAngle, removals, refusals);
  EXPECT_GT(refusals, 0); // the test refused something
  EXPECT_GT(removals, 0); // and let something through
}
