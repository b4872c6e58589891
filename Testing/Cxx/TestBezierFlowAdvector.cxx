// SPDX-License-Identifier: BSD-3-Clause
// vtkBezierFlowAdvector: a meshed circle carried by a rigid rotation (a quarter turn, RK4
// against its exact linear map, adaptive against the exact rotation), a translation, a
// linear field sampled from a dataset, chained steps with their time, and bad input (dt <= 0,
// bad formulas, NaN velocity, a dataset with a NaN vector or that does not cover the mesh,
// a grid that is not a mesh, a mesh with a folded or a clockwise cell): an error and an
// empty output.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezierFlowAdvector.h"
#include "vtkBezmeshArrays.h"
#include "InvalidCellTest.h"
#include "TemporalFlowSource.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>
#include <functional>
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

using PointMap = std::function<void(const double in[3], double out[3])>;

vtkSmartPointer<vtkUnstructuredGrid> circleMesh()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToCircle();
  source->SetCenter(0.4, -0.3);
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(triangulator->GetOutput());
  return grid;
}

// Largest distance between node i of cell c of `moved` and map(node i of cell c of `in`).
double maxNodeError(vtkUnstructuredGrid* in, vtkUnstructuredGrid* moved, const PointMap& map)
{
  if (in->GetNumberOfCells() != moved->GetNumberOfCells())
  {
    return INFINITY;
  }
  vtkNew<vtkIdList> a, b;
  double worst = 0.0;
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    in->GetCellPoints(c, a);
    moved->GetCellPoints(c, b);
    if (a->GetNumberOfIds() != 6 || b->GetNumberOfIds() != 6 ||
      moved->GetCellType(c) != VTK_QUADRATIC_TRIANGLE)
    {
      return INFINITY;
    }
    for (int i = 0; i < 6; ++i)
    {
      double p[3], q[3], expected[3];
      in->GetPoint(a->GetId(i), p);
      moved->GetPoint(b->GetId(i), q);
      map(p, expected);
      worst = std::max(worst, std::hypot(q[0] - expected[0], q[1] - expected[1]));
    }
  }
  return worst;
}

// Node i of cell c carries the same tuple of array `name` in both grids.
bool sameNodeValues(vtkUnstructuredGrid* in, vtkUnstructuredGrid* moved, const char* name)
{
  vtkDataArray* a = in->GetPointData()->GetArray(name);
  vtkDataArray* b = moved->GetPointData()->GetArray(name);
  if (!a || !b || a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    b->GetNumberOfTuples() != moved->GetNumberOfPoints() ||
    in->GetNumberOfCells() != moved->GetNumberOfCells())
  {
    return false;
  }
  vtkNew<vtkIdList> ia, ib;
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    in->GetCellPoints(c, ia);
    moved->GetCellPoints(c, ib);
    for (int i = 0; i < 6; ++i)
    {
      for (int k = 0; k < a->GetNumberOfComponents(); ++k)
      {
        if (a->GetComponent(ia->GetId(i), k) != b->GetComponent(ib->GetId(i), k))
        {
          return false;
        }
      }
    }
  }
  return true;
}

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* a = grid->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, 0) : std::nan("");
}

// Rotation by theta about (cx, cy) after `scale`: (c, s) = (cos, sin) for the exact turn.
PointMap turn(double c, double s, double cx, double cy)
{
  return [=](const double p[3], double q[3]) {
    const double x = p[0] - cx, y = p[1] - cy;
    q[0] = cx + c * x - s * y;
    q[1] = cy + s * x + c * y;
    q[2] = 0.0;
  };
}

