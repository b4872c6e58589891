// SPDX-License-Identifier: BSD-3-Clause
// Shared by the image-baseline tests: mesh a boundary source's loops and compare the
// curved picture (cells filled, every curved edge drawn) with the test's baseline.
#ifndef MeshImageTest_h
#define MeshImageTest_h

#include "vtkBSplineBoundarySource.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "RenderCurvedMesh.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>

// Returns the test's exit code: EXIT_SUCCESS when the picture matches its baseline.
inline int compareMeshPicture(vtkBSplineBoundarySource* source, int argc, char* argv[])
{
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->Update();
  vtkUnstructuredGrid* grid = triangulator->GetOutput();
  if (grid->GetNumberOfCells() == 0)
  {
    std::cerr << "FAILED: the triangulator produced no cells\n";
    return EXIT_FAILURE;
  }
  std::cout << grid->GetNumberOfCells() << " curved triangles\n";

  bezmesh_examples::PictureOptions options;
  options.width = 600;
  options.height = 450;
  vtkNew<vtkRenderWindow> window;
  bezmesh_examples::setUpMeshWindow(window, grid, {}, options);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif
