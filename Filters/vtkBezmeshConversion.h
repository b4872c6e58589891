// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshConversion
 * @brief   The one place that converts between the Bezmesh kernel and vtkUnstructuredGrid.
 *
 * Private to the module: it speaks the kernel's types (bezmesh::QuadraticTriangle), which
 * users of the module never see. A cell is VTK_QUADRATIC_TRIANGLE with Lagrange nodes
 * (corners, then mid-edge nodes on (0,1), (1,2), (2,0)); the kernel works with Bezier
 * control points, P1 = 2 M - (P0 + P2) / 2.
 */
#ifndef vtkBezmeshConversion_h
#define vtkBezmeshConversion_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/BoundaryLoop.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Maintenance.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace bezmesh
{
class NodeFields;
}

class vtkBezmeshConversion
{
public:
  /**
   * Bezier control points of cell `cellId`, in VTK node order. Returns false (and leaves
   * `controlPoints` untouched) when the cell is not a VTK_QUADRATIC_TRIANGLE.
   */
  static bool GetCellControlPoints(
    vtkUnstructuredGrid* grid, vtkIdType cellId, bezmesh::QuadraticTriangle& controlPoints);

  /**
   * A grid of VTK_QUADRATIC_TRIANGLE cells from Bezier control points. Points with
   * bit-identical coordinates are merged, so neighbours that share an edge share its
   * corners and its mid-edge node.
   */
  static vtkSmartPointer<vtkUnstructuredGrid> GridFromTriangles(
    const std::vector<bezmesh::QuadraticTriangle>& controlPoints);

  /**
   * The mesh as a grid: one point per vertex, then one mid-edge node per edge; one
   * VTK_QUADRATIC_TRIANGLE per triangle, in triangle id order, with the arrays of
   * vtkBezmeshArrays.h (ObjectId; BoundaryLoopId, CornerFlag, BoundaryCurveId,
   * BoundaryKnot, BezierControlPoint).
   */
  static vtkSmartPointer<vtkUnstructuredGrid> GridFromMesh(const bezmesh::CurvedMesh& mesh);

  /**
   * The grid as a mesh, triangle c made from cell c. Every cell must be a
   * VTK_QUADRATIC_TRIANGLE with counter-clockwise corners (a cell that is not is named in
   * `error` by its id), with neighbours sharing their edges' nodes. Control points come
   * from the BezierControlPoint array when present (exact), else from the nodes. Boundary
   * tags come from BoundaryLoopId, BoundaryCurveId, BoundaryKnot and CornerFlag when
   * present. Returns false with a message in `error` (and leaves `mesh` alone) when the
   * grid is not a Bezmesh mesh. A curved cell that is not valid (det J <= 0 inside it) is
   * not refused here: see vtkBezmeshInputValidity.
   */
  static bool MeshFromGrid(vtkUnstructuredGrid* grid, bezmesh::CurvedMesh& mesh, std::string& error);

  /**
   * MeshFromGrid, and the grid's point fields as NodeFields of the mesh: every
   * vtkDoubleArray of the point data that is not a Bezmesh array (vtkBezmeshArrays.h), with
   * its name and components; values of the cell corners go to the vertices, those of the
   * mid-edge nodes to the edges. Other arrays are ignored. `fields` is replaced.
   */
  static bool MeshFromGrid(vtkUnstructuredGrid* grid, bezmesh::CurvedMesh& mesh,
    bezmesh::NodeFields& fields, std::string& error);

  /**
   * GridFromMesh, with each field of `fields` as a point data vtkDoubleArray of its name
   * (vertex values at the vertices, edge values at the mid-edge nodes).
   */
  static vtkSmartPointer<vtkUnstructuredGrid> GridFromMesh(
    const bezmesh::CurvedMesh& mesh, const bezmesh::NodeFields& fields);

  /**
   * Adds the BoundaryRefitResidual point array to `grid`, GridFromMesh(mesh) or
   * GridFromMesh(mesh, fields): each residual's value on its edge's mid-edge node, NaN on
   * every other point.
   */
  static void AddBoundaryRefitResiduals(vtkUnstructuredGrid* grid, const bezmesh::CurvedMesh& mesh,
    const std::vector<bezmesh::PieceResidual>& residuals);

  /**
   * The BoundaryRefitResidual array of `grid` as the residuals of the boundary pieces of
   * `mesh`, which MeshFromGrid made from `grid`: one per tagged boundary edge with a finite
   * value, in ascending edge ids (what maintainMesh takes). Empty when the grid has no such
   * array; returns false with a message in `error` when it is not a one-component
   * vtkDoubleArray over the points.
   */
  static bool BoundaryRefitResidualsFromGrid(vtkUnstructuredGrid* grid,
    const bezmesh::CurvedMesh& mesh, std::vector<bezmesh::PieceResidual>& residuals,
    std::string& error);

  /**
   * B-spline loops as vtkPolyData (the output of vtkBSplineBoundarySource), exactly:
   * - points: the de Boor points of every curve in order (double, z = 0); curves share no
   *   points (a chain's corner is the last point of one curve and the first of the next);
   * - lines: one polyline per curve, its de Boor polygon; a closed curve's polyline
   *   repeats its first point id at the end (n + 1 ids for n de Boor points);
   * - cell data: "LoopId" and "CurveId" (vtkIdTypeArray: loop number, curve index in its
   *   loop), "Closed" (vtkUnsignedCharArray, 1 closed, 0 open), "EndKnot" (vtkDoubleArray:
   *   the curve's last knot u_m);
   * - point data "Knot" (vtkDoubleArray): point i of a curve carries knot u_i. A closed
   *   curve of n points has knots u_0..u_n: the n point values, then EndKnot. An open curve
   *   of n points has knots u_0..u_{n-2}: the first n - 1 point values (its last point
   *   repeats u_{n-2}, which is also EndKnot).
   * Loop l gets LoopId loopIds[l], or l when loopIds is empty.
   */
  static vtkSmartPointer<vtkPolyData> PolyDataFromBoundary(
    const bezmesh::Boundary& boundary, const std::vector<vtkIdType>& loopIds = {});

  /**
   * The loops of such polydata, ordered by LoopId, curves by CurveId (which must number
   * 0..k-1 in each loop); the LoopId of each loop goes to `loopIds` if given. Returns false
   * with a message in `error` (and `boundary` empty) for missing arrays, non-line cells,
   * gaps in curve ids, a closed polyline that does not repeat its first point, or curves
   * the kernel rejects (too few points, knots not increasing, NaN). Geometry (loops
   * closed, no intersections) is not checked here: see bezmesh::checkBoundary.
   */
  static bool BoundaryFromPolyData(vtkPolyData* input, bezmesh::Boundary& boundary,
    std::string& error, std::vector<vtkIdType>* loopIds = nullptr);
};

#endif
