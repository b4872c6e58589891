// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshCellLocation.h"

#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>

namespace
{
// Newton iterations for the parametric coordinates of a point in a curved cell: from the
// centre they converge quadratically, in 3 to 6 iterations on a valid cell.
constexpr int maxNewtonIterations = 30;
// A step of the parametric coordinates (of size ~1) below this ends the iteration: the
// convergence is quadratic, so the coordinates are then right to rounding (a smaller
// tolerance can be out of reach of rounding on a stretched cell).
constexpr double newtonStepTolerance = 1e-12;
// A point this close to a cell's parametric domain is in the cell (a point on an edge
// shared by two cells is in both; the values agree there).
constexpr double parametricTolerance = 1e-10;
// The last cell found answers for a point this far inside it (in parametric coordinates),
// where no other cell of a valid mesh comes within parametricTolerance.
constexpr double lastCellMargin = 1e-2;
// A quadratic cell lies in the box of its Bezier control points, which is within the box
// of its nodes grown by this many times the largest distance of a node from the map of
// the corners (2 for an edge's control point, at most 12 for a quadrilateral's centre).
constexpr double boxGrowth = 16.0;

// A 2D cell whose parametric domain is the triangle r, s >= 0, r + s <= 1 (three edges) or
// the square [0, 1]^2 (four): the triangles and quadrilaterals, linear or not.
bool hasTriangleOrSquareDomain(vtkCell* cell)
{
  const int type = cell->GetCellType();
  return cell->GetCellDimension() == 2 && type != VTK_POLYGON && type != VTK_QUADRATIC_POLYGON &&
    (cell->GetNumberOfEdges() == 3 || cell->GetNumberOfEdges() == 4);
}

// How far inside its parametric domain (r, s) lies: the distance to the nearest side in
// parametric coordinates, negative outside. (vtkCell's default GetParametricDistance, which
// some nonlinear triangles keep, takes the square for every cell.)
double insideMargin(vtkCell* cell, const double pcoords[3])
{
  const double r = pcoords[0], s = pcoords[1];
  if (cell->GetNumberOfEdges() == 3)
  {
    return std::min({ r, s, 1.0 - r - s });
  }
  return std::min({ r, s, 1.0 - r, 1.0 - s });
}

// The box (xmin, xmax, ymin, ymax) that contains the 2D cell: its nodes' box, grown for a
// nonlinear cell by boxGrowth times the largest distance of a node from the map of the
// corners (linear on a triangle, bilinear on a quadrilateral).
void boxOf(vtkCell* cell, double box[4])
{
  vtkPoints* points = cell->GetPoints();
  const vtkIdType n = cell->GetNumberOfPoints();
  box[0] = box[2] = HUGE_VAL;
  box[1] = box[3] = -HUGE_VAL;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    box[0] = std::min(box[0], p[0]);
    box[1] = std::max(box[1], p[0]);
    box[2] = std::min(box[2], p[1]);
    box[3] = std::max(box[3], p[1]);
  }
  const double* pcoords = cell->GetParametricCoords();
  if (cell->IsLinear() || !pcoords)
  {
    return;
  }
  const int corners = cell->GetNumberOfEdges();
  double corner[4][3];
  for (int i = 0; i < corners; ++i)
  {
    points->GetPoint(i, corner[i]);
  }
  double deviation = 0.0;
  for (vtkIdType i = corners; i < n; ++i)
  {
    const double r = pcoords[3 * i], s = pcoords[3 * i + 1];
    double p[3];
    points->GetPoint(i, p);
    for (int k = 0; k < 2; ++k)
    {
      const double mapped = corners == 3
        ? corner[0][k] + r * (corner[1][k] - corner[0][k]) + s * (corner[2][k] - corner[0][k])
        : (1 - r) * (1 - s) * corner[0][k] + r * (1 - s) * corner[1][k] + r * s * corner[2][k] +
          (1 - r) * s * corner[3][k];
      deviation = std::max(deviation, std::abs(p[k] - mapped));
    }
  }
  const double grow = boxGrowth * deviation;
  box[0] -= grow;
  box[1] += grow;
  box[2] -= grow;
  box[3] += grow;
}
} // namespace