bool checkQuarterTurn(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  const double theta = M_PI / 2, cx = 0.1, cy = 0.2;
  vtkNew<vtkBezierFlowAdvector> advector;
  advector->SetInputData(mesh);
  advector->SetFlowTypeToRigidRotation();
  advector->SetCenter(cx, cy);
  advector->SetOmega(1.0);
  advector->SetTimeStep(theta);
  advector->Update();
  // One RK4 step of y' = J y (J the quarter-turn matrix) is the Taylor polynomial of
  // exp(theta J) to degree 4: (1 - theta^2/2 + theta^4/24) I + (theta - theta^3/6) J. It is
  // linear, so the boundary refit is exact too; 1e-12 bounds the rounding at |x| ~ 1.5.
  const double c4 = 1 - theta * theta / 2 + std::pow(theta, 4) / 24, s4 = theta - std::pow(theta, 3) / 6;
  const double rk4Error = maxNodeError(mesh, advector->GetOutput(), turn(c4, s4, cx, cy));
  ok &= check(rk4Error < 1e-12, "RK4 quarter turn = its linear map, error " + std::to_string(rk4Error));
  ok &= check(advector->GetNumberOfSubSteps() == 1, "a rotation is valid in one step");
  ok &= check(std::abs(fieldValue(advector->GetOutput(), vtkBezmeshArrays::Time) - theta) == 0,
    "output time = 0 + dt");
  ok &= check(fieldValue(advector->GetOutput(), vtkBezmeshArrays::Step) == 1, "output step 1");

  // Dormand-Prince at tolerance 1e-13 per step: the global error of a quarter turn stays
  // far below 1e-10 (tens of steps of local error <= 1e-13 (1 + |x|)).
  advector->SetIntegratorToAdaptive();
  advector->SetAdaptiveTolerance(1e-13);
  advector->Update();
  const double exactError = maxNodeError(mesh, advector->GetOutput(), turn(0.0, 1.0, cx, cy));
  std::cout << "quarter turn of " << mesh->GetNumberOfCells() << " cells: RK4 vs its linear map "
            << rk4Error << ", adaptive vs the rotation " << exactError << "\n";
  ok &= check(exactError < 1e-10, "adaptive quarter turn = the rotation, error " + std::to_string(exactError));
  return ok;
}

bool checkTranslationAndTime(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  vtkNew<vtkUnstructuredGrid> timed;
  timed->DeepCopy(mesh);
  vtkNew<vtkDoubleArray> time;
  time->SetName(vtkBezmeshArrays::Time);
  time->InsertNextValue(1.5);
  vtkNew<vtkIdTypeArray> step;
  step->SetName(vtkBezmeshArrays::Step);
  step->InsertNextValue(7);
  timed->GetFieldData()->AddArray(time);
  timed->GetFieldData()->AddArray(step);
  vtkNew<vtkDoubleArray> dye;
  dye->SetName("Dye");
  dye->SetNumberOfComponents(2);
  dye->SetNumberOfTuples(timed->GetNumberOfPoints());
  for (vtkIdType p = 0; p < timed->GetNumberOfPoints(); ++p)
  {
    dye->SetTuple2(p, std::sin(3.0 * p), p);
  }
  timed->GetPointData()->AddArray(dye);

  // Two chained advectors of dt = 0.25 in u = (0.5, -1): each node moves by (0.25, -0.5)
  // twice. RK4 of a constant field is exact up to rounding of dt (U + 2U + 2U + U) / 6.
  vtkNew<vtkBezierFlowAdvector> first, second;
  for (vtkBezierFlowAdvector* a : { first.Get(), second.Get() })
  {
    a->SetFlowTypeToUniform();
    a->SetVelocity(0.5, -1.0);
    a->SetTimeStep(0.25);
  }
  first->SetInputData(timed);
  second->SetInputConnection(first->GetOutputPort());
  second->Update();
  const double error = maxNodeError(timed, second->GetOutput(), [](const double p[3], double q[3]) {
    q[0] = p[0] + 0.25;
    q[1] = p[1] - 0.5;
    q[2] = 0.0;
  });
  ok &= check(error < 1e-14, "translation exact, error " + std::to_string(error));
  ok &= check(fieldValue(second->GetOutput(), vtkBezmeshArrays::Time) == 2.0, "time 1.5 + 2 dt = 2");
  ok &= check(fieldValue(second->GetOutput(), vtkBezmeshArrays::Step) == 9, "step 7 + 2 = 9");
  ok &= check(sameNodeValues(timed, second->GetOutput(), "Dye"),
    "a point field rides with the nodes, bit for bit");
  return ok;
}

// The rotation u = (-(y - cy), x - cx) as point vectors of an image covering `bounds`.
vtkSmartPointer<vtkImageData> rotationImage(double x0, double y0, double size, double cx, double cy)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(21, 21, 1);
  image->SetOrigin(x0, y0, 0.0);
  image->SetSpacing(size / 20, size / 20, 1.0);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Flow");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    v->SetTuple3(p, -(x[1] - cy), x[0] - cx, 0.0);
  }
  image->GetPointData()->AddArray(v);
  return image;
}

