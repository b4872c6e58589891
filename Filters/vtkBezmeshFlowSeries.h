// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshFlowSeries
 * @brief   A flow given as a time series of datasets (a solver's output), linear in time
 *          between its steps.
 *
 * Private to the module (it speaks the kernel's types). Each step is a dataset with a point
 * vector array, sampled as vtkBezmeshDataSetField samples it (in the cell that holds the
 * point, with the cell's own shape functions: quadratic cells quadratically). With steps
 * u_0, ..., u_n at times t_0 < ... < t_n, for t in [t_k, t_k+1]
 *   u(x, t) = (1 - s) u_k(x) + s u_k+1(x),   s = (t - t_k) / (t_k+1 - t_k),
 * which is u_k itself at t = t_k and reproduces a field linear in time exactly.
 *
 * Time range: outside [t_0, t_n] the field is OutOfDomain: a series is refused, not clamped
 * or extrapolated, past its ends (a solver's flow is not known there). CheckTimes() says
 * beforehand whether a run over [begin, end] stays inside, with a message when it does
 * not. A series of one step is a steady field, defined at every time.
 *
 * Sources:
 * - FromFile(name, patternTimes, array):
 *   - a .pvd collection (what ParaView and bezmesh write): its DataSet entries, the time of
 *     each its `timestep` attribute, its `file` relative to the .pvd's folder; entries in
 *     any order. Two entries at one time (several parts of a partitioned step) are refused.
 *   - a file pattern with one integer conversion, printf-style ("flow_%04d.vtu",
 *     "flow_%d.vtu"): the files numbered 0, 1, 2, ... (or 1, 2, ... when there is no file
 *     0) up to the first missing number. Times: patternTimes = {t0, dt} gives step k the
 *     time t0 + k dt; when patternTimes is empty, each file's field data array TimeValue
 *     (what VTK's XML writers and ParaView store for a dataset at a time), as ParaView's
 *     file series reader takes it.
 *   - any other name: one dataset, a steady field.
 *   Files: VTK XML datasets (.vtu, .vti, .vtp, .vts, .vtr) and legacy .vtk. Every step is
 *   read, checked (cells, the vector array, finite vectors) and kept in memory when the
 *   series is made, so that a run fails before it starts rather than midway.
 * - FromDataSets(steps, times, array): datasets in memory, e.g. the time steps a filter
 *   gathered from its pipeline (vtkBezmeshTemporalFlowInput).
 *
 * Thread safety: immutable once made; sample and sampleBatch may be called from several
 * threads at once.
 */
#ifndef vtkBezmeshFlowSeries_h
#define vtkBezmeshFlowSeries_h

#include "Simulation/VelocityField.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

class vtkDataSet;
class vtkBezmeshDataSetField;

class vtkBezmeshFlowSeries : public bezmesh::VelocityField
{
public:
  /**
   * The series of `steps` at `times` (finite, strictly increasing, as many as steps, at
   * least one), each sampled in its point array `arrayName` (the active vectors when
   * empty). The datasets are referenced, not copied. Returns nullptr with a message in
   * `error` that names the offending step when a step is refused (see
   * vtkBezmeshDataSetField::Create) or the times are not as said.
   */
  static std::unique_ptr<vtkBezmeshFlowSeries> FromDataSets(const std::vector<vtkDataSet*>& steps,
    const std::vector<double>& times, const std::string& arrayName, std::string& error);

  /**
   * The series a file names (see the class comment): a .pvd, a pattern, or one dataset.
   * patternTimes: empty, or {t0, dt} with dt > 0 for a pattern (refused for the others).
   * Returns nullptr with a one-line message in `error` (a missing or unreadable file, a
   * pattern that matches no file, a step without TimeValue, a step refused as in
   * FromDataSets, ...).
   */
  static std::unique_ptr<vtkBezmeshFlowSeries> FromFile(const std::string& fileName,
    const std::vector<double>& patternTimes, const std::string& arrayName, std::string& error);

  ~vtkBezmeshFlowSeries() override;

  std::size_t GetNumberOfSteps() const { return this->Times.size(); }
  double GetTime(std::size_t step) const { return this->Times[step]; }

  /**
   * Empty when the series defines the flow over [begin, end] (always, for a steady series);
   * else a one-line message that gives both ranges.
   */
  std::string CheckTimes(double begin, double end) const;

  bezmesh::Point2 velocity(const bezmesh::Point2& x, double t) const override;

  /**
   * OutOfDomain for t outside [t_0, t_n] or x outside a step's dataset (NonFinite for a
   * time that is not finite).
   */
  bezmesh::FieldSample sample(const bezmesh::Point2& x, double t) const override;

  /**
   * The samples sample() gives, bit for bit, each step sampled as one batch.
   */
  void sampleBatch(
    const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const override;

  // True for a series of one step.
  bool isSteady() const override { return this->Times.size() == 1; }

  // True: see the class comment.
  bool isThreadSafe() const override { return true; }

private:
  vtkBezmeshFlowSeries();
  // FromDataSets, step k named labels[k] in messages.
  static std::unique_ptr<vtkBezmeshFlowSeries> Make(const std::vector<vtkDataSet*>& steps,
    const std::vector<double>& times, const std::vector<std::string>& labels,
    const std::string& arrayName, std::string& error);
  // The step k and weight s of time t in [t_0, t_n]: u = (1 - s) u_k + s u_k+1.
  void Interval(double t, std::size_t& k, double& s) const;

  std::vector<double> Times;
  std::vector<std::unique_ptr<vtkBezmeshDataSetField>> Steps;
};

#endif
