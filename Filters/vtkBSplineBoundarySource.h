// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBSplineBoundarySource
 * @brief   Boundary loops of quadratic B-splines, the input of the curved triangulator.
 *
 * No input. The output vtkPolyData holds each curve's de Boor polygon as a polyline (a
 * closed polyline, repeating its first point, for a closed curve), with cell data LoopId,
 * CurveId, Closed, EndKnot and point data Knot, from which every spline is rebuilt
 * exactly (vtkBezmeshConversion::BoundaryFromPolyData; the encoding is documented there):
 * point i of a curve carries knot u_i, a closed curve of n points has its last knot u_n in
 * EndKnot, an open curve of n points has its n - 1 knots on its first n - 1 points.
 *
 * Shapes (all counter-clockwise, built around the origin, then scaled by Scale, rotated
 * by Rotation degrees and moved to Center):
 * - Circle: Radius, NumberOfControlPoints (minimax construction, radial error
 *   R ((1 - c) / (1 + c))^2 with c = cos(pi / N), about R pi^4 / (16 N^4)).
 * - Ellipse: SemiAxes, NumberOfControlPoints.
 * - RedBloodCell: the Evans-Fung cross-section (R0 = 3.91, thickness T(r) =
 *   sqrt(1 - (r/R0)^2) (0.81 + 7.83 (r/R0)^2 - 4.39 (r/R0)^4), micrometres), fitted with
 *   NumberOfControlPoints (max error 6.1e-3 um for the default 24), its knots uniform
 *   in the outline's angle or, with EqualErrorKnots, of equal error.
 * - Rectangle: RectangleSize, PiecesPerSide (along x, along y): four open straight curves
 *   meeting at the corners.
 * - File: FileName, a boundary file (format: Data/Boundaries/README.md), any number of
 *   loops.
 * - FittedPoints: OutlinePoints, an ordered closed outline (x, y used), fitted with
 *   NumberOfControlPoints.
 * Copies: NumberOfCopies (columns, rows) copies of the shape's loops, copy (i, j) moved
 * by (i CopySpacing[0], j CopySpacing[1]) and copy k = j columns + i turned by
 * k CopyRotation degrees about Center. Loops are numbered copy by copy.
 *
 * Pieces: piece p of n gets loops [p L / n, (p + 1) L / n) of the L loops (whole loops,
 * balanced by count), keeping their global LoopId.
 *
 * Every boundary is validated (bezmesh::checkBoundary: closed chains, no self-intersection,
 * no two loops crossing or touching, no zero-length pieces or zero-area loops). Invalid
 * settings, an unreadable or malformed file, or a failed check give an error and an empty
 * output.
 */
#ifndef vtkBSplineBoundarySource_h
#define vtkBSplineBoundarySource_h

#include "BezmeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For OutlinePoints

class vtkPoints;