bool checkDataSetFlow(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  const double cx = 0.1, cy = 0.2, dt = 0.3;
  vtkNew<vtkBezierFlowAdvector> advector;
  advector->SetInputData(mesh);
  advector->SetFlowData(rotationImage(-4, -4, 8, cx, cy));
  advector->SetFlowTypeToDataSet();
  advector->SetVectorArrayName("Flow");
  advector->SetTimeStep(dt);
  advector->Update();
  // A linear field is interpolated exactly in the image's cells, so the step is the RK4
  // linear map of the rotation (as above), up to the rounding of the interpolation.
  const double c4 = 1 - dt * dt / 2 + std::pow(dt, 4) / 24, s4 = dt - std::pow(dt, 3) / 6;
  const double error = maxNodeError(mesh, advector->GetOutput(), turn(c4, s4, cx, cy));
  ok &= check(error < 1e-12, "dataset flow = RK4 rotation, error " + std::to_string(error));
  return ok;
}

bool checkTemporalDataSetFlow(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  vtkNew<vtkUnstructuredGrid> timed;
  timed->DeepCopy(mesh);
  vtkNew<vtkDoubleArray> time;
  time->SetName(vtkBezmeshArrays::Time);
  time->InsertNextValue(0.3);
  timed->GetFieldData()->AddArray(time);
  vtkNew<TemporalFlowSource> source;
  vtkNew<vtkBezierFlowAdvector> advector;
  advector->SetInputData(timed);
  advector->SetFlowDataConnection(source->GetOutputPort());
  advector->SetFlowTypeToDataSet();
  advector->SetVectorArrayName("Flow");
  advector->SetTimeStep(0.9);
  advector->Update();
  // [0.3, 1.2] needs the steps 0, 0.5, 1, 1.5, each asked for once.
  ok &= check(source->Requested.size() >= 4 &&
      std::vector<double>(source->Requested.end() - 4, source->Requested.end()) ==
        std::vector<double>({ 0.0, 0.5, 1.0, 1.5 }),
    "the time steps around [0.3, 1.2] are requested");
  // u = (g(t), 0) with g the piecewise linear interpolant of T^2: RK4 of x' = g(t) is
  // Simpson's rule, dt/6 (g(0.3) + 4 g(0.75) + g(1.2)) = 0.15 (0.15 + 2.5 + 1.5) = 0.6225.
  const double shift = 0.9 / 6 * (0.15 + 4 * 0.625 + 1.5);
  const double error = maxNodeError(timed, advector->GetOutput(), [&](const double p[3], double q[3]) {
    q[0] = p[0] + shift;
    q[1] = p[1];
    q[2] = 0.0;
  });
  ok &= check(error < 1e-13, "temporal dataset flow blended in time, error " + std::to_string(error));
  ok &= check(std::abs(fieldValue(advector->GetOutput(), vtkBezmeshArrays::Time) - 1.2) < 1e-15,
    "time 0.3 + 0.9");

  // [1.5, 2.4] leaves the advertised times.
  time->SetValue(0, 1.5);
  timed->Modified();
  vtkNew<vtkTest::ErrorObserver> errors;
  advector->AddObserver(vtkCommand::ErrorEvent, errors);
  advector->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  advector->Update();
  ok &= check(errors->GetError() &&
      errors->GetErrorMessage().find("outside the time steps") != std::string::npos,
    "a step beyond the dataset's times: " + errors->GetErrorMessage());
  ok &= check(advector->GetOutput()->GetNumberOfCells() == 0, "beyond the times: empty output");
  return ok;
}

// Runs `advector`, which must fail: an error naming `expected`, and an empty output.
bool checkFails(vtkBezierFlowAdvector* advector, const std::string& expected, const std::string& what)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  advector->AddObserver(vtkCommand::ErrorEvent, errors);
  advector->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  advector->Update();
  bool ok = check(errors->GetError(), what + ": error reported");
  ok &= check(errors->GetErrorMessage().find(expected) != std::string::npos,
    what + ": message names '" + expected + "': " + errors->GetErrorMessage());
  ok &= check(advector->GetOutput()->GetNumberOfCells() == 0 &&
      advector->GetOutput()->GetNumberOfPoints() == 0,
    what + ": empty output");
  return ok;
}

