// SPDX-License-Identifier: BSD-3-Clause
// vtkBezierMeshMaintenance: a meshed circle sheared by an affine flow (valid, but with thin
// triangles) is maintained back to the angle bound with every cell certified valid, a
// linear point field carried exactly, coarsening keeps validity, bad settings give an error,
// an input with a folded or a clockwise cell is refused, naming the cell; behind a
// vtkBezierFlowAdvector, the advector's boundary refit residuals drive the maintenance's
// tracking splits.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezierFlowAdvector.h"
#include "vtkBezierMeshMaintenance.h"
#include "vtkBezierMeshQuality.h"
#include "vtkBezmeshArrays.h"
#include "InvalidCellTest.h"
#include "vtkQuadraticBezierTriangulator.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <utility>
#include <sstream>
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

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* a = grid->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, 0) : std::nan("");
}

double concentration(const double x[3])
{
  return 2 * x[0] - 3 * x[1] + 1;
}

// A circle meshed, then sheared by u = (y, 0) for t = 1.5 (an affine map: every cell stays
// valid, angles shrink well below the bound), with the linear field 2x - 3y + 1 on its
// points as "Concentration".
vtkSmartPointer<vtkUnstructuredGrid> shearedMesh()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToCircle();
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkBezierFlowAdvector> shear;
  shear->SetInputConnection(triangulator->GetOutputPort());
  shear->SetFlowTypeToShear();
  shear->SetTimeStep(1.5);
  shear->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(shear->GetOutput());
  vtkNew<vtkDoubleArray> c;
  c->SetName("Concentration");
  c->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    c->SetValue(p, concentration(grid->GetPoint(p)));
  }
  grid->GetPointData()->AddArray(c);
  return grid;
}

double minAngleDegrees(vtkUnstructuredGrid* grid, bool& allValid)
{
  vtkNew<vtkBezierMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  vtkDataArray* valid = quality->GetOutput()->GetCellData()->GetArray(vtkBezmeshArrays::Valid);
  allValid = valid && valid->GetNumberOfTuples() > 0 && valid->GetRange(0)[0] == 1 &&
    valid->GetRange(0)[1] == 1;
  return quality->GetOutput()->GetCellData()->GetArray(vtkBezmeshArrays::MinAngleDegrees)->GetRange(0)[0];
}

bool checkMaintenance(vtkUnstructuredGrid* sheared)
{
  bool ok = true;
  const double bound = 0.45 * 180 / M_PI;
  bool valid = false;
  ok &= check(minAngleDegrees(sheared, valid) < bound, "the shear spoils the angles");
  ok &= check(valid, "the sheared mesh is valid (affine flow)");

  vtkNew<vtkBezierMeshMaintenance> maintenance;
  maintenance->SetInputData(sheared);
  maintenance->Update();
  vtkUnstructuredGrid* out = maintenance->GetOutput();
  const double angle = minAngleDegrees(out, valid);
  std::cout << "sheared circle: " << sheared->GetNumberOfCells() << " cells, min angle "
            << minAngleDegrees(sheared, valid) << " deg -> maintained: " << out->GetNumberOfCells()
            << " cells, min angle " << angle << " deg, flips " << fieldValue(out, vtkBezmeshArrays::Flips)
            << ", circumcentres " << fieldValue(out, vtkBezmeshArrays::Circumcentres)
            << ", boundary splits " << fieldValue(out, vtkBezmeshArrays::BoundarySplits) << "\n";
  minAngleDegrees(out, valid);
  ok &= check(valid, "maintained mesh: every cell certified valid");
  // A circle has no small input angle: the bound holds everywhere.
  ok &= check(angle >= bound - 1e-9, "maintained mesh: min angle " + std::to_string(angle) + " >= 0.45 rad");
  ok &= check(std::abs(maintenance->GetAchievedMinimumAngle() * 180 / M_PI - angle) < 1e-9,
    "reported angle = quality array");
  ok &= check(fieldValue(out, vtkBezmeshArrays::Flips) > 0, "flips counted");
  ok &= check(fieldValue(out, vtkBezmeshArrays::Circumcentres) + fieldValue(out, vtkBezmeshArrays::BoundarySplits) > 0,
    "refinement happened");
  ok &= check(fieldValue(out, vtkBezmeshArrays::Time) == 1.5 && fieldValue(out, vtkBezmeshArrays::Step) == 1,
    "Time and Step passed on");

  // A linear field is reproduced exactly by the isoparametric interpolation (rounding only).
  vtkDataArray* c = out->GetPointData()->GetArray("Concentration");
  ok &= check(c && c->GetNumberOfTuples() == out->GetNumberOfPoints(), "point field carried");
  double worst = 0.0;
  for (vtkIdType p = 0; c && p < out->GetNumberOfPoints(); ++p)
  {
    worst = std::max(worst, std::abs(c->GetComponent(p, 0) - concentration(out->GetPoint(p))));
  }
  std::cout << "linear field after maintenance: max error " << worst << "\n";
  ok &= check(c && worst < 1e-10, "linear field exact, error " + std::to_string(worst));
  ok &= check(fieldValue(out, vtkBezmeshArrays::FieldNodesInterpolated) > 0, "new nodes interpolated");

  return ok;
}

