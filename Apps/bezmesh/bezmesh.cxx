// SPDX-License-Identifier: BSD-3-Clause
// bezmesh: a Bezmesh simulation from the shell, without ParaView.
//
//   bezmesh --shape cell --copies 6 --rows 2 --flow cylinder --radius 6 --end-time 2 --output run
//   bezmesh --restart run --end-time 4
//
// A boundary (built-in shape or file, possibly copied on a grid) is triangulated with
// curved elements, then carried by a flow with maintenance at every step
// (bezmesh::MeshSimulation). Output folder: frame_<step>.vtu frames (GridFromMesh, Time
// and Step in field data), bezmesh.pvd (the series, for ParaView, with each frame's size
// and checksum), stats.csv (one row per step) and settings.txt (every setting, one
// "name=value" line each), each written aside and renamed, a frame with its rows and its
// entry (Apps/Outputs/RunOutputs.h): a run killed at any instant leaves whole files that
// agree. --help lists every option with its default.
//
// Restart: --restart DIR or DIR/frame_<step>.vtu reads DIR/settings.txt, applies the
// command line on top of it, reads the frame (the folder's last complete one, or the one
// named; Restart.h), cuts stats.csv and bezmesh.pvd after it and continues in DIR. The
// state after every step is canonical (bezmesh::canonicalMesh: the mesh exactly as a
// frame gives it back), so the continuation equals an uninterrupted run bit for bit. One
// MeshSimulation makes every step of a run: what it keeps between steps does not change
// them.
//
// The program's parts: Options (the option table, --help, the settings file), Setup (the
// boundary, flow and simulation settings), Restart, Progress, and the run folder's
// outputs (Apps/Outputs, shared with the examples); this file is the run.
#include "Failure.h"
#include "Files.h"
#include "Options.h"
#include "Progress.h"
#include "Restart.h"
#include "RunOutputs.h"
#include "Setup.h"

#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlow.h"
#include "vtkBezmeshGridTime.h"

#include "Mesh/CanonicalMesh.h"
#include "Simulation/Simulation.h"

#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

