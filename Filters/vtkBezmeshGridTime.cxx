// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshGridTime.h"

#include "vtkBezmeshArrays.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"

#include <cmath>
#include <limits>
#include <string>

bool vtkBezmeshGridTime::GetTimeAndStep(
  vtkDataObject* data, double& time, vtkIdType& step, std::string& error)
{
  time = 0.0;
  step = 0;
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  if (!fd)
  {
    return true;
  }
  if (vtkDataArray* t = fd->GetArray(vtkBezmeshArrays::Time))
  {
    if (t->GetNumberOfTuples() < 1 || !std::isfinite(t->GetComponent(0, 0)))
    {
      error = "the field data array Time is empty or not finite";
      return false;
    }
    time = t->GetComponent(0, 0);
  }
  if (vtkDataArray* s = fd->GetArray(vtkBezmeshArrays::Step))
  {
    const double value = s->GetNumberOfTuples() < 1 ? -1.0 : s->GetComponent(0, 0);
    // NaN fails both comparisons; a value out of range is refused before the conversion.
    if (!(value >= 0.0 && value <= std::numeric_limits<int>::max()) || value != std::floor(value))
    {
      error = "the field data array Step is empty or not a whole number from 0 to " +
        std::to_string(std::numeric_limits<int>::max());
      return false;
    }
    step = static_cast<vtkIdType>(value);
  }
  return true;
}

void vtkBezmeshGridTime::SetTimeAndStep(vtkDataObject* data, double time, vtkIdType step)
{
  vtkNew<vtkDoubleArray> t;
  t->SetName(vtkBezmeshArrays::Time);
  t->InsertNextValue(time);
  vtkNew<vtkIdTypeArray> s;
  s->SetName(vtkBezmeshArrays::Step);
  s->InsertNextValue(step);
  data->GetFieldData()->AddArray(t);
  data->GetFieldData()->AddArray(s);
}
