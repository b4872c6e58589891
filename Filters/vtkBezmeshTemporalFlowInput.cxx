#include "vtkBezmeshTemporalFlowInput.h"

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

vtkBezmeshTemporalFlowInput::Result vtkBezmeshTemporalFlowInput::Gather(vtkInformation* request,
  vtkInformation* flowInfo, vtkDataSet* flowData, double begin, double end, std::string& error)
{
  auto stop = [&](Result result)
  {
    this->Pass = 0;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return result;
  };
  if (this->Pass == 0)
  {
    const std::vector<double> times = AdvertisedTimes(flowInfo);
    if (times.empty())
    {
      error = "the flow input advertises no time steps";
      return stop(Failed);
    }
    if (!(begin >= times.front()) || !(end <= times.back()))
    {
      std::ostringstream message;
      message << "the flow is needed over [" << begin << ", " << end
              << "], outside the time steps [" << times.front() << ", " << times.back()
              << "] of the flow input (a time-dependent flow is not extrapolated)";
      error = message.str();
      return stop(Failed);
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
      error = "the flow input gave no dataset for its time " +
        std::to_string(this->Times[this->Pass - 1]);
      return stop(Failed);
    }
    auto copy = vtkSmartPointer<vtkDataSet>::Take(flowData->NewInstance());
    copy->DeepCopy(flowData);
    this->Steps.push_back(copy);
  }
  if (this->Pass < static_cast<int>(this->Times.size()))
  {
    ++this->Pass;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return Gathering;
  }
  return stop(Ready);
}

void vtkBezmeshTemporalFlowInput::RequestTime(vtkInformation* flowInfo) const
{
  if (flowInfo && this->Pass > 0 && this->Pass <= static_cast<int>(this->Times.size()))
  {
    flowInfo->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Times[this->Pass - 1]);
  }
}

std::unique_ptr<vtkBezmeshFlowSeries> vtkBezmeshTemporalFlowInput::TakeSeries(
  const std::string& arrayName, std::string& error)
{
  std::vector<vtkDataSet*> steps;
  for (const auto& data : this->Steps)
  {
    steps.push_back(data);
  }
  // The series references the copies: they live as long as it does.
  std::unique_ptr<vtkBezmeshFlowSeries> series =
    vtkBezmeshFlowSeries::FromDataSets(steps, this->Times, arrayName, error);
  this->Steps.clear();
  return series;
}
