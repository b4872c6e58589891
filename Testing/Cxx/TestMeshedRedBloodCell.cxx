// SPDX-License-Identifier: BSD-3-Clause
// Image baseline: an Evans-Fung red blood cell meshed with curved quadratic triangles.
#include "MeshImageTest.h"

int TestMeshedRedBloodCell(int argc, char* argv[])
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToRedBloodCell();
  return compareMeshPicture(source, argc, argv);
}
