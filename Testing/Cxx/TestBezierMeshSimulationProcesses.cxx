// SPDX-License-Identifier: BSD-3-Clause
// vtkBezierMeshSimulation on the processes of a vtkMPIController, without ParaView:
//   mpirun -np 2 TestBezierMeshSimulationProcesses
// Each process steps the objects of its piece (vtkBSplineBoundarySource's split of two
// shapes: one each), and every process checks its outcome against a run of one process
// (its Controller unset) on the mesh of both pieces joined: two circles driven into each
// other fail on every process at the step and with the message of that run, the cache kept
// at the last valid state; ellipses whose control boxes overlap but whose curves stay apart
// do not fail; a process whose piece is empty steps with the other; and in a
// time-dependent flow input (TemporalFlowSource on every process) the processes gather its
// steps together, step as the single process does and refuse a run past its times
// together. Exit status 0 when every check passes on every process.
#include "TemporalFlowSource.h"

#include "vtkBSplineBoundarySource.h"
#include "vtkBezierMeshSimulation.h"
#include "vtkBezmeshConversion.h"
#include "vtkBezmeshFlowTypes.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "../Kernel/Simulation/SimulationTestSupport.h"
#include "Geometry/Shapes.h"

#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int Failures = 0;
int Rank = 0;

void require(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "process " << Rank << ": FAILED: " << what << "\n";
    ++Failures;
  }
}

// The text of the filter's last error after vtkErrorMacro's prefix, or empty.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    const std::size_t at = text.find("The step from");
    this->Message = at == std::string::npos ? text : text.substr(at);
    while (!this->Message.empty() && this->Message.back() == '\n')
    {
      this->Message.pop_back();
    }
  }
  std::string Message;
};

// Two copies of the source's shape, centred at `first` and `spacing` to the right of it,
// piece `piece` of `pieces` meshed by the triangulator.
vtkSmartPointer<vtkUnstructuredGrid> copies(
  vtkBSplineBoundarySource* source, const double first[2], double spacing, int piece, int pieces)
{
  source->SetNumberOfControlPoints(12);
  source->SetCenter(first[0], first[1]);
  source->SetNumberOfCopies(2, 1);
  source->SetCopySpacing(spacing, 0.0);
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->UpdatePiece(piece, pieces, 0);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(triangulator->GetOutput());
  return grid;
}

// Both pieces as the one mesh a single process would step (piece 1's loop after piece 0's).
vtkSmartPointer<vtkUnstructuredGrid> joined(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  bezmesh::CurvedMesh first;
  bezmesh::CurvedMesh second;
  std::string error;
  require(vtkBezmeshConversion::MeshFromGrid(a, first, error) &&
      vtkBezmeshConversion::MeshFromGrid(b, second, error),
    "the pieces are Bezmesh meshes: " + error);
  return vtkBezmeshConversion::GridFromMesh(bezmesh::test::sideBySide(first, second));
}

struct Outcome
{
  std::string error; // the filter's, empty when it succeeded
  vtkIdType cells = 0;
  int steps = 0;
};

// The simulation of `input` to time t in `flow`'s flow, on `controller`'s processes (none:
// this process alone); the filter is kept in *kept when given, to be asked again.
Outcome simulate(vtkUnstructuredGrid* input, vtkMultiProcessController* controller,
  const std::function<void(vtkBezierMeshSimulation*)>& flow, double t,
  vtkSmartPointer<vtkBezierMeshSimulation>* kept = nullptr)
{
  auto simulation = vtkSmartPointer<vtkBezierMeshSimulation>::New();
  simulation->SetController(controller);
  simulation->SetInputData(input);
  flow(simulation);
  simulation->SetTimeStep(0.02);
  simulation->SetEndTime(1.0);
  vtkNew<ErrorCatcher> catcher;
  simulation->AddObserver(vtkCommand::ErrorEvent, catcher);
  simulation->UpdateTimeStep(t);
  Outcome outcome;
  outcome.error = catcher->Message;
  outcome.cells = simulation->GetOutput()->GetNumberOfCells();
  outcome.steps = simulation->GetNumberOfStepsTaken();
  simulation->RemoveObserver(catcher);
  if (kept)
  {
    *kept = simulation;
  }
  return outcome;
}

// Objects left of x = 0 move right, those right of it left, at speed 1.
void approach(vtkBezierMeshSimulation* simulation)
{
  simulation->SetFlowTypeToFormula();
  simulation->SetUFormula("-x/abs(x)");
  simulation->SetVFormula("0");
}

