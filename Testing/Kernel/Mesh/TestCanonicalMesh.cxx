// SPDX-License-Identifier: BSD-3-Clause
// canonicalMesh: the mesh rebuilt by fromTriangles from its own records, as a frame gives
// it back; idempotent, geometry unchanged, maps right.
#include "Mesh/CanonicalMesh.h"

#include "Geometry/MortonOrder.h"
#include "Geometry/Shapes.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/Maintenance.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace bezmesh
{
namespace
{
CurvedMesh meshOf(const Boundary& boundary, double maxSize)
{
  TriangulationSettings settings;
  settings.refinement.maxSize = maxSize;
  TriangulationResult r = triangulate(boundary, settings);
  EXPECT_TRUE(r.status.isOk()) << r.status.message();
  return r.mesh;
}

// A disc and a rectangle (closed curve, seam, chained open curves, corners), two objects.
CurvedMesh twoObjects()
{
  Boundary boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, 0.0), 1.0, 12) } },
    rectangleLoop(Point2(2.0, -1.0), Point2(4.0, 1.0), 3, 2) };
  return meshOf(boundary, 0.4);
}

// The same mesh after a step of a shear flow: flips, insertions, smoothing, compaction.
CurvedMesh shearedStep()
{
  SimulationSettings settings;
  settings.dt = 0.3;
  MeshSimulation simulation(twoObjects(), settings);
  const ShearField shear(1.0);
  const StepReport report = simulation.advance(shear);
  EXPECT_TRUE(report.status.isOk()) << report.status.message();
  return simulation.mesh();
}

void expectIdempotent(const CurvedMesh& mesh)
{
  const CurvedMesh once = canonicalMesh(mesh);
  const CurvedMesh twice = canonicalMesh(once);
  std::string why;
  EXPECT_TRUE(identicalRecords(once, twice, &why)) << why;
  EXPECT_TRUE(once.isValid(true));
}

// The geometry is unchanged: every old record has its image with the same data.
void expectSameGeometry(const CurvedMesh& mesh, const CurvedMesh& canonical, const CompactionMaps& maps)
{
  EXPECT_EQ(canonical.triangleCount(), mesh.triangleCount());
  EXPECT_EQ(canonical.edgeCount(), mesh.edgeCount());
  for (const VertexId v : mesh.vertexIds())
  {
    const VertexId w = maps.vertices[v];
    ASSERT_NE(w, NoId);
    EXPECT_EQ(canonical.position(w), mesh.position(v));
    EXPECT_EQ(canonical.vertex(w).corner, mesh.vertex(v).corner);
    EXPECT_EQ(canonical.vertex(w).boundary.loop, mesh.vertex(v).boundary.loop);
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    const EdgeId f = maps.edges[e];
    ASSERT_NE(f, NoId);
    EXPECT_EQ(canonical.controlPoint(f), mesh.controlPoint(e));
    const EdgeBoundaryTag& a = mesh.edge(e).boundary;
    const EdgeBoundaryTag& b = canonical.edge(f).boundary;
    EXPECT_EQ(a.loop, b.loop);
    EXPECT_EQ(a.curve, b.curve);
    EXPECT_EQ(a.piece, b.piece);
    if (a.isTagged())
    {
      EXPECT_EQ(a.startParameter, b.startParameter);
      EXPECT_EQ(a.endParameter, b.endParameter);
      // A tagged edge runs in its curve's direction in both meshes.
      EXPECT_EQ(maps.vertices[mesh.edge(e).vertices[0]], canonical.edge(f).vertices[0]);
    }
  }
  for (const TriangleId t : mesh.triangleIds())
  {
    const TriangleId u = maps.triangles[t];
    ASSERT_NE(u, NoId);
    EXPECT_EQ(canonical.triangle(u).objectId, mesh.triangle(t).objectId);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_EQ(canonical.triangle(u).v[i], maps.vertices[mesh.triangle(t).v[i]]);
      EXPECT_EQ(canonical.triangle(u).e[i], maps.edges[mesh.triangle(t).e[i]]);
    }
    EXPECT_EQ(canonical.bezierTriangle(u), mesh.bezierTriangle(t));
  }
  // The boundary B-splines are rebuilt bit for bit.
  ASSERT_EQ(canonical.loopCount(), mesh.loopCount());
  for (int l = 0; l < mesh.loopCount(); ++l)
  {
    ASSERT_EQ(canonical.curveCount(l), mesh.curveCount(l));
    for (int c = 0; c < mesh.curveCount(l); ++c)
    {
      const QuadraticBSpline a = mesh.boundaryCurve(l, c);
      const QuadraticBSpline b = canonical.boundaryCurve(l, c);
      ASSERT_EQ(a.deBoorPointCount(), b.deBoorPointCount());
      for (int i = 0; i < a.deBoorPointCount(); ++i)
      {
        EXPECT_EQ(a.deBoorPoint(i), b.deBoorPoint(i));
      }
      EXPECT_EQ(a.isClosed(), b.isClosed());
    }
  }
}

