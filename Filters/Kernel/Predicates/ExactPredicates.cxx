// SPDX-License-Identifier: BSD-3-Clause
// Shewchuk's adaptive-precision orient2d and incircle ("Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", Discrete Comput. Geom. 18, 1997),
// rewritten in C++17. The stages (A: floating-point filter, B: exact determinant of the
// rounded differences, C: first-order correction for their roundoff, D: exact) and the
// error bounds follow the paper and its reference code predicates.c (public domain).
//
// Requirements on the arithmetic: IEEE-754 binary64 with round-to-nearest-even, no
// extended-precision intermediates (true on x86-64 SSE2 and AArch64), and no value-changing
// optimisations (-ffast-math, -fassociative-math). Fused multiply-add contraction would break
// Dekker's splitting, so when the target has hardware FMA the exact products use std::fma
// instead of splitting.
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

#if defined(__FAST_MATH__)
#error "ExactPredicates.cxx must not be compiled with -ffast-math: it relies on exact IEEE rounding"
#endif

namespace bezmesh
{
namespace
{
static_assert(std::numeric_limits<double>::is_iec559 && std::numeric_limits<double>::digits == 53,
  "the error bounds below assume IEEE-754 binary64");

#if defined(__FP_FAST_FMA) || defined(__FMA__)
constexpr bool UseFusedMultiplyAdd = true;
#else
constexpr bool UseFusedMultiplyAdd = false;
#endif

// Shewchuk's exactinit() computes these at run time; for binary64 they are fixed.
// Epsilon: the largest power of two with 1 + Epsilon == 1, bounds the relative roundoff.
constexpr double Epsilon = 0x1p-53;
// 2^ceil(53 / 2) + 1: multiplying by it splits a double into two 26-bit halves.
constexpr double Splitter = 0x1p27 + 1.0;

constexpr double ResultErrBound = (3.0 + 8.0 * Epsilon) * Epsilon;
constexpr double CcwErrBoundA = (3.0 + 16.0 * Epsilon) * Epsilon;
constexpr double CcwErrBoundB = (2.0 + 12.0 * Epsilon) * Epsilon;
constexpr double CcwErrBoundC = (9.0 + 64.0 * Epsilon) * Epsilon * Epsilon;
constexpr double IccErrBoundA = (10.0 + 96.0 * Epsilon) * Epsilon;
constexpr double IccErrBoundB = (4.0 + 48.0 * Epsilon) * Epsilon;
constexpr double IccErrBoundC = (44.0 + 576.0 * Epsilon) * Epsilon * Epsilon;

// ---------------------------------------------------------------------------------------
// Error-free transformations. Each returns Head = fl(result) and Tail such that
// Head + Tail is the exact result.

struct TwoTerms
{
  double Head;
  double Tail;
};

// Requires |a| >= |b| (or a == 0).
inline TwoTerms fastTwoSum(double a, double b)
{
  const double x = a + b;
  const double bVirtual = x - a;
  return { x, b - bVirtual };
}

inline TwoTerms twoSum(double a, double b)
{
  const double x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  const double bRoundoff = b - bVirtual;
  const double aRoundoff = a - aVirtual;
  return { x, aRoundoff + bRoundoff };
}

// The roundoff of x = fl(a - b).
inline double twoDiffTail(double a, double b, double x)
{
  const double bVirtual = a - x;
  const double aVirtual = x + bVirtual;
  const double bRoundoff = bVirtual - b;
  const double aRoundoff = a - aVirtual;
  return aRoundoff + bRoundoff;
}

inline TwoTerms twoDiff(double a, double b)
{
  const double x = a - b;
  return { x, twoDiffTail(a, b, x) };
}

// Dekker's split: a == Hi + Lo, each with at most 26 significant bits, so that products of
// halves are exact.
struct Halves
{
  double Hi;
  double Lo;
};

inline Halves split(double a)
{
  const double c = Splitter * a;
  const double aBig = c - a;
  const double hi = c - aBig;
  return { hi, a - hi };
}

// a * b where b was split beforehand (scaling an expansion reuses the split of b).
inline TwoTerms twoProductPresplit(double a, double b, const Halves& bHalves)
{
  const double x = a * b;
  if constexpr (UseFusedMultiplyAdd)
  {
    return { x, std::fma(a, b, -x) };
  }
  else
  {
    const Halves aHalves = split(a);
    const double err1 = x - aHalves.Hi * bHalves.Hi;
    const double err2 = err1 - aHalves.Lo * bHalves.Hi;
    const double err3 = err2 - aHalves.Hi * bHalves.Lo;
    return { x, aHalves.Lo * bHalves.Lo - err3 };
  }
}

inline TwoTerms twoProduct(double a, double b)
{
  return twoProductPresplit(a, b, split(b));
}

inline TwoTerms square(double a)
{
  const double x = a * a;
  if constexpr (UseFusedMultiplyAdd)
  {
    return { x, std::fma(a, a, -x) };
  }
  else
  {
    const Halves halves = split(a);
    const double err1 = x - halves.Hi * halves.Hi;
    const double err3 = err1 - (halves.Hi + halves.Hi) * halves.Lo;
    return { x, halves.Lo * halves.Lo - err3 };
  }
}

// ---------------------------------------------------------------------------------------
// Expansions: the exact value is the sum of Terms[0, Length), nonoverlapping and sorted by
// increasing magnitude, so the last term carries the sign. Length >= 1 always (zero is the
// one-term expansion {0}). Capacity is a compile-time bound on the length.

template <std::size_t Capacity>
struct Expansion
{
  std::array<double, Capacity> Terms{};
  std::size_t Length = 0;

