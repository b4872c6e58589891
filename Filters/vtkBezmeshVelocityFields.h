// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkBezmeshVelocityFields.h
 * @brief   The kernel's bezmesh::VelocityField implemented with VTK.
 *
 * Private to the module (it speaks the kernel's types). Three fields:
 * - vtkBezmeshFormulaField: u(x, y, t), v(x, y, t) given as expressions and parsed as
 *   ParaView's Calculator does (vtkExprTkFunctionParser: "sin(x)*y", "-y", "x^2 + t", ...).
 *   Variables: x, y, t. The formulas are checked by that parser, then compiled once per
 *   thread with the ExprTk VTK bundles (the same expression trees as the parser's, so the
 *   same values bit for bit) and evaluated over whole batches; formulas that need the
 *   parser's own additions (vectors: iHat, mag, cross, norm, dot, ...), or a VTK that does
 *   not install ExprTk's header, are evaluated by parsers, one pair per thread.
 * - vtkBezmeshDataSetField: the point vector array of any vtkDataSet, interpolated in the
 *   cell that contains the point with that cell's own shape functions
 *   (vtkBezmeshCellLocation: exact isoparametric weights on curved quadratic cells too);
 *   steady; a point in no cell is OutOfDomain ("the field does not cover it").
 * A time series of datasets is vtkBezmeshFlowSeries.
 *
 * Thread safety: both fields may be sampled from several threads at once: each call takes
 * the scratch state it needs (an evaluator, a cell) from the field's vtkBezmeshPool.
 */
#ifndef vtkBezmeshVelocityFields_h
#define vtkBezmeshVelocityFields_h

#include "Simulation/VelocityField.h"
#include "vtkBezmeshCellLocation.h"
#include "vtkBezmeshPool.h"

#include "vtkSmartPointer.h"

#include <cstddef>
#include <memory>
#include <string>

class vtkDataArray;
class vtkDataSet;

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
   * NaN in a component whose formula gives NaN or inf (e.g. "1/x" at x = 0): sample()
   * reports NonFinite there.
   */
  bezmesh::Point2 velocity(const bezmesh::Point2& x, double t) const override;

  /**
   * The samples sample() gives, bit for bit, from one evaluator for the whole batch.
   */
  void sampleBatch(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const override;

  /**
   * True when neither formula uses t.
   */
  bool isSteady() const override { return this->Steady; }

  /**
   * True: every call evaluates with an evaluator that no other thread holds meanwhile.
   */
  bool isThreadSafe() const override { return true; }

  /**
   * True when the formulas are compiled with ExprTk, false when parsers evaluate them (see
   * the file comment).
   */
  bool IsCompiled() const { return this->Compiled; }

  /**
   * One thread's means of evaluating both formulas (defined in the .cxx).
   */
  class Evaluator;

private:
  vtkBezmeshFormulaField();
  // The samples at x[i], t (i < n), by an evaluator taken for the call.
  void Evaluate(const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const;

  bool Compiled = false;
  bool Steady = false;
  // Evaluators, made as Create() made the first.
  std::unique_ptr<vtkBezmeshPool<Evaluator>> Evaluators;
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

  /**
   * The samples sample() gives, bit for bit, with one scratch for the whole batch.
   */
  void sampleBatch(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const override;

  bool isSteady() const override { return true; }

  /**
   * True: every call locates its points with a scratch that no other thread holds meanwhile.
   */
  bool isThreadSafe() const override { return true; }

private:
  vtkBezmeshDataSetField() = default;
  // The sample at x, located with `scratch`.
  bezmesh::FieldSample SampleWith(
    const bezmesh::Point2& x, vtkBezmeshCellLocation::Scratch& scratch) const;

  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkDataArray> Vectors;
  std::unique_ptr<vtkBezmeshCellLocation> Location;
  std::unique_ptr<vtkBezmeshPool<vtkBezmeshCellLocation::Scratch>> Scratches;
  double Z = 0.0;
};

#endif
