// SPDX-License-Identifier: BSD-3-Clause
// vtkBezierMeshSimulation: advertised time steps; requests at increasing times step on from
// the cache, a request back in time or a changed property restarts, and every result equals
// a fresh run bit for bit (also at times between grid steps); progress events, abort, a
// failing step (error, empty output, cache kept), point fields carried; a time-dependent
// flow input asked for the time steps each run needs; an input with a folded or a
// clockwise cell is refused, naming the cell.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezierMeshQuality.h"
#include "vtkBezierMeshSimulation.h"
#include "vtkBezmeshArrays.h"
#include "InvalidCellTest.h"
#include "vtkQuadraticBezierTriangulator.h"
#include "TemporalFlowSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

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

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* a = grid->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, 0) : std::nan("");
}

// A meshed circle off the rotation centre, with the constant point field "Dye" = 3.5.
vtkSmartPointer<vtkUnstructuredGrid> initialMesh()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToCircle();
  source->SetCenter(1.5, 0.0);
  source->SetNumberOfControlPoints(16);
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(triangulator->GetOutput());
  vtkNew<vtkDoubleArray> dye;
  dye->SetName("Dye");
  dye->SetNumberOfTuples(grid->GetNumberOfPoints());
  dye->Fill(3.5);
  grid->GetPointData()->AddArray(dye);
  return grid;
}

vtkSmartPointer<vtkBezierMeshSimulation> newSimulation(vtkUnstructuredGrid* mesh)
{
  auto simulation = vtkSmartPointer<vtkBezierMeshSimulation>::New();
  simulation->SetInputData(mesh);
  simulation->SetFlowTypeToRigidRotation(); // about the origin: the circle travels
  simulation->SetTimeStep(0.05);
  simulation->SetEndTime(1.0);
  simulation->SetNumberOfTimeSteps(20);
  return simulation;
}

// Copy of the output at time t.
vtkSmartPointer<vtkUnstructuredGrid> at(vtkBezierMeshSimulation* simulation, double t)
{
  simulation->UpdateTimeStep(t);
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->DeepCopy(simulation->GetOutput());
  return copy;
}

// Same cells, the same point coordinates and Dye values bit for bit.
bool identical(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() == 0 || a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (x[0] != y[0] || x[1] != y[1] ||
      a->GetPointData()->GetArray("Dye")->GetComponent(p, 0) !=
        b->GetPointData()->GetArray("Dye")->GetComponent(p, 0))
    {
      return false;
    }
  }
  return fieldValue(a, vtkBezmeshArrays::Step) == fieldValue(b, vtkBezmeshArrays::Step);
}

bool checkTimeSteps(vtkUnstructuredGrid* mesh)
{
  auto simulation = newSimulation(mesh);
  simulation->UpdateInformation();
  vtkInformation* info = simulation->GetOutputInformation(0);
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  bool ok = check(n == 21, "21 time steps advertised");
  ok &= check(n == 21 && steps[0] == 0.0 && steps[20] == 1.0 && std::abs(steps[7] - 0.35) < 1e-15,
    "time steps 0, 0.05, .., 1");
  ok &= check(range && range[0] == 0.0 && range[1] == 1.0, "time range [0, 1]");
  return ok;
}