  double mostSignificant() const { return this->Terms[this->Length - 1]; }
};

template <std::size_t N>
Expansion<N> zeroExpansion()
{
  Expansion<N> zero; // Terms are value-initialised to 0
  zero.Length = 1;
  return zero;
}

inline void appendNonZero(double* h, std::size_t& hLength, double term)
{
  if (term != 0.0)
  {
    h[hLength++] = term;
  }
}

// Shewchuk's fast_expansion_sum_zeroelim: h = e + f with zero terms removed.
// h must hold eLength + fLength terms and alias neither input; fLength >= 1.
std::size_t sumZeroElim(
  const double* e, std::size_t eLength, const double* f, std::size_t fLength, double* h)
{
  std::size_t ei = 0;
  std::size_t fi = 0;
  // Merge by increasing magnitude (Shewchuk's comparison, including its tie rule).
  auto takeSmaller = [&]() -> double {
    if (fi == fLength || (ei < eLength && ((f[fi] > e[ei]) == (f[fi] > -e[ei]))))
    {
      return e[ei++];
    }
    return f[fi++];
  };

  std::size_t hLength = 0;
  double q = takeSmaller();
  if (ei < eLength && fi < fLength)
  {
    // The second-smallest term is at least as large as q, so the fast sum is exact.
    const TwoTerms s = fastTwoSum(takeSmaller(), q);
    q = s.Head;
    appendNonZero(h, hLength, s.Tail);
  }
  while (ei < eLength || fi < fLength)
  {
    const TwoTerms s = twoSum(q, takeSmaller());
    q = s.Head;
    appendNonZero(h, hLength, s.Tail);
  }
  if (q != 0.0 || hLength == 0)
  {
    h[hLength++] = q;
  }
  return hLength;
}

// Shewchuk's scale_expansion_zeroelim: h = b * e with zero terms removed.
// h must hold 2 * eLength terms; eLength >= 1.
std::size_t scaleZeroElim(const double* e, std::size_t eLength, double b, double* h)
{
  const Halves bHalves = split(b);
  std::size_t hLength = 0;
  const TwoTerms first = twoProductPresplit(e[0], b, bHalves);
  appendNonZero(h, hLength, first.Tail);
  double q = first.Head;
  for (std::size_t i = 1; i < eLength; ++i)
  {
    const TwoTerms product = twoProductPresplit(e[i], b, bHalves);
    const TwoTerms s = twoSum(q, product.Tail);
    appendNonZero(h, hLength, s.Tail);
    const TwoTerms t = fastTwoSum(product.Head, s.Head);
    appendNonZero(h, hLength, t.Tail);
    q = t.Head;
  }
  if (q != 0.0 || hLength == 0)
  {
    h[hLength++] = q;
  }
  return hLength;
}

template <std::size_t M, std::size_t N>
Expansion<M + N> sum(const Expansion<M>& e, const Expansion<N>& f)
{
  Expansion<M + N> h;
  h.Length = sumZeroElim(e.Terms.data(), e.Length, f.Terms.data(), f.Length, h.Terms.data());
  return h;
}

template <std::size_t N>
Expansion<2 * N> scale(const Expansion<N>& e, double b)
{
  Expansion<2 * N> h;
  h.Length = scaleZeroElim(e.Terms.data(), e.Length, b, h.Terms.data());
  return h;
}

// Shewchuk's Two_One_Sum / Two_One_Diff: (a.Head + a.Tail) +- b as three terms.
struct ThreeTerms
{
  double X2, X1, X0;
};

inline ThreeTerms twoOneSum(const TwoTerms& a, double b)
{
  const TwoTerms low = twoSum(a.Tail, b);
  const TwoTerms high = twoSum(a.Head, low.Head);
  return { high.Head, high.Tail, low.Tail };
}

inline ThreeTerms twoOneDiff(const TwoTerms& a, double b)
{
  const TwoTerms low = twoDiff(a.Tail, b);
  const TwoTerms high = twoSum(a.Head, low.Head);
  return { high.Head, high.Tail, low.Tail };
}

// Shewchuk's Two_Two_Sum: a + b exactly, four terms (zeros kept).
inline Expansion<4> twoTwoSum(const TwoTerms& a, const TwoTerms& b)
{
  const ThreeTerms low = twoOneSum(a, b.Tail);
  const ThreeTerms high = twoOneSum({ low.X2, low.X1 }, b.Head);
  return { { { low.X0, high.X0, high.X1, high.X2 } }, 4 };
}

// Shewchuk's Two_Two_Diff: a - b exactly, four terms (zeros kept).
inline Expansion<4> twoTwoDiff(const TwoTerms& a, const TwoTerms& b)
{
  const ThreeTerms low = twoOneDiff(a, b.Tail);
  const ThreeTerms high = twoOneDiff({ low.X2, low.X1 }, b.Head);
  return { { { low.X0, high.X0, high.X1, high.X2 } }, 4 };
}

// An approximation of the expansion's value (Shewchuk's estimate()).
template <std::size_t N>
double estimate(const Expansion<N>& e)
{
  double value = e.Terms[0];
  for (std::size_t i = 1; i < e.Length; ++i)
  {
    value += e.Terms[i];
  }
  return value;
}

// A running exact sum with room for the worst case of incircle's last stage. Two buffers
// because the expansion sum cannot work in place.
class ExpansionAccumulator
{
public:
  // Shewchuk's bound for incircleadapt's fin1/fin2: 96 terms from stage B, 288 from the
  // first-order tail products, 768 from the higher-order ones.
  static constexpr std::size_t Capacity = 1152;

