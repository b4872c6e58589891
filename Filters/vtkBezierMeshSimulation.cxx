// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezierMeshSimulation.h"

#include "vtkBezmeshArrays.h"
#include "vtkBezmeshControllerExchange.h"
#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlow.h"
#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"
#include "vtkBezmeshMaintenanceSettings.h"
#include "vtkBezmeshTemporalFlowInput.h"

#include "Operations/FieldTransfer.h"
#include "Simulation/Simulation.h"

#include "vtkCommunicator.h"
#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkBezierMeshSimulation);
vtkCxxSetObjectMacro(vtkBezierMeshSimulation, Controller, vtkMultiProcessController);

// The cached state: the simulation on the time grid StartTime + k TimeStep.
struct vtkBezierMeshSimulation::vtkInternals
{
  std::unique_ptr<bezmesh::MeshSimulation> State;
  vtkIdType FirstStep = 0;  // the input's step: State->step() - FirstStep grid steps done
  std::string Settings;     // the settings the state was computed with
  vtkMTimeType InputTime = 0; // MTime of the inputs then
  bezmesh::StepReport LastReport; // of the step that led to State
  vtkBezmeshTemporalFlowInput TemporalFlow; // the steps of a time-dependent flow input
};

namespace
{
void addValue(vtkFieldData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}

void addCount(vtkFieldData* data, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}

void addStatistics(vtkFieldData* data, const bezmesh::MeshStatistics& statistics)
{
  addCount(data, vtkBezmeshArrays::NumberOfTriangles, statistics.triangles);
  addCount(data, vtkBezmeshArrays::NumberOfVertices, statistics.vertices);
  addValue(data, vtkBezmeshArrays::MinimumAngle, statistics.minAngle);
  addValue(data, vtkBezmeshArrays::MinimumJacobian, statistics.minJacobian);
  addValue(data, vtkBezmeshArrays::MeshArea, statistics.area);
  vtkNew<vtkDoubleArray> areas;
  areas->SetName(vtkBezmeshArrays::ObjectAreas);
  for (double area : statistics.objectAreas)
  {
    areas->InsertNextValue(area);
  }
  data->AddArray(areas);
  vtkNew<vtkIdTypeArray> markers;
  markers->SetName(vtkBezmeshArrays::ObjectMarkers);
  for (const int count : statistics.objectMarkers)
  {
    markers->InsertNextValue(count);
  }
  data->AddArray(markers);
}

void addStepReport(vtkFieldData* data, const bezmesh::StepReport& report)
{
  addCount(data, vtkBezmeshArrays::SubSteps, report.advection.subSteps);
  addValue(data, vtkBezmeshArrays::BoundaryResidual, report.advection.maxRefitResidual);
  addCount(data, vtkBezmeshArrays::Coarsened, report.coarsened ? 1 : 0);
  vtkBezmeshMaintenanceSettings::AddReport(data, report.maintenance);
}

// The time of the last change of the inputs: the mesh's MTime and the flow dataset's, or
// for a time-dependent flow (whose dataset is new at every time step asked for) the
// pipeline MTime of its producer.
vtkMTimeType inputsTime(vtkAlgorithm* self, vtkDataObject* mesh, vtkDataObject* flowData, bool temporal)
{
  vtkMTimeType time = mesh ? mesh->GetMTime() : 0;
  if (temporal)
  {
    if (auto* flow = vtkDemandDrivenPipeline::SafeDownCast(self->GetInputExecutive(1, 0)))
    {
      time = std::max(time, flow->GetPipelineMTime());
    }
  }
  else if (flowData)
  {
    time = std::max(time, flowData->GetMTime());
  }
  return time;
}
}

vtkBezierMeshSimulation::vtkBezierMeshSimulation()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkBezierMeshSimulation::~vtkBezierMeshSimulation()
{
  this->SetController(nullptr);
}

