// SPDX-License-Identifier: BSD-3-Clause
#include "vtkQuadraticBezierTriangulator.h"

#include "vtkBezierMeshQuality.h"
#include "vtkBezmeshConversion.h"

#include "Operations/Triangulate.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <exception>
#include <string>

vtkStandardNewMacro(vtkQuadraticBezierTriangulator);

vtkQuadraticBezierTriangulator::vtkQuadraticBezierTriangulator() = default;

int vtkQuadraticBezierTriangulator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkQuadraticBezierTriangulator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();

  bezmesh::Boundary boundary;
  std::string error;
  if (!vtkBezmeshConversion::BoundaryFromPolyData(input, boundary, error))
  {
    vtkErrorMacro("The input is not a set of B-spline loops: " << error);
    return 0;
  }
  if (boundary.empty())
  {
    // Nothing to mesh (e.g. a piece that got no object): an empty output, no error.
    return 1;
  }
  this->UpdateProgress(0.05);

  bezmesh::TriangulationSettings settings;
  settings.refinement.minAngle = this->MinimumAngle;
  settings.refinement.maxSize = this->MaximumSize;
  settings.refinement.maxBoundaryTurn = this->MaximumBoundaryTurn;
  settings.refinement.setInsertionBudget(static_cast<long>(this->MaximumInsertions));
  settings.regionRule = this->RegionRule == ALL_ENCLOSED ? bezmesh::RegionRule::AllEnclosed
                                                         : bezmesh::RegionRule::NestingParity;
  bezmesh::TriangulationResult result;
  try
  {
    result = bezmesh::triangulate(boundary, settings);
  }
  catch (const std::exception& e)
  {
    // The kernel reports bad input by status; an exception here is a kernel bug, and a
    // pipeline (or ParaView) must not die of it.
    vtkErrorMacro("Triangulation failed with an internal error: " << e.what());
    return 0;
  }
  const bool budgetHit = result.status.code() == bezmesh::StatusCode::BudgetExhausted;
  if (!result.status.isOk() && !budgetHit)
  {
    vtkErrorMacro("Triangulation failed: " << result.status.message());
    return 0;
  }
  if (budgetHit)
  {
    vtkWarningMacro("A refinement budget ran out (" << result.status.message()
                                                    << "); the mesh is valid but coarser: "
                                                       "raise MaximumInsertions.");
  }
  this->AchievedMinimumAngle = result.report.minAngle;
  this->CertifiedMinimumJacobian = result.report.minJacobianLower;
  this->NumberOfBoundarySplits = result.report.boundarySplits;
  this->NumberOfInteriorInsertions = result.report.circumcentres;
  this->UpdateProgress(0.9);

  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkBezmeshConversion::GridFromMesh(result.mesh);
  if (this->ComputeQuality)
  {
    vtkNew<vtkBezierMeshQuality> quality;
    quality->SetInputData(grid);
    quality->Update();
    output->ShallowCopy(quality->GetOutput());
  }
  else
  {
    output->ShallowCopy(grid);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkQuadraticBezierTriangulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "MaximumBoundaryTurn: " << this->MaximumBoundaryTurn << "\n";
  os << indent << "RegionRule: "
     << (this->RegionRule == ALL_ENCLOSED ? "ALL_ENCLOSED" : "NESTING_PARITY") << "\n";
  os << indent << "MaximumInsertions: " << this->MaximumInsertions << "\n";
  os << indent << "ComputeQuality: " << (this->ComputeQuality ? "On" : "Off") << "\n";
  os << indent << "AchievedMinimumAngle: " << this->AchievedMinimumAngle << "\n";
  os << indent << "CertifiedMinimumJacobian: " << this->CertifiedMinimumJacobian << "\n";
  os << indent << "NumberOfBoundarySplits: " << this->NumberOfBoundarySplits << "\n";
  os << indent << "NumberOfInteriorInsertions: " << this->NumberOfInteriorInsertions << "\n";
}
