// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry/QuadraticBSpline.h"

#include "Geometry/Constants.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <utility>

namespace bezmesh
{
namespace
{
void requireFiniteValue(double value, const char* where, const char* what)
{
  if (!std::isfinite(value))
  {
    throw InputError(std::string(where) + ": " + what + " is NaN or infinite");
  }
}

// A quadratic Bezier piece held by value: the intersection search halves pieces millions
// of times, and its adjacency test needs the shared end point kept bit for bit.
using Quad = std::array<Point2, 3>;

std::pair<Quad, Quad> halve(const Quad& c)
{
  const Point2 left = 0.5 * (c[0] + c[1]);
  const Point2 right = 0.5 * (c[1] + c[2]);
  const Point2 middle = 0.5 * (left + right);
  return { Quad{ { c[0], left, middle } }, Quad{ { middle, right, c[2] } } };
}

Quad toQuad(const BezierCurve& curve)
{
  return Quad{ { curve.controlPoint(0), curve.controlPoint(1), curve.controlPoint(2) } };
}

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b)
{
  const Point2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0)
  {
    return (p - a).norm();
  }
  const double s = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

// How far the piece is from its chord segment (a bound: the curve is within half of it).
double chordDeviation(const Quad& c)
{
  return distanceToSegment(c[1], c[0], c[2]);
}

Eigen::AlignedBox2d boundsOf(const Quad& c)
{
  Eigen::AlignedBox2d box(c[0]);
  box.extend(c[1]);
  box.extend(c[2]);
  return box;
}

// The line through edge e of `own` has all of `other` strictly on the side away from own.
bool edgeSeparates(const Quad& own, int e, const Quad& other)
{
  const Point2& p = own[e];
  const Point2& q = own[nextSlot(e)];
  if (p == q)
  {
    return false;
  }
  const Sign ownSide = orient2d(p, q, own[previousSlot(e)]);
  const Sign first = orient2d(p, q, other[0]);
  if (first == Sign::Zero || first == ownSide)
  {
    return false;
  }
  return orient2d(p, q, other[1]) == first && orient2d(p, q, other[2]) == first;
}

// Conservative: true only if the control triangles are disjoint (exact signs).
bool controlTrianglesSeparated(const Quad& a, const Quad& b)
{
  if (!boundsOf(a).intersects(boundsOf(b)))
  {
    return true;
  }
  for (int e = 0; e < 3; ++e)
  {
    if (edgeSeparates(a, e, b) || edgeSeparates(b, e, a))
    {
      return true;
    }
  }
  return false;
}

int signOf(Sign s)
{
  return static_cast<int>(s);
}

bool onSegment(const Point2& a, const Point2& b, const Point2& p)
{
  // p is known to be collinear with a, b.
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
    std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a, b] and [c, d] share a point (exact).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const int o1 = signOf(orient2d(a, b, c));
  const int o2 = signOf(orient2d(a, b, d));
  const int o3 = signOf(orient2d(c, d, a));
  const int o4 = signOf(orient2d(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0)
  {
    return true;
  }
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
    (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

// Two pieces that share their apex q: a ends at q, b starts at q. Each lies in the cone
// its control points span from q; the cones meet only at q if some line through q along
// one of their rays has one cone on each side (rays on the line must point away from
// each other). Exact signs; false means "could not separate", not "they meet".
bool conesMeetOnlyAtApex(const Point2& q, const std::vector<Point2>& raysA,
  const std::vector<Point2>& raysB)
{
  if (raysA.empty() || raysB.empty())
  {
    return true;
  }
  for (int owner = 0; owner < 2; ++owner)
  {
    const std::vector<Point2>& own = owner == 0 ? raysA : raysB;
    const std::vector<Point2>& other = owner == 0 ? raysB : raysA;
    for (const Point2& r : own)
    {
      bool ownLeft = false;
      bool ownRight = false;
      bool ownOpposite = false;
      for (const Point2& x : own)
      {
        const Sign s = orient2d(q, r, x);
        ownLeft = ownLeft || s == Sign::Positive;
        ownRight = ownRight || s == Sign::Negative;
        ownOpposite = ownOpposite || (s == Sign::Zero && (r - q).dot(x - q) < 0.0);
      }
      if (ownLeft && ownRight)
      {
        continue;
      }
      for (int sigma : { 1, -1 })
      {
        if ((sigma == 1 && ownRight) || (sigma == -1 && ownLeft))
        {
          continue;
        }
        bool separated = true;
        for (const Point2& y : other)
        {
          const int s = signOf(orient2d(q, r, y));
          const bool blocked = s == sigma ||
            (s == 0 && ((r - q).dot(y - q) > 0.0 || ownOpposite));
          if (blocked)
          {
            separated = false;
            break;
          }
        }
        if (separated)
        {
          return true;
        }
      }
    }
  }
  return false;
}

std::vector<Point2> raysFrom(const Point2& q, const Quad& c)
{
  std::vector<Point2> rays;
  for (const Point2& p : c)
  {
    if (p != q)
    {
      rays.push_back(p);
    }
  }
  return rays;
}

// A piece whose control points are collinear with the middle one beyond an end runs back
// over itself.
bool foldsBack(const Quad& c)
{
  return orient2d(c[0], c[1], c[2]) == Sign::Zero && (c[1] - c[0]).dot(c[2] - c[1]) < 0.0;
}

Point2 foldTip(const Quad& c)
{
  const Point2 second = c[0] - 2.0 * c[1] + c[2];
  const double t = (c[0] - c[1]).dot(second) / second.squaredNorm();
  const double s = 1.0 - t;
  return s * s * c[0] + 2.0 * s * t * c[1] + t * t * c[2];
}

// Whether two boxes come within margin of each other: pieces farther apart cannot meet,
// so the search need not start on them (which keeps it near linear for long curves).
bool boxesNear(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b, double margin)
{
  return a.min().x() <= b.max().x() + margin && b.min().x() <= a.max().x() + margin &&
    a.min().y() <= b.max().y() + margin && b.min().y() <= a.max().y() + margin;
}

struct PiecePair
{
  Quad A;
  Quad B;
  int pieceA;
  int pieceB;
  int Depth;
  bool Adjacent; // A ends exactly where B starts
};

constexpr int MaxDepth = 64;
constexpr long MaxVisits = 4000000;

double segmentDistance(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  if (segmentsIntersect(a, b, c, d))
  {
    return 0.0;
  }
  return std::min({ distanceToSegment(a, c, d), distanceToSegment(b, c, d),
    distanceToSegment(c, a, b), distanceToSegment(d, a, b) });
}

// Two leaves (pieces within the resolution of their chords) meet if their chords cross
// (exact), or, when touchDistance >= 0, if the chords come within touchDistance.
bool leavesMeet(const Quad& a, const Quad& b, double touchDistance)
{
  if (touchDistance < 0.0)
  {
    return segmentsIntersect(a[0], a[2], b[0], b[2]);
  }
  return segmentDistance(a[0], a[2], b[0], b[2]) <= touchDistance;
}

// The subdivision search shared by findSelfIntersection and findCurveIntersection (see
// findSelfIntersection for the method).
SelfIntersection searchPiecePairs(
  std::vector<PiecePair> work, double resolution, double touchDistance, const char* where)
{
  SelfIntersection result;
  long visits = 0;
  while (!work.empty())
  {
    if (++visits > MaxVisits)
    {
      result.status = Status::error(StatusCode::BudgetExhausted,
        std::string(where) + ": subdivision budget exhausted; undecided");
      return result;
    }
    const PiecePair pair = work.back();
    work.pop_back();
    if (pair.Adjacent)
    {
      const Point2& apex = pair.A[2];
      if (conesMeetOnlyAtApex(apex, raysFrom(apex, pair.A), raysFrom(apex, pair.B)))
      {
        continue;
      }
      if (pair.Depth >= MaxDepth)
      {
        result.status = Status::error(StatusCode::BudgetExhausted,
          std::string(where) + ": pieces " + std::to_string(pair.pieceA) + " and " +
            std::to_string(pair.pieceB) + " could not be separated near their shared point");
        return result;
      }
      const auto [a1, a2] = halve(pair.A);
      const auto [b1, b2] = halve(pair.B);
      const int d = pair.Depth + 1;
      work.push_back({ a2, b1, pair.pieceA, pair.pieceB, d, true });
      work.push_back({ a1, b1, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a1, b2, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a2, b2, pair.pieceA, pair.pieceB, d, false });
      continue;
    }
    if (controlTrianglesSeparated(pair.A, pair.B))
    {
      continue;
    }
    const bool aLeaf = chordDeviation(pair.A) <= resolution || pair.Depth >= MaxDepth;
    const bool bLeaf = chordDeviation(pair.B) <= resolution || pair.Depth >= MaxDepth;
    if (aLeaf && bLeaf)
    {
      if (leavesMeet(pair.A, pair.B, touchDistance))
      {
        result.found = true;
        result.pieceA = pair.pieceA;
        result.pieceB = pair.pieceB;
        result.location = 0.25 * (pair.A[0] + pair.A[2] + pair.B[0] + pair.B[2]);
        return result;
      }
      continue;
    }
    const int d = pair.Depth + 1;
    if (aLeaf)
    {
      const auto [b1, b2] = halve(pair.B);
      work.push_back({ pair.A, b1, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ pair.A, b2, pair.pieceA, pair.pieceB, d, false });
    }
    else if (bLeaf)
    {
      const auto [a1, a2] = halve(pair.A);
      work.push_back({ a1, pair.B, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a2, pair.B, pair.pieceA, pair.pieceB, d, false });
    }
    else
    {
      const auto [a1, a2] = halve(pair.A);
      const auto [b1, b2] = halve(pair.B);
      work.push_back({ a1, b1, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a1, b2, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a2, b1, pair.pieceA, pair.pieceB, d, false });
      work.push_back({ a2, b2, pair.pieceA, pair.pieceB, d, false });
    }
  }
  result.status = Status::ok();
  return result;
}

void simplifyChain(const PointList& points, const std::vector<int>& chain, double tolerance,
  std::vector<bool>& keep)
{
  std::vector<std::pair<int, int>> ranges{ { 0, static_cast<int>(chain.size()) - 1 } };
  while (!ranges.empty())
  {
    const auto [first, last] = ranges.back();
    ranges.pop_back();
    double worst = -1.0;
    int worstAt = -1;
    for (int k = first + 1; k < last; ++k)
    {
      const double d =
        distanceToSegment(points[chain[k]], points[chain[first]], points[chain[last]]);
      if (d > worst)
      {
        worst = d;
        worstAt = k;
      }
    }
    if (worstAt >= 0 && worst > tolerance)
    {
      keep[chain[worstAt]] = true;
      ranges.emplace_back(first, worstAt);
      ranges.emplace_back(worstAt, last);
    }
  }
}
} // namespace

// ---------------------------------------------------------------------------------------
QuadraticBSpline::QuadraticBSpline(PointList deBoorPoints, std::vector<double> knots, bool closed)
  : Closed(closed)
  , Points(std::move(deBoorPoints))
  , Knots(std::move(knots))
{
  const char* where = "QuadraticBSpline";
  const std::size_t n = this->Points.size();
  if (n < 3)
  {
    throw InputError(std::string(where) + ": needs at least 3 de Boor points, got " +
      std::to_string(n));
  }
  const std::size_t expected = closed ? n + 1 : n - 1;
  if (this->Knots.size() != expected)
  {
    throw InputError(std::string(where) + ": " + (closed ? "a closed" : "an open") +
      " spline with " + std::to_string(n) + " de Boor points needs " +
      std::to_string(expected) + " knots, got " + std::to_string(this->Knots.size()));
  }
  requireFinite(this->Points, where);
  for (std::size_t i = 0; i < this->Knots.size(); ++i)
  {
    requireFiniteValue(this->Knots[i], where, ("knot " + std::to_string(i)).c_str());
    if (i > 0 && !(this->Knots[i - 1] < this->Knots[i]))
    {
      throw InputError(std::string(where) + ": knots must be strictly increasing, but knot " +
        std::to_string(i) + " (" + std::to_string(this->Knots[i]) + ") does not exceed knot " +
        std::to_string(i - 1) + " (" + std::to_string(this->Knots[i - 1]) + ")");
    }
  }
}

QuadraticBSpline QuadraticBSpline::uniformClosed(PointList deBoorPoints)
{
  std::vector<double> knots(deBoorPoints.size() + 1);
  for (std::size_t i = 0; i < knots.size(); ++i)
  {
    knots[i] = static_cast<double>(i);
  }
  return QuadraticBSpline(std::move(deBoorPoints), std::move(knots), true);
}

QuadraticBSpline QuadraticBSpline::uniformOpen(PointList deBoorPoints)
{
  std::vector<double> knots(deBoorPoints.size() < 2 ? 0 : deBoorPoints.size() - 1);
  for (std::size_t i = 0; i < knots.size(); ++i)
  {
    knots[i] = static_cast<double>(i);
  }
  return QuadraticBSpline(std::move(deBoorPoints), std::move(knots), false);
}

// ---------------------------------------------------------------------------------------
double QuadraticBSpline::intervalLength(int j) const
{
  const int m = this->pieceCount();
  if (this->Closed)
  {
    const int r = ((j % m) + m) % m;
    return this->Knots[r + 1] - this->Knots[r];
  }
  // The clamped end knots make the intervals beyond the ends empty.
  return (j < 0 || j >= m) ? 0.0 : this->Knots[j + 1] - this->Knots[j];
}

int QuadraticBSpline::pointIndex(int j) const
{
  const int n = this->deBoorPointCount();
  return this->Closed ? ((j % n) + n) % n : j;
}

double QuadraticBSpline::wrap(double t) const
{
  const double first = this->Knots.front();
  const double last = this->Knots.back();
  if (!this->Closed || (first <= t && t < last))
  {
    return t;
  }
  const double period = last - first;
  double s = std::fmod(t - first, period);
  if (s < 0.0)
  {
    s += period;
  }
  const double wrapped = first + s;
  return wrapped < last ? wrapped : first;
}

int QuadraticBSpline::pieceAt(double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::pieceAt", "parameter");
  const double u = this->wrap(t);
  const auto after = std::upper_bound(this->Knots.begin(), this->Knots.end(), u);
  const int piece = static_cast<int>(after - this->Knots.begin()) - 1;
  return std::clamp(piece, 0, this->pieceCount() - 1);
}

// First level of de Boor's triangle on piece k: t = u_k gives q0 = q_k, and the curve is
// (1 - c) q0 + c q1 with c = (t - u_k) / h_k.
void QuadraticBSpline::deBoorLevels(int piece, double t, Point2& q0, Point2& q1) const
{
  const int mid = this->middlePointIndex(piece);
  const Point2& p0 = this->Points[this->pointIndex(mid - 1)];
  const Point2& p1 = this->Points[this->pointIndex(mid)];
  const Point2& p2 = this->Points[this->pointIndex(mid + 1)];
  const double before = this->intervalLength(piece - 1);
  const double here = this->intervalLength(piece);
  const double after = this->intervalLength(piece + 1);
  const double local = t - this->Knots[piece];
  const double a = (local + before) / (before + here);
  const double b = local / (here + after);
  q0 = (1.0 - a) * p0 + a * p1;
  q1 = (1.0 - b) * p1 + b * p2;
}

Point2 QuadraticBSpline::evaluateOnPiece(int piece, double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::evaluateOnPiece", "parameter");
  Point2 q0;
  Point2 q1;
  this->deBoorLevels(piece, t, q0, q1);
  const double c = (t - this->Knots[piece]) / this->intervalLength(piece);
  return (1.0 - c) * q0 + c * q1;
}

Point2 QuadraticBSpline::derivativeOnPiece(int piece, double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::derivativeOnPiece", "parameter");
  Point2 q0;
  Point2 q1;
  this->deBoorLevels(piece, t, q0, q1);
  return 2.0 * (q1 - q0) / this->intervalLength(piece);
}

Point2 QuadraticBSpline::evaluate(double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::evaluate", "parameter");
  const double u = this->wrap(t);
  return this->evaluateOnPiece(this->pieceAt(u), u);
}

Point2 QuadraticBSpline::derivative(double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::derivative", "parameter");
  const double u = this->wrap(t);
  return this->derivativeOnPiece(this->pieceAt(u), u);
}

BSplineBasis QuadraticBSpline::basis(double t) const
{
  requireFiniteValue(t, "QuadraticBSpline::basis", "parameter");
  const double u = this->wrap(t);
  BSplineBasis result;
  result.piece = this->pieceAt(u);
  const int k = result.piece;
  const int mid = this->middlePointIndex(k);
  const double before = this->intervalLength(k - 1);
  const double here = this->intervalLength(k);
  const double after = this->intervalLength(k + 1);
  const double local = u - this->Knots[k];
  const double a = (local + before) / (before + here);
  const double b = local / (here + after);
  const double c = local / here;
  result.indices = { { this->pointIndex(mid - 1), this->pointIndex(mid),
    this->pointIndex(mid + 1) } };
  result.weights = { { (1.0 - c) * (1.0 - a), (1.0 - c) * a + c * (1.0 - b), c * b } };
  return result;
}

Point2 QuadraticBSpline::knotPoint(int i) const
{
  const int m = this->pieceCount();
  if (this->Closed && i == m)
  {
    i = 0; // bit for bit the same point as q_0
  }
  const auto [start, end] = this->knotLeg(i);
  const double before = this->intervalLength(i - 1);
  const double f = before / (before + this->intervalLength(i));
  return (1.0 - f) * start + f * end;
}

PointList QuadraticBSpline::knotPoints() const
{
  const int count = this->Closed ? this->pieceCount() : this->pieceCount() + 1;
  PointList points;
  points.reserve(count);
  for (int i = 0; i < count; ++i)
  {
    points.push_back(this->knotPoint(i));
  }
  return points;
}

BezierCurve QuadraticBSpline::bezierPiece(int piece) const
{
  return BezierCurve({ this->knotPoint(piece),
    this->Points[this->pointIndex(this->middlePointIndex(piece))], this->knotPoint(piece + 1) });
}

// ---------------------------------------------------------------------------------------
int QuadraticBSpline::insertKnot(double t)
{
  const char* where = "QuadraticBSpline::insertKnot";
  requireFiniteValue(t, where, "parameter");
  if (!this->Closed && !(this->Knots.front() <= t && t <= this->Knots.back()))
  {
    throw InputError(std::string(where) + ": parameter " + std::to_string(t) +
      " is outside the open spline's range [" + std::to_string(this->Knots.front()) + ", " +
      std::to_string(this->Knots.back()) + "]");
  }
  const double u = this->wrap(t);
  const int k = this->pieceAt(u);
  if (u == this->Knots[k] || u == this->Knots[k + 1])
  {
    throw InputError(std::string(where) + ": parameter " + std::to_string(t) +
      " coincides with an existing knot");
  }
  // Boehm: the middle point of piece k is replaced by the two first-level de Boor points.
  Point2 left;
  Point2 right;
  this->deBoorLevels(k, u, left, right);
  const int mid = this->middlePointIndex(k);
  this->Points[mid] = left;
  this->Points.insert(this->Points.begin() + mid + 1, right);
  this->Knots.insert(this->Knots.begin() + k + 1, u);
  return k + 1;
}

// ---------------------------------------------------------------------------------------
ControlPointFit QuadraticBSpline::fitControlPoints(
  const PointList& samples, const std::vector<double>& parameters) const
{
  return ControlPointFitter(*this, parameters).fit(samples); // fit checks the sample count
}

struct ControlPointFitter::Factorization
{
  Eigen::SparseMatrix<double> design;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
};

namespace
{
const char* const FitWhere = "QuadraticBSpline::fitControlPoints";

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
} // namespace

ControlPointFitter::ControlPointFitter(
  const QuadraticBSpline& frame, const std::vector<double>& parameters)
  : Frame(frame)
  , Parameters(parameters)
{
  const char* where = FitWhere;
  const int n = frame.deBoorPointCount();
  const int m = static_cast<int>(parameters.size());
  if (m < n)
  {
    throw InputError(std::string(where) + ": needs at least " + std::to_string(n) +
      " samples (one per de Boor point), got " + std::to_string(m));
  }
  const std::vector<double>& knots = frame.knots();
  for (int k = 0; k < m; ++k)
  {
    requireFiniteValue(parameters[k], where, ("parameter " + std::to_string(k)).c_str());
    if (!frame.isClosed() && !(knots.front() <= parameters[k] && parameters[k] <= knots.back()))
    {
      throw InputError(std::string(where) + ": parameter " + std::to_string(k) + " (" +
        std::to_string(parameters[k]) + ") is outside the open spline's range");
    }
  }

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(3 * m);
  for (int k = 0; k < m; ++k)
  {
    const BSplineBasis b = frame.basis(parameters[k]);
    for (int j = 0; j < 3; ++j)
    {
      entries.emplace_back(k, b.indices[j], b.weights[j]);
    }
  }
  auto normal = std::make_shared<Factorization>();
  normal->design.resize(m, n);
  normal->design.setFromTriplets(entries.begin(), entries.end()); // sums duplicates (n = 3 wraps)
  normal->design.makeCompressed();

  // Normal equations: the B-spline design matrix is banded (cyclically for a closed loop)
  // and well conditioned for samples spread over every knot interval, so a sparse
  // Cholesky factorisation of the small banded product is accurate, and much cheaper than
  // a sparse QR of the tall design matrix.
  // A knot interval without enough samples shows as a (near) zero pivot.
  const Eigen::SparseMatrix<double> product = normal->design.transpose() * normal->design;
  normal->ldlt.compute(product);
  const double largest = product.coeffs().cwiseAbs().maxCoeff();
  if (normal->ldlt.info() != Eigen::Success || normal->ldlt.vectorD().minCoeff() <= 1e-12 * largest)
  {
    this->Singular = Status::error(StatusCode::Degenerate,
      std::string(where) + ": the samples do not determine all " + std::to_string(n) +
        " de Boor points (a singular fit); some knot interval has too few samples");
    return;
  }
  this->Normal = std::move(normal);
}

bool ControlPointFitter::fits(
  const QuadraticBSpline& frame, const std::vector<double>& parameters) const
{
  return frame.isClosed() == this->Frame.isClosed() &&
    sameBits(frame.knots(), this->Frame.knots()) && sameBits(parameters, this->Parameters);
}

ControlPointFit ControlPointFitter::fit(const PointList& samples) const
{
  const char* where = FitWhere;
  const int m = static_cast<int>(this->Parameters.size());
  if (static_cast<int>(samples.size()) != m)
  {
    throw InputError(std::string(where) + ": " + std::to_string(samples.size()) +
      " samples but " + std::to_string(m) + " parameters");
  }
  requireFinite(samples, where);
  if (!this->Normal)
  {
    return ControlPointFit{ this->Frame, 0.0, 0.0, this->Singular };
  }
  Eigen::MatrixX2d rhs(m, 2);
  for (int k = 0; k < m; ++k)
  {
    rhs.row(k) = samples[k].transpose();
  }
  const Eigen::MatrixX2d solution =
    this->Normal->ldlt.solve(Eigen::MatrixX2d(this->Normal->design.transpose() * rhs));
  const int n = this->Frame.deBoorPointCount();
  PointList fitted(n);
  for (int j = 0; j < n; ++j)
  {
    fitted[j] = solution.row(j).transpose();
  }
  ControlPointFit result{ QuadraticBSpline(std::move(fitted), this->Frame.knots(),
                            this->Frame.isClosed()),
    0.0, 0.0, Status::ok() };
  // C(t_k) by the basis of the design matrix (evaluate would find every piece again).
  const Eigen::MatrixX2d onCurve = this->Normal->design * solution;
  double sum2 = 0.0;
  for (int k = 0; k < m; ++k)
  {
    const double r = (onCurve.row(k) - rhs.row(k)).norm();
    result.maxResidual = std::max(result.maxResidual, r);
    sum2 += r * r;
  }
  result.rmsResidual = std::sqrt(sum2 / m);
  return result;
}

// ---------------------------------------------------------------------------------------
void QuadraticBSpline::requireSlidableKnot(int i, const char* where) const
{
  const int m = this->pieceCount();
  const int first = this->Closed ? 0 : 1;
  const int last = m - 1;
  if (i < first || i > last)
  {
    throw InputError(std::string(where) + ": knot " + std::to_string(i) +
      " cannot slide; valid knots are " + std::to_string(first) + ".." + std::to_string(last) +
      (this->Closed ? "" : " (the end knots of an open spline are fixed)"));
  }
}

std::pair<Point2, Point2> QuadraticBSpline::knotLeg(int i) const
{
  const int end = this->Closed ? i : i + 1;
  return { this->Points[this->pointIndex(end - 1)], this->Points[this->pointIndex(end)] };
}

double QuadraticBSpline::knotFraction(int i) const
{
  const double before = this->intervalLength(i - 1);
  return before / (before + this->intervalLength(i));
}

void QuadraticBSpline::slideKnot(int i, double newKnot)
{
  const char* where = "QuadraticBSpline::slideKnot";
  this->requireSlidableKnot(i, where);
  requireFiniteValue(newKnot, where, "new knot");
  const double lower = this->Knots[i] - this->intervalLength(i - 1);
  const double upper = this->Knots[i] + this->intervalLength(i);
  if (!(lower < newKnot && newKnot < upper))
  {
    throw InputError(std::string(where) + ": knot " + std::to_string(i) +
      " must stay strictly between its neighbours " + std::to_string(lower) + " and " +
      std::to_string(upper) + ", got " + std::to_string(newKnot));
  }
  const int m = this->pieceCount();
  if (this->Closed && i == 0)
  {
    // Knot 0 is also knot m, one period on: move both, keeping the period.
    const double shiftedLast = this->Knots[m] + (newKnot - this->Knots[0]);
    if (!(this->Knots[m - 1] < shiftedLast && newKnot < this->Knots[1]))
    {
      throw InputError(std::string(where) + ": knot 0 moved to " + std::to_string(newKnot) +
        " leaves no room for the last interval after rounding");
    }
    this->Knots[0] = newKnot;
    this->Knots[m] = shiftedLast;
    return;
  }
  this->Knots[i] = newKnot;
}

void QuadraticBSpline::slideKnotToFraction(int i, double fraction)
{
  const char* where = "QuadraticBSpline::slideKnotToFraction";
  this->requireSlidableKnot(i, where);
  requireFiniteValue(fraction, where, "fraction");
  if (!(0.0 < fraction && fraction < 1.0))
  {
    throw InputError(std::string(where) + ": fraction must be strictly between 0 and 1, got " +
      std::to_string(fraction));
  }
  const double lower = this->Knots[i] - this->intervalLength(i - 1);
  const double span = this->intervalLength(i - 1) + this->intervalLength(i);
  this->slideKnot(i, lower + fraction * span);
}

KnotSlide QuadraticBSpline::slideKnotToward(int i, const Point2& target)
{
  const char* where = "QuadraticBSpline::slideKnotToward";
  this->requireSlidableKnot(i, where);
  if (!isFinite(target))
  {
    throw InputError(std::string(where) + ": target is NaN or infinite");
  }
  KnotSlide result;
  const auto [start, end] = this->knotLeg(i);
  const Point2 leg = end - start;
  const double length2 = leg.squaredNorm();
  if (length2 == 0.0)
  {
    result.status = Status::error(StatusCode::Degenerate,
      std::string(where) + ": the de Boor leg of knot " + std::to_string(i) + " has zero length");
    return result;
  }
  result.fraction = (target - start).dot(leg) / length2;
  result.distanceToLeg = std::abs(cross(leg, target - start)) / std::sqrt(length2);
  const double lower = this->Knots[i] - this->intervalLength(i - 1);
  const double newKnot =
    lower + result.fraction * (this->intervalLength(i - 1) + this->intervalLength(i));
  const double upper = this->Knots[i] + this->intervalLength(i);
  if (!(0.0 < result.fraction && result.fraction < 1.0 && lower < newKnot && newKnot < upper))
  {
    result.status = Status::error(StatusCode::Degenerate,
      std::string(where) + ": the target projects to fraction " + std::to_string(result.fraction) +
        " of the leg of knot " + std::to_string(i) + ", not strictly inside it");
    return result;
  }
  this->slideKnot(i, newKnot);
  result.status = Status::ok();
  return result;
}

// ---------------------------------------------------------------------------------------
std::vector<int> douglasPeucker(const PointList& points, double tolerance, bool closed)
{
  const char* where = "douglasPeucker";
  if (!std::isfinite(tolerance) || tolerance < 0.0)
  {
    throw InputError(std::string(where) + ": tolerance must be finite and >= 0, got " +
      std::to_string(tolerance));
  }
  requireFinite(points, where);
  const int n = static_cast<int>(points.size());
  if (n <= 2)
  {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i)
    {
      all[i] = i;
    }
    return all;
  }
  std::vector<bool> keep(n, false);
  if (!closed)
  {
    keep[0] = keep[n - 1] = true;
    std::vector<int> chain(n);
    for (int i = 0; i < n; ++i)
    {
      chain[i] = i;
    }
    simplifyChain(points, chain, tolerance, keep);
  }
  else
  {
    // Quadratic, but exact and deterministic; control polygons are small.
    int a = 0;
    int b = 0;
    double farthest = -1.0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = i + 1; j < n; ++j)
      {
        const double d2 = (points[i] - points[j]).squaredNorm();
        if (d2 > farthest)
        {
          farthest = d2;
          a = i;
          b = j;
        }
      }
    }
    keep[a] = true;
    if (farthest == 0.0)
    {
      return { a };
    }
    keep[b] = true;
    std::vector<int> forward;
    for (int i = a; i <= b; ++i)
    {
      forward.push_back(i);
    }
    std::vector<int> backward;
    for (int i = b; i <= a + n; ++i)
    {
      backward.push_back(i % n);
    }
    simplifyChain(points, forward, tolerance, keep);
    simplifyChain(points, backward, tolerance, keep);
  }
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
  {
    if (keep[i])
    {
      kept.push_back(i);
    }
  }
  return kept;
}

