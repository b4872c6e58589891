#include "vtkBezmeshCellLocation.h"

#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>

namespace
{
// Newton iterations for the parametric coordinates of a point in a curved cell: from the
// linear guess they converge quadratically, in 3 to 5 iterations on a valid cell.
constexpr int maxNewtonIterations = 30;
// A step of the parametric coordinates (of size ~1) below this ends the iteration: the
// convergence is quadratic, so the coordinates are then right to rounding (a smaller
// tolerance can be out of reach of rounding on a stretched cell).
constexpr double newtonStepTolerance = 1e-12;
// A point this close to a cell's parametric domain is in the cell (a point on an edge
// shared by two cells is in both; the first found is taken, the values agree there).
constexpr double parametricTolerance = 1e-10;

bool isCurved(vtkCell* cell)
{
  return !cell->IsLinear() && cell->GetCellDimension() == 2;
}

// How far (r, s) lies outside the parametric domain of a 2D cell: the triangle r, s >= 0,
// r + s <= 1 for a cell of three edges, the square [0, 1]^2 for one of four. (vtkCell's
// default GetParametricDistance, which some nonlinear triangles keep, takes the square.)
double parametricDistance(vtkCell* cell, const double pcoords[3])
{
  const double r = pcoords[0], s = pcoords[1];
  double outside = std::max({ 0.0, -r, -s });
  if (cell->GetNumberOfEdges() == 3)
  {
    return std::max(outside, r + s - 1.0);
  }
  return std::max({ outside, r - 1.0, s - 1.0 });
}
}

vtkBezmeshCellLocation::Scratch::Scratch()
  : Cell(vtkSmartPointer<vtkGenericCell>::New())
{
}

vtkBezmeshCellLocation::Scratch::~Scratch() = default;

