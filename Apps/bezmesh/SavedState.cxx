// SPDX-License-Identifier: BSD-3-Clause
#include "SavedState.h"

#include "Failure.h"

#include "vtkBezmeshGridTime.h"
#include "vtkBezmeshInputValidity.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <string>

namespace bezmesh_cli
{

namespace
{

// The most components an array of a frame may have: VTK's XML reader (9.2) spends time in
// proportion to an array's NumberOfComponents before it reads any value.
constexpr long MaxComponents = 65535;

// Whether an attribute value is a whole number from 1 to MaxComponents, in decimal digits.
bool isComponentCount(const std::string& value)
{
  if (value.empty() || value.size() > 5 ||
    !std::all_of(value.begin(), value.end(),
      [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
  {
    return false;
  }
  const long count = std::stol(value);
  return count >= 1 && count <= MaxComponents;
}

// The value of attribute `name` in an element's start tag (the name after white space, then
// ="), or nullopt without one.
std::optional<std::string> attributeOf(const std::string& tag, const std::string& name)
{
  const std::string key = name + "=\"";
  for (std::size_t at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1))
  {
    if (at > 0 && std::isspace(static_cast<unsigned char>(tag[at - 1])))
    {
      const std::size_t begin = at + key.size();
      const std::size_t end = tag.find('"', begin);
      if (end == std::string::npos)
      {
        return std::nullopt;
      }
      return tag.substr(begin, end - begin);
    }
  }
  return std::nullopt;
}

// What VTK's XML reader cannot be given, found in the XML before any appended data, for
// every DataArray and Array element: a type missing or not one of its word types (9.1 and
// 9.2 dereference a null array), and a NumberOfComponents that is not a whole number from 1
// to MaxComponents (9.2 can loop for seconds over a count it could not parse). Returns what
// is wrong and the element's start, or an empty string.
std::string arrayVtkCannotRead(const std::string& bytes)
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
      const std::optional<std::string> type = attributeOf(tag, "type");
      const std::optional<std::string> components = attributeOf(tag, "NumberOfComponents");
      std::string problem;
      if (!type || !types.count(*type))
      {
        problem = "an array has no VTK data type: ";
      }
      else if (components && !isComponentCount(*components))
      {
        problem = "an array's NumberOfComponents is not a whole number from 1 to " +
          std::to_string(MaxComponents) + ": ";
      }
      if (!problem.empty())
      {
        std::string shown = tag.substr(0, 80) + ">";
        for (char& c : shown)
        {
          c = std::isprint(static_cast<unsigned char>(c)) ? c : ' '; // one line
        }
        return problem + shown;
      }
    }
  }
  return std::string();
}

} // namespace

SavedState readSavedState(const std::string& bytes, const std::string& path)
{
  const std::string unreadable = arrayVtkCannotRead(bytes);
  if (!unreadable.empty())
  {
    throw Failure("--restart: '" + path + "' is not a Bezmesh mesh: " + unreadable);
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