bool checkCache(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  auto simulation = newSimulation(mesh);
  vtkSmartPointer<vtkUnstructuredGrid> at03 = at(simulation, 0.3);
  ok &= check(simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 6, "t = 0.3: 6 steps from the input");
  ok &= check(simulation->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == 0.3,
    "DATA_TIME_STEP = 0.3");
  ok &= check(fieldValue(at03, vtkBezmeshArrays::Time) == 0.3 && fieldValue(at03, vtkBezmeshArrays::Step) == 6,
    "Time 0.3, Step 6 in field data");
  ok &= check(fieldValue(at03, vtkBezmeshArrays::NumberOfTriangles) == at03->GetNumberOfCells(),
    "statistics: triangles");
  ok &= check(fieldValue(at03, vtkBezmeshArrays::MinimumAngle) >= 0.45 - 1e-12, "statistics: min angle >= 0.45");
  ok &= check(fieldValue(at03, vtkBezmeshArrays::MinimumJacobian) > 0, "statistics: min |J| > 0");

  vtkSmartPointer<vtkUnstructuredGrid> at06 = at(simulation, 0.6);
  ok &= check(!simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 6,
    "t = 0.6: 6 more steps from the cache, not 12");
  vtkSmartPointer<vtkUnstructuredGrid> at02 = at(simulation, 0.2);
  ok &= check(simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 4, "t = 0.2: restart, 4 steps");
  // Between grid times: 0.325 = 6 grid steps and a partial one on a copy; 0.35 then steps on
  // from the grid state at 0.3 with one step.
  vtkSmartPointer<vtkUnstructuredGrid> at0325 = at(simulation, 0.325);
  ok &= check(!simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 3,
    "t = 0.325: 2 grid steps from 0.2 and a partial one");
  vtkSmartPointer<vtkUnstructuredGrid> at035 = at(simulation, 0.35);
  ok &= check(!simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 1,
    "t = 0.35: one step from the grid state at 0.3");

  for (double t : { 0.2, 0.3, 0.325, 0.35, 0.6 })
  {
    auto fresh = newSimulation(mesh);
    vtkSmartPointer<vtkUnstructuredGrid> expected = at(fresh, t);
    vtkUnstructuredGrid* got = t == 0.2 ? at02 : t == 0.3 ? at03 : t == 0.325 ? at0325 : t == 0.35 ? at035 : at06;
    ok &= check(identical(got, expected), "t = " + std::to_string(t) + ": equals a fresh run bit for bit");
  }
  ok &= check(!identical(at03, at06), "the mesh moves");

  // Rigid rotation: one RK4 step of theta = 0.05 is the linear map c4 I + s4 J (see
  // TestBezierFlowAdvector), which scales areas by det = c4^2 + s4^2 = 1 - theta^6 / 72 + ..;
  // the boundary refit is exact for linear maps and maintenance keeps the curves, so from
  // t = 0.3 to 0.6 (6 steps) the area scales by det^6 (rounding: 1e-12 relative).
  const double theta = 0.05, c4 = 1 - theta * theta / 2 + std::pow(theta, 4) / 24,
               s4 = theta - std::pow(theta, 3) / 6;
  const double expectedRatio = std::pow(c4 * c4 + s4 * s4, 6);
  const double area0 = fieldValue(at03, vtkBezmeshArrays::MeshArea);
  const double ratio = fieldValue(at06, vtkBezmeshArrays::MeshArea) / area0;
  std::cout << "t = 0.6: " << at06->GetNumberOfCells() << " cells, min angle "
            << fieldValue(at06, vtkBezmeshArrays::MinimumAngle) << " rad, area ratio - 1 = "
            << ratio - 1 << " (RK4: " << expectedRatio - 1 << ")\n";
  ok &= check(std::abs(ratio - expectedRatio) < 1e-12, "area scaled as RK4 predicts");
  const double objectArea = at06->GetFieldData()->GetArray(vtkBezmeshArrays::ObjectAreas)->GetComponent(0, 0);
  ok &= check(std::abs(std::abs(objectArea) - fieldValue(at06, vtkBezmeshArrays::MeshArea)) < 1e-12 * area0,
    "the object's enclosed area is the mesh area");

  vtkDataArray* dye = at06->GetPointData()->GetArray("Dye");
  ok &= check(dye && dye->GetNumberOfTuples() == at06->GetNumberOfPoints() &&
      std::abs(dye->GetRange(0)[0] - 3.5) < 1e-12 && std::abs(dye->GetRange(0)[1] - 3.5) < 1e-12,
    "constant point field carried");

  simulation->SetOmega(1.0); // unchanged: no restart
  at(simulation, 0.4);
  ok &= check(!simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 1,
    "an unchanged property keeps the cache");
  simulation->SetOmega(2.0);
  at(simulation, 0.45);
  ok &= check(simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 9,
    "a changed property restarts");
  return ok;
}

struct ProgressCounter
{
  int events = 0;
  bool abort = false;
};

void onProgress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* counter = static_cast<ProgressCounter*>(clientData);
  ++counter->events;
  if (counter->abort)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

bool checkProgressAndAbort(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  ProgressCounter counter;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(onProgress);
  callback->SetClientData(&counter);
  auto simulation = newSimulation(mesh);
  simulation->AddObserver(vtkCommand::ProgressEvent, callback);
  at(simulation, 0.25);
  ok &= check(counter.events >= 5, "a progress event per step (" + std::to_string(counter.events) + ")");

  counter.abort = true;
  auto aborted = newSimulation(mesh);
  aborted->AddObserver(vtkCommand::ProgressEvent, callback);
  at(aborted, 0.5);
  ok &= check(aborted->GetNumberOfStepsTaken() == 1, "abort stops after the first step");
  ok &= check(aborted->GetOutput()->GetNumberOfCells() == 0, "aborted: empty output");
  return ok;
}

bool checkFailure(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  // The velocity is NaN for t > 0.25: the step from 0.25 (sampling t = 0.275) fails.
  auto simulation = newSimulation(mesh);
  simulation->SetFlowTypeToFormula();
  simulation->SetUFormula("-y*sqrt(0.25 - t)");
  simulation->SetVFormula("x*sqrt(0.25 - t)");
  vtkNew<vtkTest::ErrorObserver> errors;
  simulation->AddObserver(vtkCommand::ErrorEvent, errors);
  simulation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  simulation->UpdateTimeStep(0.4);
  ok &= check(errors->GetError() && errors->GetErrorMessage().find("NaN") != std::string::npos,
    "NaN velocity reported: " + errors->GetErrorMessage());
  ok &= check(simulation->GetOutput()->GetNumberOfCells() == 0, "failed step: empty output");
  ok &= check(simulation->GetNumberOfStepsTaken() == 5, "5 steps before the failure");
  errors->Clear();
  simulation->UpdateTimeStep(0.25);
  ok &= check(!errors->GetError() && !simulation->GetRestarted() &&
      simulation->GetNumberOfStepsTaken() == 0 && simulation->GetOutput()->GetNumberOfCells() > 0,
    "the cache kept the last valid state, t = 0.25");

  auto bad = newSimulation(mesh);
  bad->SetTimeStep(0.0);
  vtkNew<vtkTest::ErrorObserver> badErrors;
  bad->AddObserver(vtkCommand::ErrorEvent, badErrors);
  bad->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, badErrors);
  bad->UpdateTimeStep(0.1);
  ok &= check(badErrors->GetError() && badErrors->GetErrorMessage().find("TimeStep") != std::string::npos,
    "dt = 0 refused: " + badErrors->GetErrorMessage());
  ok &= check(bad->GetOutput()->GetNumberOfCells() == 0, "dt = 0: empty output");
  return ok;
}

