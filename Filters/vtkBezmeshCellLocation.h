// SPDX-License-Identifier: BSD-3-Clause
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
 *   x(r, s) = sum_i N_i(r, s) x_i = x   (Newton's method),
 * the point is in the cell when they lie in the cell's parametric domain (within 1e-10),
 * and the weights are N_i(r, s): the isoparametric interpolation, which reproduces a
 * linear field exactly on curved cells and a quadratic one on straight-sided cells. Newton
 * starts from the cell's parametric centre (exact after one step on a straight-sided cell),
 * so that the weights depend on the cell and the point only.
 *
 * Candidates: a dataset of triangles and quadrilaterals (linear or not, at least one not)
 * is binned here by boxes that contain its cells, curved edges included (a quadratic cell
 * lies in the box of its Bezier control points, within the box of its nodes grown by 16
 * times the largest distance of a node from the map of its corners); the cells of x's bin
 * are tried in the order of their ids, the first that contains x taken. The cell found
 * last is tried first: a point inside it by more than 1e-2 in parametric coordinates is
 * given that cell, which is the one the search finds, with the same weights, so that the
 * result does not depend on the order of the calls. Any other dataset (linear cells only,
 * 3D cells) is located by vtkStaticCellLocator::FindCell, with VTK's weights. Only the x
 * and y of the points are used for a 2D cell: the dataset lies in a plane z = const.
 *
 * Thread safety: Locate may be called from several threads at once, each with a Scratch of
 * its own (NewScratch).
 */
#ifndef vtkBezmeshCellLocation_h
#define vtkBezmeshCellLocation_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstddef>
#include <memory>
#include <vector>

class vtkDataSet;
class vtkGenericCell;
class vtkStaticCellLocator;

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
    std::vector<double> Nodes; // x, y of the cell's points
    vtkIdType LastCell = -1;   // the cell found last (a 2D cell), tried first
    vtkIdType LoadedCell = -1; // the cell in Cell and Nodes, -1: unknown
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

private:
  // The cell `cellId` into scratch.Cell and its x, y into scratch.Nodes (once).
  void Load(vtkIdType cellId, Scratch& scratch) const;
  // Newton's method for the parametric coordinates of x in the cell scratch.Cell, from the
  // guess `pcoords`: true when it converges, the weights then in scratch.Weights.
  bool SolveInCell(const double x[3], double pcoords[3], Scratch& scratch) const;
  // x located in the 2D cell `cellId` (loaded into scratch, its weights in
  // scratch.Weights): how far inside the cell's parametric domain x lies, negative outside,
  // -1 when unknown. A nonlinear cell by its own map from its parametric centre, a linear
  // one by its EvaluatePosition.
  double Evaluate(vtkIdType cellId, const double x[3], Scratch& scratch) const;
  // Locate without the last cell.
  vtkIdType Search(const double x[3], Scratch& scratch) const;
  // The bin of a coordinate along axis 0 (x) or 1 (y), clamped to the grid.
  int BinOf(double coordinate, int axis) const;

  vtkSmartPointer<vtkDataSet> Data;
  int MaxCellSize = 1;
  // Other datasets: VTK's locator.
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  // Triangles and quadrilaterals, some nonlinear: each cell's box (xmin, xmax, ymin, ymax),
  // the bins' grid over Bounds, and the cells of each bin (bin b:
  // BinCells[BinOffsets[b], BinOffsets[b + 1]), in the order of their ids).
  std::vector<double> Boxes;
  double Bounds[4] = { 0.0, 0.0, 0.0, 0.0 };
  int Bins[2] = { 1, 1 };
  std::vector<vtkIdType> BinOffsets;
  std::vector<vtkIdType> BinCells;
};

#endif