// A mesh with dead records and free lists: the sheared step maintained finer (insertions,
// flips) and then one triangle at the boundary removed, not compacted.
CurvedMesh meshWithDeadRecords()
{
  CurvedMesh mesh = shearedStep();
  MaintenanceSettings finer;
  finer.maxSize = 0.3;
  EXPECT_GT(maintainMesh(mesh, finer).circumcentres, 0);
  for (const TriangleId t : mesh.triangleIds())
  {
    const MeshTriangle& record = mesh.triangle(t);
    if (record.n[0] == NoId || record.n[1] == NoId || record.n[2] == NoId)
    {
      CurvedMeshBuilder(mesh).removeTriangle(t);
      break;
    }
  }
  EXPECT_LT(mesh.triangleCount(), mesh.triangleIdEnd());
  return mesh;
}

TEST(CanonicalMesh, TriangulatedMeshIsRebuiltWithTheSameGeometry)
{
  const CurvedMesh mesh = twoObjects();
  CompactionMaps maps;
  const CurvedMesh canonical = canonicalMesh(mesh, &maps);
  expectSameGeometry(mesh, canonical, maps);
  expectIdempotent(mesh);
  EXPECT_EQ(canonical.totalArea(), mesh.totalArea());
}

TEST(CanonicalMesh, MeshAfterAStepIsRebuiltAndIdempotent)
{
  const CurvedMesh mesh = shearedStep();
  CompactionMaps maps;
  const CurvedMesh canonical = canonicalMesh(mesh, &maps);
  expectSameGeometry(mesh, canonical, maps);
  expectIdempotent(mesh);
}

