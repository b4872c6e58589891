// SPDX-License-Identifier: BSD-3-Clause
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
 *   RequestData: const int pass = input.Gather(this, request, flowInfo, flowData, begin, end,
 *                  arrayName, field);
 *                if (pass >= 0) return pass; // gathering (1) or failed (0, reported)
 *                // field: the series over [begin, end]
 */
#ifndef vtkBezmeshTemporalFlowInput_h
#define vtkBezmeshTemporalFlowInput_h

#include "vtkBezmeshFlowSeries.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataSet;
class vtkInformation;

class vtkBezmeshTemporalFlowInput
{
public:
  // The flow input's advertised TIME_STEPS when there are two or more, else empty.
  static std::vector<double> AdvertisedTimes(vtkInformation* flowInfo);

  /**
   * One pass (see the class comment): 1 when a step was asked for (RequestData returns 1
   * and is called again with it), 0 on failure (reported on `filter` by vtkErrorMacro:
   * [begin, end] not within the advertised times, or a step refused by the series), -1
   * when every step is there and `field` is their series. The first call chooses the steps
   * that cover [begin, end]; later calls keep the dataset that arrived and ignore begin
   * and end. The steps are dropped once the series is made.
   */
  int Gather(vtkAlgorithm* filter, vtkInformation* request, vtkInformation* flowInfo,
    vtkDataSet* flowData, double begin, double end, const std::string& arrayName,
    std::unique_ptr<bezmesh::VelocityField>& field);

  // Sets the UPDATE_TIME_STEP of the flow input to the step asked for, while gathering.
  void RequestTime(vtkInformation* flowInfo) const;

private:
  // 0: not gathering; k > 0: Times[k - 1] asked for.
  int Pass = 0;
  std::vector<double> Times;
  std::vector<vtkSmartPointer<vtkDataSet>> Steps;
};

#endif
