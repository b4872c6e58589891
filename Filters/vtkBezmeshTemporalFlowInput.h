/**
 * @class   vtkBezmeshTemporalFlowInput
 * @brief   The time steps of a filter's flow input (port 1) gathered from the pipeline for a
 *          time interval: how vtkBezierFlowAdvector and vtkBezierMeshSimulation follow a
 *          time-dependent flow (a .pvd or a file series in ParaView, a solver's output).
 *
 * Private to the module. A flow input that advertises two or more TIME_STEPS is a flow that
 * changes in time. To advance over [begin, end] a filter needs the steps from the last
 * advertised time at or before begin to the first at or after end; it asks the pipeline
 * for them one at a time (UPDATE_TIME_STEP of the flow input, one upstream update each, by
 * CONTINUE_EXECUTING passes, as vtkTemporalStatistics does), keeps a copy of each, and
 * samples them as a vtkBezmeshFlowSeries (linear in time between steps). An interval that
 * leaves the advertised times is refused, not clamped. The steps gathered stay in memory
 * until the series is made.
 *
 * Use, in the filter:
 *   RequestUpdateExtent: input.RequestTime(flowInfo);
 *   RequestData: switch (input.Gather(request, flowInfo, flowData, begin, end, error)):
 *     Failed: an error; Gathering: return 1 (the executive calls again with the next step);
 *     Ready: field = input.TakeSeries(arrayName, error).
 */
#ifndef vtkBezmeshTemporalFlowInput_h
#define vtkBezmeshTemporalFlowInput_h

#include "vtkBezmeshFlowSeries.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataSet;
class vtkInformation;

class vtkBezmeshTemporalFlowInput
{
public:
  // The flow input's advertised TIME_STEPS when there are two or more, else empty.
  static std::vector<double> AdvertisedTimes(vtkInformation* flowInfo);

  enum Result
  {
    Failed,    // the message in `error`
    Gathering, // a step was asked for; return from RequestData
    Ready      // every step is there: TakeSeries
  };

  /**
   * One pass (see the class comment). The first call chooses the steps that cover
   * [begin, end] (later calls keep the dataset that arrived and ignore begin and end).
   * Failed when [begin, end] is not within the advertised times, or the flow input has
   * none.
   */
  Result Gather(vtkInformation* request, vtkInformation* flowInfo, vtkDataSet* flowData,
    double begin, double end, std::string& error);

  // Sets the UPDATE_TIME_STEP of the flow input to the step asked for, while gathering.
  void RequestTime(vtkInformation* flowInfo) const;

  // True between the first pass and Ready or Failed.
  bool IsGathering() const { return this->Pass > 0; }

  /**
   * The series of the gathered steps (see vtkBezmeshFlowSeries::FromDataSets); the steps
   * are then dropped.
   */
  std::unique_ptr<vtkBezmeshFlowSeries> TakeSeries(
    const std::string& arrayName, std::string& error);

private:
  // 0: not gathering; k > 0: Times[k - 1] asked for.
  int Pass = 0;
  std::vector<double> Times;
  std::vector<vtkSmartPointer<vtkDataSet>> Steps;
};

#endif
