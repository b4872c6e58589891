// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezierMeshMaintenance.h"

#include "vtkBezmeshConversion.h"
#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"
#include "vtkBezmeshMaintenanceSettings.h"

#include "Operations/FieldTransfer.h"
#include "Operations/Maintenance.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkBezierMeshMaintenance);

vtkBezierMeshMaintenance::vtkBezierMeshMaintenance() = default;

int vtkBezierMeshMaintenance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  this->AchievedMinimumAngle = 0.0;
  this->BudgetExhausted = false;

  const bezmesh::MaintenanceSettings settings = vtkBezmeshMaintenanceSettings::SettingsOf(this);
  double time = 0.0;
  vtkIdType step = 0;
  std::string error;
  if (!vtkBezmeshGridTime::GetTimeAndStep(input, time, step, error))
  {
    vtkErrorMacro("The input's time: " << error);
    return 0;
  }
  bezmesh::CurvedMesh mesh;
  bezmesh::NodeFields fields;
  if (!vtkBezmeshInputValidity::ReadCertifiedMesh(input, "maintained", mesh, &fields, error))
  {
    vtkErrorMacro("The input is " << error);
    return 0;
  }
  std::vector<bezmesh::PieceResidual> residuals;
  if (!vtkBezmeshConversion::BoundaryRefitResidualsFromGrid(input, mesh, residuals, error))
  {
    vtkErrorMacro("The input's boundary refit residuals: " << error);
    return 0;
  }
  // The advector's residuals drive the tracking splits and keep knots in coarsening.
  const std::vector<bezmesh::PieceResidual>* refitResiduals =
    residuals.empty() ? nullptr : &residuals;
  bezmesh::MaintenanceReport report;
  try
  {
    bezmesh::validateMaintenanceSettings(settings);
    report = this->Coarsen ? bezmesh::coarsenMesh(mesh, settings, &fields, refitResiduals)
                           : bezmesh::maintainMesh(mesh, settings, &fields, refitResiduals);
  }
  catch (const bezmesh::InputError& e)
  {
    vtkErrorMacro("Maintenance refused its settings or input: " << e.what());
    return 0;
  }
  this->BudgetExhausted = report.status.code() == bezmesh::StatusCode::BudgetExhausted;
  if (!report.status.isOk() && !this->BudgetExhausted)
  {
    vtkErrorMacro("Maintenance failed: " << report.status.message());
    return 0;
  }
  if (this->BudgetExhausted)
  {
    vtkWarningMacro("Maintenance stopped by a budget (the mesh is valid, the angle bound "
                    "perhaps not reached everywhere): "
      << report.status.message());
  }

  output->ShallowCopy(vtkBezmeshConversion::GridFromMesh(mesh, fields));
  vtkBezmeshGridTime::SetTimeAndStep(output, time, step);
  vtkBezmeshMaintenanceSettings::AddReport(output->GetFieldData(), report);
  this->AchievedMinimumAngle = bezmesh::smallestLogicalAngle(mesh);
  return 1;
}

void vtkBezierMeshMaintenance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkBezmeshMaintenanceSettings::Print(vtkBezmeshMaintenanceSettings::SettingsOf(this), os, indent);
  os << indent << "Coarsen: " << (this->Coarsen ? "On" : "Off") << "\n";
  os << indent << "AchievedMinimumAngle: " << this->AchievedMinimumAngle << "\n";
  os << indent << "BudgetExhausted: " << (this->BudgetExhausted ? "yes" : "no") << "\n";
}