vtkBezmeshCellLocation::vtkBezmeshCellLocation(vtkDataSet* data)
  : Data(data)
{
  this->MaxCellSize = std::max(1, data->GetMaxCellSize());
  this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  this->Locator->SetDataSet(data);
  this->Locator->BuildLocator();
  bool seen[VTK_NUMBER_OF_CELL_TYPES] = {};
  bool curved = false;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < data->GetNumberOfCells() && !curved; ++c)
  {
    const int type = data->GetCellType(c);
    if (type >= 0 && type < VTK_NUMBER_OF_CELL_TYPES && !seen[type])
    {
      seen[type] = true;
      cell->SetCellType(type);
      curved = isCurved(cell);
    }
  }
  if (!curved)
  {
    return;
  }
  const vtkIdType points = data->GetNumberOfPoints();
  this->CellsOfPointOffsets.assign(points + 1, 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      ++this->CellsOfPointOffsets[ids->GetId(i) + 1];
    }
  }
  for (vtkIdType p = 0; p < points; ++p)
  {
    this->CellsOfPointOffsets[p + 1] += this->CellsOfPointOffsets[p];
  }
  this->CellsOfPoint.resize(this->CellsOfPointOffsets.back());
  std::vector<vtkIdType> next(this->CellsOfPointOffsets.begin(), this->CellsOfPointOffsets.end() - 1);
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      this->CellsOfPoint[next[ids->GetId(i)]++] = c;
    }
  }
  vtkNew<vtkPoints> used;
  used->SetDataTypeToDouble();
  for (vtkIdType p = 0; p < points; ++p)
  {
    if (this->CellsOfPointOffsets[p + 1] > this->CellsOfPointOffsets[p])
    {
      double x[3];
      data->GetPoint(p, x);
      used->InsertNextPoint(x);
      this->UsedPointIds.push_back(p);
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(used);
  this->UsedPoints = cloud;
  this->PointLocator = vtkSmartPointer<vtkStaticPointLocator>::New();
  this->PointLocator->SetDataSet(cloud);
  this->PointLocator->BuildLocator();
}

vtkBezmeshCellLocation::~vtkBezmeshCellLocation() = default;

std::unique_ptr<vtkBezmeshCellLocation::Scratch> vtkBezmeshCellLocation::NewScratch() const
{
  auto scratch = std::make_unique<Scratch>();
  scratch->Weights.resize(this->MaxCellSize);
  scratch->Derivatives.resize(3 * this->MaxCellSize);
  scratch->Nodes.resize(2 * this->MaxCellSize);
  return scratch;
}

bool vtkBezmeshCellLocation::SolveInCell(
  const double x[3], double pcoords[3], Scratch& scratch) const
{
  vtkGenericCell* cell = scratch.Cell;
  const int n = static_cast<int>(cell->GetNumberOfPoints());
  double* w = scratch.Weights.data();
  double* d = scratch.Derivatives.data(); // dN/dr of every point, then dN/ds
  double* nodes = scratch.Nodes.data();
  vtkPoints* points = cell->GetPoints();
  for (int i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    nodes[2 * i] = p[0];
    nodes[2 * i + 1] = p[1];
  }
  pcoords[2] = 0.0;
  bool converged = false;
  for (int iteration = 0; iteration < maxNewtonIterations && !converged; ++iteration)
  {
    cell->InterpolateFunctions(pcoords, w);
    cell->InterpolateDerivs(pcoords, d);
    double fx = -x[0];
    double fy = -x[1];
    double xr = 0.0, xs = 0.0, yr = 0.0, ys = 0.0;
    for (int i = 0; i < n; ++i)
    {
      fx += w[i] * nodes[2 * i];
      fy += w[i] * nodes[2 * i + 1];
      xr += d[i] * nodes[2 * i];
      xs += d[n + i] * nodes[2 * i];
      yr += d[i] * nodes[2 * i + 1];
      ys += d[n + i] * nodes[2 * i + 1];
    }
    const double det = xr * ys - xs * yr;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    {
      return false;
    }
    const double dr = (ys * fx - xs * fy) / det;
    const double ds = (xr * fy - yr * fx) / det;
    pcoords[0] -= dr;
    pcoords[1] -= ds;
    if (!std::isfinite(pcoords[0]) || !std::isfinite(pcoords[1]))
    {
      return false;
    }
    converged = std::abs(dr) + std::abs(ds) < newtonStepTolerance;
  }
  if (!converged || parametricDistance(cell, pcoords) > parametricTolerance)
  {
    return false;
  }
  cell->InterpolateFunctions(pcoords, w);
  return true;
}

bool vtkBezmeshCellLocation::Contains(vtkIdType cellId, const double x[3], Scratch& scratch) const
{
  this->Data->GetCell(cellId, scratch.Cell);
  double pcoords[3] = { 0.0, 0.0, 0.0 };
  double dist2 = 0.0;
  int subId = 0;
  const int status =
    scratch.Cell->EvaluatePosition(x, nullptr, subId, pcoords, dist2, scratch.Weights.data());
  if (!isCurved(scratch.Cell))
  {
    return status == 1;
  }
  if (status == -1)
  {
    scratch.Cell->GetParametricCenter(pcoords);
  }
  return this->SolveInCell(x, pcoords, scratch);
}

void vtkBezmeshCellLocation::AddNeighbours(std::size_t seeds, Scratch& scratch) const
{
  for (std::size_t k = 0; k < seeds; ++k)
  {
    this->Data->GetCell(scratch.Candidates[k], scratch.Cell);
    vtkIdList* ids = scratch.Cell->GetPointIds();
    scratch.SeedPoints.assign(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    for (const vtkIdType p : scratch.SeedPoints)
    {
      for (vtkIdType i = this->CellsOfPointOffsets[p]; i < this->CellsOfPointOffsets[p + 1]; ++i)
      {
        const vtkIdType c = this->CellsOfPoint[i];
        if (std::find(scratch.Candidates.begin(), scratch.Candidates.end(), c) ==
          scratch.Candidates.end())
        {
          scratch.Candidates.push_back(c);
        }
      }
    }
  }
}

vtkIdType vtkBezmeshCellLocation::Locate(const double x[3], Scratch& scratch) const
{
  double position[3] = { x[0], x[1], x[2] };
  double pcoords[3] = { 0.0, 0.0, 0.0 };
  int subId = 0;
  const vtkIdType found = this->Locator->FindCell(
    position, 0.0, scratch.Cell, subId, pcoords, scratch.Weights.data());
  if (!this->HasCurvedCells())
  {
    return found;
  }
  scratch.Candidates.clear();
  if (found >= 0)
  {
    if (!isCurved(scratch.Cell) || this->SolveInCell(x, pcoords, scratch))
    {
      return found;
    }
    scratch.Candidates.push_back(found);
  }
  else
  {
    const vtkIdType closest = this->PointLocator->FindClosestPoint(x);
    if (closest < 0)
    {
      return -1;
    }
    const vtkIdType nearest = this->UsedPointIds[closest];
    scratch.Candidates.assign(this->CellsOfPoint.begin() + this->CellsOfPointOffsets[nearest],
      this->CellsOfPoint.begin() + this->CellsOfPointOffsets[nearest + 1]);
    for (const vtkIdType c : scratch.Candidates)
    {
      if (this->Contains(c, x, scratch))
      {
        return c;
      }
    }
  }
  const std::size_t seeds = scratch.Candidates.size();
  this->AddNeighbours(seeds, scratch);
  for (std::size_t k = seeds; k < scratch.Candidates.size(); ++k)
  {
    if (this->Contains(scratch.Candidates[k], x, scratch))
    {
      return scratch.Candidates[k];
    }
  }
  return -1;
}