// The boundary refit residuals of one advection step, through the pipeline: the advector
// writes one finite value on the mid-edge node of every boundary piece (NaN elsewhere), zero
// at rounding for an affine flow (shear) and positive in the reversed vortex; the
// maintenance behind it splits pieces by them (a tolerance below every residual splits more
// pieces than the same input without the array) and drops the array from its output.
bool checkTrackingResiduals()
{
  bool ok = true;
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToCircle();
  source->SetCenter(0.5, 0.75);
  source->SetRadius(0.15);
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkBezierFlowAdvector> advector;
  advector->SetInputConnection(triangulator->GetOutputPort());
  advector->SetTimeStep(0.05);
  advector->SetFlowTypeToShear();
  advector->Update();
  auto finiteValues = [](vtkUnstructuredGrid* grid, double& largest)
  {
    vtkDataArray* a = grid->GetPointData()->GetArray(vtkBezmeshArrays::BoundaryRefitResidual);
    int finite = 0;
    largest = 0.0;
    for (vtkIdType p = 0; a && p < a->GetNumberOfTuples(); ++p)
    {
      if (std::isfinite(a->GetComponent(p, 0)))
      {
        ++finite;
        largest = std::max(largest, a->GetComponent(p, 0));
      }
    }
    return a ? finite : -1;
  };
  // The boundary pieces are the mid-edge nodes on the loop: BoundaryLoopId marks vertices
  // only, so count the cells' edges whose two corners are on the loop and that no other
  // cell shares.
  vtkUnstructuredGrid* meshed = triangulator->GetOutput();
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  for (vtkIdType c = 0; c < meshed->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    meshed->GetCellPoints(c, count, ids);
    for (int i = 0; i < 3; ++i)
    {
      ++edgeUses[std::minmax(ids[i], ids[(i + 1) % 3])];
    }
  }
  int pieces = 0;
  for (const auto& use : edgeUses)
  {
    pieces += use.second == 1 ? 1 : 0;
  }
  double largest = 0.0;
  const int sheared = finiteValues(advector->GetOutput(), largest);
  std::cout << "shear: " << sheared << " residuals for " << pieces << " pieces, largest "
            << largest << "\n";
  ok &= check(sheared == pieces, "one residual per boundary piece");
  ok &= check(largest < 1e-12, "affine flow: residuals at rounding");

  advector->SetFlowTypeToReversedVortex();
  advector->Update();
  auto advected = vtkSmartPointer<vtkUnstructuredGrid>::New();
  advected->DeepCopy(advector->GetOutput());
  double smallest = 1e300;
  vtkDataArray* residuals =
    advected->GetPointData()->GetArray(vtkBezmeshArrays::BoundaryRefitResidual);
  for (vtkIdType p = 0; residuals && p < residuals->GetNumberOfTuples(); ++p)
  {
    if (std::isfinite(residuals->GetComponent(p, 0)))
    {
      smallest = std::min(smallest, residuals->GetComponent(p, 0));
    }
  }
  ok &= check(finiteValues(advected, largest) == pieces && largest > 0.0,
    "vortex: a positive residual per piece");

  auto boundarySplits = [](vtkUnstructuredGrid* input, double tolerance, bool& passedOn)
  {
    vtkNew<vtkBezierMeshMaintenance> maintenance;
    maintenance->SetInputData(input);
    maintenance->SetBoundaryTolerance(tolerance);
    maintenance->Update();
    passedOn = maintenance->GetOutput()->GetPointData()->GetArray(
                 vtkBezmeshArrays::BoundaryRefitResidual) != nullptr;
    return fieldValue(maintenance->GetOutput(), vtkBezmeshArrays::BoundarySplits);
  };
  bool passedOn = false;
  const double tracked = boundarySplits(advected, 0.5 * smallest, passedOn);
  ok &= check(!passedOn, "the maintenance drops the residuals");
  auto untracked = vtkSmartPointer<vtkUnstructuredGrid>::New();
  untracked->DeepCopy(advected);
  untracked->GetPointData()->RemoveArray(vtkBezmeshArrays::BoundaryRefitResidual);
  const double plain = boundarySplits(untracked, 0.5 * smallest, passedOn);
  std::cout << "vortex: residuals " << smallest << " .. " << largest << "; boundary splits "
            << tracked << " with them, " << plain << " without\n";
  ok &= check(tracked >= plain + pieces, "every piece above the tolerance is split");
  return ok;
}

