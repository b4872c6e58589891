// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/FieldTransfer.h"

#include "../Mesh/MeshTestSupport.h"
#include "OperationsTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace bezmesh
{
namespace
{

using Function = std::function<std::vector<double>(const Point2&)>;

// A linear vector field (2 components) of size O(1) on the unit disc.
std::vector<double> linearField(const Point2& p)
{
  return { 0.7 + 1.3 * p.x() - 2.1 * p.y(), 3.0 - 0.4 * p.x() + 0.9 * p.y() };
}

std::vector<double> quadraticField(const Point2& p)
{
  const double x = p.x();
  const double y = p.y();
  return { 1.0 + x - 2.0 * y + 0.3 * x * x - 0.7 * x * y + 0.5 * y * y };
}

std::vector<double> smoothField(const Point2& p)
{
  return { std::sin(p.x()) * std::cos(p.y()) };
}

// Largest difference between the stored nodal values and f at the nodes.
double nodalError(const CurvedMesh& mesh, const NodeFields& fields, int field, const Function& f)
{
  double error = 0.0;
  auto compare = [&](const double* values, const Point2& p)
  {
    const std::vector<double> exact = f(p);
    for (std::size_t c = 0; c < exact.size(); ++c)
    {
      error = std::max(error, std::abs(values[c] - exact[c]));
    }
  };
  for (const VertexId v : mesh.vertexIds())
  {
    compare(fields.vertexValues(field, v), mesh.position(v));
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    compare(fields.edgeValues(field, e), midEdgeNode(mesh, e));
  }
  return error;
}

// Largest difference between the interpolant and f(B(xi)) at points inside every element.
double sampledError(const CurvedMesh& mesh, const NodeFields& fields, int field, const Function& f)
{
  const Barycentric samples[] = { { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 }, { 0.6, 0.3, 0.1 },
    { 0.1, 0.15, 0.75 }, { 0.25, 0.7, 0.05 }, { 0.45, 0.1, 0.45 } };
  double error = 0.0;
  for (const TriangleId t : mesh.triangleIds())
  {
    const BezierTriangle<Point2> b = toBezierTriangle(mesh.bezierTriangle(t));
    for (const Barycentric& xi : samples)
    {
      const std::vector<double> value = fields.interpolate(mesh, field, t, xi);
      const std::vector<double> exact = f(b.evaluate(xi));
      for (std::size_t c = 0; c < exact.size(); ++c)
      {
        error = std::max(error, std::abs(value[c] - exact[c]));
      }
    }
  }
  return error;
}

std::vector<EdgeId> interiorEdges(const CurvedMesh& mesh)
{
  std::vector<EdgeId> edges;
  for (const EdgeId e : mesh.edgeIds())
  {
    if (!mesh.isConstraint(e))
    {
      edges.push_back(e);
    }
  }
  return edges;
}

std::vector<VertexId> interiorVertices(const CurvedMesh& mesh)
{
  std::vector<VertexId> vertices;
  for (const VertexId v : mesh.vertexIds())
  {
    if (!isBoundaryVertex(mesh, v))
    {
      vertices.push_back(v);
    }
  }
  return vertices;
}

// Bends interior edges sideways (certified moves; refused ones stay straight) so that
// the elements are curved everywhere, not only at the boundary. Returns how many moved.
int bendInteriorEdges(CurvedMesh& mesh, double amount)
{
  int moved = 0;
  int k = 0;
  for (const EdgeId e : interiorEdges(mesh))
  {
    const MeshEdge& edge = mesh.edge(e);
    const Point2 chord = mesh.position(edge.vertices[1]) - mesh.position(edge.vertices[0]);
    const double side = (k++ % 2 == 0) ? amount : -amount;
    const Point2 target = mesh.controlPoint(e) + side * Point2(-chord.y(), chord.x());
    moved += mesh.moveEdgeControlPoint(e, target).done() ? 1 : 0;
  }
  return moved;
}

CurvedMesh curvedCircleMesh(double maxSize)
{
  CurvedMesh mesh = test::circleMesh(maxSize, 12);
  EXPECT_GT(bendInteriorEdges(mesh, 0.15), static_cast<int>(interiorEdges(mesh).size()) / 2);
  return mesh;
}

// The unit square cut into n x n squares, each split by a diagonal; straight edges.
CurvedMesh straightSquareMesh(int n)
{
  MeshInput input;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      input.vertices.emplace_back(static_cast<double>(i) / n, static_cast<double>(j) / n);
    }
  }
  auto id = [n](int i, int j) { return static_cast<VertexId>(j * (n + 1) + i); };
  auto add = [&input](VertexId a, VertexId b, VertexId c)
  {
    input.triangles.push_back({ { a, b, c } });
    const Point2& pa = input.vertices[a];
    const Point2& pb = input.vertices[b];
    const Point2& pc = input.vertices[c];
    input.edgeControlPoints.push_back(
      { { test::mid(pa, pb), test::mid(pb, pc), test::mid(pc, pa) } });
  };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      add(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return CurvedMesh::fromTriangles(input);
}

// Largest distance of a control point from its chord's midpoint, relative to the chord.
double largestBend(const CurvedMesh& mesh)
{
  double bend = 0.0;
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    const Point2& a = mesh.position(edge.vertices[0]);
    const Point2& b = mesh.position(edge.vertices[1]);
    bend = std::max(bend, (edge.controlPoint - test::mid(a, b)).norm() / (b - a).norm());
  }
  return bend;
}