vtkBezmeshCellLocation::Scratch::Scratch()
  : Cell(vtkSmartPointer<vtkGenericCell>::New())
{
}

vtkBezmeshCellLocation::Scratch::~Scratch() = default;

vtkBezmeshCellLocation::vtkBezmeshCellLocation(vtkDataSet* data)
  : Data(data)
{
  this->MaxCellSize = std::max(1, data->GetMaxCellSize());
  const vtkIdType cells = data->GetNumberOfCells();
  bool planar = cells > 0;
  bool nonlinear = false;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < cells && planar; ++c)
  {
    data->GetCell(c, cell);
    planar = hasTriangleOrSquareDomain(cell);
    nonlinear = nonlinear || !cell->IsLinear();
  }
  if (!planar || !nonlinear)
  {
    this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Locator->SetDataSet(data);
    this->Locator->BuildLocator();
    return;
  }
  // The bins: about one per cell over the cells' boxes.
  this->Boxes.resize(4 * cells);
  double* all = this->Bounds;
  all[0] = all[2] = HUGE_VAL;
  all[1] = all[3] = -HUGE_VAL;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    data->GetCell(c, cell);
    double* box = &this->Boxes[4 * c];
    boxOf(cell, box);
    all[0] = std::min(all[0], box[0]);
    all[1] = std::max(all[1], box[1]);
    all[2] = std::min(all[2], box[2]);
    all[3] = std::max(all[3], box[3]);
  }
  const double width = std::max(all[1] - all[0], 1e-300);
  const double height = std::max(all[3] - all[2], 1e-300);
  const double side = std::sqrt(width * height / static_cast<double>(cells));
  this->Bins[0] = std::max(1, std::min(4096, static_cast<int>(std::ceil(width / side))));
  this->Bins[1] = std::max(1, std::min(4096, static_cast<int>(std::ceil(height / side))));
  const std::size_t binCount = static_cast<std::size_t>(this->Bins[0]) * this->Bins[1];
  auto binRange = [&](const double* box, int range[4])
  {
    range[0] = this->BinOf(box[0], 0);
    range[1] = this->BinOf(box[1], 0);
    range[2] = this->BinOf(box[2], 1);
    range[3] = this->BinOf(box[3], 1);
  };
  this->BinOffsets.assign(binCount + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<vtkIdType> next(this->BinOffsets.begin(), this->BinOffsets.end() - 1);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      int range[4];
      binRange(&this->Boxes[4 * c], range);
      for (int j = range[2]; j <= range[3]; ++j)
      {
        for (int i = range[0]; i <= range[1]; ++i)
        {
          const std::size_t bin = static_cast<std::size_t>(j) * this->Bins[0] + i;
          if (pass == 0)
          {
            ++this->BinOffsets[bin + 1];
          }
          else
          {
            this->BinCells[next[bin]++] = c;
          }
        }
      }
    }
    if (pass == 0)
    {
      for (std::size_t b = 0; b < binCount; ++b)
      {
        this->BinOffsets[b + 1] += this->BinOffsets[b];
      }
      this->BinCells.resize(this->BinOffsets.back());
    }
  }
}

vtkBezmeshCellLocation::~vtkBezmeshCellLocation() = default;

int vtkBezmeshCellLocation::BinOf(double coordinate, int axis) const
{
  const double low = this->Bounds[2 * axis], high = this->Bounds[2 * axis + 1];
  const double f = (coordinate - low) / (high - low) * this->Bins[axis];
  return std::max(0, std::min(this->Bins[axis] - 1, static_cast<int>(std::floor(f))));
}

std::unique_ptr<vtkBezmeshCellLocation::Scratch> vtkBezmeshCellLocation::NewScratch() const
{
  auto scratch = std::make_unique<Scratch>();
  scratch->Weights.resize(this->MaxCellSize);
  scratch->Derivatives.resize(3 * this->MaxCellSize);
  scratch->Nodes.resize(2 * this->MaxCellSize);
  return scratch;
}

