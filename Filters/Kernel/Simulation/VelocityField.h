// SPDX-License-Identifier: BSD-3-Clause
// Velocity fields u(x, t) in the plane, the flows that move a mesh (paper section 8).
//
// Interface. A field implements velocity(x, t). Sampling for a simulation goes through
// sample(x, t), which returns the velocity with a SampleStatus, so that a NaN/infinite
// velocity or a point outside the field's domain is reported instead of silently
// propagated:
//   - the default sample() calls velocity() and reports NonFinite when a component is NaN
//     or infinite;
//   - a field with a domain (the cylinder flows, a field sampled from a dataset) overrides
//     sample() to report OutOfDomain, and its velocity() returns NaN outside the domain.
// sampleError() turns a failed sample into a Status with a clear message ("NaN or infinite
// velocity ...", "... outside the domain of the velocity field ..."), the messages the
// integrators and the simulation report.
// sampleBatch(x, n, t, out) samples many points at one time: the batch RK4 samples each of
// its stages that way, so that a field whose cost is per call rather than per point (an
// expression evaluator taken from a pool, say) pays that cost once per batch; its default
// calls sample() point by point.
//
// Built-in fields (all exact formulas, steady unless said):
//   UniformField            u = U
//   RigidRotationField      u = omega (-(y - cy), x - cx)
//   ShearField              u = (rate y, 0)
//   CylinderFlowField       potential flow past a cylinder of radius a in a free stream U
//   ChannelCylinderFlowField  the same in a channel |y - cy| <= H, by the method of images
//   ReversedVortexField     the reversed single vortex of period T (time-dependent)
//
// Thread safety: the built-in fields are immutable after construction and safe to sample
// from several threads; fields defined elsewhere say what they allow.
#ifndef bezmesh_VelocityField_h
#define bezmesh_VelocityField_h

#include "Geometry/Point.h"
#include "Status.h"

#include <cstddef>
#include <string>

namespace bezmesh
{

enum class SampleStatus
{
  Ok,
  NonFinite,  // the field returned a NaN or infinite component
  OutOfDomain // the point (or the time) lies outside the field's domain
};

struct FieldSample
{
  Point2 velocity = Point2::Zero();
  SampleStatus status = SampleStatus::Ok;
};

class VelocityField
{
public:
  virtual ~VelocityField();

  // Velocity at position x and time t. NaN outside the field's domain.
  virtual Point2 velocity(const Point2& x, double t) const = 0;

  // Velocity with a status; see the file comment.
  virtual FieldSample sample(const Point2& x, double t) const;

  // out[i] = sample(x[i], t) for i < n, the same values bit for bit; see the file comment.
  virtual void sampleBatch(const Point2* x, std::size_t n, double t, FieldSample* out) const;

  // True when the velocity does not depend on t.
  virtual bool isSteady() const { return false; }

  // True when velocity and sample may be called from several threads at once (the
  // simulation then steps its objects in parallel; see SimulationSettings::parallelFor).
  virtual bool isThreadSafe() const { return false; }
};

// The Status of a failed sample taken at (x, t), with a message naming `where`; Ok for a
// good sample. Both failures have code StatusCode::InvalidInput (the field, not the
// algorithm, is at fault).
Status sampleError(const FieldSample& sample, const Point2& x, double t, const char* where);

// u = U everywhere.
class UniformField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  explicit UniformField(const Point2& U = Point2(1.0, 0.0));
  Point2 velocity(const Point2& x, double t) const override;
  bool isSteady() const override { return true; }

private:
  Point2 U;
};

// Rigid rotation about `centre` with angular velocity omega (counter-clockwise for
// omega > 0): u = -omega (y - cy), v = omega (x - cx). A point turns once in 2 pi / omega.
// Divergence free.
class RigidRotationField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  explicit RigidRotationField(double omega = 1.0, const Point2& centre = Point2::Zero());
  Point2 velocity(const Point2& x, double t) const override;
  bool isSteady() const override { return true; }