TEST(CanonicalMesh, SimulationStepsEndCanonicalCompactedMeshesDoNot)
{
  // MeshSimulation ends every step with the canonical mesh (what a frame gives back).
  const CurvedMesh stepped = shearedStep();
  std::string why;
  EXPECT_TRUE(identicalRecords(stepped, canonicalMesh(stepped), &why)) << why;
  // After insertions and flips, a compacted mesh's edges are not in fromTriangles order:
  // the reason canonicalMesh exists.
  CurvedMesh changed = stepped;
  MaintenanceSettings finer;
  finer.maxSize = 0.3;
  ASSERT_GT(maintainMesh(changed, finer).circumcentres, 0);
  changed.compact();
  const CurvedMesh canonical = canonicalMesh(changed);
  EXPECT_FALSE(identicalRecords(changed, canonical, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_TRUE(identicalRecords(canonical, canonicalMesh(canonical)));
}

TEST(CanonicalMesh, CanonicalStateMakesTheSameStepAsItsRebuiltCopy)
{
  // Two simulations from canonicalMesh(m) and canonicalMesh(canonicalMesh(m)) step alike.
  SimulationSettings settings;
  settings.dt = 0.2;
  const CurvedMesh start = canonicalMesh(shearedStep());
  MeshSimulation a(start, settings);
  MeshSimulation b(canonicalMesh(start), settings);
  const ShearField shear(1.0);
  ASSERT_TRUE(a.advance(shear).status.isOk());
  ASSERT_TRUE(b.advance(shear).status.isOk());
  std::string why;
  EXPECT_TRUE(identicalRecords(a.mesh(), b.mesh(), &why)) << why;
}

// CurvedMesh::sideBySide of canonical parts is fromTriangles of their joined inputs,
// record for record: a disc, then the two objects (closed curve, open curves, corners)
// with their loops numbered after the disc's, after a sheared step.
TEST(CanonicalMesh, PartsSideBySideAreTheirJoinedInputRebuilt)
{
  const CurvedMesh disc = canonicalMesh(CurvedMesh::fromTriangles(canonicalMeshInput(
    meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, 3.0), 1.0, 12) } } }, 0.3))));
  const CurvedMesh objects = canonicalMesh(shearedStep());
  ASSERT_EQ(objects.loopCount(), 2);
  const std::vector<std::vector<int>> loops{ { 2 }, { 0, 1 } };
  const CurvedMesh joined = CurvedMesh::sideBySide({ &disc, &objects }, loops);
  MeshInput input;
  appendMeshInput(input, canonicalMeshInput(disc), loops[0]);
  appendMeshInput(input, canonicalMeshInput(objects), loops[1]);
  std::string why;
  EXPECT_TRUE(identicalRecords(joined, CurvedMesh::fromTriangles(input), &why)) << why;
  EXPECT_TRUE(joined.isValid(true));
  EXPECT_EQ(joined.loopCount(), 3);
  EXPECT_EQ(joined.boundaryCurve(2, 0).deBoorPoints(), disc.boundaryCurve(0, 0).deBoorPoints());
  for (const EdgeId e : joined.edgeIds())
  {
    EXPECT_EQ(joined.edgeBetween(joined.edge(e).vertices[0], joined.edge(e).vertices[1]), e);
  }
  // Into a mesh with records of its own (and free lists): the same records.
  CurvedMesh into = meshWithDeadRecords();
  CurvedMeshBuilder(into).sideBySideFrom({ &disc, &objects }, loops);
  EXPECT_TRUE(identicalRecords(into, joined, &why)) << why;
  EXPECT_TRUE(into.isValid(true));
  EXPECT_THROW(CurvedMeshBuilder(into).sideBySideFrom({ &disc, &into }, loops), std::logic_error);
  EXPECT_EQ(CurvedMesh::sideBySide({}, {}).triangleCount(), 0);
  EXPECT_THROW(CurvedMesh::sideBySide({ &disc }, {}), InputError);
  EXPECT_THROW(CurvedMesh::sideBySide({ &disc, &objects }, { { 2 }, { 0 } }), InputError);
  CurvedMesh holed = objects;
  CurvedMeshBuilder(holed).removeTrianglesAround(holed.triangle(0).v[0]);
  EXPECT_THROW(CurvedMesh::sideBySide({ &holed }, { { 0, 1 } }), InputError);
}

