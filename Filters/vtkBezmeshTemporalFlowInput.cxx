// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshTemporalFlowInput.h"

#include "vtkAlgorithm.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstddef>
#include <sstream>

std::vector<double> vtkBezmeshTemporalFlowInput::AdvertisedTimes(vtkInformation* flowInfo)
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

int vtkBezmeshTemporalFlowInput::Gather(vtkAlgorithm* filter, vtkInformation* request,
  vtkInformation* flowInfo, vtkDataSet* flowData, double begin, double end,
  const std::string& arrayName, std::unique_ptr<bezmesh::VelocityField>& field)
{
  auto fail = [&](const std::string& error)
  {
    this->Pass = 0;
    this->Steps.clear();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    vtkErrorWithObjectMacro(filter, "The flow: " << error);
    return 0;
  };
  if (this->Pass == 0)
  {
    const std::vector<double> times = AdvertisedTimes(flowInfo);
    if (times.empty())
    {
      return fail("the flow input advertises no time steps");
    }
    if (!(begin >= times.front()) || !(end <= times.back()))
    {
      std::ostringstream message;
      message << "the flow is needed over [" << begin << ", " << end
              << "], outside the time steps [" << times.front() << ", " << times.back()
              << "] of the flow input (a time-dependent flow is not extrapolated)";
      return fail(message.str());
    }
    // Steps first..last: t_first <= begin, end <= t_last, at least two.
    const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(times.size());
    const std::ptrdiff_t first = std::min<std::ptrdiff_t>(
      std::upper_bound(times.begin(), times.end(), begin) - times.begin() - 1, count - 2);
    const std::ptrdiff_t last = std::max<std::ptrdiff_t>(
      std::lower_bound(times.begin(), times.end(), end) - times.begin(), first + 1);
    this->Times.assign(times.begin() + first, times.begin() + last + 1);
    this->Steps.clear();
  }
  else
  {
    if (!flowData)
    {
      return fail("the flow input gave no dataset for its time " +
        std::to_string(this->Times[this->Pass - 1]));
    }
    auto copy = vtkSmartPointer<vtkDataSet>::Take(flowData->NewInstance());
    copy->DeepCopy(flowData);
    this->Steps.push_back(copy);
  }
  if (this->Pass < static_cast<int>(this->Times.size()))
  {
    ++this->Pass;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  // Every step is there. The series references the copies: they live as long as it does.
  std::vector<vtkDataSet*> steps;
  for (const auto& data : this->Steps)
  {
    steps.push_back(data);
  }
  std::string error;
  field = vtkBezmeshFlowSeries::FromDataSets(steps, this->Times, arrayName, error);
  if (!field)
  {
    return fail(error);
  }
  this->Pass = 0;
  this->Steps.clear();
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  return -1;
}

void vtkBezmeshTemporalFlowInput::RequestTime(vtkInformation* flowInfo) const
{
  if (flowInfo && this->Pass > 0 && this->Pass <= static_cast<int>(this->Times.size()))
  {
    flowInfo->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Times[this->Pass - 1]);
  }
}