double longestEdge(const CurvedMesh& mesh)
{
  double h = 0.0;
  for (const EdgeId e : mesh.edgeIds())
  {
    const MeshEdge& edge = mesh.edge(e);
    h = std::max(h, (mesh.position(edge.vertices[1]) - mesh.position(edge.vertices[0])).norm());
  }
  return h;
}

Point2 centroidOf(const CurvedMesh& mesh, TriangleId t)
{
  return toBezierTriangle(mesh.bezierTriangle(t)).evaluate({ 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 });
}

// Insertions at curved centroids, interior and boundary edge splits, Lawson flips,
// control-point smoothing, curved flips and deletions, all carrying the fields.
// With `curving`, also control-point smoothing and flips that keep the old control point:
// they bend elements by O(h) (not O(h^2) as a smooth boundary does).
void operateOn(
  CurvedMesh& mesh, NodeFields& fields, FieldTransferReport& report, int stride, bool curving)
{
  const std::vector<TriangleId> triangles = mesh.triangleIds();
  for (std::size_t i = 0; i < triangles.size(); i += stride)
  {
    const InsertResult r =
      insertInTriangleWithFields(mesh, fields, triangles[i], centroidOf(mesh, triangles[i]), &report);
    EXPECT_TRUE(r.done()) << r.status.message();
  }
  const std::vector<EdgeId> edges = mesh.edgeIds();
  for (std::size_t i = 0; i < edges.size(); i += stride)
  {
    if (mesh.isEdgeAlive(edges[i]))
    {
      splitEdgeWithFields(mesh, fields, edges[i], mesh.isBoundaryEdge(edges[i]) ? 0.5 : 0.4, &report);
    }
  }
  restoreDelaunayWithFields(mesh, fields, DelaunayOptions(), &report);
  const std::vector<EdgeId> inner = interiorEdges(mesh);
  for (std::size_t i = 0; curving && i < inner.size(); i += 2 * stride)
  {
    smoothEdgeWithFields(mesh, fields, inner[i], SmoothingOptions(), &report);
  }
  for (std::size_t i = 1; i < inner.size(); i += 2 * stride)
  {
    if (mesh.isEdgeAlive(inner[i]) && !mesh.isConstraint(inner[i]))
    {
      flipEdgeWithFields(mesh, fields, inner[i],
        curving ? FlipPolicy::KeepControlPoint : FlipPolicy::Straighten, &report);
    }
  }
  const std::vector<VertexId> vertices = interiorVertices(mesh);
  for (std::size_t i = 0; i < vertices.size(); i += stride)
  {
    deleteVertexWithFields(mesh, fields, vertices[i], VertexDeletionOptions(), &report);
  }
}

