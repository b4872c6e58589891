// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezierMeshQuality.h"

#include "vtkBezmeshArrays.h"
#include "vtkBezmeshConversion.h"

#include "Predicates/TriangleValidity.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBezierMeshQuality);

namespace
{
vtkSmartPointer<vtkDoubleArray> newCellArray(const char* name, vtkIdType cells, int components = 1)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(cells);
  return array;
}

struct QualityArrays
{
  explicit QualityArrays(vtkIdType cells)
    : MinJacobian(newCellArray(vtkBezmeshArrays::MinJacobian, cells))
    , MinJacobianLocation(newCellArray(vtkBezmeshArrays::MinJacobianLocation, cells, 3))
    , MinRatio(newCellArray(vtkBezmeshArrays::MinJacobianRatio, cells))
    , MaxRatio(newCellArray(vtkBezmeshArrays::MaxJacobianRatio, cells))
    , LogicalTau(newCellArray(vtkBezmeshArrays::LogicalTau, cells))
    , ControlNetTau(newCellArray(vtkBezmeshArrays::ControlNetTau, cells))
    , MinAngle(newCellArray(vtkBezmeshArrays::MinAngleDegrees, cells))
  {
    this->Valid->SetName(vtkBezmeshArrays::Valid);
    this->Valid->SetNumberOfTuples(cells);
  }

  void setUnknown(vtkIdType cell)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (vtkDoubleArray* a : { this->MinJacobian.Get(), this->MinRatio.Get(),
           this->MaxRatio.Get(), this->LogicalTau.Get(), this->ControlNetTau.Get(),
           this->MinAngle.Get() })
    {
      a->SetValue(cell, nan);
    }
    this->MinJacobianLocation->SetTuple3(cell, nan, nan, nan);
    this->Valid->SetValue(cell, -1);
  }

  void addTo(vtkCellData* cd) const
  {
    for (vtkDataArray* a : { static_cast<vtkDataArray*>(this->MinJacobian),
           static_cast<vtkDataArray*>(this->MinJacobianLocation),
           static_cast<vtkDataArray*>(this->MinRatio), static_cast<vtkDataArray*>(this->MaxRatio),
           static_cast<vtkDataArray*>(this->LogicalTau),
           static_cast<vtkDataArray*>(this->ControlNetTau),
           static_cast<vtkDataArray*>(this->MinAngle),
           static_cast<vtkDataArray*>(this->Valid) })
    {
      cd->AddArray(a);
    }
  }

  vtkSmartPointer<vtkDoubleArray> MinJacobian, MinJacobianLocation, MinRatio, MaxRatio,
    LogicalTau, ControlNetTau, MinAngle;
  vtkNew<vtkSignedCharArray> Valid;
};

signed char validityFlag(bezmesh::Validity validity)
{
  switch (validity)
  {
    case bezmesh::Validity::Valid:
      return 1;
    case bezmesh::Validity::Invalid:
      return 0;
    default:
      return -1;
  }
}
}

vtkBezierMeshQuality::vtkBezierMeshQuality() = default;

int vtkBezierMeshQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->ShallowCopy(input);
  this->NumberOfInvalidCells = 0;
  this->NumberOfUndecidedCells = 0;

  const vtkIdType cells = input->GetNumberOfCells();
  QualityArrays arrays(cells);
  bezmesh::SubdivisionOptions options;
  options.maxSubTriangles = this->SubdivisionBudget;
  const bezmesh::SubdivisionOptions ratioOptions{ this->SubdivisionBudget, 1e-9 };

  vtkIdType skipped = 0;
  const vtkIdType progressInterval = cells / 20 + 1;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (c % progressInterval == 0)
    {
      this->UpdateProgress(static_cast<double>(c) / cells);
      if (this->GetAbortExecute())
      {
        break;
      }
    }
    bezmesh::QuadraticTriangle controlPoints;
    if (!vtkBezmeshConversion::GetCellControlPoints(input, c, controlPoints))
    {
      arrays.setUnknown(c);
      ++skipped;
      continue;
    }
    try
    {
      const bezmesh::ValidityCertificate certificate =
        bezmesh::certifyValidity(controlPoints, options);
      const bezmesh::CurvatureQuality quality =
        bezmesh::curvatureQuality(controlPoints, ratioOptions);
      arrays.MinJacobian->SetValue(c, certificate.lowerBound);
      arrays.MinJacobianLocation->SetTuple3(
        c, certificate.minimumPoint.x(), certificate.minimumPoint.y(), 0.0);
      arrays.MinRatio->SetValue(c, quality.minRatioLower);
      arrays.MaxRatio->SetValue(c, quality.maxRatioUpper);
      arrays.LogicalTau->SetValue(c, bezmesh::logicalTau(controlPoints));
      arrays.ControlNetTau->SetValue(c, bezmesh::controlNetTau(controlPoints));
      arrays.MinAngle->SetValue(c, bezmesh::logicalMinAngle(controlPoints) * 180.0 / M_PI);
      arrays.Valid->SetValue(c, validityFlag(certificate.validity));
      this->NumberOfInvalidCells += certificate.validity == bezmesh::Validity::Invalid;
      this->NumberOfUndecidedCells += certificate.validity == bezmesh::Validity::Undecided;
    }
    catch (const bezmesh::InputError& e)
    {
      vtkErrorMacro("Cell " << c << ": " << e.what());
      output->Initialize();
      return 0;
    }
  }

  if (skipped > 0)
  {
    vtkWarningMacro(<< skipped << " of " << cells
                    << " cells are not VTK_QUADRATIC_TRIANGLE; their quality is NaN.");
  }
  arrays.addTo(output->GetCellData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBezierMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubdivisionBudget: " << this->SubdivisionBudget << "\n";
  os << indent << "NumberOfInvalidCells: " << this->NumberOfInvalidCells << "\n";
  os << indent << "NumberOfUndecidedCells: " << this->NumberOfUndecidedCells << "\n";
}
