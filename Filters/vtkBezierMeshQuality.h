// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezierMeshQuality
 * @brief   Certified validity and curvature quality of quadratic triangles.
 *
 * Input: any vtkUnstructuredGrid. Output: the same grid with, per cell, the arrays named
 * in vtkBezmeshArrays.h: MinJacobian (certified lower bound of min det J; det J is twice
 * the area for a straight cell), MinJacobianLocation (where the smallest det J found
 * lies), MinJacobianRatio and MaxJacobianRatio (bounds of det J / (2 A), exactly 1 for a
 * straight cell; the paper's curvature quality is their deviation from 1), LogicalTau,
 * ControlNetTau, MinAngleDegrees (of the straight triangle through the corners) and Valid
 * (1 certified valid, 0 certified invalid, -1 undecided within SubdivisionBudget).
 *
 * ParaView's Mesh Quality gives nothing for quadratic cells; this fills that gap. Cells
 * that are not VTK_QUADRATIC_TRIANGLE get NaN values and Valid = -1, with one warning.
 */
#ifndef vtkBezierMeshQuality_h
#define vtkBezierMeshQuality_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class BEZMESHFILTERS_EXPORT vtkBezierMeshQuality : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBezierMeshQuality* New();
  vtkTypeMacro(vtkBezierMeshQuality, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Most sub-triangles the validity certificate may examine per cell before it answers
   * undecided (Valid = -1). Default 1000; at least 1.
   */
  vtkSetClampMacro(SubdivisionBudget, int, 1, VTK_INT_MAX);
  vtkGetMacro(SubdivisionBudget, int);
  ///@}

  /**
   * Number of cells of the last run that were certified invalid / left undecided.
   */
  vtkGetMacro(NumberOfInvalidCells, vtkIdType);
  vtkGetMacro(NumberOfUndecidedCells, vtkIdType);

protected:
  vtkBezierMeshQuality();
  ~vtkBezierMeshQuality() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SubdivisionBudget = 1000;
  vtkIdType NumberOfInvalidCells = 0;
  vtkIdType NumberOfUndecidedCells = 0;

private:
  vtkBezierMeshQuality(const vtkBezierMeshQuality&) = delete;
  void operator=(const vtkBezierMeshQuality&) = delete;
};

#endif