namespace
{
using namespace bezmesh_cli;
using bezmesh_outputs::makeDirectory;

int run(int argc, char* argv[])
{
  bool help = false;
  const auto given = parseCommandLine(argc, argv, help);
  if (help)
  {
    printHelp(std::cout);
    return 0;
  }
  Values values = defaults();
  std::string restart;
  for (const auto& [name, value] : given)
  {
    if (name == "restart")
    {
      restart = value;
    }
  }
  std::string directory;
  std::unique_ptr<RestartFrame> from;
  if (!restart.empty())
  {
    from = std::make_unique<RestartFrame>(readRestartFrame(restart));
    directory = from->directory;
    readSettings(directory + "/" + SettingsFile, values);
  }
  for (const auto& [name, value] : given)
  {
    values[name] = value;
  }
  if (restart.empty())
  {
    directory = values.at("output");
  }

  // Everything is checked before anything is written.
  const vtkBezmeshFlow::Parameters flow = flowParameters(values);
  const bezmesh::SimulationSettings settings = simulationSettings(values, flow);
  const double endTime = number(values, "end-time");
  const long every = integer(values, "every");
  if (every < 1)
  {
    throw Failure("--every must be >= 1", 2);
  }
  double time = 0.0;
  long step = 0;
  bezmesh::Boundary boundary;
  bezmesh::TriangulationSettings triangulation;
  bezmesh::CurvedMesh mesh;
  if (restart.empty())
  {
    requireEndNotBeforeStart(endTime, time, restart);
    boundary = makeBoundary(values);
    triangulation = triangulationSettings(values);
    requireSizeBoundWithinBudget(boundary, triangulation);
  }
  else
  {
    mesh = std::move(from->mesh);
    time = from->time;
    step = from->step;
    requireEndNotBeforeStart(endTime, time, from->path);
  }
  std::string error;
  const std::unique_ptr<bezmesh::VelocityField> field = flow.FlowType == vtkBezmeshFlowTypes::DATA_SET
    ? datasetFlow(values, flow, time, endTime)
    : vtkBezmeshFlow::CreateField(flow, nullptr, error);
  if (!field)
  {
    throw Failure("--flow " + values.at("flow") + ": " + error);
  }

  if (restart.empty())
  {
    mesh = triangulateBoundary(boundary, triangulation);
  }
  // The same certificate budget on both paths (a frame does not carry it).
  mesh.setValidityOptions(bezmesh::SubdivisionOptions());
  std::unique_ptr<bezmesh::MeshSimulation> simulation;
  try
  {
    simulation = std::make_unique<bezmesh::MeshSimulation>(
      bezmesh::canonicalMesh(mesh), settings, time, static_cast<int>(step));
  }
  catch (const bezmesh::InputError& e)
  {
    throw Failure(std::string("bad settings: ") + e.what(), 2);
  }

  makeDirectory(directory);
  bezmesh_outputs::RunLayout layout;
  layout.directory = directory;
  bezmesh_outputs::RunOutputs outputs(layout, simulation->mesh().loopCount());
  auto writeFrame = [&outputs](const bezmesh::CurvedMesh& state, double at, long number)
  {
    vtkSmartPointer<vtkUnstructuredGrid> grid = vtkBezmeshConversion::GridFromMesh(state);
    vtkBezmeshGridTime::SetTimeAndStep(grid, at, number);
    outputs.addFrame(grid, at, number);
  };
  // A fresh run removes an earlier run's series before its settings replace that run's,
  // and a restart cuts the series at its frame before the settings change: whenever the
  // run is killed, the folder's series and settings belong together.
  if (restart.empty())
  {
    outputs.start();
    writeSettings(directory, values);
    outputs.addRow(bezmesh_outputs::statisticsRow(
      0, time, bezmesh::meshStatistics(simulation->mesh()), nullptr));
    writeFrame(simulation->mesh(), time, 0);
  }
  else
  {
    try
    {
      outputs.resume(step);
    }
    catch (const bezmesh_outputs::OutputError& error)
    {
      throw Failure(std::string("--restart: ") + error.what());
    }
    writeSettings(directory, values);
    std::cerr << "bezmesh: continuing from '" << from->path << "' (step " << step
              << ", t = " << readable(time) << ")\n";
  }

  Progress progress(time, endTime);
  while (simulation->time() < endTime)
  {
    // One step (runTo lands the last one exactly on endTime); it ends with the canonical
    // state, which a frame gives back.
    const bezmesh::MeshSimulation::RunReport run =
      simulation->runTo(*field, endTime, [](const bezmesh::StepReport&) { return false; });
    if (!run.status.isOk())
    {
      // A failed step leaves the state as it was: the last good step, whose frame ends
      // the outputs so that a restart continues from it.
      progress.finish();
      if (outputs.lastFrameStep() != simulation->step())
      {
        writeFrame(simulation->mesh(), simulation->time(), simulation->step());
      }
      throw Failure(run.status.message());
    }
    const long done = simulation->step();
    // The statistics the step made of the state it ends with (meshStatistics of it).
    const bezmesh::MeshStatistics& statistics = run.last.statistics;
    outputs.addRow(bezmesh_outputs::statisticsRow(done, simulation->time(), statistics, &run.last));
    if (done % every == 0 || simulation->time() >= endTime)
    {
      writeFrame(simulation->mesh(), simulation->time(), done);
    }
    const bezmesh::MaintenanceReport& maintained = run.last.maintenance;
    progress.update(done, simulation->time(), statistics.triangles,
      run.last.advection.maxRefitResidual, maintained.refusedFlips + maintained.refusedInsertions);
  }
  progress.finish();
  return 0;
}
} // namespace

// Objects are stepped in parallel on VTK's STDThread backend unless the user chose one
// (VTK_SMP_BACKEND_IN_USE); results are the same on any backend.
void useAllCores()
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 1, 0)
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
#endif
}

int main(int argc, char* argv[])
{
  useAllCores();
  try
  {
    return run(argc, argv);
  }
  catch (const Failure& failure)
  {
    std::cerr << "bezmesh: " << failure.what() << "\n";
    return failure.Code;
  }
  catch (const bezmesh::InputError& e)
  {
    std::cerr << "bezmesh: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "bezmesh: " << e.what() << "\n";
    return 1;
  }
}