// A circle meshed finely (size bound 0.15) is coarsened without a size bound: fewer
// points, still valid and at the angle bound.
bool checkCoarsening()
{
  vtkNew<vtkBSplineBoundarySource> source;
  source->SetShapeToCircle();
  vtkNew<vtkQuadraticBezierTriangulator> triangulator;
  triangulator->SetInputConnection(source->GetOutputPort());
  triangulator->SetMaximumSize(0.15);
  triangulator->Update();
  vtkNew<vtkBezierMeshMaintenance> coarsening;
  coarsening->SetInputConnection(triangulator->GetOutputPort());
  coarsening->CoarsenOn();
  coarsening->Update();
  vtkUnstructuredGrid* fine = triangulator->GetOutput();
  vtkUnstructuredGrid* coarse = coarsening->GetOutput();
  bool valid = false;
  const double angle = minAngleDegrees(coarse, valid);
  std::cout << "coarsening: " << fine->GetNumberOfPoints() << " -> " << coarse->GetNumberOfPoints()
            << " points, deletions " << fieldValue(coarse, vtkBezmeshArrays::Deletions) << "\n";
  bool ok = check(valid, "coarsened mesh valid");
  ok &= check(angle >= 0.45 * 180 / M_PI - 1e-9, "coarsened mesh: angle bound");
  ok &= check(fieldValue(coarse, vtkBezmeshArrays::Deletions) > 0, "coarsening deleted vertices");
  ok &= check(coarse->GetNumberOfPoints() < fine->GetNumberOfPoints(),
    "coarsening: fewer points (" + std::to_string(coarse->GetNumberOfPoints()) + " < " +
      std::to_string(fine->GetNumberOfPoints()) + ")");
  return ok;
}

bool checkBadSettings(vtkUnstructuredGrid* sheared)
{
  bool ok = true;
  vtkNew<vtkBezierMeshMaintenance> maintenance;
  maintenance->SetInputData(sheared);
  maintenance->SetMinimumAngle(0.7);
  vtkNew<vtkTest::ErrorObserver> errors;
  maintenance->AddObserver(vtkCommand::ErrorEvent, errors);
  maintenance->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  maintenance->Update();
  ok &= check(errors->GetError(), "min angle 0.7 refused");
  ok &= check(errors->GetErrorMessage().find("minAngle") != std::string::npos,
    "message names minAngle: " + errors->GetErrorMessage());
  ok &= check(maintenance->GetOutput()->GetNumberOfCells() == 0, "refused: empty output");

  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<vtkBezierMeshMaintenance> fromEmpty;
  fromEmpty->SetInputData(empty);
  vtkNew<vtkTest::ErrorObserver> emptyErrors;
  fromEmpty->AddObserver(vtkCommand::ErrorEvent, emptyErrors);
  fromEmpty->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, emptyErrors);
  fromEmpty->Update();
  ok &= check(emptyErrors->GetError() &&
      emptyErrors->GetErrorMessage().find("no cells") != std::string::npos,
    "empty input refused: " + emptyErrors->GetErrorMessage());
  ok &= check(fromEmpty->GetOutput()->GetNumberOfCells() == 0, "empty input: empty output");
  return ok;
}
}

int TestBezierMeshMaintenance(int, char*[])
{
  vtkSmartPointer<vtkUnstructuredGrid> sheared = shearedMesh();
  bool ok = check(sheared->GetNumberOfCells() > 0, "sheared mesh");
  ok &= checkMaintenance(sheared);
  ok &= checkCoarsening();
  ok &= checkTrackingResiduals();
  ok &= checkBadSettings(sheared);
  ok &= refusesInvalidCells(sheared, [] { return vtkSmartPointer<vtkBezierMeshMaintenance>::New(); });
  ok &= refusesInvalidCells(sheared, [] {
    auto coarsening = vtkSmartPointer<vtkBezierMeshMaintenance>::New();
    coarsening->CoarsenOn();
    return coarsening;
  });
  vtkNew<vtkBezierMeshMaintenance> printed;
  std::ostringstream settings;
  printed->Print(settings);
  ok &= check(settings.str().find("MinimumAngle: 0.45") != std::string::npos &&
      settings.str().find("Coarsen: Off") != std::string::npos,
    "PrintSelf prints the settings");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
