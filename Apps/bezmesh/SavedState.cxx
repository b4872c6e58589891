// SPDX-License-Identifier: BSD-3-Clause
#include "SavedState.h"

#include "Failure.h"

#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace bezmesh_cli
{

SavedState readSavedState(const std::string& bytes, const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  SavedState state;
  std::string error;
  vtkIdType step = 0;
  if (!vtkBezmeshGridTime::GetTimeAndStep(grid, state.time, step, error))
  {
    throw Failure("--restart: '" + path + "' is not a Bezmesh mesh: " + error);
  }
  if (!vtkBezmeshInputValidity::ReadCertifiedMesh(grid, "continued", state.mesh, nullptr, error))
  {
    throw Failure("--restart: '" + path + "' is " + error);
  }
  state.step = static_cast<long>(step);
  return state;
}

} // namespace bezmesh_cli