// Every element certified valid and the topology and boundary intact (the operations
// here need not leave the mesh Delaunay).
bool validElements(const CurvedMesh& mesh)
{
  MeshCheckOptions options;
  options.checkDelaunay = false;
  const MeshCheckReport report = mesh.check(options);
  for (const std::string& message : report.messages)
  {
    ADD_FAILURE() << message;
  }
  return report.valid;
}

// Exactness of a linear field: the transfer evaluates sum N_i f_i = f(B(xi)) at Newton's
// xi (residual at rounding level), so only rounding remains: values are O(5), a few
// hundred operations each add O(1e-16 * 5); 1e-13 relative leaves room for that.
constexpr double linearTolerance = 5e-13;

TEST(NodeFields, AddFindAndStorage)
{
  NodeFields fields;
  EXPECT_EQ(fields.fieldCount(), 0);
  EXPECT_EQ(fields.addField("concentration", 1), 0);
  EXPECT_EQ(fields.addField("velocity", 2), 1);
  EXPECT_EQ(fields.fieldCount(), 2);
  EXPECT_EQ(fields.findField("velocity"), 1);
  EXPECT_EQ(fields.findField("pressure"), -1);
  EXPECT_EQ(fields.name(0), "concentration");
  EXPECT_EQ(fields.components(1), 2);

  const NodeFields& constant = fields;
  EXPECT_EQ(constant.vertexValues(1, 1000)[1], 0.0); // never written: zero, no growth
  fields.vertexValues(1, 7)[1] = 2.5;
  fields.edgeValues(0, 3)[0] = -1.0;
  EXPECT_EQ(constant.vertexValues(1, 7)[1], 2.5);
  EXPECT_EQ(constant.vertexValues(1, 7)[0], 0.0);
  EXPECT_EQ(constant.vertexValues(1, 6)[1], 0.0);
  EXPECT_EQ(constant.edgeValues(0, 3)[0], -1.0);
  EXPECT_EQ(constant.edgeValues(0, 4)[0], 0.0);
  EXPECT_EQ(constant.vertexValues(0, 7)[0], 0.0); // fields are separate
}

TEST(NodeFields, BadInput)
{
  NodeFields fields;
  fields.addField("c", 1);
  EXPECT_THROW(fields.addField("", 1), InputError);
  EXPECT_THROW(fields.addField("c", 1), InputError);
  EXPECT_THROW(fields.addField("d", 0), InputError);
  EXPECT_THROW(fields.addField("d", -2), InputError);
  EXPECT_EQ(fields.fieldCount(), 1);
  EXPECT_THROW(fields.vertexValues(fields.findField("unknown"), 0), InputError);
  EXPECT_THROW(fields.edgeValues(1, 0), InputError);
  EXPECT_THROW(fields.name(3), InputError);
  EXPECT_THROW(fields.components(-1), InputError);
  EXPECT_THROW(fields.vertexValues(0, -1), InputError);
  EXPECT_THROW(fields.edgeValues(0, -5), InputError);

  const CurvedMesh mesh = straightSquareMesh(2);
  EXPECT_THROW(fields.setFromFunction(mesh, 0, linearField), InputError); // 2 values, 1 wanted
  EXPECT_THROW(fields.setFromFunction(mesh, 0,
                 [](const Point2&) { return std::vector<double>{ std::nan("") }; }),
    InputError);
  EXPECT_THROW(fields.setFromFunction(mesh, 2, smoothField), InputError);
  fields.setFromFunction(mesh, 0, smoothField);
  EXPECT_THROW(fields.interpolate(mesh, 0, 999, { 1.0, 0.0, 0.0 }), InputError);
  EXPECT_THROW(fields.interpolate(mesh, 0, 0, { std::nan(""), 0.5, 0.5 }), InputError);
  EXPECT_THROW(fields.interpolate(mesh, 1, 0, { 1.0, 0.0, 0.0 }), InputError);
}

