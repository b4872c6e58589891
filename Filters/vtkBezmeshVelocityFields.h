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
 *   cell that contains the point (vtkStaticCellLocator, the cell's interpolation weights);
 *   steady; a point in no cell is OutOfDomain ("the field does not cover it").
 * - vtkBezmeshTimeInterpolatedField: two steady fields at times t0 < t1, linear in time in
 *   between, OutOfDomain for t outside [t0, t1]: the building block of a temporal input.
 *
 * Thread safety: the formula field may be sampled from several threads at once (each call
 * takes an evaluator of its own from the field's pool). The others may not (the cached cell
 * is mutable state); use one field per thread.
 */
#ifndef vtkBezmeshVelocityFields_h
#define vtkBezmeshVelocityFields_h

#include "Simulation/VelocityField.h"

#include "vtkSmartPointer.h"

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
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
  // An idle evaluator from the pool, or a new one.
  std::unique_ptr<Evaluator> Take() const;
  // Back into the pool.
  void Give(std::unique_ptr<Evaluator> evaluator) const;
  // The samples at x[i], t (i < n), by an evaluator taken for the call.
  void Evaluate(const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const;

  std::string UFormula;
  std::string VFormula;
  bool Compiled = false;
  bool Steady = false;
  mutable std::mutex PoolMutex;
  mutable std::vector<std::unique_ptr<Evaluator>> Idle;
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