bool checkBadInput(vtkUnstructuredGrid* mesh)
{
  bool ok = true;
  auto advectorOf = [&](vtkUnstructuredGrid* input) {
    auto a = vtkSmartPointer<vtkBezierFlowAdvector>::New();
    a->SetInputData(input);
    return a;
  };
  for (double dt : { 0.0, -0.1, std::nan("") })
  {
    auto a = advectorOf(mesh);
    a->SetTimeStep(dt);
    ok &= checkFails(a, "TimeStep", "dt = " + std::to_string(dt));
  }
  {
    auto a = advectorOf(mesh);
    a->SetFlowTypeToFormula();
    a->SetUFormula("x +* y");
    ok &= checkFails(a, "bad formula", "formula that does not parse");
  }
  {
    auto a = advectorOf(mesh);
    a->SetFlowTypeToFormula();
    a->SetUFormula("sqrt(-1)");
    ok &= checkFails(a, "NaN", "formula giving NaN");
  }
  {
    auto a = advectorOf(mesh);
    a->SetFlowTypeToFormula();
    a->SetVFormula("1/(x-x)");
    ok &= checkFails(a, "infinite", "formula giving inf");
  }
  {
    // The image covers [0, 1]^2 only; the circle reaches from -0.6 to 1.4.
    auto a = advectorOf(mesh);
    a->SetFlowTypeToDataSet();
    a->SetFlowData(rotationImage(0, 0, 1, 0, 0));
    a->SetVectorArrayName("Flow");
    ok &= checkFails(a, "domain", "dataset that does not cover the mesh");
  }
  {
    auto a = advectorOf(mesh);
    a->SetFlowTypeToDataSet();
    ok &= checkFails(a, "input port 1", "DataSet flow without a dataset");
  }
  {
    // A NaN vector far from the mesh is refused all the same, before any step.
    auto a = advectorOf(mesh);
    a->SetFlowTypeToDataSet();
    vtkSmartPointer<vtkImageData> image = rotationImage(-4, -4, 8, 0, 0);
    image->GetPointData()->GetArray("Flow")->SetComponent(3, 1, std::nan(""));
    a->SetFlowData(image);
    a->SetVectorArrayName("Flow");
    ok &= checkFails(a, "point 3 of array \"Flow\" has the vector (", "dataset with a NaN vector");
  }
  {
    // The cylinder of radius 1 about the circle's centre contains the mesh's centre.
    auto a = advectorOf(mesh);
    a->SetFlowTypeToCylinderFlow();
    a->SetCenter(0.4, -0.3);
    ok &= checkFails(a, "domain", "mesh inside the cylinder");
  }
  {
    auto a = advectorOf(mesh);
    a->SetFlowTypeToCylinderFlow();
    a->SetCylinderRadius(-1.0);
    ok &= checkFails(a, "The flow", "negative cylinder radius");
  }
  {
    vtkNew<vtkUnstructuredGrid> linear;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    linear->SetPoints(points);
    vtkIdType ids[3] = { 0, 1, 2 };
    linear->InsertNextCell(VTK_TRIANGLE, 3, ids);
    ok &= checkFails(advectorOf(linear), "VTK_QUADRATIC_TRIANGLE", "linear triangle grid");
    vtkNew<vtkUnstructuredGrid> empty;
    ok &= checkFails(advectorOf(empty), "no cells", "empty grid");
  }
  return ok;
}
}

int TestBezierFlowAdvector(int, char*[])
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh = circleMesh();
  bool ok = check(mesh->GetNumberOfCells() > 0, "circle meshed");
  ok &= checkQuarterTurn(mesh);
  ok &= checkTranslationAndTime(mesh);
  ok &= checkDataSetFlow(mesh);
  ok &= checkTemporalDataSetFlow(mesh);
  ok &= checkBadInput(mesh);
  ok &= refusesInvalidCells(mesh, [] { return vtkSmartPointer<vtkBezierFlowAdvector>::New(); });

  vtkNew<vtkBezierFlowAdvector> printed;
  std::ostringstream settings;
  printed->Print(settings);
  ok &= check(settings.str().find("FlowType: 1 (RigidRotation)") != std::string::npos &&
      settings.str().find("TimeStep: 0.01") != std::string::npos,
    "PrintSelf prints the settings");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