TEST(NodeFields, InterpolantIsIsoparametric)
{
  // Linear fields are exact on curved elements, quadratic ones on straight elements, and
  // at the nodes the interpolant is the nodal value.
  const CurvedMesh curved = curvedCircleMesh(0.4);
  NodeFields fields;
  const int linear = fields.addField("linear", 2);
  const int quadratic = fields.addField("quadratic", 1);
  fields.setFromFunction(curved, linear, linearField);
  fields.setFromFunction(curved, quadratic, quadraticField);
  EXPECT_LT(sampledError(curved, fields, linear, linearField), 1e-14 * 5);
  // Not exact on curved elements: the test can tell (f o B is quartic there).
  EXPECT_GT(sampledError(curved, fields, quadratic, quadraticField), 1e-6);
  const TriangleId t = curved.triangleIds().front();
  EXPECT_EQ(fields.interpolate(curved, quadratic, t, { 0.0, 1.0, 0.0 })[0],
    fields.vertexValues(quadratic, curved.triangle(t).v[1])[0]);
  EXPECT_EQ(fields.interpolate(curved, quadratic, t, { 0.5, 0.5, 0.0 })[0],
    fields.edgeValues(quadratic, curved.triangle(t).e[0])[0]);

  const CurvedMesh straight = straightSquareMesh(4);
  fields.setFromFunction(straight, quadratic, quadraticField);
  EXPECT_LT(sampledError(straight, fields, quadratic, quadraticField), 1e-14 * 5);
}

