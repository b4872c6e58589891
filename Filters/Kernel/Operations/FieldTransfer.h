// SPDX-License-Identifier: BSD-3-Clause
// Point fields on a curved mesh that survive local operations (the paper's future work,
// section 11): values live at the nodes of the quadratic mesh, interpolated in the curved
// elements when the mesh changes.
//
// A field has `components` values at every node of the mesh: its vertices and the mid-edge
// Lagrange nodes M = (a + b) / 4 + c / 2 of its edges (a, b the ends, c the Bezier control
// point; the VTK_QUADRATIC_TRIANGLE points). On each curved element B (a quadratic Bezier
// triangle over barycentric xi) the field is the quadratic Lagrange interpolant of its six
// nodal values, f(B(xi)) = sum_i N_i(xi) f_i: an isoparametric element. So a field that
// is linear in x, y is represented exactly on any curved element (f o B is quadratic in
// xi), and a quadratic one exactly on straight-sided (affine) elements.
//
// Transfer: before a local operation the triangles it may change are captured (their
// control points and their nodes' values: a FieldPatch); afterwards every node of the new
// triangles that is not a captured node (same vertex at the same position; same edge end
// points and same mid-node position) is located in the captured curved triangles by Newton
// inversion and gets the old interpolant's value there. Nodes that did not move keep their
// values bit for bit, linear fields stay exact on curved meshes, quadratic ones on affine
// meshes, and a smooth field picks up the interpolation error O(h^3) at each new node.
//
// NodeFields does not know the mesh: values are stored by vertex and edge id, so they stay
// right only when every change of the mesh goes through a transfer (the *WithFields
// wrappers below, or capture / operation / transfer by hand) and compact() is followed
// by remap(). A node whose values were never written reads as zero.
#ifndef bezmesh_FieldTransfer_h
#define bezmesh_FieldTransfer_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/Point.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Coarsening.h"
#include "Operations/Smoothing.h"
#include "Operations/VertexDeletion.h"
#include "Status.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace bezmesh
{

class NodeFields
{
public:
  // Adds a field with `components` (>= 1) values per node, all zero; returns its index.
  // Throws InputError for an empty or repeated name or components < 1.
  int addField(const std::string& name, int components);
  int fieldCount() const { return static_cast<int>(this->Fields.size()); }
  // Throw InputError for a field index out of range.
  const std::string& name(int field) const;
  int components(int field) const;
  int findField(const std::string& name) const; // -1 if none

  // Values of vertex v / the mid node of edge e: components(field) doubles. The non-const
  // versions grow the storage to hold the id; the const ones read zeros past its end.
  // Throw InputError for a field out of range or a negative id.
  double* vertexValues(int field, VertexId v);
  const double* vertexValues(int field, VertexId v) const;
  double* edgeValues(int field, EdgeId e);
  const double* edgeValues(int field, EdgeId e) const;

  // Sets every node of the mesh from f(x) (components(field) values). Throws InputError
  // when f returns a vector of another size or a value that is not finite.
  void setFromFunction(const CurvedMesh& mesh, int field,
    const std::function<std::vector<double>(const Point2&)>& f);
  // Value of a field at barycentric coordinates of triangle t (the quadratic Lagrange
  // interpolant of its six nodes). Throws InputError for a dead triangle, a bad field or
  // non-finite coordinates.
  std::vector<double> interpolate(
    const CurvedMesh& mesh, int field, TriangleId t, const Barycentric& coords) const;
  // After mesh.compact(): renumbers the stored values with the maps (dead ids dropped).
  void remap(const CompactionMaps& maps);

private:
  struct Field
  {
    std::string Name;
    int Components = 1;
    std::vector<double> VertexData; // Components values per vertex id
    std::vector<double> EdgeData;   // Components values per edge id
    std::vector<double> Zeros;      // what the const accessors read past the end
  };
  const Field& checkedField(int field, const char* where) const;
  Field& checkedField(int field, const char* where);

  std::vector<Field> Fields;
};

// Quadratic Lagrange shape functions of VTK_QUADRATIC_TRIANGLE at barycentric (u, v, w):
// corners u(2u - 1), v(2v - 1), w(2w - 1), then edges 4uv, 4vw, 4wu.
std::array<double, 6> quadraticShapeFunctions(const Barycentric& coords);

// The mid-edge Lagrange node of e: (a + b) / 4 + c / 2.
Point2 midEdgeNode(const CurvedMesh& mesh, EdgeId e);

struct FieldTransferReport
{
  int nodesKept = 0;         // captured nodes unchanged: values kept bit for bit
  int nodesInterpolated = 0; // located in a captured triangle
  // Found in no captured triangle (outside all by more than insideTolerance in barycentric
  // terms): values extrapolated from the nearest one (in barycentric terms).
  int nodesExtrapolated = 0;
  // Largest distance outside (-min barycentric coordinate) of an extrapolated node.
  double largestOutside = 0.0;

  void add(const FieldTransferReport& other);
};

// The geometry and nodal values of some triangles before a local operation.
class FieldPatch
{
public:
  int triangleCount() const { return static_cast<int>(this->Triangles.size()); }
  int nodeCount() const { return static_cast<int>(this->Nodes.size()); }
  // A node is inside a captured triangle when its smallest barycentric coordinate there is
  // >= -insideTolerance (parameter space, unit legs): Newton's tolerance is 1e-12.
  static constexpr double insideTolerance = 1e-9;

private:
  friend FieldPatch captureFieldPatch(
    const CurvedMesh&, const NodeFields&, const std::vector<TriangleId>&);
  friend FieldTransferReport transferFieldPatch(
    const CurvedMesh&, NodeFields&, const FieldPatch&, const std::vector<TriangleId>&);

  struct Node
  {
    Point2 position = Point2::Zero();
    VertexId vertex = NoId; // a vertex node, or
    EdgeId edge = NoId;     // an edge's mid node, with its end points (sorted)
    std::array<VertexId, 2> ends{ { NoId, NoId } };
  };
  struct Element
  {
    BezierTriangle<Point2> triangle;
    std::array<int, 6> nodes; // VTK order
    Point2 low;               // bounding box of the control points (contains the element)
    Point2 high;
  };
  struct Location
  {
    int element = -1;
    Barycentric coords;
    double smallest = -1e300; // smallest barycentric coordinate
  };
  int addNode(const Node& node, const NodeFields& fields);
  void buildGrid();
  Location locate(const Point2& p) const;
  void inspect(int element, const Point2& p, Location& best) const;
  // The values of all fields at coordinates of a captured element, field after field.
  void interpolate(const Location& where, std::vector<double>& out) const;

  std::vector<int> Components; // per field, to check the fields did not change
  int Stride = 0;              // sum of Components
  std::vector<Element> Triangles;
  std::vector<Node> Nodes;
  std::vector<double> Values; // Stride per node
  std::unordered_map<VertexId, int> VertexNodes;
  std::unordered_map<EdgeId, int> EdgeNodes;
  std::unordered_map<std::uint64_t, int> EdgeNodesByEnds;
  // Uniform grid over the elements' boxes (for large patches): cell -> elements.
  Point2 GridLow = Point2::Zero();
  double GridCell = 1.0;
  int GridColumns = 0;
  int GridRows = 0;
  std::vector<std::vector<int>> Grid;
};

// Captures the triangles (and their nodes' positions and values). Throws InputError for a
// dead triangle id.
FieldPatch captureFieldPatch(
  const CurvedMesh& mesh, const NodeFields& fields, const std::vector<TriangleId>& triangles);

// For every node (vertex, mid-edge node) of `triangles` (the triangles of the region after
// the operation; a superset is fine): if the same node (vertex id at the same position bit
// for bit; edge with the same two vertices and the same mid-node position, bit for bit) was
// captured, its captured values are written back; otherwise its position is located in
// the captured triangles (Newton inversion of each captured curved triangle whose box
// holds it: the one containing it, else the nearest in barycentric terms among all) and its
// values interpolated there. Throws InputError when the fields' layout (count, components)
// differs from the capture's, for a dead triangle, or when a node must be located in a
// patch without triangles.
FieldTransferReport transferFieldPatch(const CurvedMesh& mesh, NodeFields& fields,
  const FieldPatch& patch, const std::vector<TriangleId>& triangles);

// The triangles touching any of these vertices, ascending, without repeats.
std::vector<TriangleId> trianglesTouching(
  const CurvedMesh& mesh, const std::vector<VertexId>& vertices);

// Any change from `before` to `after` (two states of the same mesh, ids continued):
// the triangles of `before` that are dead in `after` or differ there (vertex ids,
// positions or control points) are captured from `before` with the fields' current values,
// and the new or differing triangles of `after` get the transfer. O(mesh size): for
// operations whose reach is not known in advance (Lawson flips, coarsening, refinement).
FieldTransferReport transferMeshChange(
  const CurvedMesh& before, const CurvedMesh& after, NodeFields& fields);

// Mesh operations with the fields carried along: each captures the star of the operation,
// calls the mesh operation, and on success transfers (adding to *report when given); on
// refusal nothing changes.
FlipResult flipEdgeWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  FlipPolicy policy = FlipPolicy::KeepControlPoint, FieldTransferReport* report = nullptr);
InsertResult insertInTriangleWithFields(CurvedMesh& mesh, NodeFields& fields, TriangleId t,
  const Point2& p, FieldTransferReport* report = nullptr);