private:
  double Omega;
  Point2 Centre;
};

// Simple shear: u = rate y, v = 0. Divergence free; vorticity -rate.
class ShearField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  explicit ShearField(double rate = 1.0);
  Point2 velocity(const Point2& x, double t) const override;
  bool isSteady() const override { return true; }

private:
  double Rate;
};

// Potential flow past a cylinder of radius a centred at c, in a free stream U along x.
// With (x, y) relative to c and r^2 = x^2 + y^2 (complex potential U (z + a^2 / z)):
//   u = U (1 - a^2 (x^2 - y^2) / r^4),   v = -2 U a^2 x y / r^4.
// Stagnation points at (+-a, 0), speed 2U at (0, +-a), u -> (U, 0) far away.
// Domain: r >= a; inside the cylinder sample() reports OutOfDomain.
class CylinderFlowField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  // Throws InputError unless a > 0 and U, a, centre are finite.
  explicit CylinderFlowField(double U = 1.0, double a = 1.0, const Point2& centre = Point2::Zero());
  Point2 velocity(const Point2& x, double t) const override;
  FieldSample sample(const Point2& x, double t) const override;
  bool isSteady() const override { return true; }

private:
  double U;
  double A;
  Point2 Centre;
};

// Potential flow past a cylinder of radius a centred at c in the channel |y - cy| <= H,
// free stream U along x, by the method of images: the cylinder's doublet (strength U a^2)
// is repeated at y = 2 k H, k = -K..K, so the walls y = +-H are (nearly) streamlines:
//   u - i v = U (1 - a^2 sum_k 1 / (z - 2 i k H)^2 - a^2 tail_K),   z = (x - cx) + i (y - cy),
// where tail_K = -(2 / (2H)^2) sum_{k > K} 1 / k^2 replaces the missing images by their
// leading (constant) term. The full row sums to (pi / 2H)^2 / sinh^2(pi z / 2H); with the
// tail, the truncation error is about 2 U a^2 |z|^2 / (K^3 (2H)^4) (the first neglected
// term of the images' expansion): small near the cylinder, growing like |x - cx|^2, so a
// truncated row is meant for |x - cx| << 2 K H. K = -1 (allImages) uses the closed form of
// the infinite row instead (exact walls everywhere). Default K = 10. The cylinder is a
// streamline only up to O((a/H)^2): the images add a nearly uniform stream
// U a^2 pi^2 / (12 H^2) near it. Needs a < H.
// Domain: r >= a and |y - cy| <= H; elsewhere OutOfDomain.
class ChannelCylinderFlowField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  static constexpr int allImages = -1;
  // Throws InputError unless 0 < a < H, K >= -1, all finite.
  ChannelCylinderFlowField(double U = 1.0, double a = 0.25, double H = 1.0, int K = 10,
    const Point2& centre = Point2::Zero());
  Point2 velocity(const Point2& x, double t) const override;
  FieldSample sample(const Point2& x, double t) const override;
  bool isSteady() const override { return true; }
  int imageCount() const { return this->K; }

private:
  double U;
  double A;
  double H;
  int K;
  Point2 Centre;
  double Tail;
};

// The reversed single vortex (LeVeque's deformation test), period T (default 8):
//   u =  sin^2(pi x) sin(2 pi y) cos(pi t / T),
//   v = -sin(2 pi x) sin^2(pi y) cos(pi t / T).
// Divergence free; stretches a disc into a spiral until t = T/2, then undoes it: the flow
// map over [0, T] is the identity. Defined everywhere (the unit square is invariant).
class ReversedVortexField : public VelocityField
{
public:
  bool isThreadSafe() const override { return true; } // immutable
  // Throws InputError unless T > 0 and finite.
  explicit ReversedVortexField(double T = 8.0);
  Point2 velocity(const Point2& x, double t) const override;
  double period() const { return this->T; }

private:
  double T;
};

} // namespace bezmesh

#endif