  template <std::size_t N>
  explicit ExpansionAccumulator(const Expansion<N>& initial)
  {
    static_assert(N <= Capacity, "initial expansion too long");
    std::copy(initial.Terms.begin(), initial.Terms.begin() + initial.Length, this->First.begin());
    this->Length = initial.Length;
  }

  template <std::size_t N>
  void add(const Expansion<N>& e)
  {
    assert(this->Length + e.Length <= Capacity);
    const double* current = this->currentBuffer();
    double* other = this->otherBuffer();
    this->Length = sumZeroElim(current, this->Length, e.Terms.data(), e.Length, other);
    this->CurrentIsFirst = !this->CurrentIsFirst;
  }

  double mostSignificant() const { return this->currentBuffer()[this->Length - 1]; }

private:
  const double* currentBuffer() const
  {
    return this->CurrentIsFirst ? this->First.data() : this->Second.data();
  }
  double* otherBuffer() { return this->CurrentIsFirst ? this->Second.data() : this->First.data(); }

  // Deliberately not value-initialised: only the first Length terms are ever read.
  std::array<double, Capacity> First;
  std::array<double, Capacity> Second;
  std::size_t Length = 0;
  bool CurrentIsFirst = true;
};

inline bool isDecided(double det, double errBound)
{
  return det >= errBound || -det >= errBound;
}

// ---------------------------------------------------------------------------------------
// orient2d

// Stages B to D (Shewchuk's orient2dadapt); detSum bounds |detLeft| + |detRight|.
double orient2dAdaptive(const Point2& a, const Point2& b, const Point2& c, double detSum)
{
  const double acx = a.x() - c.x();
  const double bcx = b.x() - c.x();
  const double acy = a.y() - c.y();
  const double bcy = b.y() - c.y();

  const Expansion<4> exactOfRounded = twoTwoDiff(twoProduct(acx, bcy), twoProduct(acy, bcx));
  double det = estimate(exactOfRounded);
  if (isDecided(det, CcwErrBoundB * detSum))
  {
    return det;
  }

  const double acxTail = twoDiffTail(a.x(), c.x(), acx);
  const double bcxTail = twoDiffTail(b.x(), c.x(), bcx);
  const double acyTail = twoDiffTail(a.y(), c.y(), acy);
  const double bcyTail = twoDiffTail(b.y(), c.y(), bcy);
  if (acxTail == 0.0 && acyTail == 0.0 && bcxTail == 0.0 && bcyTail == 0.0)
  {
    return det; // the differences were exact, so exactOfRounded is the determinant
  }

  const double errBound = CcwErrBoundC * detSum + ResultErrBound * std::abs(det);
  det += (acx * bcyTail + bcy * acxTail) - (acy * bcxTail + bcx * acyTail);
  if (isDecided(det, errBound))
  {
    return det;
  }

  const Expansion<8> c1 =
    sum(exactOfRounded, twoTwoDiff(twoProduct(acxTail, bcy), twoProduct(acyTail, bcx)));
  const Expansion<12> c2 = sum(c1, twoTwoDiff(twoProduct(acx, bcyTail), twoProduct(acy, bcxTail)));
  const Expansion<16> d =
    sum(c2, twoTwoDiff(twoProduct(acxTail, bcyTail), twoProduct(acyTail, bcxTail)));
  return d.mostSignificant();
}

// A value with the sign of the exact determinant | ax-cx  ay-cy ; bx-cx  by-cy |.
double orient2dValue(const Point2& a, const Point2& b, const Point2& c)
{
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;

  // When the two products differ in sign (or one is zero) their difference cannot cancel.
  double detSum = 0.0;
  if (detLeft > 0.0)
  {
    if (detRight <= 0.0)
    {
      return det;
    }
    detSum = detLeft + detRight;
  }
  else if (detLeft < 0.0)
  {
    if (detRight >= 0.0)
    {
      return det;
    }
    detSum = -detLeft - detRight;
  }
  else
  {
    return det;
  }

  if (isDecided(det, CcwErrBoundA * detSum))
  {
    return det;
  }
  return orient2dAdaptive(a, b, c, detSum);
}

// ---------------------------------------------------------------------------------------
// incircle. Each of a, b, c is taken relative to d; the three terms of the determinant are
// cyclic permutations of one another, so the helpers take a vertex p and the next two, q, r.

struct Offset
{
  double X;
  double Y;
  double XTail; // exact p.x - d.x == X + XTail
  double YTail;