InsertResult insertAtCoordinatesWithFields(CurvedMesh& mesh, NodeFields& fields,
  TriangleId t, const Barycentric& coords, FieldTransferReport* report = nullptr);
SplitEdgeResult splitEdgeWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e, double s,
  FieldTransferReport* report = nullptr);
SplitEdgeResult splitEdgeAtPointWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const Point2& p, FieldTransferReport* report = nullptr);
SmoothingResult smoothEdgeWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const SmoothingOptions& options = SmoothingOptions(), FieldTransferReport* report = nullptr);
MoveResult moveVertexWithFields(CurvedMesh& mesh, NodeFields& fields, VertexId v,
  const Point2& p, FieldTransferReport* report = nullptr);
MoveResult moveEdgeControlPointWithFields(CurvedMesh& mesh, NodeFields& fields, EdgeId e,
  const Point2& p, FieldTransferReport* report = nullptr);
// The patch is the star of v's link; the region after, the triangles touching the link
// and those of every edge that changed (Lawson flips after a non-Delaunay ear may reach
// beyond the star; nodes outside the patch would be reported as extrapolated).
VertexDeletionResult deleteVertexWithFields(CurvedMesh& mesh, NodeFields& fields, VertexId v,
  const VertexDeletionOptions& options = VertexDeletionOptions(),
  FieldTransferReport* report = nullptr);
// By transferMeshChange: every new node is interpolated in the mesh before the call.
DelaunayResult restoreDelaunayWithFields(CurvedMesh& mesh, NodeFields& fields,
  const DelaunayOptions& options = DelaunayOptions(), FieldTransferReport* report = nullptr);
CoarseningResult coarsenWithFields(CurvedMesh& mesh, NodeFields& fields,
  const CoarseningOptions& options = CoarseningOptions(), FieldTransferReport* report = nullptr);

} // namespace bezmesh

#endif
