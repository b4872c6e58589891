#include "vtkBezierFlowAdvector.h"

#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlow.h"
#include "vtkBezmeshInputValidity.h"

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
{
  this->SetNumberOfInputPorts(2);
}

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

namespace
{
// The flow input's advertised time steps when it has two or more, else empty.
std::vector<double> advertisedTimes(vtkInformation* flowInfo)
{
  if (!flowInfo || !flowInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) ||
    flowInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) < 2)
  {
    return {};
  }
  const double* steps = flowInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(
    steps, steps + flowInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
}
}

int vtkBezierFlowAdvector::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* flowInfo = inputVector[1]->GetInformationObject(0);
  if (flowInfo && this->TemporalPass > 0 &&
    this->TemporalPass <= static_cast<int>(this->NeededTimes.size()))
  {
    flowInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
      this->NeededTimes[this->TemporalPass - 1]);
  }
  return 1;
}

// Pass 0 finds the time steps [t, t + dt] needs and asks for the first; each later pass
// keeps the step that arrived and asks for the next. Returns 1 while passes remain, 0 on
// error, -1 when every step is there (FlowSteps, NeededTimes).
int vtkBezierFlowAdvector::RequestTemporalFlow(vtkInformation* request,
  vtkInformation* flowInfo, vtkUnstructuredGrid* input, vtkDataSet* flowData)
{
  auto stop = [&](int result) {
    this->TemporalPass = 0;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return result;
  };
  if (this->TemporalPass == 0)
  {
    double time = 0.0;
    vtkIdType step = 0;
    std::string error;
    vtkBezmeshFlow::GetTimeAndStep(input, time, step, error);
    const std::vector<double> times = advertisedTimes(flowInfo);
    const double end = time + this->TimeStep;
    if (time < times.front() || end > times.back())
    {
      vtkErrorMacro("The step [" << time << ", " << end << "] is outside the time steps ["
                                 << times.front() << ", " << times.back()
                                 << "] of the flow dataset");
      return stop(0);
    }
    const auto first = std::upper_bound(times.begin(), times.end(), time) - 1;
    const auto last = std::lower_bound(times.begin(), times.end(), end);
    this->NeededTimes.assign(first, std::max(last, first + 1) + 1);
    this->FlowSteps.clear();
  }
  else
  {
    auto copy = vtkSmartPointer<vtkDataSet>::Take(flowData->NewInstance());
    copy->DeepCopy(flowData);
    this->FlowSteps.push_back(copy);
  }
  if (this->TemporalPass < static_cast<int>(this->NeededTimes.size()))
  {
    ++this->TemporalPass;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  return stop(-1);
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
  if (!vtkBezmeshFlow::GetTimeAndStep(input, time, step, error))
  {
    vtkErrorMacro("The input's time: " << error);
    return 0;
  }
  bezmesh::CurvedMesh mesh;
  bezmesh::NodeFields fields;
  if (!vtkBezmeshConversion::MeshFromGrid(input, mesh, fields, error))
  {
    vtkErrorMacro("The input is not a Bezmesh mesh: " << error);
    return 0;
  }
  if (!vtkBezmeshInputValidity::CertifyEveryCell(mesh, error))
  {
    vtkErrorMacro(
      "The input is refused: " << error << " (only a mesh of certified valid cells is advected)");
    return 0;
  }
  const vtkBezmeshFlow::Parameters parameters = vtkBezmeshFlow::ParametersOf(this);
  vtkInformation* flowInfo = inputVector[1]->GetInformationObject(0);
  std::unique_ptr<bezmesh::VelocityField> field;
  if (this->FlowType == vtkBezmeshFlowTypes::DATA_SET && flowData &&
    !advertisedTimes(flowInfo).empty())
  {
    const int pass = this->RequestTemporalFlow(request, flowInfo, input, flowData);
    if (pass >= 0)
    {
      return pass;
    }
    std::vector<vtkDataSet*> steps;
    for (const auto& data : this->FlowSteps)
    {
      steps.push_back(data);
    }
    field = vtkBezmeshFlow::CreateTemporalDataSetField(parameters, steps, this->NeededTimes, error);
    this->FlowSteps.clear();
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
  vtkBezmeshFlow::SetTimeAndStep(output, time + this->TimeStep, step + 1);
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