// Parts copied on two threads give the records of the copy on one, into fresh storage,
// into storage of a larger or a smaller mesh, and an unmapped loop still leaves `into`
// empty.
TEST(CanonicalMesh, PartsSideBySideOnThreadsAreTheSame)
{
  const CurvedMesh disc = canonicalMesh(CurvedMesh::fromTriangles(canonicalMeshInput(
    meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2(0.0, 3.0), 1.0, 12) } } }, 0.3))));
  const CurvedMesh objects = canonicalMesh(shearedStep());
  std::vector<const CurvedMesh*> parts;
  std::vector<std::vector<int>> loops;
  int loop = 0;
  for (int k = 0; k < 30; ++k)
  {
    const bool isDisc = k % 3 != 1;
    parts.push_back(isDisc ? &disc : &objects);
    loops.push_back(isDisc ? std::vector<int>{ loop } : std::vector<int>{ loop + 1, loop });
    loop += isDisc ? 1 : 2;
  }
  const CurvedMesh serial = CurvedMesh::sideBySide(parts, loops);
  const ParallelFor twoThreads = threadedFor(2);
  std::string why;
  CurvedMesh into;
  CurvedMeshBuilder(into).sideBySideFrom(parts, loops, twoThreads);
  EXPECT_TRUE(identicalRecords(into, serial, &why)) << why;
  for (const EdgeId e : into.edgeIds())
  {
    ASSERT_EQ(into.edgeBetween(into.edge(e).vertices[0], into.edge(e).vertices[1]), e);
  }
  EXPECT_TRUE(into.isValid(true));
  const std::vector<const CurvedMesh*> fewer(parts.begin(), parts.begin() + 7);
  const std::vector<std::vector<int>> fewerLoops(loops.begin(), loops.begin() + 7);
  CurvedMeshBuilder(into).sideBySideFrom(fewer, fewerLoops, twoThreads); // from a larger mesh
  EXPECT_TRUE(identicalRecords(into, CurvedMesh::sideBySide(fewer, fewerLoops), &why)) << why;
  CurvedMeshBuilder(into).sideBySideFrom(parts, loops, twoThreads); // and back to a larger one
  EXPECT_TRUE(identicalRecords(into, serial, &why)) << why;
  std::vector<std::vector<int>> unmapped = loops;
  unmapped[19] = {}; // part 19 is a disc: its loop 0 is not mapped
  EXPECT_THROW(CurvedMeshBuilder(into).sideBySideFrom(parts, unmapped, twoThreads), InputError);
  EXPECT_EQ(into.triangleCount(), 0);
  EXPECT_EQ(into.triangleIdEnd(), 0);
}

// copyFrom gives a copy, whatever the storage held before (nothing, a larger mesh, a
// smaller one): the same records, and the same free lists and edge lookups, which the same
// maintenance of both then shows.
TEST(CanonicalMesh, CopyFromIsACopyInAnyStorage)
{
  CurvedMesh coarsened = shearedStep();
  MaintenanceSettings settings;
  ASSERT_GT(coarsenMesh(coarsened, settings).deletions, 0); // dead records, free ids
  settings.maxSize = 0.15;
  CurvedMesh expected = coarsened;
  const MaintenanceReport refined = maintainMesh(expected, settings);
  ASSERT_GT(refined.circumcentres + refined.boundarySplits, 0);
  const CurvedMesh larger = meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2::Zero(), 3.0, 24) } } }, 0.1);
  const CurvedMesh smaller = meshOf(Boundary{ BoundaryLoop{ { circleSpline(Point2::Zero(), 1.0, 12) } } }, 0.8);
  ASSERT_GT(larger.edgeIdEnd(), coarsened.edgeIdEnd());
  ASSERT_LT(smaller.edgeIdEnd(), coarsened.edgeIdEnd());
  for (const CurvedMesh* before : { static_cast<const CurvedMesh*>(nullptr), &larger, &smaller })
  {
    CurvedMesh copy = before ? *before : CurvedMesh();
    CurvedMeshBuilder(copy).copyFrom(coarsened);
    std::string why;
    EXPECT_TRUE(identicalRecords(copy, coarsened, &why)) << why;
    for (const EdgeId e : copy.edgeIds())
    {
      ASSERT_EQ(copy.edgeBetween(copy.edge(e).vertices[0], copy.edge(e).vertices[1]), e);
    }
    const MaintenanceReport again = maintainMesh(copy, settings);
    EXPECT_EQ(again.circumcentres, refined.circumcentres);
    EXPECT_TRUE(identicalRecords(copy, expected, &why)) << why;
  }
}