// The flow of TemporalFlowSource, (g(t), 0) with g the piecewise linear interpolant of T^2
// at T = 0, 0.5, .., 2: the mesh translates by the integral of g (RK4 is Simpson's rule,
// exact on each linear piece: the grid 0.1 k has the kinks 0.5, 1 on it).
bool checkTemporalFlow(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  vtkNew<TemporalFlowSource> source;
  auto simulation = newSimulation(mesh);
  simulation->SetFlowTypeToDataSet();
  simulation->SetVectorArrayName("Flow");
  simulation->SetFlowDataConnection(source->GetOutputPort());
  simulation->SetTimeStep(0.1);
  simulation->SetEndTime(3.0);
  simulation->SetNumberOfTimeSteps(30);
  simulation->SetCoarsenEvery(0);
  double before[6];
  mesh->GetBounds(before);
  auto shiftOf = [&](vtkUnstructuredGrid* grid) {
    double after[6];
    grid->GetBounds(after);
    return std::max(after[0] - before[0], after[1] - before[1]);
  };
  auto dyeKept = [](vtkUnstructuredGrid* grid) {
    return grid->GetPointData()->GetArray("Dye") && grid->GetPointData()->GetArray("Dye")->GetRange()[0] == 3.5;
  };

  // [0, 0.6]: the steps 0, 0.5, 1; the shift 0.5 (0 + 0.25) / 2 + 0.1 (0.25 + 0.4) / 2.
  vtkSmartPointer<vtkUnstructuredGrid> at06 = at(simulation, 0.6);
  ok &= check(source->Requested.size() >= 3 &&
      std::vector<double>(source->Requested.end() - 3, source->Requested.end()) ==
        std::vector<double>({ 0.0, 0.5, 1.0 }),
    "t = 0.6: the flow's steps 0, 0.5, 1 asked for");
  ok &= check(simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 6, "t = 0.6: 6 steps");
  ok &= check(std::abs(shiftOf(at06) - 0.095) < 1e-12, "t = 0.6: shifted by 0.095, not " + std::to_string(shiftOf(at06)));
  ok &= check(dyeKept(at06), "the point field rides along");

  // On to 1.2 from the cache: the steps 0.5, 1, 1.5; the shift 0.0625 + 0.3125 + 0.25.
  source->Requested.clear();
  vtkSmartPointer<vtkUnstructuredGrid> at12 = at(simulation, 1.2);
  ok &= check(source->Requested == std::vector<double>({ 0.5, 1.0, 1.5 }),
    "t = 1.2 from 0.6: the flow's steps 0.5, 1, 1.5 asked for, once each");
  ok &= check(!simulation->GetRestarted() && simulation->GetNumberOfStepsTaken() == 6,
    "t = 1.2: 6 steps on from the cache (the flow's new datasets do not restart it)");
  ok &= check(std::abs(shiftOf(at12) - 0.625) < 1e-12, "t = 1.2: shifted by 0.625, not " + std::to_string(shiftOf(at12)));

  // A change upstream of the flow restarts; the result is the same.
  source->Modified();
  vtkSmartPointer<vtkUnstructuredGrid> again = at(simulation, 1.2);
  ok &= check(simulation->GetRestarted() && identical(again, at12), "a modified flow source restarts, same result");

  // Past the flow's last time step: refused.
  vtkNew<vtkTest::ErrorObserver> errors;
  simulation->AddObserver(vtkCommand::ErrorEvent, errors);
  simulation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  simulation->UpdateTimeStep(2.5);
  ok &= check(errors->GetError() &&
      errors->GetErrorMessage().find("[1.2, 2.5], outside the time steps [0, 2]") != std::string::npos,
    "a run past the flow's times: " + errors->GetErrorMessage());
  ok &= check(simulation->GetOutput()->GetNumberOfCells() == 0, "past the times: empty output");
  return ok;
}
}

int TestBezierMeshSimulation(int, char*[])
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh = initialMesh();
  bool ok = check(mesh->GetNumberOfCells() > 0, "initial mesh");
  ok &= checkTimeSteps(mesh);
  ok &= checkCache(mesh);
  ok &= checkProgressAndAbort(mesh);
  ok &= checkFailure(mesh);
  ok &= checkTemporalFlow(mesh);
  ok &= refusesInvalidCells(mesh, [] { return vtkSmartPointer<vtkBezierMeshSimulation>::New(); });
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
