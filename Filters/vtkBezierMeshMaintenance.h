// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezierMeshMaintenance
 * @brief   Repairs a Bezmesh mesh that a flow has spoiled: flips, smoothing, refinement,
 *          optionally coarsening (paper sections 5.2, 6, 7).
 *
 * Input: a Bezmesh mesh (vtkUnstructuredGrid of VTK_QUADRATIC_TRIANGLE cells with the
 * arrays of vtkBezmeshArrays.h). Output: the maintained mesh (bezmesh::maintainMesh, or
 * bezmesh::coarsenMesh when Coarsen is on): the logical mesh Delaunay again by certified
 * curved flips, badly curved edges smoothed, every logical angle >= MinimumAngle (away from
 * small input angles) by circumcentre insertion and boundary knot insertion; every element
 * stays certified valid. The input's Time and Step field data are passed on; the counts of
 * the maintenance are added as field data (Flips, RefusedFlips, Smoothings, Circumcentres,
 * BoundarySplits, RefusedInsertions, SkippedInputAngle, Deletions, BoundaryDeletions,
 * FieldNodesInterpolated, MaintenanceStatus; see vtkBezmeshArrays.h). The input's
 * BoundaryRefitResidual array (see BoundaryTolerance) is not passed on.
 *
 * Point fields: every vtkDoubleArray of the input's point data that is not a Bezmesh array
 * is carried through the operations (values at the vertices and mid-edge nodes, the
 * quadratic interpolant in the curved elements at new nodes). Other point and cell arrays
 * are dropped (the cells change).
 *
 * A budget that ends the maintenance early gives the (valid) mesh with a warning; settings
 * out of range, an input that is not a Bezmesh mesh and an input with a cell that is not
 * certified valid (inverted, certified invalid or undecided; the message names the first
 * such cell by its id) give vtkErrorMacro and an empty output.
 */
