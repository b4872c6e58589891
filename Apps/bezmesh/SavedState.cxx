// SPDX-License-Identifier: BSD-3-Clause
#include "SavedState.h"

#include "Failure.h"

#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cctype>
#include <set>

namespace bezmesh_cli
{

namespace
{

// VTK's XML reader (9.1, 9.2) dereferences a null array when an array element's type is
// missing or not one of its word types, so the XML before any appended data is checked
// for that first: the type of every DataArray and Array element.
std::string arrayWithoutAType(const std::string& bytes)
{
  static const std::set<std::string> types = { "Int8", "UInt8", "Int16", "UInt16", "Int32",
    "UInt32", "Int64", "UInt64", "Float32", "Float64", "String", "Bit" };
  const std::string xml = bytes.substr(0, bytes.find("<AppendedData"));
  for (const char* element : { "<DataArray", "<Array" })
  {
    const std::string start(element);
    for (std::size_t at = xml.find(start); at != std::string::npos; at = xml.find(start, at + 1))
    {
      const std::size_t after = at + start.size();
      if (after < xml.size() && !std::isspace(static_cast<unsigned char>(xml[after])))
      {
        continue; // another element whose name starts the same
      }
      const std::string tag = xml.substr(at, xml.find('>', at) - at);
      const std::size_t type = tag.find(" type=\"");
      const std::size_t end = type == std::string::npos ? type : tag.find('"', type + 7);
      if (end == std::string::npos || !types.count(tag.substr(type + 7, end - type - 7)))
      {
        std::string shown = tag.substr(0, 80) + ">";
        for (char& c : shown)
        {
          c = std::isprint(static_cast<unsigned char>(c)) ? c : ' '; // one line
        }
        return shown;
      }
    }
  }
  return std::string();
}

} // namespace

SavedState readSavedState(const std::string& bytes, const std::string& path)
{
  const std::string untyped = arrayWithoutAType(bytes);
  if (!untyped.empty())
  {
    throw Failure("--restart: '" + path +
      "' is not a Bezmesh mesh: an array has no VTK data type: " + untyped);
  }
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
