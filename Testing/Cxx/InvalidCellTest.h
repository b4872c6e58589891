// SPDX-License-Identifier: BSD-3-Clause
// Shared by the tests of the filters that refuse an input with a cell that is not
// certified valid: a valid mesh spoiled in one of two ways, and the check that a filter
// refuses it, naming the first bad cell, with an empty output.
#ifndef InvalidCellTest_h
#define InvalidCellTest_h

#include "vtkBezierMeshQuality.h"
#include "vtkBezmeshArrays.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <string>

// A copy of `mesh` whose cell `cell` has the control point of its first edge (nodes 0, 1;
// mid-edge node 3) moved beyond the opposite corner, as far again as that corner is from
// the edge's midpoint: the edge folds over the corner and det J changes sign inside the
// cell, while the corners stay counter-clockwise. The node and the BezierControlPoint
// array move together. The cell across that edge changes too.
inline vtkSmartPointer<vtkUnstructuredGrid> withFoldedCell(
  vtkUnstructuredGrid* mesh, vtkIdType cell)
{
  auto folded = vtkSmartPointer<vtkUnstructuredGrid>::New();
  folded->DeepCopy(mesh);
  vtkNew<vtkIdList> ids;
  folded->GetCellPoints(cell, ids);
  double a[3], b[3], c[3];
  folded->GetPoint(ids->GetId(0), a);
  folded->GetPoint(ids->GetId(1), b);
  folded->GetPoint(ids->GetId(2), c);
  double control[3], node[3];
  for (int k = 0; k < 3; ++k)
  {
    const double middle = 0.5 * (a[k] + b[k]);
    control[k] = c[k] + 2.0 * (c[k] - middle);
    node[k] = 0.25 * (a[k] + b[k]) + 0.5 * control[k];
  }
  control[2] = node[2] = 0.0;
  folded->GetPoints()->SetPoint(ids->GetId(3), node);
  vtkDataArray* controls =
    folded->GetPointData()->GetArray(vtkBezmeshArrays::BezierControlPoint);
  if (controls)
  {
    controls->SetTuple(ids->GetId(3), control);
  }
  return folded;
}

// A copy of `mesh` whose cell `cell` lists its nodes in the opposite order (corners
// 0, 2, 1): the same element, clockwise.
inline vtkSmartPointer<vtkUnstructuredGrid> withClockwiseCell(
  vtkUnstructuredGrid* mesh, vtkIdType cell)
{
  auto turned = vtkSmartPointer<vtkUnstructuredGrid>::New();
  turned->DeepCopy(mesh);
  vtkNew<vtkIdList> ids;
  turned->GetCellPoints(cell, ids);
  const vtkIdType reversed[6] = { ids->GetId(0), ids->GetId(2), ids->GetId(1), ids->GetId(5),
    ids->GetId(4), ids->GetId(3) };
  turned->ReplaceCell(cell, 6, reversed);
  return turned;
}

// The first cell of `grid` that vtkBezierMeshQuality does not flag valid, -1 if none.
inline vtkIdType firstCellNotValid(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkBezierMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  vtkDataArray* valid = quality->GetOutput()->GetCellData()->GetArray(vtkBezmeshArrays::Valid);
  for (vtkIdType c = 0; valid && c < valid->GetNumberOfTuples(); ++c)
  {
    if (valid->GetComponent(c, 0) != 1)
    {
      return c;
    }
  }
  return -1;
}

// Runs `filter` on `input`, which it must refuse: an error whose message holds `expected`,
// and an empty output (no points, no cells).
inline bool refusesInput(vtkAlgorithm* filter, vtkUnstructuredGrid* input,
  const std::string& expected, const std::string& what)
{
  filter->SetInputDataObject(0, input);
  vtkNew<vtkTest::ErrorObserver> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->Update();
  const std::string message = errors->GetError() ? errors->GetErrorMessage() : std::string();
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::SafeDownCast(filter->GetOutputDataObject(0));
  bool ok = true;
  if (!errors->GetError())
  {
    std::cerr << "FAILED: " << what << ": no error reported\n";
    ok = false;
  }
  else if (message.find(expected) == std::string::npos)
  {
    std::cerr << "FAILED: " << what << ": the message does not hold '" << expected
              << "': " << message << "\n";
    ok = false;
  }
  if (!output || output->GetNumberOfCells() != 0 || output->GetNumberOfPoints() != 0)
  {
    std::cerr << "FAILED: " << what << ": the output is not empty\n";
    ok = false;
  }
  // The filter's own message without VTK's prefix (its "ERROR: " would fail the test).
  const std::size_t start = message.find("): ");
  const std::string text = start == std::string::npos ? message : message.substr(start + 3);
  std::cout << what << ": " << text.substr(0, text.find('\n')) << "\n";
  return ok;
}

// The filter made by `newFilter` refuses a folded cell and a clockwise cell of `mesh`
// (each in the middle of the cell ids), naming the first bad cell.
template <typename NewFilter>
bool refusesInvalidCells(vtkUnstructuredGrid* mesh, NewFilter newFilter)
{
  const vtkIdType middle = mesh->GetNumberOfCells() / 2;
  vtkSmartPointer<vtkUnstructuredGrid> folded = withFoldedCell(mesh, middle);
  const vtkIdType firstFolded = firstCellNotValid(folded);
  bool ok = firstFolded >= 0 && firstCellNotValid(mesh) == -1;
  if (!ok)
  {
    std::cerr << "FAILED: the folded mesh has an invalid cell (first " << firstFolded
              << ") and the mesh none\n";
  }
  ok &= refusesInput(newFilter(), folded,
    "cell " + std::to_string(firstFolded) + " is invalid: det J <= ", "folded cell");
  ok &= refusesInput(newFilter(), withClockwiseCell(mesh, middle),
    "cell " + std::to_string(middle) + " is inverted", "clockwise cell");
  return ok;
}

#endif