#ifndef vtkBezierMeshMaintenance_h
#define vtkBezierMeshMaintenance_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class BEZMESHFILTERS_EXPORT vtkBezierMeshMaintenance : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBezierMeshMaintenance* New();
  vtkTypeMacro(vtkBezierMeshMaintenance, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Smallest logical angle wanted, in radians (default 0.45, the paper's 25.8 degrees; in
   * (0, 0.6]). Triangles with a smaller angle get their circumcentre inserted.
   */
  vtkSetMacro(MinimumAngle, double);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Longest logical edge allowed (default 0: no size bound; >= 0).
   */
  vtkSetMacro(MaximumSize, double);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /**
   * The boundary tolerance, relative to each boundary curve's size (default 1e-6; >= 0):
   * coarsening changes the boundary by at most that much (0: it keeps every boundary
   * vertex). The splits that keep a moving boundary within it need the advection's refit
   * residuals: the input's BoundaryRefitResidual array (vtkBezierFlowAdvector writes it);
   * pieces whose residual per distance travelled exceeds the tolerance are split, and
   * coarsening keeps the knots of pieces near it. Without the array, no tracking splits.
   */
  vtkSetClampMacro(BoundaryTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BoundaryTolerance, double);
  ///@}

  ///@{
  /**
   * Largest angle between a boundary piece's chord and its end tangents, radians (default
   * 0.25; in (0, pi/4]); a piece that turns more is split by knot insertion.
   */
  vtkSetMacro(MaximumBoundaryTurn, double);
  vtkGetMacro(MaximumBoundaryTurn, double);
  ///@}

  ///@{
  /**
   * The three passes of the maintenance (each on by default): Lawson flips of the logical
   * mesh (curved, certified), control-point smoothing where det J / (2 A) strays, and
   * refinement (circumcentres, boundary splits).
   */
  vtkSetMacro(Flip, bool);
  vtkGetMacro(Flip, bool);
  vtkBooleanMacro(Flip, bool);
  vtkSetMacro(Smooth, bool);
  vtkGetMacro(Smooth, bool);
  vtkBooleanMacro(Smooth, bool);
  vtkSetMacro(Refine, bool);
  vtkGetMacro(Refine, bool);
  vtkBooleanMacro(Refine, bool);
  ///@}

  ///@{
  /**
   * Smoothing: curvature deviation max |det J / (2 A) - 1| above which a triangle's edges
   * are smoothed (default 0.5; > 0); whether a valid star is improved further (default on);
   * objective evaluations per NLopt run (default 400; >= 1); convergence tolerance relative
   * to the star's size (default 1e-9; > 0); step halvings when a candidate fails (default
   * 30; >= 0).
   */
  vtkSetMacro(SmoothingThreshold, double);
  vtkGetMacro(SmoothingThreshold, double);
  vtkSetMacro(SmoothingImprove, bool);
  vtkGetMacro(SmoothingImprove, bool);
  vtkBooleanMacro(SmoothingImprove, bool);
  vtkSetMacro(SmoothingMaximumEvaluations, int);
  vtkGetMacro(SmoothingMaximumEvaluations, int);
  vtkSetMacro(SmoothingTolerance, double);
  vtkGetMacro(SmoothingTolerance, double);
  vtkSetMacro(SmoothingMaximumBacktracks, int);
  vtkGetMacro(SmoothingMaximumBacktracks, int);
  ///@}

  ///@{
  /**
   * Sub-triangles a validity certificate may examine during smoothing (default 1000; >= 1).
   */
  vtkSetMacro(SubdivisionBudget, int);
  vtkGetMacro(SubdivisionBudget, int);
  ///@}

  ///@{
  /**
   * Budgets of one maintenance: flips (default 1000000) and inserted vertices (default
   * 100000); >= 0. Reaching one ends the maintenance with a valid mesh and a warning.
   */
  vtkSetMacro(MaximumFlips, vtkIdType);
  vtkGetMacro(MaximumFlips, vtkIdType);
  vtkSetMacro(MaximumInsertions, vtkIdType);
  vtkGetMacro(MaximumInsertions, vtkIdType);
  ///@}

  ///@{
  /**
   * Coarsening (function-based: the vertices whose balls of radius CoarseningScale f(p) / 2
   * do not meet are kept, the others deleted; Douglas-Peucker on the boundary): the ball
   * scale beta (default 1; > 0), the grading g of the default spacing f(p) = max(mean edge
   * length at p, g * distance to the nearest boundary vertex) (default 0.5; >= 0) and the
   * most deletions attempted (default 1000000; >= 0). With a MaximumSize h, f is at most
   * h / 2, so that coarsening does not delete vertices the refinement would put back.
   */
  vtkSetMacro(CoarseningScale, double);
  vtkGetMacro(CoarseningScale, double);
  vtkSetMacro(CoarseningGrading, double);
  vtkGetMacro(CoarseningGrading, double);
  vtkSetMacro(MaximumDeletions, int);
  vtkGetMacro(MaximumDeletions, int);
  ///@}

  ///@{
  /**
   * Coarsen first (function-based coarsening, then the maintenance). Default off.
   */
  vtkSetMacro(Coarsen, bool);
  vtkGetMacro(Coarsen, bool);
  vtkBooleanMacro(Coarsen, bool);
  ///@}

  /**
   * Of the last run: the smallest logical angle of the output (radians), and whether a
   * budget ended the maintenance early.
   */
  vtkGetMacro(AchievedMinimumAngle, double);
  vtkGetMacro(BudgetExhausted, bool);

protected:
  vtkBezierMeshMaintenance();
  ~vtkBezierMeshMaintenance() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Maintenance properties (defaults: bezmesh::MaintenanceSettings).
  double MinimumAngle = 0.45;
  double MaximumSize = 0.0;
  double BoundaryTolerance = 1e-6;
  double MaximumBoundaryTurn = 0.25;
  bool Flip = true;
  bool Smooth = true;
  bool Refine = true;
  double SmoothingThreshold = 0.5;
  bool SmoothingImprove = true;
  int SmoothingMaximumEvaluations = 400;
  double SmoothingTolerance = 1e-9;
  int SmoothingMaximumBacktracks = 30;
  int SubdivisionBudget = 1000;
  vtkIdType MaximumFlips = 1000000;
  vtkIdType MaximumInsertions = 100000;
  double CoarseningScale = 1.0;
  double CoarseningGrading = 0.5;
  int MaximumDeletions = 1000000;
  bool Coarsen = false;

  double AchievedMinimumAngle = 0.0;
  bool BudgetExhausted = false;

private:
  vtkBezierMeshMaintenance(const vtkBezierMeshMaintenance&) = delete;
  void operator=(const vtkBezierMeshMaintenance&) = delete;
};

#endif
