// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkQuadraticBezierTriangulator
 * @brief   Meshes the inside of quadratic B-spline loops with curved quadratic triangles.
 *
 * Input: vtkPolyData of boundary loops as vtkBSplineBoundarySource writes them (each
 * B-spline's de Boor polygon as a polyline, with its knots). Output: a vtkUnstructuredGrid
 * of VTK_QUADRATIC_TRIANGLE cells whose boundary edges are exactly the B-splines' Bezier
 * pieces (knots at the mesh vertices), interior edges straight, every cell certified
 * valid (det J > 0 everywhere), the logical mesh Delaunay and its smallest angle at least
 * MinimumAngle away from small input angles. The output carries the arrays of
 * vtkBezmeshArrays.h, and the quality arrays of vtkBezierMeshQuality when
 * ComputeQuality is on.
 *
 * Bad input (self-intersecting or overlapping loops, duplicate points, degenerate loops,
 * a MinimumAngle that cannot terminate) is reported with vtkErrorMacro and gives an
 * empty output; a budget that runs out gives a warning and a valid, coarser mesh.
 */
#ifndef vtkQuadraticBezierTriangulator_h
#define vtkQuadraticBezierTriangulator_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class BEZMESHFILTERS_EXPORT vtkQuadraticBezierTriangulator : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkQuadraticBezierTriangulator* New();
  vtkTypeMacro(vtkQuadraticBezierTriangulator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RegionRules
  {
    NESTING_PARITY = 0, ///< mesh regions inside an odd number of loops (holes stay empty)
    ALL_ENCLOSED = 1    ///< mesh every region inside some loop (a channel and the cells in it)
  };

  ///@{
  /**
   * Smallest angle of the logical (straight) mesh, in radians. Default 0.45 (25.8
   * degrees, the paper's value); smooth inputs reach 0.5236 (30 degrees). Values above
   * 0.6 (34 degrees) are refused: refinement would not terminate.
   */
  vtkSetClampMacro(MinimumAngle, double, 0.0, 1.0);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Longest logical edge allowed, in input units. Default 0: no bound (the size follows
   * from the boundary and the angle bound).
   */
  vtkSetClampMacro(MaximumSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /**
   * Largest angle, in radians, between a boundary piece's chord and its end tangents;
   * pieces that turn more are split by knot insertion (the curve does not change).
   * Default 0.25; at most pi/4.
   */
  vtkSetClampMacro(MaximumBoundaryTurn, double, 0.01, 0.7853981633974483);
  vtkGetMacro(MaximumBoundaryTurn, double);
  ///@}

  ///@{
  /**
   * Which regions are meshed: NESTING_PARITY (default) or ALL_ENCLOSED.
   */
  vtkSetClampMacro(RegionRule, int, NESTING_PARITY, ALL_ENCLOSED);
  vtkGetMacro(RegionRule, int);
  ///@}

  ///@{
  /**
   * Most vertices refinement may insert (and 10 visits of a queued triangle each). Default
   * 1000000. When reached, the output is a valid mesh that may not meet MinimumAngle or
   * MaximumSize everywhere (with a warning).
   */
  vtkSetClampMacro(MaximumInsertions, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumInsertions, vtkIdType);
  ///@}

  ///@{
  /**
   * Also compute the per-cell quality arrays of vtkBezierMeshQuality. Default off.
   */
  vtkSetMacro(ComputeQuality, bool);
  vtkGetMacro(ComputeQuality, bool);
  vtkBooleanMacro(ComputeQuality, bool);
  ///@}

  ///@{
  /**
   * Figures of the last run: smallest logical angle (radians), certified lower bound of
   * the smallest det J, number of boundary knot insertions and of interior insertions.
   */
  vtkGetMacro(AchievedMinimumAngle, double);
  vtkGetMacro(CertifiedMinimumJacobian, double);
  vtkGetMacro(NumberOfBoundarySplits, vtkIdType);
  vtkGetMacro(NumberOfInteriorInsertions, vtkIdType);
  ///@}

protected:
  vtkQuadraticBezierTriangulator();
  ~vtkQuadraticBezierTriangulator() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumAngle = 0.45;
  double MaximumSize = 0.0;
  double MaximumBoundaryTurn = 0.25;
  int RegionRule = NESTING_PARITY;
  vtkIdType MaximumInsertions = 1000000;
  bool ComputeQuality = false;

  double AchievedMinimumAngle = 0.0;
  double CertifiedMinimumJacobian = 0.0;
  vtkIdType NumberOfBoundarySplits = 0;
  vtkIdType NumberOfInteriorInsertions = 0;

private:
  vtkQuadraticBezierTriangulator(const vtkQuadraticBezierTriangulator&) = delete;
  void operator=(const vtkQuadraticBezierTriangulator&) = delete;
};

#endif
