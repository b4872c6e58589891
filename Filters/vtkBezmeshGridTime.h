// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshGridTime
 * @brief   The simulation time and step a grid carries in its field data.
 *
 * Private to the module: shared by the filters that step a mesh and by bezmesh's frames.
 */
#ifndef vtkBezmeshGridTime_h
#define vtkBezmeshGridTime_h

#include "vtkType.h"

#include <string>

class vtkDataObject;

class vtkBezmeshGridTime
{
public:
  /**
   * The simulation time and step of a grid: its field data arrays Time and Step
   * (vtkBezmeshArrays.h), or 0 when absent. False with a message in `error` when present
   * but not a finite number, or a Step that is not a whole number from 0 to INT_MAX (the
   * simulation counts its steps in an int).
   */
  static bool GetTimeAndStep(
    vtkDataObject* data, double& time, vtkIdType& step, std::string& error);

  // Writes the Time (vtkDoubleArray) and Step (vtkIdTypeArray) field data arrays.
  static void SetTimeAndStep(vtkDataObject* data, double time, vtkIdType step);
};

#endif