TEST(FieldTransfer, FlipKeepsOldNodesBitForBit)
{
  CurvedMesh mesh = curvedCircleMesh(0.4);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  int flips = 0;
  for (const EdgeId e : interiorEdges(mesh))
  {
    if (!mesh.canFlip(e).done())
    {
      continue;
    }
    const MeshEdge old = mesh.edge(e);
    const std::vector<TriangleId> star = { old.triangles[0], old.triangles[1] };
    // The four outer vertices and edges: their values must come back unchanged.
    std::vector<std::pair<EdgeId, double>> outer;
    for (const TriangleId t : star)
    {
      for (const EdgeId x : mesh.triangle(t).e)
      {
        if (x != e)
        {
          outer.emplace_back(x, fields.edgeValues(field, x)[0]);
        }
      }
    }
    FieldTransferReport report;
    const FlipResult r = flipEdgeWithFields(mesh, fields, e, FlipPolicy::KeepControlPoint, &report);
    ASSERT_TRUE(r.done());
    EXPECT_EQ(report.nodesKept, 8);        // 4 vertices, 4 outer edges
    EXPECT_EQ(report.nodesInterpolated, 1); // the new diagonal's mid node
    EXPECT_EQ(report.nodesExtrapolated, 0);
    for (const auto& [x, value] : outer)
    {
      EXPECT_EQ(fields.edgeValues(field, x)[0], value);
    }
    if (++flips == 10)
    {
      break;
    }
  }
  EXPECT_EQ(flips, 10);
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesFlipsOfBothPolicies)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  FieldTransferReport report;
  int flips = 0;
  int k = 0;
  for (const EdgeId e : interiorEdges(mesh))
  {
    const FlipPolicy policy = (k++ % 2) ? FlipPolicy::Straighten : FlipPolicy::KeepControlPoint;
    flips += flipEdgeWithFields(mesh, fields, e, policy, &report).done() ? 1 : 0;
  }
  EXPECT_GT(flips, 20);
  EXPECT_EQ(report.nodesInterpolated, flips);
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_TRUE(validElements(mesh));
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesInsertions)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  FieldTransferReport report;
  int inserted = 0;
  for (const TriangleId t : mesh.triangleIds())
  {
    FieldTransferReport one;
    const InsertResult r = (t % 2)
      ? insertInTriangleWithFields(mesh, fields, t, centroidOf(mesh, t), &one)
      : insertAtCoordinatesWithFields(mesh, fields, t, { 0.2, 0.5, 0.3 }, &one);
    ASSERT_TRUE(r.done()) << r.status.message();
    EXPECT_EQ(one.nodesKept, 6);         // the old triangle's corners and edges
    EXPECT_EQ(one.nodesInterpolated, 4); // the new vertex and the three new edges
    report.add(one);
    ++inserted;
  }
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_GT(inserted, 20);
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesInteriorAndBoundarySplits)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  const Boundary boundaryBefore = mesh.boundary();
  int interior = 0;
  int boundary = 0;
  FieldTransferReport report;
  for (const EdgeId e : mesh.edgeIds())
  {
    const bool onBoundary = mesh.isBoundaryEdge(e);
    FieldTransferReport one;
    const SplitEdgeResult r = splitEdgeWithFields(mesh, fields, e, onBoundary ? 0.5 : 0.35, &one);
    if (!r.done())
    {
      continue;
    }
    // Kept: the old vertices and the outer edges (two per triangle); interpolated: the new
    // vertex, both halves (the first keeps its id but not its ends) and the new spokes.
    const int sides = onBoundary ? 1 : 2;
    EXPECT_EQ(one.nodesKept, 2 + sides + 2 * sides);
    EXPECT_EQ(one.nodesInterpolated, 3 + sides);
    report.add(one);
    (onBoundary ? boundary : interior) += 1;
  }
  EXPECT_GT(interior, 20);
  EXPECT_GT(boundary, 6);
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_TRUE(validElements(mesh));
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesControlPointSmoothing)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  FieldTransferReport report;
  int moved = 0;
  for (const EdgeId e : interiorEdges(mesh))
  {
    if (mesh.isBoundaryEdge(e) || mesh.edge(e).boundary.isTagged())
    {
      continue;
    }
    FieldTransferReport one;
    const SmoothingResult r = smoothEdgeWithFields(mesh, fields, e, SmoothingOptions(), &one);
    if (r.moved)
    {
      ++moved;
      EXPECT_EQ(one.nodesInterpolated, 1); // the smoothed edge's mid node only
      EXPECT_EQ(one.nodesKept, 4 + 4);
    }
    else
    {
      EXPECT_EQ(one.nodesKept + one.nodesInterpolated, 0); // nothing transferred
    }
    report.add(one);
  }
  EXPECT_GT(moved, 10);
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesVertexMoves)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  int moved = 0;
  for (const VertexId v : interiorVertices(mesh))
  {
    const Point2 target = mesh.position(v) + Point2(0.01, -0.007);
    moved += moveVertexWithFields(mesh, fields, v, target).done() ? 1 : 0;
  }
  EXPECT_GT(moved, 10);
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesVertexDeletions)
{
  CurvedMesh mesh = curvedCircleMesh(0.2);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  FieldTransferReport report;
  int deleted = 0;
  const std::vector<VertexId> vertices = interiorVertices(mesh);
  for (std::size_t i = 0; i < vertices.size(); i += 2)
  {
    deleted += deleteVertexWithFields(mesh, fields, vertices[i], VertexDeletionOptions(), &report)
                 .done()
      ? 1
      : 0;
  }
  EXPECT_GT(deleted, 10);
  EXPECT_GT(report.nodesInterpolated, deleted); // at least the new diagonals' mid nodes
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_TRUE(validElements(mesh));
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, LinearFieldSurvivesCoarsening)
{
  CurvedMesh mesh = curvedCircleMesh(0.1);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  FieldTransferReport report;
  const CoarseningResult r = coarsenWithFields(mesh, fields, CoarseningOptions(), &report);
  EXPECT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_GT(r.removed, 50);
  EXPECT_GT(report.nodesInterpolated, 100); // the new diagonals' mid nodes
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_TRUE(validElements(mesh));
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, QuadraticFieldExactOnStraightElements)
{
  CurvedMesh mesh = straightSquareMesh(6);
  NodeFields fields;
  const int field = fields.addField("quadratic", 1);
  fields.setFromFunction(mesh, field, quadraticField);
  FieldTransferReport report;
  for (const TriangleId t : mesh.triangleIds())
  {
    if (t % 3 == 0)
    {
      ASSERT_TRUE(insertInTriangleWithFields(mesh, fields, t, centroidOf(mesh, t), &report).done());
    }
  }
  for (const EdgeId e : mesh.edgeIds())
  {
    if (e % 5 == 0)
    {
      splitEdgeWithFields(mesh, fields, e, 0.3, &report);
    }
  }
  for (const EdgeId e : interiorEdges(mesh))
  {
    if (e % 4 == 1)
    {
      flipEdgeWithFields(mesh, fields, e, FlipPolicy::Straighten, &report);
    }
  }
  restoreDelaunayWithFields(mesh, fields, DelaunayOptions(), &report);
  int deleted = 0;
  const std::vector<VertexId> vertices = interiorVertices(mesh);
  for (std::size_t i = 0; i < vertices.size(); i += 3)
  {
    deleted += deleteVertexWithFields(mesh, fields, vertices[i], VertexDeletionOptions(), &report)
                 .done()
      ? 1
      : 0;
  }
  EXPECT_GT(deleted, 5);
  EXPECT_GT(report.nodesInterpolated, 100);
  EXPECT_EQ(report.nodesExtrapolated, 0);
  // Still affine everywhere (else f o B would not be quadratic and exactness not owed).
  EXPECT_LT(largestBend(mesh), 1e-14);
  EXPECT_TRUE(validElements(mesh));
  // Values O(1), rounding only.
  EXPECT_LT(nodalError(mesh, fields, field, quadraticField), 1e-13);
  EXPECT_LT(sampledError(mesh, fields, field, quadraticField), 1e-13);
}

