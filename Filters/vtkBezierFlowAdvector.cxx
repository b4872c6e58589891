// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezierFlowAdvector.h"

#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlow.h"
#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"
#include "vtkBezmeshTemporalFlowInput.h"

#include "Operations/FieldTransfer.h"
#include "Simulation/Advection.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBezierFlowAdvector);

vtkBezierFlowAdvector::vtkBezierFlowAdvector()
  : TemporalFlow(new vtkBezmeshTemporalFlowInput)
{
  this->SetNumberOfInputPorts(2);
}

vtkBezierFlowAdvector::~vtkBezierFlowAdvector() = default;

int vtkBezierFlowAdvector::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkBezierFlowAdvector::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->TemporalFlow->RequestTime(inputVector[1]->GetInformationObject(0));
  return 1;
}

int vtkBezierFlowAdvector::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkDataSet* flowData = vtkDataSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  this->NumberOfSubSteps = 0;
  this->MaximumBoundaryResidual = 0.0;

  if (!(this->TimeStep > 0.0) || !std::isfinite(this->TimeStep))
  {
    vtkErrorMacro("TimeStep must be > 0 and finite, not " << this->TimeStep);
    return 0;
  }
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
  if (!vtkBezmeshInputValidity::ReadCertifiedMesh(input, "advected", mesh, &fields, error))
  {
    vtkErrorMacro("The input is " << error);
    return 0;
  }
  const vtkBezmeshFlow::Parameters parameters = vtkBezmeshFlow::ParametersOf(this);
  vtkInformation* flowInfo = inputVector[1]->GetInformationObject(0);
  std::unique_ptr<bezmesh::VelocityField> field;
  if (this->FlowType == vtkBezmeshFlowTypes::DATA_SET && flowData &&
    !vtkBezmeshTemporalFlowInput::AdvertisedTimes(flowInfo).empty())
  {
    const int pass = this->TemporalFlow->Gather(this, request, flowInfo, flowData, time,
      time + this->TimeStep, parameters.VectorArrayName, field);
    if (pass >= 0)
    {
      return pass; // gathering the flow's steps, or failed
    }
  }
  else
  {
    field = vtkBezmeshFlow::CreateField(parameters, flowData, error);
  }
  if (!field)
  {
    vtkErrorMacro("The flow: " << error);
    return 0;
  }

  bezmesh::AdvectionResult result;
  try
  {
    result = bezmesh::advect(
      mesh, *field, time, this->TimeStep, vtkBezmeshFlow::AdvectionOptions(parameters));
  }
  catch (const bezmesh::InputError& e)
  {
    vtkErrorMacro("Advection refused its input: " << e.what());
    return 0;
  }
  this->NumberOfSubSteps = result.subSteps;
  this->MaximumBoundaryResidual = result.maxRefitResidual;
  if (!result.status.isOk())
  {
    vtkErrorMacro("Advection from t = " << time << " by dt = " << this->TimeStep
                                        << " failed: " << result.status.message());
    return 0;
  }

  // The nodes keep their ids and their values: the fields ride with the material.
  output->ShallowCopy(vtkBezmeshConversion::GridFromMesh(mesh, fields));
  vtkBezmeshConversion::AddBoundaryRefitResiduals(output, mesh, result.pieceResiduals);
  vtkBezmeshGridTime::SetTimeAndStep(output, time + this->TimeStep, step + 1);
  return 1;
}

void vtkBezierFlowAdvector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkBezmeshFlow::Print(vtkBezmeshFlow::ParametersOf(this), os, indent);
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "NumberOfSubSteps: " << this->NumberOfSubSteps << "\n";
  os << indent << "MaximumBoundaryResidual: " << this->MaximumBoundaryResidual << "\n";
}
