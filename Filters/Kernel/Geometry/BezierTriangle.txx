// SPDX-License-Identifier: BSD-3-Clause
// Template definitions of BezierTriangle.h (included at its bottom).
#ifndef bezmesh_BezierTriangle_txx
#define bezmesh_BezierTriangle_txx

#include "Geometry/BezierTriangle.h"

#include <cmath>
#include <string>
#include <utility>

namespace bezmesh
{
namespace detail
{

// Overloads so the templates work for scalar and point values alike.
inline bool isFiniteValue(double x)
{
  return std::isfinite(x);
}

inline bool isFiniteValue(const Point2& p)
{
  return isFinite(p);
}

inline double zeroLike(double)
{
  return 0.0;
}

inline Point2 zeroLike(const Point2&)
{
  return Point2::Zero();
}

// One de Casteljau step from degree m to m - 1, in place: the new b_{ijk} goes to
// index(m - 1, i, j), which equals the old index(m, i + 1, j) and precedes the other two
// old points it reads, so increasing index order never overwrites a point still needed.
template <typename T>
void deCasteljauStep(std::vector<T>& points, int m, const Barycentric& b)
{
  for (int i = m - 1; i >= 0; --i)
  {
    for (int j = m - 1 - i; j >= 0; --j)
    {
      const int out = BezierTriangle<T>::index(m - 1, i, j);
      const T value = b.u * points[BezierTriangle<T>::index(m, i + 1, j)] +
        b.v * points[BezierTriangle<T>::index(m, i, j + 1)] +
        b.w * points[BezierTriangle<T>::index(m, i, j)];
      points[out] = value;
    }
  }
}

// The blossom (polar form) evaluated at `count[0]` copies of a, `count[1]` copies of b and
// `count[2]` copies of c: the control point b_{count} of the patch restricted to the
// triangle (a, b, c). `work` holds the de Casteljau levels (its storage reused from call
// to call: certification subdivides thousands of patches per step).
template <typename T>
T blossom(const std::vector<T>& points, std::vector<T>& work, int degree, const Barycentric& a,
  const Barycentric& b, const Barycentric& c, int countA, int countB)
{
  work.assign(points.begin(), points.end());
  int m = degree;
  for (int s = 0; s < countA; ++s, --m)
  {
    deCasteljauStep(work, m, a);
  }
  for (int s = 0; s < countB; ++s, --m)
  {
    deCasteljauStep(work, m, b);
  }
  for (; m > 0; --m)
  {
    deCasteljauStep(work, m, c);
  }
  return work[0];
}

} // namespace detail

template <typename T>
BezierTriangle<T>::BezierTriangle(int degree, std::vector<T> points)
  : Degree(degree)
  , Points(std::move(points))
{
  if (degree < 1)
  {
    throw InputError("BezierTriangle: degree " + std::to_string(degree) + " is below 1");
  }
  if (static_cast<int>(this->Points.size()) != pointCount(degree))
  {
    throw InputError("BezierTriangle: degree " + std::to_string(degree) + " needs " +
      std::to_string(pointCount(degree)) + " control points, got " +
      std::to_string(this->Points.size()));
  }
  for (std::size_t p = 0; p < this->Points.size(); ++p)
  {
    if (!detail::isFiniteValue(this->Points[p]))
    {
      throw InputError("BezierTriangle: control point " + std::to_string(p) +
        " has a NaN or infinite value");
    }
  }
}

template <typename T>
int BezierTriangle<T>::index(int degree, int i, int j)
{
  // Rows of equal i, i descending; row i holds n - i + 1 points, j descending.
  const int a = degree - i;
  return a * (a + 1) / 2 + (a - j);
}

template <typename T>
T BezierTriangle<T>::evaluateQuadratic(const T* p, const Barycentric& b)
{
  // Closed Bernstein form: cheaper than two de Casteljau levels, and the mesh's case.
  const T value = (b.u * b.u) * p[0] + (2.0 * b.u * b.v) * p[1] + (2.0 * b.u * b.w) * p[2] +
    (b.v * b.v) * p[3] + (2.0 * b.v * b.w) * p[4] + (b.w * b.w) * p[5];
  return value;
}

template <typename T>
T BezierTriangle<T>::evaluate(const Barycentric& b) const
{
  if (this->Degree == 2)
  {
    return evaluateQuadratic(this->Points.data(), b);
  }
  std::vector<T> work = this->Points;
  for (int m = this->Degree; m > 0; --m)
  {
    detail::deCasteljauStep(work, m, b);
  }
  return work[0];
}

template <typename T>
void BezierTriangle<T>::evaluateWithDerivatives(
  const Barycentric& b, T& value, T& du, T& dv) const
{
  // n - 1 de Casteljau levels leave b^{n-1}_{100}, b^{n-1}_{010}, b^{n-1}_{001}: the
  // value is their combination and the directional derivatives are n times differences.
  std::vector<T> work = this->Points;
  for (int m = this->Degree; m > 1; --m)
  {
    detail::deCasteljauStep(work, m, b);
  }
  const double n = static_cast<double>(this->Degree);
  value = b.u * work[0] + b.v * work[1] + b.w * work[2];
  du = n * (work[0] - work[2]);
  dv = n * (work[1] - work[2]);
}

template <typename T>
T BezierTriangle<T>::derivativeU(const Barycentric& b) const
{
  T value = detail::zeroLike(this->Points[0]);
  T du = value;
  T dv = value;
  this->evaluateWithDerivatives(b, value, du, dv);
  return du;
}

template <typename T>
T BezierTriangle<T>::derivativeV(const Barycentric& b) const
{
  T value = detail::zeroLike(this->Points[0]);
  T du = value;
  T dv = value;
  this->evaluateWithDerivatives(b, value, du, dv);
  return dv;
}

template <typename T>
std::array<BezierTriangle<T>, 3> BezierTriangle<T>::splitAt(const Barycentric& b) const
{
  const int n = this->Degree;
  // levels[l] holds the de Casteljau points b^l_{ijk}, i + j + k = n - l.
  std::vector<std::vector<T>> levels(n + 1);
  levels[0] = this->Points;
  for (int l = 1; l <= n; ++l)
  {
    levels[l] = levels[l - 1];
    detail::deCasteljauStep(levels[l], n - l + 1, b);
    levels[l].resize(pointCount(n - l));
  }

  // Sub-triangle s replaces corner s by p: its control point with local index
  // (I, J, K) is the level-(I, J or K) point with index s set to zero.
  std::vector<T> sub0(pointCount(n));
  std::vector<T> sub1(pointCount(n));
  std::vector<T> sub2(pointCount(n));
  for (int i = n; i >= 0; --i)
  {
    for (int j = n - i; j >= 0; --j)
    {
      const int k = n - i - j;
      const int out = index(n, i, j);
      sub0[out] = levels[i][index(n - i, 0, j)];
      sub1[out] = levels[j][index(n - j, i, 0)];
      sub2[out] = levels[k][index(n - k, i, j)];
    }
  }
  return { BezierTriangle(n, std::move(sub0)), BezierTriangle(n, std::move(sub1)),
    BezierTriangle(n, std::move(sub2)) };
}

template <typename T>
BezierTriangle<T> BezierTriangle<T>::restrictedTo(
  const Barycentric& a, const Barycentric& b, const Barycentric& c) const
{
  const int n = this->Degree;
  std::vector<T> sub(pointCount(n));
  std::vector<T> work;
  for (int i = n; i >= 0; --i)
  {
    for (int j = n - i; j >= 0; --j)
    {
      sub[index(n, i, j)] = detail::blossom(this->Points, work, n, a, b, c, i, j);
    }
  }
  return BezierTriangle(n, std::move(sub));
}

template <typename T>
std::array<BezierTriangle<T>, 4> BezierTriangle<T>::subdivideFour() const
{
  const Barycentric c0{ 1.0, 0.0, 0.0 };
  const Barycentric c1{ 0.0, 1.0, 0.0 };
  const Barycentric c2{ 0.0, 0.0, 1.0 };
  const Barycentric m12{ 0.0, 0.5, 0.5 };
  const Barycentric m20{ 0.5, 0.0, 0.5 };
  const Barycentric m01{ 0.5, 0.5, 0.0 };
  return { this->restrictedTo(c0, m01, m20), this->restrictedTo(m01, c1, m12),
    this->restrictedTo(m20, m12, c2), this->restrictedTo(m12, m20, m01) };
}

template <typename T>
BezierTriangle<T> BezierTriangle<T>::elevated() const
{
  const int n = this->Degree;
  // Weights i / (n + 1) rather than a common factor 1 / (n + 1): the corner weight is
  // then exactly 1 and corners are copied bit for bit.
  const double raisedDegree = static_cast<double>(n + 1);
  std::vector<T> raised(pointCount(n + 1));
  for (int i = n + 1; i >= 0; --i)
  {
    for (int j = n + 1 - i; j >= 0; --j)
    {
      const int k = n + 1 - i - j;
      // b'_{ijk} = (i b_{i-1,j,k} + j b_{i,j-1,k} + k b_{i,j,k-1}) / (n + 1).
      T sum = detail::zeroLike(this->Points[0]);
      if (i > 0)
      {
        sum = sum + (i / raisedDegree) * this->at(i - 1, j);
      }
      if (j > 0)
      {
        sum = sum + (j / raisedDegree) * this->at(i, j - 1);
      }
      if (k > 0)
      {
        sum = sum + (k / raisedDegree) * this->at(i, j);
      }
      raised[index(n + 1, i, j)] = sum;
    }
  }
  return BezierTriangle(n + 1, std::move(raised));
}

} // namespace bezmesh

#endif
