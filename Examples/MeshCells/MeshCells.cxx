// SPDX-License-Identifier: BSD-3-Clause
// MeshCells: red blood cells meshed with curved quadratic triangles through the VTK
// pipeline a C++ user would write, and the main job until the moving-cells experiment:
//
//   vtkBSplineBoundarySource (Evans-Fung cells) -> vtkQuadraticBezierTriangulator
//     -> .vtu (open in ParaView), .vtp of the B-spline control polygons, and a PNG.
//
// Usage: MeshCells [output-folder] [columns] [rows]   (defaults: output 3 2)
#include "vtkBSplineBoundarySource.h"
#include "vtkBezmeshArrays.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "RenderCurvedMesh.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{
int positiveArgument(int argc, char* argv[], int index, int fallback)
{
  if (argc <= index)
  {
    return fallback;
  }
  const int value = std::atoi(argv[index]);
  if (value < 1)
  {
    std::cerr << "MeshCells: argument " << index << " must be a positive count, got '"
              << argv[index] << "'\nUsage: MeshCells [output-folder] [columns] [rows]\n";
    std::exit(EXIT_FAILURE);
  }
  return value;
}

double cellRange(vtkUnstructuredGrid* grid, const char* name, int end)
{
  return grid->GetCellData()->GetArray(name)->GetRange(0)[end];
}

template <typename WriterT, typename DataT>
bool write(DataT* data, const std::filesystem::path& path)
{
  vtkNew<WriterT> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(data);
  if (writer->Write() == 0)
  {
    std::cerr << "MeshCells: could not write " << path << "\n";
    return false;
  }
  std::cout << "Wrote " << path.string() << "\n";
  return true;
}
}

int main(int argc, char* argv[])
{
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
  {
    std::cout << "Usage: MeshCells [output-folder] [columns] [rows]\n"
                 "Meshes a grid of Evans-Fung red blood cells with curved quadratic triangles.\n";
    return EXIT_SUCCESS;
  }
  const std::filesystem::path out = argc > 1 ? argv[1] : "output";
  const int columns = positiveArgument(argc, argv, 2, 3);
  const int rows = positiveArgument(argc, argv, 3, 2);
  std::filesystem::create_directories(out);
  const auto start = std::chrono::steady_clock::now();

  vtkNew<vtkBSplineBoundarySource> cells;
  cells->SetShapeToRedBloodCell();
  cells->SetNumberOfCopies(columns, rows);
  cells->SetCopySpacing(10.0, 8.0);
  cells->SetCopyRotation(15.0); // degrees, copy k turned by 15 k
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(cells->GetOutputPort());
  triangulator->ComputeQualityOn();
  triangulator->Update();
  vtkUnstructuredGrid* mesh = triangulator->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
  {
    std::cerr << "MeshCells: meshing failed (see the error above)\n";
    return EXIT_FAILURE;
  }

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool allValid = cellRange(mesh, vtkBezmeshArrays::Valid, 0) == 1;
  std::cout << "Meshed " << columns * rows << " Evans-Fung red blood cells (R0 = 3.91 um, "
            << cells->GetNumberOfControlPoints() << " B-spline control points each) with "
            << mesh->GetNumberOfCells() << " curved quadratic triangles in " << seconds << " s\n"
            << "  min logical angle " << cellRange(mesh, vtkBezmeshArrays::MinAngleDegrees, 0)
            << " deg (bound " << triangulator->GetMinimumAngle() * 180 / M_PI << ")\n"
            << "  certified min det J " << cellRange(mesh, vtkBezmeshArrays::MinJacobian, 0)
            << ", det J / 2A in [" << cellRange(mesh, vtkBezmeshArrays::MinJacobianRatio, 0)
            << ", " << cellRange(mesh, vtkBezmeshArrays::MaxJacobianRatio, 1) << "]\n"
            << "  " << (allValid ? "every triangle certified valid" : "SOME TRIANGLES NOT VALID")
            << "; " << triangulator->GetNumberOfBoundarySplits()
            << " boundary knot insertions, " << triangulator->GetNumberOfInteriorInsertions()
            << " interior insertions\n";

  if (!write<vtkXMLUnstructuredGridWriter>(mesh, out / "cells.vtu") ||
    !write<vtkXMLPolyDataWriter>(cells->GetOutput(), out / "cells-boundary.vtp"))
  {
    return EXIT_FAILURE;
  }
  bezmesh_examples::PictureOptions picture;
  picture.colorArray = vtkBezmeshArrays::MinJacobianRatio;
  picture.title = std::to_string(columns * rows) + " red blood cells, " +
    std::to_string(mesh->GetNumberOfCells()) + " curved triangles (B-spline control polygons in red)";
  bezmesh_examples::Overlay controlPolygons;
  controlPolygons.lines = cells->GetOutput();
  controlPolygons.lineWidth = 1.0;
  controlPolygons.pointSize = 4.0;
  const std::filesystem::path png = out / "cells.png";
  if (!bezmesh_examples::writeMeshPicture(mesh, { controlPolygons }, picture, png.string()))
  {
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << png.string() << "\n";
  return allValid ? EXIT_SUCCESS : EXIT_FAILURE;
}
