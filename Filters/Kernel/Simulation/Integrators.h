// SPDX-License-Identifier: BSD-3-Clause
// Time integrators that advance points in a VelocityField from t to t + dt.
//
// - rk4Step: one step of the classical fourth-order Runge-Kutta method (the paper's
//   integrator), for a point or a batch of points.
// - integrateAdaptive: Dormand-Prince 5(4) with error control (FSAL, local extrapolation:
//   the fifth-order solution is kept), per point, landing exactly on t + dt.
//
// Errors. Malformed input (dt <= 0 or non-finite, non-finite t, a NaN point, bad
// tolerances) throws InputError. A failure of the field (a NaN or infinite velocity, a point
// outside the field's domain) or of the algorithm (the step budget runs out, the step size
// underflows) is returned in `status` (with `fieldStatus` telling which field failure, if
// any), and the positions are the input ones: nothing moves when something failed, so the
// caller keeps its last valid state.
#ifndef bezmesh_Integrators_h
#define bezmesh_Integrators_h

#include "Simulation/VelocityField.h"

#include <cstddef>

namespace bezmesh
{

struct PointAdvance
{
  Point2 position = Point2::Zero();           // at t + dt, or the start point on failure
  Status status;
  SampleStatus fieldStatus = SampleStatus::Ok; // the field failure behind `status`, if any
  int acceptedSteps = 0;                        // adaptive only (rk4Step: 1)
  int rejectedSteps = 0;                        // adaptive only
};

struct BatchAdvance
{
  PointList positions;                          // at t + dt, or the input on failure
  Status status;
  SampleStatus fieldStatus = SampleStatus::Ok;
  std::size_t failedIndex = 0;                  // first point that failed (when !status.isOk())
  int acceptedSteps = 0;                        // summed over the points
  int rejectedSteps = 0;
};

// One classical RK4 step from (x, t) to t + dt: k1 = u(x, t), k2 = u(x + dt/2 k1, t + dt/2),
// k3 = u(x + dt/2 k2, t + dt/2), k4 = u(x + dt k3, t + dt), x' = x + dt/6 (k1 + 2k2 + 2k3 + k4).
// A failed stage sample fails the step. Global error O(dt^4).
PointAdvance rk4Step(const VelocityField& field, const Point2& x, double t, double dt);
// A batch is stepped stage by stage, each stage sampled by VelocityField::sampleBatch over
// up to 256 points at a time; every point takes the steps it takes alone, bit for bit, and
// the batch fails at the first point that fails alone, with its message.
BatchAdvance rk4Step(const VelocityField& field, const PointList& x, double t, double dt);
// The same, the positions written into the memory of `storage` (its contents are
// overwritten): a caller that advects a batch every step passes its last positions back.
BatchAdvance rk4Step(
  const VelocityField& field, const PointList& x, double t, double dt, PointList storage);

struct AdaptiveOptions
{
  // Error per step: max over components of |e_i| / (absoluteTolerance + relativeTolerance
  // max(|y_i|, |y'_i|)) must be <= 1, e being the difference of the embedded 5th and 4th
  // order solutions.
  double absoluteTolerance = 1e-8;
  double relativeTolerance = 1e-8;
  // First trial step; 0: dt (the controller shrinks it as needed).
  double initialStep = 0.0;
  // Attempted steps (accepted + rejected) allowed per point over [t, t + dt].
  int maxSteps = 10000;
  // Step-size controller h' = h min(maxFactor, max(minFactor, safety err^(-1/5))).
  double safety = 0.9;
  double minFactor = 0.2;
  double maxFactor = 5.0;
};

// Dormand-Prince 5(4) from (x, t) to t + dt. A stage that samples outside the field's domain
// or a non-finite velocity (a trial step overshooting) rejects the step and halves h; a
// failure of the sample at an accepted point fails the integration with that field status.
// Budget exhausted: StatusCode::BudgetExhausted; step underflow: StatusCode::NotConverged.
PointAdvance integrateAdaptive(const VelocityField& field, const Point2& x, double t, double dt,
  const AdaptiveOptions& options = AdaptiveOptions());
// Each point independently (its own steps); fails at the first point that fails.
BatchAdvance integrateAdaptive(const VelocityField& field, const PointList& x, double t,
  double dt, const AdaptiveOptions& options = AdaptiveOptions());
// The same in the memory of `storage`, as rk4Step's.
BatchAdvance integrateAdaptive(const VelocityField& field, const PointList& x, double t,
  double dt, const AdaptiveOptions& options, PointList storage);

} // namespace bezmesh

#endif