std::vector<int> QuadraticBSpline::simplifiedControlPolygon(double tolerance) const
{
  return douglasPeucker(this->Points, tolerance, this->Closed);
}

// ---------------------------------------------------------------------------------------
// Method: every pair of pieces is tested. Disjoint control triangles (exact separating
// axis test with orient2d) cannot meet. Otherwise both are halved by de Casteljau and the
// overlapping sub-pairs are tested again, until a sub-curve lies within the resolution of
// its chord; two such leaves meet if their chords do (exact segment test). Pieces that
// share a knot point are split around it: the two sub-curves touching the shared point
// are done once their control cones from that point are separated by a line (exact), the
// other sub-pairs go through the general test.
namespace
{
// Diagonal of the box of all de Boor points of the curves: the scale of resolutions.
double deBoorDiameter(std::initializer_list<const QuadraticBSpline*> curves)
{
  Eigen::AlignedBox2d box((*curves.begin())->deBoorPoint(0));
  for (const QuadraticBSpline* curve : curves)
  {
    for (const Point2& p : curve->deBoorPoints())
    {
      box.extend(p);
    }
  }
  return box.diagonal().norm();
}
}

SelfIntersection QuadraticBSpline::findSelfIntersection(double relativeResolution) const
{
  return this->findSelfIntersection(relativeResolution, 0, this->pieceCount() - 1);
}