  bool hasTail() const { return this->XTail != 0.0 || this->YTail != 0.0; }
};

Offset offsetFrom(const Point2& p, const Point2& d)
{
  const double x = p.x() - d.x();
  const double y = p.y() - d.y();
  return { x, y, twoDiffTail(p.x(), d.x(), x), twoDiffTail(p.y(), d.y(), y) };
}

// Exact q.X * r.Y - r.X * q.Y.
Expansion<4> crossExpansion(const Offset& q, const Offset& r)
{
  return twoTwoDiff(twoProduct(q.X, r.Y), twoProduct(r.X, q.Y));
}

// Exact p.X^2 + p.Y^2.
Expansion<4> liftExpansion(const Offset& p)
{
  return twoTwoSum(square(p.X), square(p.Y));
}

// Exact (p.X^2 + p.Y^2) * qr.
Expansion<32> liftedTerm(const Offset& p, const Expansion<4>& qr)
{
  return sum(scale(scale(qr, p.X), p.X), scale(scale(qr, p.Y), p.Y));
}

// Stage C: first-order effect of the tails on p's term, evaluated in floating point.
double firstOrderCorrection(const Offset& p, const Offset& q, const Offset& r)
{
  const double liftOfRounded = p.X * p.X + p.Y * p.Y;
  const double crossOfTails = (q.X * r.YTail + r.Y * q.XTail) - (q.Y * r.XTail + r.X * q.YTail);
  return liftOfRounded * crossOfTails +
    2.0 * (p.X * p.XTail + p.Y * p.YTail) * (q.X * r.Y - q.Y * r.X);
}

// The inputs to stage D for one vertex p with successors q, r.
struct CyclicTerm
{
  const Offset& P;
  const Offset& Q;
  const Offset& R;
  const Expansion<4>& QR; // exact cross of the rounded q and r
  const Expansion<4>& QQ; // exact lift of the rounded q
  const Expansion<4>& RR; // exact lift of the rounded r
};

// Products of one tail of p with the rounded terms of q and r.
void addSingleTailTerms(ExpansionAccumulator& fin, const CyclicTerm& t)
{
  if (t.P.XTail != 0.0)
  {
    const Expansion<16> withCross = scale(scale(t.QR, t.P.XTail), 2.0 * t.P.X);
    const Expansion<16> withR = scale(scale(t.RR, t.P.XTail), t.Q.Y);
    const Expansion<16> withQ = scale(scale(t.QQ, t.P.XTail), -t.R.Y);
    fin.add(sum(withQ, sum(withCross, withR)));
  }
  if (t.P.YTail != 0.0)
  {
    const Expansion<16> withCross = scale(scale(t.QR, t.P.YTail), 2.0 * t.P.Y);
    const Expansion<16> withQ = scale(scale(t.QQ, t.P.YTail), t.R.X);
    const Expansion<16> withR = scale(scale(t.RR, t.P.YTail), -t.Q.X);
    fin.add(sum(withR, sum(withCross, withQ)));
  }
}

// The terms of p's lifted product that involve p's tail together with other tails, or p's
// tail squared: in real arithmetic they complete the exact determinant.
void addMultipleTailTerms(ExpansionAccumulator& fin, const CyclicTerm& t)
{
  if (!t.P.hasTail())
  {
    return;
  }

  // qrTail + qrTailTail is the part of cross(q, r) that involves the tails of q or r.
  Expansion<8> qrTail = zeroExpansion<8>();
  Expansion<4> qrTailTail = zeroExpansion<4>();
  if (t.Q.hasTail() || t.R.hasTail())
  {
    const Expansion<4> u = twoTwoSum(twoProduct(t.Q.XTail, t.R.Y), twoProduct(t.Q.X, t.R.YTail));
    const Expansion<4> v =
      twoTwoSum(twoProduct(t.R.XTail, -t.Q.Y), twoProduct(t.R.X, -t.Q.YTail));
    qrTail = sum(u, v);
    qrTailTail = twoTwoDiff(twoProduct(t.Q.XTail, t.R.YTail), twoProduct(t.R.XTail, t.Q.YTail));
  }

  if (t.P.XTail != 0.0)
  {
    const double tail = t.P.XTail;
    const Expansion<16> tailSquaredCross = scale(scale(t.QR, tail), tail);
    const Expansion<16> tailTimesQrTail = scale(qrTail, tail);
    fin.add(sum(tailSquaredCross, scale(tailTimesQrTail, 2.0 * t.P.X)));
    if (t.Q.YTail != 0.0)
    {
      fin.add(scale(scale(t.RR, tail), t.Q.YTail));
    }
    if (t.R.YTail != 0.0)
    {
      fin.add(scale(scale(t.QQ, -tail), t.R.YTail));
    }
    const Expansion<8> tailTimesQrTailTail = scale(qrTailTail, tail);
    const Expansion<32> high =
      sum(scale(tailTimesQrTailTail, 2.0 * t.P.X), scale(tailTimesQrTailTail, tail));
    fin.add(sum(scale(tailTimesQrTail, tail), high));
  }
  if (t.P.YTail != 0.0)
  {
    const double tail = t.P.YTail;
    const Expansion<16> tailSquaredCross = scale(scale(t.QR, tail), tail);
    const Expansion<16> tailTimesQrTail = scale(qrTail, tail);
    fin.add(sum(tailSquaredCross, scale(tailTimesQrTail, 2.0 * t.P.Y)));
    const Expansion<8> tailTimesQrTailTail = scale(qrTailTail, tail);
    const Expansion<32> high =
      sum(scale(tailTimesQrTailTail, 2.0 * t.P.Y), scale(tailTimesQrTailTail, tail));
    fin.add(sum(scale(tailTimesQrTail, tail), high));
  }
}

// Stages B to D (Shewchuk's incircleadapt); permanent bounds the sum of the absolute terms.
double incircleAdaptive(
  const Point2& pa, const Point2& pb, const Point2& pc, const Point2& pd, double permanent)
{
  const Offset a = offsetFrom(pa, pd);
  const Offset b = offsetFrom(pb, pd);
  const Offset c = offsetFrom(pc, pd);

  const Expansion<4> bc = crossExpansion(b, c);
  const Expansion<4> ca = crossExpansion(c, a);
  const Expansion<4> ab = crossExpansion(a, b);
  const Expansion<96> exactOfRounded =
    sum(sum(liftedTerm(a, bc), liftedTerm(b, ca)), liftedTerm(c, ab));

  double det = estimate(exactOfRounded);
  if (isDecided(det, IccErrBoundB * permanent))
  {
    return det;
  }
  if (!a.hasTail() && !b.hasTail() && !c.hasTail())
  {
    return det; // the differences were exact, so exactOfRounded is the determinant
  }

  const double errBound = IccErrBoundC * permanent + ResultErrBound * std::abs(det);
  det += firstOrderCorrection(a, b, c) + firstOrderCorrection(b, c, a) +
    firstOrderCorrection(c, a, b);
  if (isDecided(det, errBound))
  {
    return det;
  }

  const Expansion<4> aa = liftExpansion(a);
  const Expansion<4> bb = liftExpansion(b);
  const Expansion<4> cc = liftExpansion(c);
  const CyclicTerm terms[3] = { { a, b, c, bc, bb, cc }, { b, c, a, ca, cc, aa },
    { c, a, b, ab, aa, bb } };

  ExpansionAccumulator fin(exactOfRounded);
  for (const CyclicTerm& t : terms)
  {
    addSingleTailTerms(fin, t);
  }
  for (const CyclicTerm& t : terms)
  {
    addMultipleTailTerms(fin, t);
  }
  return fin.mostSignificant();
}

// A value with the sign of the exact 3x3 in-circle determinant of a-d, b-d, c-d.
double incircleValue(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const double adx = a.x() - d.x();
  const double bdx = b.x() - d.x();
  const double cdx = c.x() - d.x();
  const double ady = a.y() - d.y();
  const double bdy = b.y() - d.y();
  const double cdy = c.y() - d.y();

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double aLift = adx * adx + ady * ady;

  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double bLift = bdx * bdx + bdy * bdy;

  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double cLift = cdx * cdx + cdy * cdy;

  const double det =
    aLift * (bdxcdy - cdxbdy) + bLift * (cdxady - adxcdy) + cLift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * aLift +
    (std::abs(cdxady) + std::abs(adxcdy)) * bLift + (std::abs(adxbdy) + std::abs(bdxady)) * cLift;
  if (std::abs(det) > IccErrBoundA * permanent)
  {
    return det;
  }
  return incircleAdaptive(a, b, c, d, permanent);
}

Sign signOf(double x)
{
  return x > 0.0 ? Sign::Positive : (x < 0.0 ? Sign::Negative : Sign::Zero);
}
} // namespace

Sign orient2d(const Point2& a, const Point2& b, const Point2& c)
{
  return signOf(orient2dValue(a, b, c));
}

Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  return signOf(incircleValue(a, b, c, d));
}

} // namespace bezmesh