TEST(CanonicalMesh, DeadRecordsAndIsolatedVerticesAreDropped)
{
  CurvedMesh mesh = twoObjects();
  const int triangles = mesh.triangleCount();
  // Remove one triangle at the boundary; an isolated vertex is added too.
  TriangleId boundaryTriangle = NoId;
  for (const TriangleId t : mesh.triangleIds())
  {
    for (int i = 0; i < 3 && boundaryTriangle == NoId; ++i)
    {
      if (mesh.triangle(t).n[i] == NoId)
      {
        boundaryTriangle = t;
      }
    }
  }
  ASSERT_NE(boundaryTriangle, NoId);
  CurvedMeshBuilder(mesh).removeTriangle(boundaryTriangle);
  const VertexId isolated = CurvedMeshBuilder(mesh).addVertex(Point2(10.0, 10.0));
  CompactionMaps maps;
  const CurvedMesh canonical = canonicalMesh(mesh, &maps);
  EXPECT_EQ(canonical.triangleCount(), triangles - 1);
  EXPECT_EQ(maps.triangles[boundaryTriangle], NoId);
  EXPECT_EQ(maps.vertices[isolated], NoId);
  EXPECT_EQ(canonical.vertexIdEnd(), canonical.vertexCount());
  EXPECT_EQ(canonical.edgeIdEnd(), canonical.edgeCount());
  EXPECT_EQ(canonical.triangleIdEnd(), canonical.triangleCount());
  for (VertexId v = 0; v < canonical.vertexIdEnd(); ++v)
  {
    EXPECT_NE(canonical.vertex(v).triangle, NoId);
  }
}

// canonicalMesh renumbers the records directly; fromTriangles of canonicalMeshInput looks
// every edge up again. Both must give the same records, bit for bit, and the same lookup.
TEST(CanonicalMesh, IsFromTrianglesOfItsInput)
{
  for (const CurvedMesh& mesh : { twoObjects(), shearedStep(), meshWithDeadRecords() })
  {
    const CurvedMesh canonical = canonicalMesh(mesh);
    std::string why;
    const CurvedMesh slow = CurvedMesh::fromTriangles(canonicalMeshInput(mesh));
    EXPECT_TRUE(identicalRecords(canonical, slow, &why)) << why;
    for (const EdgeId e : canonical.edgeIds())
    {
      const MeshEdge& edge = canonical.edge(e);
      EXPECT_EQ(canonical.edgeBetween(edge.vertices[0], edge.vertices[1]), e);
    }
    // (The removed triangle opened a loop: that mesh is not valid, nor its renumbering.)
    EXPECT_EQ(canonical.isValid(), mesh.isValid());
  }
}

// The input renumberFrom stands for, built the slow way: the canonical input with its
// vertices and triangles permuted (vertex k of the result is vertex vertexOrder[k] of the
// canonical input, triangle k its triangle triangleOrder[k]).
MeshInput permutedInput(const MeshInput& input, const std::vector<VertexId>& vertexOrder,
  const std::vector<TriangleId>& triangleOrder)
{
  std::vector<VertexId> position(vertexOrder.size());
  MeshInput permuted;
  for (std::size_t k = 0; k < vertexOrder.size(); ++k)
  {
    position[vertexOrder[k]] = static_cast<VertexId>(k);
    permuted.vertices.push_back(input.vertices[vertexOrder[k]]);
    permuted.vertexBoundary.push_back(input.vertexBoundary[vertexOrder[k]]);
    permuted.corners.push_back(input.corners[vertexOrder[k]]);
  }
  for (const TriangleId t : triangleOrder)
  {
    std::array<VertexId, 3> v = input.triangles[t];
    for (VertexId& corner : v)
    {
      corner = position[corner];
    }
    permuted.triangles.push_back(v);
    permuted.edgeControlPoints.push_back(input.edgeControlPoints[t]);
    permuted.objectIds.push_back(input.objectIds[t]);
  }
  return permuted;
}

std::vector<std::int32_t> shuffledIds(std::int32_t count, std::mt19937& random)
{
  std::vector<std::int32_t> ids(static_cast<std::size_t>(count));
  std::iota(ids.begin(), ids.end(), 0);
  std::shuffle(ids.begin(), ids.end(), random);
  return ids;
}