SelfIntersection QuadraticBSpline::findSelfIntersection(
  double relativeResolution, int firstPiece, int lastPiece) const
{
  const char* where = "QuadraticBSpline::findSelfIntersection";
  if (firstPiece > lastPiece)
  {
    throw InputError(std::string(where) + ": the first piece comes after the last");
  }
  if (!std::isfinite(relativeResolution) || relativeResolution <= 0.0)
  {
    throw InputError(std::string(where) + ": relative resolution must be finite and > 0");
  }
  SelfIntersection result;
  const double diameter = deBoorDiameter({ this });
  if (diameter == 0.0)
  {
    result.status = Status::error(StatusCode::Degenerate,
      std::string(where) + ": all de Boor points coincide");
    return result;
  }
  const double resolution = relativeResolution * diameter;
  const int count = this->pieceCount();
  std::vector<Quad> pieces;
  pieces.reserve(count);
  for (int i = 0; i < count; ++i)
  {
    pieces.push_back(toQuad(this->bezierPiece(i)));
  }

  // The pieces searched, ascending; all of them for the whole search.
  std::vector<char> chosen(count, 0);
  for (int k = firstPiece; k <= lastPiece && k - firstPiece < count; ++k)
  {
    const int i = this->Closed ? ((k % count) + count) % count : std::clamp(k, 0, count - 1);
    chosen[i] = 1;
  }
  std::vector<int> chosenPieces;
  for (int i = 0; i < count; ++i)
  {
    if (chosen[i])
    {
      chosenPieces.push_back(i);
    }
  }
  for (const int i : chosenPieces)
  {
    if (foldsBack(pieces[i]))
    {
      result.found = true;
      result.pieceA = result.pieceB = i;
      result.location = foldTip(pieces[i]);
      return result;
    }
  }

  std::vector<Eigen::AlignedBox2d> boxes;
  boxes.reserve(count);
  for (const Quad& q : pieces)
  {
    boxes.push_back(boundsOf(q));
  }
  // Pairs (i, j), i < j, in the same order as the whole search makes them.
  std::vector<PiecePair> work;
  auto addPair = [&](int i, int j)
  {
    if (j == i + 1)
    {
      work.push_back({ pieces[i], pieces[j], i, j, 0, true });
    }
    else if (this->Closed && i == 0 && j == count - 1)
    {
      work.push_back({ pieces[j], pieces[i], j, i, 0, true });
    }
    else if (boxesNear(boxes[i], boxes[j], 0.0))
    {
      work.push_back({ pieces[i], pieces[j], i, j, 0, false });
    }
  };
  for (int i = 0; i < count; ++i)
  {
    if (chosen[i])
    {
      for (int j = i + 1; j < count; ++j)
      {
        addPair(i, j);
      }
      continue;
    }
    for (auto j = std::upper_bound(chosenPieces.begin(), chosenPieces.end(), i);
         j != chosenPieces.end(); ++j)
    {
      addPair(i, *j);
    }
  }

  return searchPiecePairs(std::move(work), resolution, -1.0, where);
}

