// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Integrators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace bezmesh
{

namespace
{

void requireTimeStep(double t, double dt, const char* where)
{
  if (!std::isfinite(t))
  {
    throw InputError(std::string(where) + ": the time t is NaN or infinite");
  }
  if (!std::isfinite(dt) || !(dt > 0.0))
  {
    throw InputError(std::string(where) + ": the time step dt must be positive and finite");
  }
}

void requireOptions(const AdaptiveOptions& o)
{
  const char* where = "integrateAdaptive";
  auto fail = [where](const char* what) { throw InputError(std::string(where) + ": " + what); };
  if (!std::isfinite(o.absoluteTolerance) || !(o.absoluteTolerance > 0.0))
  {
    fail("absoluteTolerance must be positive and finite");
  }
  if (!std::isfinite(o.relativeTolerance) || o.relativeTolerance < 0.0)
  {
    fail("relativeTolerance must be non-negative and finite");
  }
  if (!std::isfinite(o.initialStep) || o.initialStep < 0.0)
  {
    fail("initialStep must be non-negative and finite (0: automatic)");
  }
  if (o.maxSteps < 1)
  {
    fail("maxSteps must be at least 1");
  }
  if (!(o.safety > 0.0 && o.safety <= 1.0) || !(o.minFactor > 0.0 && o.minFactor <= 1.0) ||
    !(o.maxFactor >= 1.0 && std::isfinite(o.maxFactor)))
  {
    fail("the step controller needs 0 < safety <= 1, 0 < minFactor <= 1 <= maxFactor");
  }
}

PointAdvance fieldFailure(
  const Point2& start, const FieldSample& s, const Point2& at, double t, const char* where)
{
  PointAdvance r;
  r.position = start;
  r.fieldStatus = s.status;
  r.status = sampleError(s, at, t, where);
  return r;
}

// Points an RK4 call samples at once: each stage of a batch is one sampleBatch call over
// this many points, whose scratch (the stage positions and the four samples) stays on the
// stack and in the first-level cache.
constexpr std::size_t rk4Chunk = 256;

// Scratch for rk4Points over up to `capacity` points.
struct Rk4Scratch
{
  Point2* at;        // the stage positions
  FieldSample* s[4]; // the stages' samples
};

template <std::size_t Capacity>
struct Rk4Storage
{
  Point2 at[Capacity];
  FieldSample s[4][Capacity];
  Rk4Scratch scratch() { return { this->at, { this->s[0], this->s[1], this->s[2], this->s[3] } }; }
};

// Classical RK4 of p[0, n) into out[0, n), stage by stage, each stage one sampleBatch call
// (the points and the step are already checked). Each point takes the very steps it would
// alone. Returns how many points come before the first that fails (n when none does), that
// point's failure in `failure`: the failure it would meet alone, at its first failing stage
// or, when finite velocities overflow its position, at the end. Points after it are not
// sampled further, and out[i] is meaningful only below the returned count.
std::size_t rk4Points(const VelocityField& field, const Point2* p, std::size_t n, double t,
  double dt, Point2* out, const Rk4Scratch& scratch, PointAdvance& failure)
{
  const char* where = "rk4Step";
  const double half = 0.5 * dt;
  std::size_t live = n;
  FieldSample* const s1 = scratch.s[0];
  FieldSample* const s2 = scratch.s[1];
  FieldSample* const s3 = scratch.s[2];
  FieldSample* const s4 = scratch.s[3];
  // Samples the live points at `at` and time `time` into s, and ends the live range at the
  // first that fails.
  auto stage = [&](const Point2* at, double time, FieldSample* s)
  {
    field.sampleBatch(at, live, time, s);
    for (std::size_t i = 0; i < live; ++i)
    {
      if (s[i].status != SampleStatus::Ok)
      {
        failure = fieldFailure(p[i], s[i], at[i], time, where);
        live = i;
        break;
      }
    }
  };
  stage(p, t, s1);
  for (std::size_t i = 0; i < live; ++i)
  {
    scratch.at[i] = p[i] + half * s1[i].velocity;
  }
  stage(scratch.at, t + half, s2);
  for (std::size_t i = 0; i < live; ++i)
  {
    scratch.at[i] = p[i] + half * s2[i].velocity;
  }
  stage(scratch.at, t + half, s3);
  for (std::size_t i = 0; i < live; ++i)
  {
    scratch.at[i] = p[i] + dt * s3[i].velocity;
  }
  stage(scratch.at, t + dt, s4);
  for (std::size_t i = 0; i < live; ++i)
  {
    out[i] = p[i] +
      (dt / 6.0) * (s1[i].velocity + 2.0 * s2[i].velocity + 2.0 * s3[i].velocity + s4[i].velocity);
    if (!isFinite(out[i]))
    {
      // Finite velocities can still overflow the position.
      FieldSample overflow;
      overflow.status = SampleStatus::NonFinite;
      failure = fieldFailure(p[i], overflow, p[i], t, where);
      live = i;
      break;
    }
  }
  return live;
}

// Dormand-Prince 5(4) tableau (Hairer, Norsett, Wanner, Solving ODEs I, table 5.2).
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                 a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                 b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
// Fifth minus fourth order weights.
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                 e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;

PointAdvance adaptiveChecked(
  const VelocityField& field, const Point2& x, double t, double dt, const AdaptiveOptions& o)
{
  const char* where = "integrateAdaptive";
  const double tEnd = t + dt;
  FieldSample k1 = field.sample(x, t);
  if (k1.status != SampleStatus::Ok)
  {
    return fieldFailure(x, k1, x, t, where);
  }
  // Smallest step that still advances time measurably.
  const double minStep =
    16.0 * std::numeric_limits<double>::epsilon() * std::max({ std::abs(t), std::abs(tEnd), dt });
  Point2 y = x;
  double tc = t;
  double h = o.initialStep > 0.0 ? std::min(o.initialStep, dt) : dt;
  int attempts = 0;
  bool lastRejected = false;
  PointAdvance r;
  FieldSample lastFailure;
  while (tc < tEnd)
  {
    if (attempts >= o.maxSteps)
    {
      PointAdvance fail;
      fail.position = x;
      fail.acceptedSteps = r.acceptedSteps;
      fail.rejectedSteps = r.rejectedSteps;
      fail.status = Status::error(StatusCode::BudgetExhausted,
        std::string(where) + ": the step budget (" + std::to_string(o.maxSteps) +
          " steps) ran out at t = " + std::to_string(tc) + " before t + dt = " +
          std::to_string(tEnd));
      return fail;
    }
    if (h < minStep)
    {
      if (lastFailure.status != SampleStatus::Ok)
      {
        // The step shrank to nothing because the field kept failing just ahead.
        PointAdvance fail = fieldFailure(x, lastFailure, y, tc, where);
        fail.acceptedSteps = r.acceptedSteps;
        fail.rejectedSteps = r.rejectedSteps;
        return fail;
      }
      PointAdvance fail;
      fail.position = x;
      fail.status = Status::error(StatusCode::NotConverged,
        std::string(where) + ": the step size underflowed at t = " + std::to_string(tc));
      return fail;
    }
    bool last = false;
    if (tc + h >= tEnd)
    {
      h = tEnd - tc;
      last = true;
    }
    ++attempts;

    bool stageFailed = false;
    auto stage = [&](const Point2& at, double time) {
      FieldSample s = field.sample(at, time);
      if (s.status != SampleStatus::Ok)
      {
        stageFailed = true;
        lastFailure = s;
      }
      return s.velocity;
    };
    const Point2& v1 = k1.velocity;
    Point2 v2, v3, v4, v5, v6;
    v2 = stage(y + h * a21 * v1, tc + c2 * h);
    if (!stageFailed)
      v3 = stage(y + h * (a31 * v1 + a32 * v2), tc + c3 * h);
    if (!stageFailed)
      v4 = stage(y + h * (a41 * v1 + a42 * v2 + a43 * v3), tc + c4 * h);
    if (!stageFailed)
      v5 = stage(y + h * (a51 * v1 + a52 * v2 + a53 * v3 + a54 * v4), tc + c5 * h);
    if (!stageFailed)
      v6 = stage(y + h * (a61 * v1 + a62 * v2 + a63 * v3 + a64 * v4 + a65 * v5), tc + h);
    Point2 y5 = y;
    FieldSample k7;
    if (!stageFailed)
    {
      y5 = y + h * (b1 * v1 + b3 * v3 + b4 * v4 + b5 * v5 + b6 * v6);
      k7 = field.sample(y5, last ? tEnd : tc + h);
      if (k7.status != SampleStatus::Ok || !isFinite(y5))
      {
        stageFailed = true;
        lastFailure = k7;
        if (lastFailure.status == SampleStatus::Ok)
        {
          lastFailure.status = SampleStatus::NonFinite;
        }
      }
    }
    if (stageFailed)
    {
      ++r.rejectedSteps;
      lastRejected = true;
      h *= 0.5;
      continue;
    }

    const Point2 e =
      h * (e1 * v1 + e3 * v3 + e4 * v4 + e5 * v5 + e6 * v6 + e7 * k7.velocity);
    double err = 0.0;
    for (int i = 0; i < 2; ++i)
    {
      const double scale =
        o.absoluteTolerance + o.relativeTolerance * std::max(std::abs(y[i]), std::abs(y5[i]));
      err = std::max(err, std::abs(e[i]) / scale);
    }
    if (!std::isfinite(err))
    {
      ++r.rejectedSteps;
      lastRejected = true;
      h *= 0.5;
      continue;
    }
    const double factor =
      err == 0.0 ? o.maxFactor
                 : std::min(o.maxFactor, std::max(o.minFactor, o.safety * std::pow(err, -0.2)));
    if (err <= 1.0)
    {
      y = y5;
      tc = last ? tEnd : tc + h;
      k1 = k7;
      ++r.acceptedSteps;
      lastFailure = FieldSample();
      // No growth right after a rejection (Hairer's advice against oscillation).
      h *= lastRejected ? std::min(1.0, factor) : factor;
      lastRejected = false;
    }
    else
    {
      ++r.rejectedSteps;
      lastRejected = true;
      h *= factor;
    }
  }
  r.position = y;
  return r;
}

// The batch failed at point i with `failure`: nothing moves.
BatchAdvance batchFailure(
  const PointList& x, std::size_t i, const PointAdvance& failure, BatchAdvance batch)
{
  batch.positions = x;
  batch.status = Status::error(
    failure.status.code(), "point " + std::to_string(i) + ": " + failure.status.message());
  batch.fieldStatus = failure.fieldStatus;
  batch.failedIndex = i;
  return batch;
}

template <typename Advance>
BatchAdvance advanceBatch(const PointList& x, Advance advance, PointList storage)
{
  BatchAdvance batch;
  batch.positions = std::move(storage);
  batch.positions.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    const PointAdvance r = advance(x[i]);
    batch.acceptedSteps += r.acceptedSteps;
    batch.rejectedSteps += r.rejectedSteps;
    if (!r.status.isOk())
    {
      return batchFailure(x, i, r, std::move(batch));
    }
    batch.positions[i] = r.position;
  }
  return batch;
}

} // namespace