struct SmoothRun
{
  double h = 0.0;
  double nodal = 0.0;
  double sampled = 0.0;
};

// sin x cos y carried through the operations on the unit circle meshed with maxSize.
SmoothRun smoothRun(double maxSize, bool curving)
{
  CurvedMesh mesh = curving ? curvedCircleMesh(maxSize) : test::circleMesh(maxSize, 12);
  NodeFields fields;
  const int field = fields.addField("smooth", 1);
  fields.setFromFunction(mesh, field, smoothField);
  FieldTransferReport report;
  operateOn(mesh, fields, report, 3, curving);
  EXPECT_TRUE(validElements(mesh));
  SmoothRun run;
  run.h = longestEdge(mesh);
  run.nodal = nodalError(mesh, fields, field, smoothField);
  run.sampled = sampledError(mesh, fields, field, smoothField);
  std::printf("%s maxSize %.3f: h = %.4f, %d triangles, nodes kept %d, interpolated %d, "
              "extrapolated %d; max nodal error %.3e (%.4f h^3, %.4f h^2), max sampled "
              "error %.3e\n",
    curving ? "bent, smoothed, curved flips:" : "straight interior, straight flips:", maxSize,
    run.h, mesh.triangleCount(), report.nodesKept, report.nodesInterpolated,
    report.nodesExtrapolated, run.nodal, run.nodal / std::pow(run.h, 3),
    run.nodal / std::pow(run.h, 2), run.sampled);
  EXPECT_GT(report.nodesInterpolated, 50);
  EXPECT_EQ(report.nodesExtrapolated, 0);
  EXPECT_GT(run.nodal, 0.0); // the field is not quadratic: some error is owed
  return run;
}