// Same search over the piece pairs (one piece of each curve). Chained: a's last piece and
// b's first piece share their end point when it is bit-identical (and b's last and a's
// first), and go through the apex test of adjacent pieces.
CurveIntersection findCurveIntersection(const QuadraticBSpline& a, const QuadraticBSpline& b,
  bool chained, double relativeResolution)
{
  const char* where = "findCurveIntersection";
  if (!std::isfinite(relativeResolution) || relativeResolution <= 0.0)
  {
    throw InputError(std::string(where) + ": relative resolution must be finite and > 0");
  }
  CurveIntersection result;
  const double diameter = deBoorDiameter({ &a, &b });
  if (diameter == 0.0)
  {
    result.status = Status::error(StatusCode::Degenerate,
      std::string(where) + ": all de Boor points coincide");
    return result;
  }
  const double resolution = relativeResolution * diameter;
  const int countA = a.pieceCount();
  const int countB = b.pieceCount();
  const bool chainAB = chained && !a.isClosed() && !b.isClosed() &&
    a.knotPoint(countA) == b.knotPoint(0);
  const bool chainBA = chained && !a.isClosed() && !b.isClosed() &&
    b.knotPoint(countB) == a.knotPoint(0);
  std::vector<Quad> piecesB;
  piecesB.reserve(countB);
  for (int j = 0; j < countB; ++j)
  {
    piecesB.push_back(toQuad(b.bezierPiece(j)));
  }
  std::vector<Eigen::AlignedBox2d> boxesB;
  boxesB.reserve(countB);
  for (const Quad& q : piecesB)
  {
    boxesB.push_back(boundsOf(q));
  }
  // Leaves meet within 2 resolution (leavesMeet); twice that is a safe margin.
  const double margin = 4.0 * resolution;
  std::vector<PiecePair> work;
  for (int i = 0; i < countA; ++i)
  {
    const Quad pieceA = toQuad(a.bezierPiece(i));
    const Eigen::AlignedBox2d boxA = boundsOf(pieceA);
    for (int j = 0; j < countB; ++j)
    {
      if (chainAB && i == countA - 1 && j == 0)
      {
        work.push_back({ pieceA, piecesB[j], i, j, 0, true });
      }
      else if (chainBA && i == 0 && j == countB - 1)
      {
        // The adjacent-pair test wants A to end where B starts: reverse both (exact).
        const Quad reversedA{ { pieceA[2], pieceA[1], pieceA[0] } };
        const Quad reversedB{ { piecesB[j][2], piecesB[j][1], piecesB[j][0] } };
        work.push_back({ reversedA, reversedB, i, j, 0, true });
      }
      else if (boxesNear(boxA, boxesB[j], margin))
      {
        work.push_back({ pieceA, piecesB[j], i, j, 0, false });
      }
    }
  }
  const SelfIntersection found =
    searchPiecePairs(std::move(work), resolution, 2.0 * resolution, where);
  result.found = found.found;
  result.pieceA = found.pieceA;
  result.pieceB = found.pieceB;
  result.location = found.location;
  result.status = found.status;
  return result;
}