PointAdvance rk4Step(const VelocityField& field, const Point2& x, double t, double dt)
{
  requireTimeStep(t, dt, "rk4Step");
  requireFinite({ x }, "rk4Step");
  Rk4Storage<1> storage;
  PointAdvance r;
  if (rk4Points(field, &x, 1, t, dt, &r.position, storage.scratch(), r) == 1)
  {
    r.acceptedSteps = 1;
  }
  return r;
}

BatchAdvance rk4Step(const VelocityField& field, const PointList& x, double t, double dt)
{
  return rk4Step(field, x, t, dt, PointList());
}

BatchAdvance rk4Step(
  const VelocityField& field, const PointList& x, double t, double dt, PointList storage)
{
  requireTimeStep(t, dt, "rk4Step");
  requireFinite(x, "rk4Step");
  BatchAdvance batch;
  batch.positions = std::move(storage);
  batch.positions.resize(x.size());
  Rk4Storage<rk4Chunk> chunk;
  const Rk4Scratch scratch = chunk.scratch();
  for (std::size_t first = 0; first < x.size(); first += rk4Chunk)
  {
    const std::size_t n = std::min(rk4Chunk, x.size() - first);
    PointAdvance failure;
    const std::size_t done = rk4Points(
      field, x.data() + first, n, t, dt, batch.positions.data() + first, scratch, failure);
    batch.acceptedSteps += static_cast<int>(done);
    if (done < n)
    {
      return batchFailure(x, first + done, failure, std::move(batch));
    }
  }
  return batch;
}

PointAdvance integrateAdaptive(
  const VelocityField& field, const Point2& x, double t, double dt, const AdaptiveOptions& options)
{
  requireTimeStep(t, dt, "integrateAdaptive");
  requireFinite({ x }, "integrateAdaptive");
  requireOptions(options);
  return adaptiveChecked(field, x, t, dt, options);
}

BatchAdvance integrateAdaptive(const VelocityField& field, const PointList& x, double t,
  double dt, const AdaptiveOptions& options)
{
  return integrateAdaptive(field, x, t, dt, options, PointList());
}

BatchAdvance integrateAdaptive(const VelocityField& field, const PointList& x, double t,
  double dt, const AdaptiveOptions& options, PointList storage)
{
  requireTimeStep(t, dt, "integrateAdaptive");
  requireFinite(x, "integrateAdaptive");
  requireOptions(options);
  return advanceBatch(
    x, [&](const Point2& p) { return adaptiveChecked(field, p, t, dt, options); },
    std::move(storage));
}

} // namespace bezmesh
