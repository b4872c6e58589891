/**
 * @file    vtkBezmeshVelocityFields.h
 * @brief   The kernel's bezmesh::VelocityField implemented with VTK.
 *
 * Private to the module (it speaks the kernel's types). Three fields:
 * - vtkBezmeshFormulaField: u(x, y, t), v(x, y, t) given as expressions and parsed as
 *   ParaView's Calculator does (vtkExprTkFunctionParser: "sin(x)*y", "-y", "x^2 + t", ...).
 *   Variables: x, y, t.
 * - vtkBezmeshDataSetField: the point vector array of any vtkDataSet, interpolated in the
 *   cell that contains the point (vtkStaticCellLocator, the cell's interpolation weights);
 *   steady; a point in no cell is OutOfDomain ("the field does not cover it").
 * - vtkBezmeshTimeInterpolatedField: two steady fields at times t0 < t1, linear in time in
 *   between, OutOfDomain for t outside [t0, t1]: the building block of a temporal input.
 *
 * Thread safety: none of them may be sampled from several threads at once (the parsers and
 * the cached cell are mutable state); use one field per thread.
 */
#ifndef vtkBezmeshVelocityFields_h
#define vtkBezmeshVelocityFields_h

#include "Simulation/VelocityField.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkExprTkFunctionParser;
class vtkGenericCell;
class vtkStaticCellLocator;

class vtkBezmeshFormulaField : public bezmesh::VelocityField
{
public:
  /**
   * The field (u, v) = (uFormula, vFormula) in x, y, t. Returns nullptr with the parser's
   * message in `error` when a formula does not parse or does not give a scalar.
   */
  static std::unique_ptr<vtkBezmeshFormulaField> Create(
    const std::string& uFormula, const std::string& vFormula, std::string& error);

  ~vtkBezmeshFormulaField() override;

  /**
   * NaN or inf where the formulas give them (e.g. "1/x" at x = 0): sample() reports
   * NonFinite there.
   */
  bezmesh::Point2 velocity(const bezmesh::Point2& x, double t) const override;

  /**
   * True when neither formula uses t.
   */
  bool isSteady() const override { return this->Steady; }

private:
  vtkBezmeshFormulaField() = default;
  vtkSmartPointer<vtkExprTkFunctionParser> U;
  vtkSmartPointer<vtkExprTkFunctionParser> V;
  bool Steady = false;
};

class vtkBezmeshDataSetField : public bezmesh::VelocityField
{
public:
  /**
   * The point vector array `arrayName` of `data` (the active point vectors when the name is
   * empty), 2 or 3 components (the third is ignored). The dataset is sampled on the plane
   * z = (zmin + zmax) / 2 of its bounds (a 2D dataset lies in a plane z = const). The
   * dataset is referenced, not copied: do not modify it while the field lives. Returns
   * nullptr with a message in `error` when there is no such array, it is not a vector
   * array, the dataset has no cells, or a point's vector has a NaN or infinite x or y
   * component (the message names the first such point by its id).
   */
  static std::unique_ptr<vtkBezmeshDataSetField> Create(
    vtkDataSet* data, const std::string& arrayName, std::string& error);

  ~vtkBezmeshDataSetField() override;

  bezmesh::Point2 velocity(const bezmesh::Point2& x, double t) const override;

  /**
   * OutOfDomain when x lies in no cell of the dataset.
   */
  bezmesh::FieldSample sample(const bezmesh::Point2& x, double t) const override;

  bool isSteady() const override { return true; }

private:
  vtkBezmeshDataSetField() = default;
  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkDataArray> Vectors;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkSmartPointer<vtkGenericCell> Cell; // cached, hence not thread safe
  mutable std::vector<double> Weights;
  double Z = 0.0;
};

class vtkBezmeshTimeInterpolatedField : public bezmesh::VelocityField
{
public:
  /**
   * u(x, t) = (1 - s) u0(x) + s u1(x), s = (t - t0) / (t1 - t0), for t in [t0, t1]
   * (OutOfDomain outside). A point outside the domain of either field is OutOfDomain.
   * Returns nullptr with a message in `error` unless t0 < t1, both finite, and both fields
   * are given and steady.
   */
  static std::unique_ptr<vtkBezmeshTimeInterpolatedField> Create(
    std::unique_ptr<bezmesh::VelocityField> at0, double t0,
    std::unique_ptr<bezmesh::VelocityField> at1, double t1, std::string& error);

  bezmesh::Point2 velocity(const bezmesh::Point2& x, double t) const override;
  bezmesh::FieldSample sample(const bezmesh::Point2& x, double t) const override;
  bool isSteady() const override { return false; }

private:
  vtkBezmeshTimeInterpolatedField() = default;
  std::unique_ptr<bezmesh::VelocityField> At0;
  std::unique_ptr<bezmesh::VelocityField> At1;
  double T0 = 0.0;
  double T1 = 1.0;
};

#endif