// Any order: renumberFrom is fromTriangles of the records in that order; the target's
// old contents (a bigger mesh, another run's free lists) leave no trace.
TEST(CanonicalMesh, RenumberIntoAnyOrderIsFromTrianglesOfThatOrder)
{
  std::mt19937 random(7);
  const CurvedMesh mesh = canonicalMesh(shearedStep());
  CurvedMesh into = meshWithDeadRecords();
  into.setValidityOptions(SubdivisionOptions{ 5, 0.0 });
  for (int trial = 0; trial < 3; ++trial)
  {
    const std::vector<VertexId> vertices = shuffledIds(mesh.vertexCount(), random);
    const std::vector<TriangleId> triangles = shuffledIds(mesh.triangleCount(), random);
    CompactionMaps maps;
    CurvedMeshBuilder(into).renumberFrom(mesh, vertices, triangles, maps);
    const CurvedMesh slow =
      CurvedMesh::fromTriangles(permutedInput(canonicalMeshInput(mesh), vertices, triangles));
    std::string why;
    EXPECT_TRUE(identicalRecords(into, slow, &why)) << why;
    EXPECT_EQ(into.validityOptions().maxSubTriangles, mesh.validityOptions().maxSubTriangles);
    EXPECT_TRUE(into.isValid(true));
    for (std::size_t k = 0; k < vertices.size(); ++k)
    {
      EXPECT_EQ(maps.vertices[vertices[k]], static_cast<VertexId>(k));
    }
    for (const EdgeId e : mesh.edgeIds())
    {
      const MeshEdge& edge = mesh.edge(e);
      EXPECT_EQ(maps.edges[e],
        into.edgeBetween(maps.vertices[edge.vertices[0]], maps.vertices[edge.vertices[1]]));
    }
    // New records come from the end, as in a fresh mesh.
    const VertexId added = CurvedMeshBuilder(into).addVertex(Point2(9.0, 9.0));
    EXPECT_EQ(added, into.vertexIdEnd() - 1);
  }
}

TEST(CanonicalMesh, RenumberIntoRefusesListsThatAreNotTheMesh)
{
  const CurvedMesh mesh = canonicalMesh(twoObjects());
  const std::vector<VertexId> vertices = mesh.vertexIds();
  const std::vector<TriangleId> triangles = mesh.triangleIds();
  CurvedMesh into = mesh;
  CompactionMaps maps;
  auto refused = [&](std::vector<VertexId> v, std::vector<TriangleId> t)
  {
    EXPECT_THROW(CurvedMeshBuilder(into).renumberFrom(mesh, v, t, maps), InputError);
    EXPECT_EQ(into.triangleIdEnd(), 0); // left empty
    EXPECT_EQ(into.vertexIdEnd(), 0);
  };
  std::vector<VertexId> repeated = vertices;
  repeated[1] = repeated[0];
  refused(repeated, triangles);
  // One missing:
  refused(std::vector<VertexId>(vertices.begin() + 1, vertices.end()), triangles);
  std::vector<VertexId> extra = vertices;
  CurvedMesh withIsolated = mesh;
  extra.push_back(CurvedMeshBuilder(withIsolated).addVertex(Point2(9.0, 9.0)));
  EXPECT_THROW(CurvedMeshBuilder(into).renumberFrom(withIsolated, extra, triangles, maps),
    InputError); // unused
  refused(vertices, { triangles[0], triangles[0] });
  refused(vertices, { mesh.triangleIdEnd() });
  EXPECT_THROW(
    CurvedMeshBuilder(const_cast<CurvedMesh&>(mesh)).renumberFrom(mesh, vertices, triangles, maps),
    std::logic_error);
  // and the lists of the mesh are fine
  CurvedMeshBuilder(into).renumberFrom(mesh, vertices, triangles, maps);
  EXPECT_TRUE(identicalRecords(into, mesh));
}

// The triangles' centroids along the Z curve, in id order, is the identity order.
void expectMortonOrdered(const CurvedMesh& mesh)
{
  PointList centroids;
  for (const TriangleId t : mesh.triangleIds())
  {
    const std::array<Point2, 3> p = mesh.logicalTriangle(t);
    centroids.push_back((p[0] + p[1] + p[2]) / 3.0);
  }
  const std::vector<std::int32_t> order = mortonOrder(centroids);
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    ASSERT_EQ(order[k], static_cast<std::int32_t>(k));
  }
}

