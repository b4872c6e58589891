/**
 * @class   vtkBezmeshCellLocation
 * @brief   The cell of a dataset that contains a point, and the weights of that cell's own
 *          shape functions there: exact for linear cells and for curved quadratic ones.
 *
 * Private to the module. vtkStaticCellLocator::FindCell asks each candidate cell's
 * EvaluatePosition, which for a quadratic 2D cell (VTK_QUADRATIC_TRIANGLE,
 * VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD, ...) tests the linear sub-cells through its
 * nodes and takes its parametric coordinates from the linear sub-cell that holds the
 * point. The weights are then the cell's quadratic shape functions, but at those linear
 * coordinates: right on a straight-sided cell (whose map is affine), wrong on a cell with
 * curved edges, where the point is interpolated as if it sat elsewhere in the cell; a point
 * between a curved edge and its two chords is given to the neighbouring cell, and one in
 * the bulge of a curved boundary edge is found in no cell. Here the parametric coordinates
 * of a nonlinear 2D cell are the solution of the cell's own map,
 *   x(r, s) = sum_i N_i(r, s) x_i = x   (Newton's method from the linear guess),
 * the point is in the cell when they lie in the cell's parametric domain (within 1e-10),
 * and the weights are N_i(r, s): the isoparametric interpolation, which reproduces a
 * linear field exactly on curved cells and a quadratic one on straight-sided cells.
 * Candidates, in order: the cell FindCell gives (when it gives none, the cells of the
 * cell point nearest x), then every cell that shares a point with those.
 *
 * Linear cells, and 3D cells (whose EvaluatePosition solves their own map), are taken as
 * FindCell gives them. Only the x and y of the points are used for a 2D cell: the dataset
 * lies in a plane z = const.
 *
 * Thread safety: Locate may be called from several threads at once, each with a Scratch of
 * its own (NewScratch).
 */
#ifndef vtkBezmeshCellLocation_h
#define vtkBezmeshCellLocation_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstddef>
#include <memory>
#include <vector>

class vtkCell;
class vtkDataSet;
class vtkGenericCell;
class vtkStaticCellLocator;
class vtkStaticPointLocator;

class vtkBezmeshCellLocation
{
public:
  // One thread's working memory; after Locate, the cell found and its weights.
  struct Scratch
  {
    Scratch();
    ~Scratch();
    vtkSmartPointer<vtkGenericCell> Cell;
    std::vector<double> Weights;
    std::vector<double> Derivatives;
    std::vector<double> Nodes;             // x, y of the cell's points
    std::vector<vtkIdType> Candidates;     // cells tried, seeds first
    std::vector<vtkIdType> SeedPoints;     // the points of a seed
  };

  /**
   * Builds the locators of `data` (a dataset with cells). The dataset is referenced, not
   * copied: do not modify it while this lives.
   */
  explicit vtkBezmeshCellLocation(vtkDataSet* data);
  ~vtkBezmeshCellLocation();

  std::unique_ptr<Scratch> NewScratch() const;

  /**
   * The id of a cell that contains x, -1 when none does. On success scratch.Cell is that
   * cell and scratch.Weights[i] the weight of its i-th point.
   */
  vtkIdType Locate(const double x[3], Scratch& scratch) const;

  // True when the dataset has a nonlinear 2D cell (located by its own map, see above).
  bool HasCurvedCells() const { return !this->CellsOfPointOffsets.empty(); }

private:
  // True when x lies in the nonlinear 2D cell scratch.Cell, Newton started from the guess
  // `pcoords`; the weights then in scratch.Weights.
  bool SolveInCell(const double x[3], double pcoords[3], Scratch& scratch) const;
  // True when x lies in the cell `cellId` (loaded into scratch.Cell), weights in scratch.
  bool Contains(vtkIdType cellId, const double x[3], Scratch& scratch) const;
  // Appends to scratch.Candidates the cells that share a point with its first `seeds`.
  void AddNeighbours(std::size_t seeds, Scratch& scratch) const;

  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  // The points that belong to a cell (a dataset may have others), their dataset ids, and
  // a locator over them: with curved cells only.
  vtkSmartPointer<vtkDataSet> UsedPoints;
  std::vector<vtkIdType> UsedPointIds;
  vtkSmartPointer<vtkStaticPointLocator> PointLocator;
  // The cells of each point (point p: CellsOfPoint[CellsOfPointOffsets[p], ...[p + 1])),
  // with curved cells only.
  std::vector<vtkIdType> CellsOfPointOffsets;
  std::vector<vtkIdType> CellsOfPoint;
  int MaxCellSize = 1;
};

#endif