bool QuadraticBSpline::isSelfIntersecting() const
{
  const SelfIntersection s = this->findSelfIntersection();
  return s.found || !s.status.isOk();
}

// ---------------------------------------------------------------------------------------
double QuadraticBSpline::signedArea() const
{
  if (!this->Closed)
  {
    throw InputError("QuadraticBSpline::signedArea: the spline is open and encloses no area");
  }
  // Relative to q_0, to keep the fan terms small (the area does not depend on the origin).
  const Point2 origin = this->knotPoint(0);
  double twiceFan = 0.0;
  double triangles = 0.0;
  for (int i = 0; i < this->pieceCount(); ++i)
  {
    const Point2 a = this->knotPoint(i) - origin;
    const Point2 d = this->Points[this->pointIndex(this->middlePointIndex(i))] - origin;
    const Point2 b = this->knotPoint(i + 1) - origin;
    twiceFan += cross(a, b);
    triangles += cross(d - a, b - a); // twice the signed control triangle
  }
  return 0.5 * twiceFan + triangles / 3.0;
}

Sign QuadraticBSpline::orientation() const
{
  const double area = this->signedArea();
  return area > 0.0 ? Sign::Positive : (area < 0.0 ? Sign::Negative : Sign::Zero);
}

} // namespace bezmesh
