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

#include "vtkSmartPointer.h"
#include "vtkType.h"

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
};

#endif