bool vtkBezierMeshSimulation::EveryProcess(bool mine)
{
  if (!this->Controller || this->Controller->GetNumberOfProcesses() < 2)
  {
    return mine;
  }
  const int local = mine ? 1 : 0;
  int all = 0;
  this->Controller->AllReduce(&local, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

int vtkBezierMeshSimulation::FillInputPortInformation(int port, vtkInformation* info)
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

int vtkBezierMeshSimulation::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!std::isfinite(this->StartTime) || !std::isfinite(this->EndTime) ||
    !(this->EndTime > this->StartTime))
  {
    vtkErrorMacro("EndTime (" << this->EndTime << ") must be finite and after StartTime ("
                              << this->StartTime << ")");
    return 0;
  }
  std::vector<double> times(this->NumberOfTimeSteps + 1);
  for (int i = 0; i <= this->NumberOfTimeSteps; ++i)
  {
    times[i] = i == this->NumberOfTimeSteps
      ? this->EndTime
      : this->StartTime + i * (this->EndTime - this->StartTime) / this->NumberOfTimeSteps;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
    static_cast<int>(times.size()));
  const double range[2] = { this->StartTime, this->EndTime };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkBezierMeshSimulation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The initial mesh is not asked for a time of ours, nor a steady flow dataset; a
  // time-dependent one is asked for the time step being gathered.
  for (int port = 0; port < 2; ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      inputVector[port]->GetInformationObject(i)->Remove(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
  }
  this->Internals->TemporalFlow.RequestTime(inputVector[1]->GetInformationObject(0));
  return 1;
}

int vtkBezierMeshSimulation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkDataSet* flowData = vtkDataSet::GetData(inputVector[1], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  this->NumberOfStepsTaken = 0;
  this->Restarted = false;

  // With several processes, every process steps with the others (see the class comment):
  // each decision below that could differ between them is agreed by all.
  vtkMultiProcessController* controller = this->Controller;
  const bool together = controller && controller->GetNumberOfProcesses() > 1;
  auto everyProcess = [&](bool mine, const char* what)
  {
    const bool all = this->EveryProcess(mine);
    if (mine && !all)
    {
      vtkErrorMacro("Another process " << what << " (see its error)");
    }
    return all;
  };

  const double dt = this->TimeStep;
  double t = this->StartTime;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  const vtkBezmeshFlow::Parameters flow = vtkBezmeshFlow::ParametersOf(this);
  // A time-dependent flow's field is made from the time steps gathered below.
  vtkInformation* flowInfo = inputVector[1]->GetInformationObject(0);
  const bool temporal = flow.FlowType == vtkBezmeshFlowTypes::DATA_SET && flowData &&
    !vtkBezmeshTemporalFlowInput::AdvertisedTimes(flowInfo).empty();
  std::string error;
  std::unique_ptr<bezmesh::VelocityField> field;
  bool ready = false;
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(this->StartTime))
  {
    vtkErrorMacro("TimeStep must be > 0 and finite (not " << dt << "), StartTime finite");
  }
  else if (!std::isfinite(t))
  {
    vtkErrorMacro("The requested time is not finite");
  }
  else if (!temporal && !(field = vtkBezmeshFlow::CreateField(flow, flowData, error)))
  {
    vtkErrorMacro("The flow: " << error);
  }
  else
  {
    ready = true;
  }
  if (!everyProcess(ready, "could not set up the simulation"))
  {
    return 0;
  }
  t = std::max(t, this->StartTime);

  bezmesh::SimulationSettings settings;
  settings.dt = dt;
  settings.advection = vtkBezmeshFlow::AdvectionOptions(flow);
  settings.maintenance = vtkBezmeshMaintenanceSettings::SettingsOf(this);
  settings.coarsenEvery = this->CoarsenEvery;
  settings.maintainBetweenSubSteps = this->MaintainBetweenSubSteps;
  settings.detectCollisions = this->DetectCollisions;
  settings.checkEveryStep = this->CheckEveryStep;
  settings.parallelFor = vtkBezmeshFlow::SMPParallelFor(); // the same result on any backend
  if (together)
  {
    settings.exchange = std::make_shared<vtkBezmeshControllerExchange>(controller);
  }

  // What the results depend on, to 17 digits: every setting but the advertised times.
  std::ostringstream signature;
  signature.precision(17);
  vtkBezmeshFlow::Print(flow, signature, vtkIndent());
  vtkBezmeshMaintenanceSettings::Print(settings.maintenance, signature, vtkIndent());
  signature << dt << " " << this->StartTime << " " << this->CoarsenEvery << " "
            << this->MaintainBetweenSubSteps << this->DetectCollisions << this->CheckEveryStep
            << " " << (together ? controller : nullptr);
  const vtkMTimeType inputTime = inputsTime(this, input, flowData, temporal);

  // Grid steps to reach t; a time within 1e-9 dt of a grid time is that grid time.
  const long target = static_cast<long>(std::floor((t - this->StartTime) / dt + 1e-9));
  vtkInternals& cache = *this->Internals;
  const bool reuse = this->EveryProcess(cache.State && cache.Settings == signature.str() &&
    cache.InputTime == inputTime && cache.State->step() - cache.FirstStep <= target);
  if (temporal)
  {
    // The flow over [the state stepped from, t], gathered before anything is changed. Every
    // process's flow input advertises the same times, so all gather in the same passes.
    const double from = reuse ? cache.State->time() : this->StartTime;
    const int pass = cache.TemporalFlow.Gather(
      this, request, flowInfo, flowData, from, std::max(from, t), flow.VectorArrayName, field);
    if (!everyProcess(pass != 0, "could not gather the flow's time steps"))
    {
      return 0;
    }
    if (pass > 0)
    {
      return pass; // called again with the next time step
    }
  }
  if (!reuse)
  {
    cache.State.reset();
    double inputTimeValue = 0.0;
    vtkIdType firstStep = 0;
    bezmesh::CurvedMesh mesh;
    bezmesh::NodeFields fields;
    // A process whose piece holds no object steps with the others, without objects.
    const bool noObjects = together && input && input->GetNumberOfCells() == 0;
    if (!vtkBezmeshGridTime::GetTimeAndStep(input, inputTimeValue, firstStep, error))
    {
      vtkErrorMacro("The input is not a Bezmesh mesh: " << error);
    }
    else if (!noObjects &&
      !vtkBezmeshInputValidity::ReadCertifiedMesh(input, "simulated", mesh, &fields, error))
    {
      vtkErrorMacro("The input is " << error);
    }
    else
    {
      try
      {
        cache.State = std::make_unique<bezmesh::MeshSimulation>(
          std::move(mesh), settings, this->StartTime, static_cast<int>(firstStep));
        cache.State->fields() = std::move(fields);
      }
      catch (const bezmesh::InputError& e)
      {
        vtkErrorMacro("The simulation refused its settings or input: " << e.what());
      }
    }
    if (!everyProcess(bool(cache.State), "could not start the simulation"))
    {
      cache.State.reset();
      return 0;
    }
    cache.FirstStep = firstStep;
    cache.Settings = signature.str();
    cache.InputTime = inputTime;
    cache.LastReport = bezmesh::StepReport();
    this->Restarted = true;
  }

  const long done = cache.State->step() - cache.FirstStep;
  const double gridTime = this->StartTime + target * dt;
  const bool partial = t - gridTime > 1e-9 * dt;
  const double stepsToTake = static_cast<double>(target - done) + (partial ? 1 : 0);
  auto stepTo = [&](bezmesh::MeshSimulation& simulation, double endTime) {
    bezmesh::MeshSimulation::RunReport run;
    try
    {
      run = simulation.runTo(*field, endTime);
    }
    catch (const bezmesh::InputError& e)
    {
      vtkErrorMacro("A step was refused: " << e.what());
      return false;
    }
    if (!run.status.isOk())
    {
      vtkErrorMacro("The step from t = " << run.last.time << " failed: " << run.status.message());
      return false;
    }
    ++this->NumberOfStepsTaken;
    this->UpdateProgress(this->NumberOfStepsTaken / stepsToTake);
    if (run.steps > 0)
    {
      cache.LastReport = run.last;
    }
    return true;
  };

  for (long k = done; k < target; ++k)
  {
    if (!stepTo(*cache.State, this->StartTime + (k + 1) * dt))
    {
      return 0;
    }
    if (!this->EveryProcess(!this->GetAbortExecute()))
    {
      return 1;
    }
  }
  const bezmesh::MeshSimulation* result = cache.State.get();
  bezmesh::StepReport report = cache.LastReport;
  std::unique_ptr<bezmesh::MeshSimulation> last;
  if (partial)
  {
    // The partial step is taken on a copy, so the cache stays on the grid.
    const bezmesh::StepReport gridReport = cache.LastReport;
    last = std::make_unique<bezmesh::MeshSimulation>(*cache.State);
    if (!stepTo(*last, t))
    {
      cache.LastReport = gridReport;
      return 0;
    }
    report = cache.LastReport;
    cache.LastReport = gridReport;
    result = last.get();
  }

  output->ShallowCopy(vtkBezmeshConversion::GridFromMesh(result->mesh(), result->fields()));
  vtkBezmeshGridTime::SetTimeAndStep(output, t, result->step());
  addStatistics(output->GetFieldData(), bezmesh::meshStatistics(result->mesh()));
  addStepReport(output->GetFieldData(), report);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBezierMeshSimulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkBezmeshFlow::Print(vtkBezmeshFlow::ParametersOf(this), os, indent);
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  vtkBezmeshMaintenanceSettings::Print(vtkBezmeshMaintenanceSettings::SettingsOf(this), os, indent);
  os << indent << "CoarsenEvery: " << this->CoarsenEvery << "\n";
  os << indent << "MaintainBetweenSubSteps: " << (this->MaintainBetweenSubSteps ? "On" : "Off") << "\n";
  os << indent << "DetectCollisions: " << (this->DetectCollisions ? "On" : "Off") << "\n";
  os << indent << "CheckEveryStep: " << (this->CheckEveryStep ? "On" : "Off") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfStepsTaken: " << this->NumberOfStepsTaken << "\n";
  os << indent << "Restarted: " << (this->Restarted ? "yes" : "no") << "\n";
}
