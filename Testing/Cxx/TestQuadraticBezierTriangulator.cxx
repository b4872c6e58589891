// SPDX-License-Identifier: BSD-3-Clause
// vtkQuadraticBezierTriangulator: a red blood cell, an annulus from a boundary file and a
// grid of cells are meshed with certified-valid curved triangles whose boundary is exactly
// the input B-splines; bad input gives an error and an empty output.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezmeshArrays.h"
#include "vtkBezmeshConversion.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "Geometry/BoundaryLoop.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

namespace
{
bool check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

double range(vtkUnstructuredGrid* grid, const char* name, int end)
{
  vtkDataArray* a = grid->GetCellData()->GetArray(name);
  return a ? a->GetRange(0)[end] : std::nan("");
}

double enclosedArea(const bezmesh::Boundary& boundary, int loop)
{
  return std::abs(boundary[loop].curves.front().signedArea());
}

// Meshes `source`'s loops and checks what every Bezmesh mesh must satisfy.
bool checkMeshOf(vtkBSplineBoundarySource* source, const std::string& what, double expectedArea,
  int expectedObjects, int regionRule = vtkQuadraticBezierTriangulator::NESTING_PARITY)
{
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->ComputeQualityOn();
  triangulator->SetRegionRule(regionRule);
  triangulator->Update();
  vtkUnstructuredGrid* grid = triangulator->GetOutput();

  bool ok = check(grid->GetNumberOfCells() > 0, what + ": cells");
  ok &= check(range(grid, vtkBezmeshArrays::Valid, 0) == 1, what + ": every cell certified valid");
  ok &= check(range(grid, vtkBezmeshArrays::MinJacobian, 0) > 0, what + ": min det J > 0");
  // The logical min angle bound, 0.45 rad (25.78 degrees), holds on smooth inputs.
  ok &= check(range(grid, vtkBezmeshArrays::MinAngleDegrees, 0) >= 0.45 * 180 / M_PI - 1e-9,
    what + ": min angle >= 0.45 rad");
  ok &= check(std::abs(triangulator->GetAchievedMinimumAngle() * 180 / M_PI -
                range(grid, vtkBezmeshArrays::MinAngleDegrees, 0)) < 1e-9,
    what + ": reported min angle matches the quality array");

  bezmesh::CurvedMesh mesh;
  std::string error;
  ok &= check(vtkBezmeshConversion::MeshFromGrid(grid, mesh, error), what + ": grid is a mesh " + error);
  ok &= check(mesh.isValid(true), what + ": mesh invariants (topology, validity, boundary, Delaunay)");
  // The mesh's area is exact for its B-spline boundary: it equals the loops' areas.
  ok &= check(std::abs(mesh.totalArea() - expectedArea) <= 1e-11 * expectedArea,
    what + ": mesh area equals the B-spline area");
  std::set<int> objects;
  vtkDataArray* ids = grid->GetCellData()->GetArray(vtkBezmeshArrays::ObjectId);
  for (vtkIdType c = 0; ids && c < ids->GetNumberOfTuples(); ++c)
  {
    objects.insert(static_cast<int>(ids->GetComponent(c, 0)));
  }
  ok &= check(static_cast<int>(objects.size()) == expectedObjects, what + ": object count");
  return ok;
}

bool checkRedBloodCell()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToRedBloodCell();
  source->Update();
  bezmesh::Boundary boundary;
  std::string error;
  vtkBezmeshConversion::BoundaryFromPolyData(source->GetOutput(), boundary, error);
  return checkMeshOf(source, "red blood cell", enclosedArea(boundary, 0), 1);
}

bool checkAnnulus(const std::string& dataDir)
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToFile();
  source->SetFileName((dataDir + "/Boundaries/annulus.bnd").c_str());
  source->Update();
  bezmesh::Boundary boundary;
  std::string error;
  bool ok = check(vtkBezmeshConversion::BoundaryFromPolyData(source->GetOutput(), boundary, error) &&
      boundary.size() == 2,
    "annulus file has two loops");
  if (!ok)
  {
    return false;
  }
  const double area = std::abs(enclosedArea(boundary, 0) - enclosedArea(boundary, 1));
  return checkMeshOf(source, "annulus", area, 1);
}