// sin x cos y = (sin(x + y) + sin(x - y)) / 2: every third directional derivative is at
// most (|d1 + d2|^3 + |d1 - d2|^3) / 2 <= sqrt(2) for a unit direction d. On elements
// whose curvature is O(h^2) (straight inside, the smooth circle at the boundary) a node
// interpolated in an element of diameter h is off by C h^3 max|D^3 f| (the quadratic
// interpolant's remainder: 1/6 of the cubic Taylor term times the Lebesgue constant 5/3,
// over a few generations of re-interpolation), so the nodal error must stay below
// sqrt(2) h^3 and fall by close to 8 per halving of h.
TEST(FieldTransfer, SmoothFieldErrorIsThirdOrder)
{
  const SmoothRun runs[] = { smoothRun(0.4, false), smoothRun(0.2, false), smoothRun(0.1, false) };
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_LT(runs[i].nodal, std::sqrt(2.0) * std::pow(runs[i].h, 3));
    if (i > 0)
    {
      const double order = std::log(runs[i - 1].nodal / runs[i].nodal) /
        std::log(runs[i - 1].h / runs[i].h);
      std::printf("observed order %.2f\n", order);
      EXPECT_GT(order, 2.5);
    }
  }
}

// Elements bent by O(h) (interior control points moved by 0.15 of the chord, smoothing,
// flips keeping the old control point) lose one order, as isoparametric elements do when
// the map's second derivatives are O(h) instead of O(h^2): D^3 (f o B) holds the term
// f'' B' B'' = O(h^2). The error must still shrink, below sqrt(2) h^2.
TEST(FieldTransfer, SmoothFieldErrorOnBentElementsIsSecondOrder)
{
  const SmoothRun runs[] = { smoothRun(0.4, true), smoothRun(0.2, true), smoothRun(0.1, true) };
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_LT(runs[i].nodal, std::sqrt(2.0) * std::pow(runs[i].h, 2));
    if (i > 0)
    {
      EXPECT_LT(runs[i].nodal, runs[i - 1].nodal);
    }
  }
}

TEST(FieldTransfer, RemapAfterCompact)
{
  CurvedMesh mesh = curvedCircleMesh(0.3);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  int deleted = 0;
  for (const VertexId v : interiorVertices(mesh))
  {
    if (v % 2 == 0)
    {
      deleted += deleteVertexWithFields(mesh, fields, v).done() ? 1 : 0;
    }
  }
  ASSERT_GT(deleted, 3);
  // The values by node position before compaction, to compare bit for bit after.
  std::vector<std::pair<Point2, std::array<double, 2>>> before;
  for (const VertexId v : mesh.vertexIds())
  {
    const double* x = fields.vertexValues(field, v);
    before.push_back({ mesh.position(v), { { x[0], x[1] } } });
  }
  const CompactionMaps maps = mesh.compact();
  fields.remap(maps);
  ASSERT_EQ(mesh.vertexIdEnd(), mesh.vertexCount());
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    const VertexId v = static_cast<VertexId>(i); // alive ids kept their order
    ASSERT_EQ(mesh.position(v), before[i].first);
    EXPECT_EQ(fields.vertexValues(field, v)[0], before[i].second[0]);
    EXPECT_EQ(fields.vertexValues(field, v)[1], before[i].second[1]);
  }
  EXPECT_LT(nodalError(mesh, fields, field, linearField), linearTolerance);
  EXPECT_LT(sampledError(mesh, fields, field, linearField), linearTolerance);
}

