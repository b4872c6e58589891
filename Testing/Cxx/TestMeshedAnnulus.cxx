// SPDX-License-Identifier: BSD-3-Clause
// Image baseline: an annulus (Data/Boundaries/annulus.bnd) meshed with curved triangles;
// nothing may be drawn inside the hole.
#include "MeshImageTest.h"

#include <string>

int TestMeshedAnnulus(int argc, char* argv[])
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToFile();
  const std::string file = std::string(BEZMESH_DATA_DIR) + "/Boundaries/annulus.bnd";
  source->SetFileName(file.c_str());
  return compareMeshPicture(source, argc, argv);
}