bool checkGridOfCells()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToRedBloodCell();
  source->SetNumberOfCopies(3, 2);
  source->SetCopySpacing(10.0, 5.0);
  source->Update();
  bezmesh::Boundary boundary;
  std::string error;
  vtkBezmeshConversion::BoundaryFromPolyData(source->GetOutput(), boundary, error);
  double area = 0;
  for (int l = 0; l < static_cast<int>(boundary.size()); ++l)
  {
    area += enclosedArea(boundary, l);
  }
  return checkMeshOf(source, "3 x 2 cells", area, 6);
}

bool checkBadInput()
{
  bool ok = true;
  // Copies closer than their size overlap.
  vtkNew<vtkBSplineBoundarySource> overlapping;
  overlapping->SetShapeToCircle();
  overlapping->SetRadius(1.0);
  overlapping->SetNumberOfCopies(2, 1);
  overlapping->SetCopySpacing(1.0, 1.0);
  vtkNew<vtkTest::ErrorObserver> sourceErrors;
  overlapping->AddObserver(vtkCommand::ErrorEvent, sourceErrors);
  overlapping->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, sourceErrors);

  vtkNew<vtkBSplineBoundarySource> circle;
  circle->SetShapeToCircle();
  vtkNew<vtkQuadraticBezierTriangulator> tooSharp;
  tooSharp->SetInputConnection(circle->GetOutputPort());
  tooSharp->SetMinimumAngle(0.7); // 40 degrees: refinement would not terminate
  vtkNew<vtkTest::ErrorObserver> errors;
  tooSharp->AddObserver(vtkCommand::ErrorEvent, errors);
  tooSharp->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  tooSharp->Update();
  ok &= check(errors->GetError(), "min angle 0.7 rad refused");
  ok &= check(errors->GetErrorMessage().find("minAngle") != std::string::npos,
    "the message names the angle: " + errors->GetErrorMessage());
  ok &= check(tooSharp->GetOutput()->GetNumberOfCells() == 0, "refused: empty output");

  vtkNew<vtkQuadraticBezierTriangulator> fromOverlap;
  fromOverlap->SetInputConnection(overlapping->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> overlapErrors;
  fromOverlap->AddObserver(vtkCommand::ErrorEvent, overlapErrors);
  fromOverlap->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, overlapErrors);
  fromOverlap->Update();
  ok &= check(sourceErrors->GetError() || overlapErrors->GetError(), "overlapping loops reported");
  ok &= check(fromOverlap->GetOutput()->GetNumberOfCells() == 0, "overlapping loops: empty output");
  return ok;
}

// A budget too small for the size bound: a valid, coarser mesh, and a warning that says
// which property to raise.
bool checkBudgetWarning()
{
  vtkNew<vtkBSplineBoundarySource> circle;
  circle->SetShapeToCircle();
  vtkNew<vtkQuadraticBezierTriangulator> small;
  small->SetInputConnection(circle->GetOutputPort());
  small->SetMaximumSize(0.1);
  small->SetMaximumInsertions(40);
  vtkNew<vtkTest::ErrorObserver> warnings;
  small->AddObserver(vtkCommand::WarningEvent, warnings);
  small->Update();
  bool ok = check(warnings->GetWarning(), "a budget of 40 insertions warns");
  ok &= check(warnings->GetWarningMessage().find("raise MaximumInsertions") != std::string::npos,
    "the warning says what to raise: " + warnings->GetWarningMessage());
  vtkNew<vtkQuadraticBezierTriangulator> full;
  full->SetInputConnection(circle->GetOutputPort());
  full->SetMaximumSize(0.1);
  full->Update();
  const vtkIdType cells = small->GetOutput()->GetNumberOfCells();
  ok &= check(cells > 0 && cells < full->GetOutput()->GetNumberOfCells(),
    "a coarser mesh than the default budget's: " + std::to_string(cells) + " cells");
  ok &= check(small->GetCertifiedMinimumJacobian() > 0, "the coarser mesh is certified valid");
  return ok;
}
}

int TestQuadraticBezierTriangulator(int, char*[])
{
  const std::string dataDir = BEZMESH_DATA_DIR;
  bool ok = checkRedBloodCell();
  ok &= checkAnnulus(dataDir);
  ok &= checkGridOfCells();
  ok &= checkBadInput();
  ok &= checkBudgetWarning();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