TEST(FieldTransfer, RefusalsChangeNothing)
{
  CurvedMesh mesh = curvedCircleMesh(0.4);
  NodeFields fields;
  const int field = fields.addField("smooth", 1);
  fields.setFromFunction(mesh, field, smoothField);
  const NodeFields copy = fields;
  auto unchanged = [&]()
  {
    for (const VertexId v : mesh.vertexIds())
    {
      EXPECT_EQ(fields.vertexValues(field, v)[0], copy.vertexValues(field, v)[0]);
    }
    for (const EdgeId e : mesh.edgeIds())
    {
      EXPECT_EQ(fields.edgeValues(field, e)[0], copy.edgeValues(field, e)[0]);
    }
  };
  EdgeId boundaryEdge = NoId;
  for (const EdgeId e : mesh.edgeIds())
  {
    if (mesh.isBoundaryEdge(e))
    {
      boundaryEdge = e;
      break;
    }
  }
  ASSERT_NE(boundaryEdge, NoId);
  FieldTransferReport report;
  EXPECT_EQ(flipEdgeWithFields(mesh, fields, boundaryEdge, FlipPolicy::Straighten, &report).refusal,
    Refusal::Constraint);
  const TriangleId t = mesh.triangleIds().front();
  EXPECT_FALSE(insertInTriangleWithFields(mesh, fields, t, Point2(5.0, 5.0), &report).done());
  const VertexId boundaryVertex = mesh.edge(boundaryEdge).vertices[0];
  EXPECT_FALSE(deleteVertexWithFields(mesh, fields, boundaryVertex, {}, &report).done());
  EXPECT_EQ(report.nodesKept + report.nodesInterpolated + report.nodesExtrapolated, 0);
  unchanged();
  EXPECT_THROW(flipEdgeWithFields(mesh, fields, 100000), InputError);
  EXPECT_THROW(smoothEdgeWithFields(mesh, fields, boundaryEdge), InputError);
  unchanged();
}

TEST(FieldTransfer, PatchMisuseAndExtrapolation)
{
  CurvedMesh mesh = curvedCircleMesh(0.4);
  NodeFields fields;
  const int field = fields.addField("linear", 2);
  fields.setFromFunction(mesh, field, linearField);
  const std::vector<TriangleId> all = mesh.triangleIds();
  EXPECT_THROW(captureFieldPatch(mesh, fields, { 100000 }), InputError);

  // Capture one triangle, then transfer to a neighbour whose far nodes were not captured:
  // they lie outside the captured element and are extrapolated (a linear field still
  // exactly: sum N_i f_i = f(B(xi)) is a polynomial identity), and the report says so.
  const TriangleId t = all.front();
  TriangleId neighbour = NoId;
  for (const TriangleId n : mesh.triangle(t).n)
  {
    neighbour = n != NoId ? n : neighbour;
  }
  ASSERT_NE(neighbour, NoId);
  const FieldPatch patch = captureFieldPatch(mesh, fields, { t });
  EXPECT_EQ(patch.triangleCount(), 1);
  EXPECT_EQ(patch.nodeCount(), 6);
  const FieldTransferReport report = transferFieldPatch(mesh, fields, patch, { t, neighbour });
  EXPECT_EQ(report.nodesKept, 6);
  EXPECT_EQ(report.nodesExtrapolated, 3); // the far vertex and the two far edges
  EXPECT_GT(report.largestOutside, 0.1);
  EXPECT_LT(nodalError(mesh, fields, field, linearField), 1e-12);

  // The fields changed since the capture.
  NodeFields more = fields;
  more.addField("extra", 1);
  EXPECT_THROW(transferFieldPatch(mesh, more, patch, { t }), InputError);
  // Nodes to interpolate but nothing captured.
  const FieldPatch empty = captureFieldPatch(mesh, fields, {});
  EXPECT_THROW(transferFieldPatch(mesh, fields, empty, { t }), InputError);
  EXPECT_THROW(transferFieldPatch(mesh, fields, patch, { 100000 }), InputError);

  const std::vector<TriangleId> touching = trianglesTouching(mesh, { mesh.triangle(t).v[0] });
  EXPECT_TRUE(std::is_sorted(touching.begin(), touching.end()));
  EXPECT_EQ(touching, [&]() {
    std::vector<TriangleId> around = mesh.trianglesAround(mesh.triangle(t).v[0]);
    std::sort(around.begin(), around.end());
    return around;
  }());
  EXPECT_THROW(trianglesTouching(mesh, { 100000 }), InputError);
}

} // namespace
} // namespace bezmesh