void uniform(vtkBezierMeshSimulation* simulation)
{
  simulation->SetFlowTypeToUniform();
  simulation->SetVelocity(1.0, 0.5);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  Rank = controller->GetLocalProcessId();
  require(controller->GetNumberOfProcesses() == 2, "run on 2 processes");
  if (controller->GetNumberOfProcesses() == 2)
  {
    // Two circles 0.4 apart driven into each other: they meet at t = 0.2.
    vtkNew<vtkBSplineBoundarySource> circle;
    circle->SetShapeToCircle();
    circle->SetRadius(1.0);
    const double left[2] = { -1.2, 0.0 };
    const auto piece0 = copies(circle, left, 2.4, 0, 2);
    const auto piece1 = copies(circle, left, 2.4, 1, 2);
    const vtkSmartPointer<vtkUnstructuredGrid> both = joined(piece0, piece1);
    const Outcome serial = simulate(both, nullptr, approach, 0.5);
    require(serial.error.find("collide") != std::string::npos,
      "the single process sees the collision: " + serial.error);
    vtkSmartPointer<vtkBezierMeshSimulation> kept;
    const Outcome split = simulate(Rank == 0 ? piece0 : piece1, controller, approach, 0.5, &kept);
    require(split.error == serial.error,
      "the collision across processes:\n  " + split.error + "\nthe single process's:\n  " +
        serial.error);
    require(split.cells == 0, "an empty output after the failed step");
    // The cache is at the last valid step (t = 0.18): asked for it, no step is taken.
    kept->UpdateTimeStep(0.18);
    require(kept->GetNumberOfStepsTaken() == 0 && !kept->GetRestarted() &&
        kept->GetOutput()->GetNumberOfCells() > 0,
      "the cache is kept at the last valid state");
    std::cout << "process " << Rank << ": " << split.error << "\n";

    // Both objects on process 0, none on process 1: the same failure on both.
    vtkNew<vtkUnstructuredGrid> nothing;
    const Outcome lopsided =
      simulate(Rank == 0 ? both.Get() : nothing.Get(), controller, approach, 0.5);
    require(lopsided.error == serial.error,
      "with an empty process:\n  " + lopsided.error + "\nthe single process's:\n  " + serial.error);

    // Parallel ellipses (semi-axes 2 and 0.5, at 45 degrees) 2 apart along x: 2 sin 45 -
    // 2 (0.5) = 0.41 between the curves, while their control boxes (half widths 1.46 and
    // more) overlap by 0.9; a uniform flow keeps them so.
    vtkNew<vtkBSplineBoundarySource> ellipse;
    ellipse->SetShapeToEllipse();
    ellipse->SetSemiAxes(2.0, 0.5);
    ellipse->SetRotation(45.0);
    const double origin[2] = { 0.0, 0.0 };
    const auto near0 = copies(ellipse, origin, 2.0, 0, 2);
    const auto near1 = copies(ellipse, origin, 2.0, 1, 2);
    vtkSmartPointer<vtkBezierMeshSimulation> one;
    const Outcome alone = simulate(joined(near0, near1), nullptr, uniform, 0.3, &one);
    const Outcome near = simulate(Rank == 0 ? near0 : near1, controller, uniform, 0.3);
    require(
      alone.error.empty() && alone.steps == 15, "the single process's near miss: " + alone.error);
    require(near.error.empty() && near.steps == 15 && near.cells > 0,
      "the near miss across processes fails nothing: " + near.error);
    bezmesh::CurvedMesh end;
    std::string error;
    require(vtkBezmeshConversion::MeshFromGrid(one->GetOutput(), end, error), error);
    const std::vector<Eigen::AlignedBox2d> boxes = bezmesh::controlBoxes(end.boundary());
    require(boxes.size() == 2 && boxes[0].intersects(boxes[1]), "the boxes overlap at the end");

    // The two circles in TemporalFlowSource's flow (g(t), 0), g piecewise linear between
    // T^2 at T = 0, 0.5, ..: to t = 0.6 each translates by 0.5 (0 + 0.25) / 2 + 0.1 (0.25 +
    // 0.4) / 2 = 0.095 (RK4 is exact on each linear piece; the grid 0.02 k has the kink 0.5).
    vtkNew<TemporalFlowSource> serialSource;
    vtkNew<TemporalFlowSource> splitSource;
    auto temporal = [](TemporalFlowSource* source) {
      return [source](vtkBezierMeshSimulation* simulation) {
        simulation->SetFlowTypeToDataSet();
        simulation->SetVectorArrayName("Flow");
        simulation->SetFlowDataConnection(source->GetOutputPort());
      };
    };
    const Outcome serialFlow = simulate(both, nullptr, temporal(serialSource), 0.6);
    vtkSmartPointer<vtkBezierMeshSimulation> split6;
    vtkUnstructuredGrid* mine = Rank == 0 ? piece0 : piece1;
    const Outcome splitFlow = simulate(mine, controller, temporal(splitSource), 0.6, &split6);
    require(serialFlow.error.empty() && serialFlow.steps == 30,
      "the single process in the temporal flow: " + serialFlow.error);
    require(splitFlow.error.empty() && splitFlow.steps == 30,
      "the processes in the temporal flow: " + splitFlow.error);
    const std::vector<double>& asked = splitSource->Requested;
    require(asked.size() >= 3 &&
        std::vector<double>(asked.end() - 3, asked.end()) == std::vector<double>({ 0.0, 0.5, 1.0 }),
      "each process gathers its flow input's steps 0, 0.5, 1");
    vtkIdType cells[2] = { splitFlow.cells, 0 };
    controller->AllReduce(cells, cells + 1, 1, vtkCommunicator::SUM_OP);
    require(cells[1] == serialFlow.cells, "the processes' cells are the single process's");
    double before[6];
    double after[6];
    mine->GetBounds(before);
    split6->GetOutput()->GetBounds(after);
    require(std::abs(after[0] - before[0] - 0.095) < 1e-12 &&
        std::abs(after[1] - before[1] - 0.095) < 1e-12,
      "each process's circle translates by 0.095, not " + std::to_string(after[0] - before[0]));
    // Past the flow's last time step: refused by every process, none left waiting.
    split6->SetEndTime(3.0);
    vtkNew<ErrorCatcher> refusal;
    split6->AddObserver(vtkCommand::ErrorEvent, refusal);
    split6->UpdateTimeStep(2.5);
    const std::string expected = "[0.6, 2.5], outside the time steps [0, 2]";
    require(refusal->Message.find(expected) != std::string::npos &&
        split6->GetOutput()->GetNumberOfCells() == 0,
      "a run past the flow's times, refused: " + refusal->Message);
  }
  int all = 0;
  controller->AllReduce(&Failures, &all, 1, vtkCommunicator::SUM_OP);
  if (Rank == 0)
  {
    std::cout << (all == 0 ? "every check passed on every process" : "checks failed") << "\n";
  }
  controller->Finalize();
  return all == 0 ? 0 : 1;
}
