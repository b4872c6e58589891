// SPDX-License-Identifier: BSD-3-Clause
// The README's C++ pipeline, built against an installed Bezmesh (CMakeLists.txt beside
// this file): six red blood cells in a 3 x 2 grid, meshed with certified curved quadratic
// triangles and written to a .vtu file.
//
// Usage: CellsPipeline [FILE]   (default cells.vtu)
// Prints the file name, the number of triangles and the smallest certified det J of the
// mesh; exits 1 when the mesh is empty or cannot be written.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezmeshArrays.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  const char* fileName = argc > 1 ? argv[1] : "cells.vtu";

  vtkNew<vtkBSplineBoundarySource> cells;
  cells->SetShapeToRedBloodCell();
  cells->SetNumberOfCopies(3, 2);
  vtkNew<vtkQuadraticBezierTriangulator> mesh;
  mesh->SetInputConnection(cells->GetOutputPort());
  mesh->ComputeQualityOn(); // adds vtkBezierMeshQuality's arrays
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputConnection(mesh->GetOutputPort());
  writer->SetFileName(fileName);
  if (!writer->Write())
  {
    std::cerr << "CellsPipeline: cannot write " << fileName << "\n";
    return 1;
  }

  vtkUnstructuredGrid* grid = mesh->GetOutput();
  vtkDataArray* minJacobian = grid->GetCellData()->GetArray(vtkBezmeshArrays::MinJacobian);
  if (grid->GetNumberOfCells() == 0 || !minJacobian)
  {
    std::cerr << "CellsPipeline: the mesh is empty or has no quality arrays\n";
    return 1;
  }
  std::cout << fileName << ": " << grid->GetNumberOfCells()
            << " quadratic triangles, certified min det J " << minJacobian->GetRange()[0] << "\n";
  return 0;
}
