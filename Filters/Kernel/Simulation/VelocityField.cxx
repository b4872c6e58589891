// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/VelocityField.h"

#include "Geometry/Constants.h"

#include <complex>
#include <limits>
#include <sstream>

namespace bezmesh
{

namespace
{


Point2 notANumber()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return Point2(nan, nan);
}

void requireFiniteValue(double value, const char* where, const char* what)
{
  if (!std::isfinite(value))
  {
    throw InputError(std::string(where) + ": " + what + " is NaN or infinite");
  }
}

std::string describePoint(const Point2& x, double t)
{
  std::ostringstream out;
  out.precision(17);
  out << "(" << x.x() << ", " << x.y() << "), t = " << t;
  return out.str();
}

} // namespace

VelocityField::~VelocityField() = default;

FieldSample VelocityField::sample(const Point2& x, double t) const
{
  FieldSample s;
  s.velocity = this->velocity(x, t);
  s.status = isFinite(s.velocity) ? SampleStatus::Ok : SampleStatus::NonFinite;
  return s;
}

void VelocityField::sampleBatch(const Point2* x, std::size_t n, double t, FieldSample* out) const
{
  for (std::size_t i = 0; i < n; ++i)
  {
    out[i] = this->sample(x[i], t);
  }
}

Status sampleError(const FieldSample& sample, const Point2& x, double t, const char* where)
{
  switch (sample.status)
  {
    case SampleStatus::Ok:
      return Status::ok();
    case SampleStatus::NonFinite:
      return Status::error(StatusCode::InvalidInput,
        std::string(where) + ": NaN or infinite velocity at " + describePoint(x, t));
    case SampleStatus::OutOfDomain:
      break;
  }
  return Status::error(StatusCode::InvalidInput,
    std::string(where) + ": point " + describePoint(x, t) +
      " is outside the domain of the velocity field (the field does not cover it)");
}

UniformField::UniformField(const Point2& U)
  : U(U)
{
  requireFinite({ U }, "UniformField");
}

Point2 UniformField::velocity(const Point2&, double) const
{
  return this->U;
}

RigidRotationField::RigidRotationField(double omega, const Point2& centre)
  : Omega(omega)
  , Centre(centre)
{
  requireFiniteValue(omega, "RigidRotationField", "omega");
  requireFinite({ centre }, "RigidRotationField");
}

Point2 RigidRotationField::velocity(const Point2& x, double) const
{
  const Point2 d = x - this->Centre;
  return Point2(-this->Omega * d.y(), this->Omega * d.x());
}

ShearField::ShearField(double rate)
  : Rate(rate)
{
  requireFiniteValue(rate, "ShearField", "rate");
}

Point2 ShearField::velocity(const Point2& x, double) const
{
  return Point2(this->Rate * x.y(), 0.0);
}

CylinderFlowField::CylinderFlowField(double U, double a, const Point2& centre)
  : U(U)
  , A(a)
  , Centre(centre)
{
  requireFiniteValue(U, "CylinderFlowField", "U");
  requireFiniteValue(a, "CylinderFlowField", "radius");
  requireFinite({ centre }, "CylinderFlowField");
  if (a <= 0.0)
  {
    throw InputError("CylinderFlowField: the radius must be positive");
  }
}

FieldSample CylinderFlowField::sample(const Point2& x, double) const
{
  FieldSample s;
  const Point2 d = x - this->Centre;
  const double r2 = d.squaredNorm();
  if (!(r2 >= this->A * this->A))
  {
    s.velocity = notANumber();
    s.status = isFinite(x) ? SampleStatus::OutOfDomain : SampleStatus::NonFinite;
    return s;
  }
  const double a2 = this->A * this->A;
  const double r4 = r2 * r2;
  s.velocity = Point2(this->U * (1.0 - a2 * (d.x() * d.x() - d.y() * d.y()) / r4),
    -2.0 * this->U * a2 * d.x() * d.y() / r4);
  s.status = isFinite(s.velocity) ? SampleStatus::Ok : SampleStatus::NonFinite;
  return s;
}

Point2 CylinderFlowField::velocity(const Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}

ChannelCylinderFlowField::ChannelCylinderFlowField(
  double U, double a, double H, int K, const Point2& centre)
  : U(U)
  , A(a)
  , H(H)
  , K(K)
  , Centre(centre)
  , Tail(0.0)
{
  requireFiniteValue(U, "ChannelCylinderFlowField", "U");
  requireFiniteValue(a, "ChannelCylinderFlowField", "radius");
  requireFiniteValue(H, "ChannelCylinderFlowField", "half-width");
  requireFinite({ centre }, "ChannelCylinderFlowField");
  if (!(a > 0.0 && a < H))
  {
    throw InputError("ChannelCylinderFlowField: needs 0 < radius < half-width");
  }
  if (K < allImages)
  {
    throw InputError("ChannelCylinderFlowField: the image count K must be >= 0 (or allImages)");
  }
  if (K >= 0)
  {
    // sum_{k > K} 1/k^2 = Pi^2/6 - sum_{k <= K} 1/k^2, summed small terms first.
    double head = 0.0;
    for (int k = K; k >= 1; --k)
    {
      head += 1.0 / (double(k) * double(k));
    }
    const double L = 2.0 * H;
    this->Tail = -(2.0 / (L * L)) * (Pi * Pi / 6.0 - head);
  }
}

FieldSample ChannelCylinderFlowField::sample(const Point2& x, double) const
{
  FieldSample s;
  const Point2 d = x - this->Centre;
  if (!isFinite(x))
  {
    s.velocity = notANumber();
    s.status = SampleStatus::NonFinite;
    return s;
  }
  if (d.squaredNorm() < this->A * this->A || std::abs(d.y()) > this->H)
  {
    s.velocity = notANumber();
    s.status = SampleStatus::OutOfDomain;
    return s;
  }
  using Complex = std::complex<double>;
  const Complex z(d.x(), d.y());
  const double L = 2.0 * this->H;
  Complex images;
  if (this->K == allImages)
  {
    // sum_{k in Z} 1/(z - i k L)^2 = (Pi/L)^2 / sinh^2(Pi z / L).
    const Complex sh = std::sinh(Pi * z / L);
    images = (Pi / L) * (Pi / L) / (sh * sh);
  }
  else
  {
    for (int k = -this->K; k <= this->K; ++k)
    {
      const Complex w = z - Complex(0.0, k * L);
      images += 1.0 / (w * w);
    }
    images += this->Tail;
  }
  const Complex conjugateVelocity = this->U * (1.0 - this->A * this->A * images);
  s.velocity = Point2(conjugateVelocity.real(), -conjugateVelocity.imag());
  s.status = isFinite(s.velocity) ? SampleStatus::Ok : SampleStatus::NonFinite;
  return s;
}

Point2 ChannelCylinderFlowField::velocity(const Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}

ReversedVortexField::ReversedVortexField(double T)
  : T(T)
{
  requireFiniteValue(T, "ReversedVortexField", "period");
  if (T <= 0.0)
  {
    throw InputError("ReversedVortexField: the period must be positive");
  }
}

Point2 ReversedVortexField::velocity(const Point2& x, double t) const
{
  const double sx = std::sin(Pi * x.x());
  const double sy = std::sin(Pi * x.y());
  const double c = std::cos(Pi * t / this->T);
  return Point2(sx * sx * std::sin(2.0 * Pi * x.y()) * c, -std::sin(2.0 * Pi * x.x()) * sy * sy * c);
}

} // namespace bezmesh