class BEZMESHFILTERS_EXPORT vtkBSplineBoundarySource : public vtkPolyDataAlgorithm
{
public:
  static vtkBSplineBoundarySource* New();
  vtkTypeMacro(vtkBSplineBoundarySource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShapeType
  {
    SHAPE_CIRCLE = 0,
    SHAPE_ELLIPSE = 1,
    SHAPE_RED_BLOOD_CELL = 2,
    SHAPE_RECTANGLE = 3,
    SHAPE_FILE = 4,
    SHAPE_FITTED_POINTS = 5
  };

  ///@{
  /**
   * The shape (default Circle).
   */
  vtkSetClampMacro(Shape, int, SHAPE_CIRCLE, SHAPE_FITTED_POINTS);
  vtkGetMacro(Shape, int);
  void SetShapeToCircle() { this->SetShape(SHAPE_CIRCLE); }
  void SetShapeToEllipse() { this->SetShape(SHAPE_ELLIPSE); }
  void SetShapeToRedBloodCell() { this->SetShape(SHAPE_RED_BLOOD_CELL); }
  void SetShapeToRectangle() { this->SetShape(SHAPE_RECTANGLE); }
  void SetShapeToFile() { this->SetShape(SHAPE_FILE); }
  void SetShapeToFittedPoints() { this->SetShape(SHAPE_FITTED_POINTS); }
  static const char* GetShapeName(int shape);
  ///@}

  ///@{
  /**
   * Placement of the shape: Center (default 0, 0), Rotation in degrees counter-clockwise
   * (default 0), Scale (default 1, must be > 0). The identity leaves File loops bit-exact.
   */
  vtkSetVector2Macro(Center, double);
  vtkGetVector2Macro(Center, double);
  vtkSetMacro(Rotation, double);
  vtkGetMacro(Rotation, double);
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Circle radius (default 1) and ellipse semi-axes along x and y before rotation
   * (default 2, 1).
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetVector2Macro(SemiAxes, double);
  vtkGetVector2Macro(SemiAxes, double);
  ///@}

  ///@{
  /**
   * De Boor points of Circle, Ellipse, RedBloodCell and FittedPoints (default 24, >= 3).
   */
  vtkSetClampMacro(NumberOfControlPoints, int, 3, 100000);
  vtkGetMacro(NumberOfControlPoints, int);
  ///@}

  ///@{
  /**
   * RedBloodCell: knots that give every piece of the fit about the same error
   * (bezmesh::RedBloodCellKnots::EqualError), so that fewer control points reach an
   * accuracy: within 1e-3 of the diameter with 18 instead of 22, within 1e-4 with 34
   * instead of 45. The fit takes 11 rounds instead of one. Default off: knots uniform in
   * the outline's angle.
   */
  vtkSetMacro(EqualErrorKnots, bool);
  vtkGetMacro(EqualErrorKnots, bool);
  vtkBooleanMacro(EqualErrorKnots, bool);
  ///@}

  ///@{
  /**
   * Rectangle width and height (default 4, 2), centred on the origin before placement,
   * and the pieces of each side along x and along y (default 4, 2; >= 1).
   */
  vtkSetVector2Macro(RectangleSize, double);
  vtkGetVector2Macro(RectangleSize, double);
  vtkSetVector2Macro(PiecesPerSide, int);
  vtkGetVector2Macro(PiecesPerSide, int);
  ///@}

  ///@{
  /**
   * Copies: columns and rows (default 1, 1; >= 1), spacing between neighbouring copies
   * along x and y (default 10, 10), rotation of copy k by k CopyRotation degrees about
   * Center (default 0).
   */
  vtkSetVector2Macro(NumberOfCopies, int);
  vtkGetVector2Macro(NumberOfCopies, int);
  vtkSetVector2Macro(CopySpacing, double);
  vtkGetVector2Macro(CopySpacing, double);
  vtkSetMacro(CopyRotation, double);
  vtkGetMacro(CopyRotation, double);
  ///@}

  ///@{
  /**
   * Boundary file for the File shape.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Ordered points of a closed outline for the FittedPoints shape (x and y are used; the
   * first point need not be repeated at the end). Not an input port: the source keeps a
   * reference, and changes to the points are noticed through their modification time.
   */
  void SetOutlinePoints(vtkPoints* points);
  vtkPoints* GetOutlinePoints();
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkBSplineBoundarySource();
  ~vtkBSplineBoundarySource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = SHAPE_CIRCLE;
  double Center[2] = { 0.0, 0.0 };
  double Rotation = 0.0;
  double Scale = 1.0;
  double Radius = 1.0;
  double SemiAxes[2] = { 2.0, 1.0 };
  int NumberOfControlPoints = 24;
  bool EqualErrorKnots = false;
  double RectangleSize[2] = { 4.0, 2.0 };
  int PiecesPerSide[2] = { 4, 2 };
  int NumberOfCopies[2] = { 1, 1 };
  double CopySpacing[2] = { 10.0, 10.0 };
  double CopyRotation = 0.0;
  char* FileName = nullptr;
  vtkSmartPointer<vtkPoints> OutlinePoints;

private:
  vtkBSplineBoundarySource(const vtkBSplineBoundarySource&) = delete;
  void operator=(const vtkBSplineBoundarySource&) = delete;
};

#endif
