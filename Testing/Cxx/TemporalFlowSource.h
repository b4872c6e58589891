// SPDX-License-Identifier: BSD-3-Clause
// Shared by the tests of the filters' time-dependent flow input: a source that advertises
// time steps and records the times it is asked for.
#ifndef TemporalFlowSource_h
#define TemporalFlowSource_h

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vector>

// A temporal flow: time steps T = 0, 0.5, .., 2, the uniform velocity (T^2, 0) on
// [-5, 5]^2 at step T, in the point array "Flow". Records the times it was asked for.
class TemporalFlowSource : public vtkImageAlgorithm
{
public:
  static TemporalFlowSource* New()
  {
    auto* source = new TemporalFlowSource;
    source->InitializeObjectBase();
    return source;
  }
  vtkTypeMacro(TemporalFlowSource, vtkImageAlgorithm);
  std::vector<double> Requested;

protected:
  TemporalFlowSource() { this->SetNumberOfInputPorts(0); }

  int RequestInformation(
    vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double steps[5] = { 0.0, 0.5, 1.0, 1.5, 2.0 };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps, 5);
    const double range[2] = { 0.0, 2.0 };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    const int extent[6] = { 0, 10, 0, 10, 0, 0 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    this->Requested.push_back(t);
    vtkImageData* image = vtkImageData::GetData(out);
    image->SetExtent(0, 10, 0, 10, 0, 0);
    image->SetOrigin(-5, -5, 0);
    image->SetSpacing(1, 1, 1);
    vtkNew<vtkDoubleArray> v;
    v->SetName("Flow");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      v->SetTuple3(p, t * t, 0.0, 0.0);
    }
    image->GetPointData()->AddArray(v);
    image->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    return 1;
  }
};

#endif
