// SPDX-License-Identifier: BSD-3-Clause
// vtkBezierMeshQuality on cells with known answers: a straight cell, a mildly curved
// valid cell, a folded cell and a linear cell that is not a Bezmesh cell.
#include "vtkBezierMeshQuality.h"
#include "vtkBezmeshArrays.h"
#include "vtkBezmeshConversion.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
bool check(bool condition, const char* what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

double value(vtkUnstructuredGrid* grid, const char* name, vtkIdType cell)
{
  vtkDataArray* a = grid->GetCellData()->GetArray(name);
  return a ? a->GetComponent(cell, 0) : std::nan("");
}
}

int TestBezierMeshQuality(int, char*[])
{
  using bezmesh::Point2;
  const Point2 p0(0, 0), p1(1, 0), p2(0, 1);
  const Point2 m01(0.5, 0), m12(0.5, 0.5), m20(0, 0.5);
  // Control points (not nodes). Straight: the control points are the edge midpoints.
  const bezmesh::QuadraticTriangle straight = { p0, p1, p2, m01, m12, m20 };
  // Edge (1,2) bulges outward a little: valid, det J no longer constant.
  const bezmesh::QuadraticTriangle curved = { p0, p1, p2, m01, Point2(0.6, 0.6), m20 };
  // Edge (0,1)'s control point pulled across the opposite corner: the control-net corner
  // triangle at corner 1, (P3, P1, P4), turns clockwise, so det J < 0 there.
  const bezmesh::QuadraticTriangle folded = { p0, p1, p2, Point2(0.5, 1.5), m12, m20 };

  auto grid = vtkBezmeshConversion::GridFromTriangles({ straight, curved, folded });
  vtkIdType linear[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, linear);

  vtkNew<vtkBezierMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  vtkUnstructuredGrid* out = quality->GetOutput();

  bool ok = true;
  ok &= check(out->GetNumberOfCells() == 4, "all cells kept");
  // Straight right isoceles triangle of area 1/2: det J = 2 A = 1 everywhere, ratio 1,
  // tau = 4 sqrt(3) A / (1 + 1 + 2) = sqrt(3) / 2 for it and its four similar sub-triangles.
  const double tauRightIsoceles = std::sqrt(3.0) / 2.0;
  ok &= check(std::abs(value(out, vtkBezmeshArrays::MinJacobian, 0) - 1.0) < 1e-12, "det J = 1");
  ok &= check(std::abs(value(out, vtkBezmeshArrays::MinJacobianRatio, 0) - 1.0) < 1e-9, "min ratio 1");
  ok &= check(std::abs(value(out, vtkBezmeshArrays::MaxJacobianRatio, 0) - 1.0) < 1e-9, "max ratio 1");
  ok &= check(std::abs(value(out, vtkBezmeshArrays::LogicalTau, 0) - tauRightIsoceles) < 1e-12, "tau");
  ok &= check(std::abs(value(out, vtkBezmeshArrays::ControlNetTau, 0) - tauRightIsoceles) < 1e-12,
    "control-net tau");
  ok &= check(std::abs(value(out, vtkBezmeshArrays::MinAngleDegrees, 0) - 45.0) < 1e-10, "45 deg");
  ok &= check(value(out, vtkBezmeshArrays::Valid, 0) == 1, "straight cell valid");

  ok &= check(value(out, vtkBezmeshArrays::Valid, 1) == 1, "curved cell valid");
  ok &= check(value(out, vtkBezmeshArrays::MinJacobian, 1) > 0, "curved cell min det J > 0");
  ok &= check(value(out, vtkBezmeshArrays::MinJacobianRatio, 1) < 1.0 &&
      value(out, vtkBezmeshArrays::MaxJacobianRatio, 1) > 1.0,
    "curved cell: det J / 2A straddles 1");

  ok &= check(value(out, vtkBezmeshArrays::Valid, 2) == 0, "folded cell invalid");
  ok &= check(value(out, vtkBezmeshArrays::MinJacobian, 2) < 0, "folded cell min det J < 0");

  ok &= check(value(out, vtkBezmeshArrays::Valid, 3) == -1, "linear cell unknown");
  ok &= check(std::isnan(value(out, vtkBezmeshArrays::MinJacobian, 3)), "linear cell NaN");

  ok &= check(quality->GetNumberOfInvalidCells() == 1, "one invalid cell counted");
  ok &= check(quality->GetNumberOfUndecidedCells() == 0, "no undecided cell");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