void vtkBezmeshCellLocation::Load(vtkIdType cellId, Scratch& scratch) const
{
  if (scratch.LoadedCell == cellId)
  {
    return;
  }
  this->Data->GetCell(cellId, scratch.Cell);
  vtkPoints* points = scratch.Cell->GetPoints();
  for (vtkIdType i = 0; i < scratch.Cell->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    scratch.Nodes[2 * i] = p[0];
    scratch.Nodes[2 * i + 1] = p[1];
  }
  scratch.LoadedCell = cellId;
}

bool vtkBezmeshCellLocation::SolveInCell(
  const double x[3], double pcoords[3], Scratch& scratch) const
{
  vtkGenericCell* cell = scratch.Cell;
  const int n = static_cast<int>(cell->GetNumberOfPoints());
  double* w = scratch.Weights.data();
  double* d = scratch.Derivatives.data(); // dN/dr of every point, then dN/ds
  const double* nodes = scratch.Nodes.data();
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
  if (converged)
  {
    cell->InterpolateFunctions(pcoords, w);
  }
  return converged;
}

double vtkBezmeshCellLocation::Evaluate(vtkIdType cellId, const double x[3], Scratch& scratch) const
{
  this->Load(cellId, scratch);
  vtkGenericCell* cell = scratch.Cell;
  double pcoords[3] = { 0.0, 0.0, 0.0 };
  if (cell->IsLinear())
  {
    double dist2 = 0.0;
    int subId = 0;
    const int status =
      cell->EvaluatePosition(x, nullptr, subId, pcoords, dist2, scratch.Weights.data());
    return status == 1 ? insideMargin(cell, pcoords) : -1.0;
  }
  // From the centre, whatever the caller: the weights are a function of the cell and x.
  cell->GetParametricCenter(pcoords);
  if (!this->SolveInCell(x, pcoords, scratch))
  {
    return -1.0;
  }
  return insideMargin(cell, pcoords);
}

vtkIdType vtkBezmeshCellLocation::Search(const double x[3], Scratch& scratch) const
{
  if (this->Locator)
  {
    double position[3] = { x[0], x[1], x[2] };
    double pcoords[3] = { 0.0, 0.0, 0.0 };
    scratch.LoadedCell = -1; // the locator loads cells without their nodes
    // The form without a sub-cell id: VTK 9.1's vtkStaticCellLocator has no other.
    return this->Locator->FindCell(position, 0.0, scratch.Cell, pcoords, scratch.Weights.data());
  }
  if (!(x[0] >= this->Bounds[0] && x[0] <= this->Bounds[1] && x[1] >= this->Bounds[2] &&
        x[1] <= this->Bounds[3]))
  {
    return -1;
  }
  const std::size_t bin =
    static_cast<std::size_t>(this->BinOf(x[1], 1)) * this->Bins[0] + this->BinOf(x[0], 0);
  for (vtkIdType k = this->BinOffsets[bin]; k < this->BinOffsets[bin + 1]; ++k)
  {
    const vtkIdType c = this->BinCells[k];
    const double* box = &this->Boxes[4 * c];
    if (x[0] >= box[0] && x[0] <= box[1] && x[1] >= box[2] && x[1] <= box[3] &&
      this->Evaluate(c, x, scratch) >= -parametricTolerance)
    {
      return c;
    }
  }
  return -1;
}

vtkIdType vtkBezmeshCellLocation::Locate(const double x[3], Scratch& scratch) const
{
  // The last cell first: well inside it (see lastCellMargin), it is the cell the search
  // finds, with the same weights, so the answer does not depend on what the scratch
  // located before.
  if (!this->Locator && scratch.LastCell >= 0 &&
    this->Evaluate(scratch.LastCell, x, scratch) > lastCellMargin)
  {
    return scratch.LastCell;
  }
  const vtkIdType found = this->Search(x, scratch);
  scratch.LastCell = found;
  return found;
}