TEST(CanonicalMesh, SpatiallyOrderedMeshIsCanonicalAndAlongTheMortonCurve)
{
  const CurvedMesh mesh = meshWithDeadRecords();
  CompactionMaps maps;
  const CurvedMesh ordered = spatiallyOrderedMesh(mesh, &maps);
  expectMortonOrdered(ordered);
  std::string why;
  EXPECT_TRUE(identicalRecords(ordered, canonicalMesh(ordered), &why)) << why;
  EXPECT_EQ(ordered.triangleCount(), mesh.triangleCount());
  for (const TriangleId t : mesh.triangleIds())
  {
    EXPECT_EQ(ordered.bezierTriangle(maps.triangles[t]), mesh.bezierTriangle(t));
    EXPECT_EQ(ordered.triangle(maps.triangles[t]).objectId, mesh.triangle(t).objectId);
  }
  // Vertices in the order the triangles first reach them.
  VertexId reached = 0;
  for (const TriangleId t : ordered.triangleIds())
  {
    for (const VertexId v : ordered.triangle(t).v)
    {
      ASSERT_LE(v, reached);
      reached = std::max<VertexId>(reached, v + 1);
    }
  }
}

TEST(CanonicalMesh, ACoarseningStepEndsSpatiallyOrdered)
{
  SimulationSettings settings;
  settings.dt = 0.05;
  settings.coarsenEvery = 2;
  MeshSimulation simulation(twoObjects(), settings);
  const ShearField shear(1.0);
  ASSERT_TRUE(simulation.advance(shear).status.isOk());
  const StepReport coarsening = simulation.advance(shear);
  ASSERT_TRUE(coarsening.status.isOk()) << coarsening.status.message();
  ASSERT_TRUE(coarsening.coarsened);
  // Each object (a part of the joined mesh) is ordered on its own, the parts in order.
  const CurvedMesh& mesh = simulation.mesh();
  std::string why;
  EXPECT_TRUE(identicalRecords(mesh, canonicalMesh(mesh), &why)) << why;
  for (int object = 0; object < 2; ++object)
  {
    PointList centroids;
    for (const TriangleId t : mesh.triangleIds())
    {
      if (mesh.triangle(t).objectId == object)
      {
        const std::array<Point2, 3> p = mesh.logicalTriangle(t);
        centroids.push_back((p[0] + p[1] + p[2]) / 3.0);
      }
    }
    const std::vector<std::int32_t> order = mortonOrder(centroids);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      ASSERT_EQ(order[k], static_cast<std::int32_t>(k)) << "object " << object;
    }
  }
}

TEST(CanonicalMesh, ValidityOptionsAreKept)
{
  CurvedMesh mesh = twoObjects();
  mesh.setValidityOptions(SubdivisionOptions{ 77, 0.0 });
  EXPECT_EQ(canonicalMesh(mesh).validityOptions().maxSubTriangles, 77);
}

TEST(CanonicalMesh, EmptyMeshGivesAnEmptyMesh)
{
  const CurvedMesh canonical = canonicalMesh(CurvedMesh());
  EXPECT_EQ(canonical.triangleCount(), 0);
  EXPECT_EQ(canonical.vertexCount(), 0);
}

TEST(CanonicalMesh, IdenticalRecordsNamesTheFirstDifference)
{
  const CurvedMesh mesh = canonicalMesh(twoObjects());
  CurvedMesh moved = mesh;
  CurvedMeshBuilder(moved).setVertexPosition(
    3, mesh.position(3) + Point2(0.0, std::ldexp(1.0, -40)));
  std::string why;
  EXPECT_FALSE(identicalRecords(mesh, moved, &why));
  EXPECT_EQ(why, "vertex 3 differs");
  CurvedMesh negativeZero = mesh;
  // -0.0 == 0.0 but the bits differ: a bit-for-bit comparison must see it.
  const VertexId v = 0;
  Point2 p = mesh.position(v);
  if (p.x() == 0.0)
  {
    p.x() = std::signbit(p.x()) ? 0.0 : -0.0;
    CurvedMeshBuilder(negativeZero).setVertexPosition(v, p);
    EXPECT_FALSE(identicalRecords(mesh, negativeZero));
  }
  EXPECT_TRUE(identicalRecords(mesh, mesh));
}
} // namespace
} // namespace bezmesh
