// SPDX-License-Identifier: BSD-3-Clause
// readSavedState (SavedState.h), the restart's reading of a frame: a frame bezmesh wrote
// is read with its time and step; frames with a fault (that the checksum of the series
// would not catch, had the frame been written so) are refused with one line naming the
// frame and the fault: a folded or a clockwise cell, a Step outside 0 to INT_MAX, and the frames FuzzRestart found accepted or crashing before the
// restart refused them (Testing/frames: a vertex whose cells are two fans, coordinates so
// large that det J overflows, a negative Step). argv[1]: frame_000003.vtu of the first run
// in Testing/Fuzz/Restart/CMakeLists.txt; argv[2]: Testing/frames.
#include "Failure.h"
#include "SavedState.h"

#include "InvalidCellTest.h"
#include "vtkBezmeshArrays.h"

#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace
{
bool check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

std::string bytesOf(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  writer->Write();
  return writer->GetOutputString();
}

std::string bytesOfFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

vtkSmartPointer<vtkUnstructuredGrid> gridOf(const std::string& bytes)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  reader->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(reader->GetOutput());
  return grid;
}

// readSavedState refuses the frame `bytes` with a message that starts with the frame's
// name and holds `expected`, on one line.
bool refuses(const std::string& bytes, const std::string& expected, const std::string& what)
{
  try
  {
    bezmesh_cli::readSavedState(bytes, "edited.vtu");
  }
  catch (const bezmesh_cli::Failure& failure)
  {
    const std::string message = failure.what();
    std::cout << what << ": " << message << "\n";
    return check(message.rfind("--restart: 'edited.vtu' ", 0) == 0 &&
        message.find(expected) != std::string::npos && message.find('\n') == std::string::npos,
      what + ": the message names the frame and holds '" + expected + "': " + message);
  }
  return check(false, what + ": accepted");
}

bool refuses(vtkUnstructuredGrid* grid, const std::string& expected, const std::string& what)
{
  return refuses(bytesOf(grid), expected, what);
}

vtkSmartPointer<vtkUnstructuredGrid> withStep(vtkUnstructuredGrid* frame, double step)
{
  auto edited = vtkSmartPointer<vtkUnstructuredGrid>::New();
  edited->DeepCopy(frame);
  edited->GetFieldData()->GetArray(vtkBezmeshArrays::Step)->SetComponent(0, 0, step);
  return edited;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: TestSavedState FRAME FOLDER\n";
    return EXIT_FAILURE;
  }
  const std::string bytes = bytesOfFile(argv[1]);
  vtkSmartPointer<vtkUnstructuredGrid> frame = gridOf(bytes);
  bool ok = check(frame->GetNumberOfCells() == 38, "the frame has 38 cells");

  const bezmesh_cli::SavedState state = bezmesh_cli::readSavedState(bytes, argv[1]);
  ok &= check(state.mesh.triangleCount() == 38, "the mesh has the frame's 38 cells");
  ok &= check(state.time == 0.3 && state.step == 3, "time 0.3, step 3");

  const vtkIdType middle = frame->GetNumberOfCells() / 2;
  vtkSmartPointer<vtkUnstructuredGrid> folded = withFoldedCell(frame, middle);
  const vtkIdType firstFolded = firstCellNotValid(folded);
  ok &= check(firstFolded >= 0, "the folded frame has a cell that is not valid");
  ok &= refuses(folded,
    "is refused: cell " + std::to_string(firstFolded) + " is invalid: det J <= ", "a folded cell");
  ok &= refuses(withClockwiseCell(frame, middle),
    "is not a Bezmesh mesh: cell " + std::to_string(middle) + " is inverted", "a clockwise cell");

  const std::string steps = "is not a Bezmesh mesh: the field data array Step is empty or not a "
                            "whole number from 0 to 2147483647";
  ok &= refuses(withStep(frame, -1.0), steps, "step -1");
  ok &= refuses(withStep(frame, 2147483648.0), steps, "step 2^31");
  ok &= refuses(withStep(frame, 1e300), steps, "step 1e300");
  ok &= check(
    bezmesh_cli::readSavedState(bytesOf(withStep(frame, 2147483647.0)), "x").step == 2147483647,
    "step 2^31 - 1 is read");

  const std::string folder = argv[2];
  // The fuzzer's frame for two fans at a vertex: its cell 8 names point -1, which the
  // conversion read out of range before it checked point ids.
  ok &= refuses(gridOf(bytesOfFile(folder + "/star_not_one_fan.vtu")),
    "cell 8 refers to point -1, not one of the grid's 65 points",
    "a point id out of range");
  // The fuzzer's frame whose Time array has the type "2loat64": VTK's reader dereferences
  // a null array for it, so the frame must be refused before the reader sees it.
  ok &= refuses(bytesOfFile(folder + "/untyped_array.vtu"),
    "is not a Bezmesh mesh: an array has no VTK data type: <DataArray type=\"2loat64\"",
    "an array of an unknown type");
  // The fuzzer's frame whose Points array has NumberOfComponents="\n": VTK's reader can loop
  // for seconds over a component count it could not parse, so the frame must be refused
  // before the reader sees it.
  ok &= refuses(bytesOfFile(folder + "/unread_component_count.vtu"),
    "is not a Bezmesh mesh: an array's NumberOfComponents is not a whole number from 1 to "
    "65535: <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\" \"",
    "an array with an unreadable component count");
  // Component counts of 0 and 65536 are refused too, after any white space.
  const std::string countOf3 = " NumberOfComponents=\"3\"";
  for (const char* count : { "\tNumberOfComponents=\"0\"", "\nNumberOfComponents=\"65536\"" })
  {
    std::string edited = bytes;
    edited.replace(edited.find(countOf3), countOf3.size(), count);
    ok &= refuses(edited, "an array's NumberOfComponents is not a whole number from 1 to 65535",
      "the component count in " + std::string(count).substr(1));
  }
  ok &= refuses(gridOf(bytesOfFile(folder + "/overflowing_jacobian.vtu")),
    " cannot be certified: jacobianDeterminant: det J overflows", "det J overflowing");
  ok &= refuses(gridOf(bytesOfFile(folder + "/negative_step.vtu")), steps, "a negative step");
  // The fuzzer's frame with a boundary loop id of 648768327: the mesh check's tables per
  // loop took 15.5 GB before such an id was refused.
  ok &= refuses(gridOf(bytesOfFile(folder + "/loop_id_too_large.vtu")),
    "has loop id 648768327 (at most 1048575)", "a loop id past MaxLoopId");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
