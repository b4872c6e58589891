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
#include "Mesh/CurvedMesh.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkUnstructuredGrid;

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
   * The grid as a mesh. Every cell must be a VTK_QUADRATIC_TRIANGLE, counter-clockwise,
   * with neighbours sharing their edges' nodes. Control points come from the
   * BezierControlPoint array when present (exact), else from the nodes. Boundary tags come
   * from BoundaryLoopId, BoundaryCurveId, BoundaryKnot and CornerFlag when present. Returns
   * false with a message in `error` (and leaves `mesh` alone) when the grid is not a
   * Bezmesh mesh.
   */
  static bool MeshFromGrid(vtkUnstructuredGrid* grid, bezmesh::CurvedMesh& mesh, std::string& error);
};

#endif
