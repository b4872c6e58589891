#include "Operations/Refinement.h"

#include "Mesh/IdMarks.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace bezmesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
} // namespace

double angleBetween(const Point2& u, const Point2& v)
{
  return std::atan2(std::abs(cross(u, v)), u.dot(v));
}

std::array<double, 3> triangleAngles(const Point2& a, const Point2& b, const Point2& c)
{
  return { { angleBetween(b - a, c - a), angleBetween(c - b, a - b),
    angleBetween(a - c, b - c) } };
}

AngleLowerBound::AngleLowerBound(double angle)
{
  if (angle > 0.0 && angle < 0.5 * Pi)
  {
    this->Slope = std::tan(angle) * (1.0 + 1e-9);
  }
}

bool AngleLowerBound::clearlyHolds(const Point2& a, const Point2& b, const Point2& c) const
{
  // angleBetween is atan2(|cross|, dot): above the bound when |cross| > tan(bound) dot, and
  // at least pi / 2 when dot <= 0 < |cross|.
  auto clearly = [this](const Point2& u, const Point2& v)
  {
    const double sine = std::abs(cross(u, v));
    const double cosine = u.dot(v);
    return cosine <= 0.0 ? sine > 0.0 : sine > this->Slope * cosine;
  };
  return this->Slope > 0.0 && clearly(b - a, c - a) && clearly(c - b, a - b) &&
    clearly(a - c, b - c);
}

Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c)
{
  const Point2 ab = b - a;
  const Point2 ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  const double ab2 = ab.squaredNorm();
  const double ac2 = ac.squaredNorm();
  return a + Point2(ac.y() * ab2 - ab.y() * ac2, ab.x() * ac2 - ac.x() * ab2) / d;
}

bool encroachesLens(const Point2& a, const Point2& d, const Point2& b, const Point2& p)
{
  if (p == a || p == b)
  {
    return false;
  }
  if ((a - p).dot(b - p) < 0.0)
  {
    return true;
  }
  const Sign o1 = orient2d(a, d, p);
  const Sign o2 = orient2d(d, b, p);
  const Sign o3 = orient2d(b, a, p);
  return o1 != Sign::Zero && o1 == o2 && o2 == o3;
}

double pieceTurn(const Point2& a, const Point2& d, const Point2& b)
{
  return std::max(angleBetween(d - a, b - a), angleBetween(d - b, a - b));
}

// --- Construction ------------------------------------------------------------------------

LogicalTriangulation::LogicalTriangulation(Boundary boundary)
  : Curves(std::move(boundary))
{
  Point2 low(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Point2 high = -low;
  for (const BoundaryLoop& loop : this->Curves)
  {
    for (const QuadraticBSpline& s : loop.curves)
    {
      for (const Point2& p : s.deBoorPoints())
      {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
    }
  }
  const Point2 centre = 0.5 * (low + high);
  const double extent = std::max((high - low).maxCoeff(), 1e-300);
  // An enclosing triangle far outside: its corners take part in the Delaunay flips only
  // until the outside is removed; exact predicates make the distance harmless.
  const double r = 64.0 * extent;
  const int s0 = this->addVertex(centre + Point2(-2.0 * r, -r));
  const int s1 = this->addVertex(centre + Point2(2.0 * r, -r));
  const int s2 = this->addVertex(centre + Point2(0.0, 2.0 * r));
  for (int v : { s0, s1, s2 })
  {
    this->Vertices[v].auxiliary = true;
  }
  this->newTriangle(s0, s1, s2);

  this->CurveEnds.resize(this->Curves.size());
  for (std::size_t l = 0; l < this->Curves.size(); ++l)
  {
    const BoundaryLoop& loop = this->Curves[l];
    this->CurveEnds[l].assign(loop.curves.size(), { { -1, -1 } });
    int chainStart = -1; // first vertex of the loop's first open curve
    int previousEnd = -1;
    for (std::size_t c = 0; c < loop.curves.size(); ++c)
    {
      const QuadraticBSpline& s = loop.curves[c];
      const int pieces = s.pieceCount();
      std::vector<int> ids;
      for (int i = 0; i < pieces; ++i)
      {
        if (i == 0 && c == 0 && !s.isClosed())
        {
          const int v = this->insertPoint(s.knotPoint(0), this->LastTriangle, nullptr);
          this->Vertices[v].boundary = true;
          ids.push_back(v);
          chainStart = v;
          continue;
        }
        if (i == 0 && previousEnd >= 0)
        {
          ids.push_back(previousEnd);
          continue;
        }
        const int v = this->insertPoint(s.knotPoint(i), this->LastTriangle, nullptr);
        this->Vertices[v].boundary = true;
        ids.push_back(v);
      }
      if (s.isClosed())
      {
        ids.push_back(ids.front());
      }
      else
      {
        const bool lastCurve = c + 1 == loop.curves.size();
        int endVertex = lastCurve ? chainStart : -1;
        if (endVertex < 0)
        {
          endVertex = this->insertPoint(s.knotPoint(pieces), this->LastTriangle, nullptr);
          this->Vertices[endVertex].boundary = true;
        }
        ids.push_back(endVertex);
        this->Vertices[ids.front()].corner = true;
        this->Vertices[endVertex].corner = true;
        this->CurveEnds[l][c] = { { ids.front(), endVertex } };
        previousEnd = endVertex;
      }
      for (int i = 0; i < pieces; ++i)
      {
        Segment seg;
        seg.a = ids[i];
        seg.b = ids[i + 1];
        seg.loop = static_cast<int>(l);
        seg.curve = static_cast<int>(c);
        seg.t0 = s.knot(i);
        seg.t1 = s.knot(i + 1);
        this->Segments.push_back(seg);
      }
    }
  }
}

int LogicalTriangulation::addVertex(const Point2& p)
{
  Vertex v;
  v.position = p;
  this->Vertices.push_back(v);
  this->VertexTriangle.push_back(-1);
  return static_cast<int>(this->Vertices.size()) - 1;
}

int LogicalTriangulation::newTriangle(int a, int b, int c)
{
  Triangle t;
  t.v = { { a, b, c } };
  this->Triangles.push_back(t);
  const int id = static_cast<int>(this->Triangles.size()) - 1;
  this->refreshVertexTriangles(id);
  return id;
}

void LogicalTriangulation::refreshVertexTriangles(int t)
{
  for (int v : this->Triangles[t].v)
  {
    this->VertexTriangle[v] = t;
  }
  this->LastTriangle = t;
}

void LogicalTriangulation::setNeighbour(int t, int slot, int u, int segment)
{
  this->Triangles[t].n[slot] = u;
  this->Triangles[t].segment[slot] = segment;
}

int LogicalTriangulation::aliveTriangleCount() const
{
  return static_cast<int>(std::count_if(this->Triangles.begin(), this->Triangles.end(),
    [](const Triangle& t) { return t.alive; }));
}

// --- Geometry of segments ----------------------------------------------------------------

Point2 LogicalTriangulation::segmentControlPoint(int s) const
{
  const Segment& seg = this->Segments[s];
  const QuadraticBSpline& spline = this->Curves[seg.loop].curves[seg.curve];
  const int piece = spline.pieceAt(0.5 * (seg.t0 + seg.t1));
  return spline.deBoorPoint(spline.middlePointIndex(piece));
}

bool LogicalTriangulation::encroaches(int s, const Point2& p) const
{
  const Segment& seg = this->Segments[s];
  return encroachesLens(this->Vertices[seg.a].position, this->segmentControlPoint(s),
    this->Vertices[seg.b].position, p);
}

double LogicalTriangulation::segmentTurn(int s) const
{
  const Segment& seg = this->Segments[s];
  return pieceTurn(this->Vertices[seg.a].position, this->segmentControlPoint(s),
    this->Vertices[seg.b].position);
}

double LogicalTriangulation::sizeBound(const RefinementSettings& settings, const Point2& p) const
{
  const double h = settings.sizing ? settings.sizing(p) : settings.maxSize;
  return (std::isfinite(h) && h > 0.0) ? h : std::numeric_limits<double>::infinity();
}

// Midpoint of the knot interval, or, next to a corner, the parameter where the chord from the
// corner has the power-of-two length nearest half the chord (concentric shells: every curve
// at the corner is cut at the same radii, so the secants around the apex come out equal).
double LogicalTriangulation::splitParameter(const Segment& seg) const
{
  const double mid = 0.5 * (seg.t0 + seg.t1);
  const bool cornerA = this->Vertices[seg.a].corner;
  const bool cornerB = this->Vertices[seg.b].corner;
  if (cornerA == cornerB)
  {
    return mid;
  }
  const QuadraticBSpline& spline = this->Curves[seg.loop].curves[seg.curve];
  const Point2 apex = this->Vertices[cornerA ? seg.a : seg.b].position;
  const double chord =
    (this->Vertices[seg.b].position - this->Vertices[seg.a].position).norm();
  const double radius = std::exp2(std::round(std::log2(0.5 * chord)));
  const int piece = spline.pieceAt(mid);
  double near = cornerA ? seg.t0 : seg.t1;
  double far = cornerA ? seg.t1 : seg.t0;
  for (int k = 0; k < 60; ++k)
  {
    const double t = 0.5 * (near + far);
    if ((spline.evaluateOnPiece(piece, t) - apex).norm() < radius)
    {
      near = t;
    }
    else
    {
      far = t;
    }
  }
  const double t = 0.5 * (near + far);
  const double span = seg.t1 - seg.t0;
  // Keep away from the ends (a shell very close to an end would make a tiny piece).
  if (!(t > seg.t0 + 0.2 * span && t < seg.t1 - 0.2 * span))
  {
    return mid;
  }
  return t;
}

// --- Topology ----------------------------------------------------------------------------

std::vector<int> LogicalTriangulation::trianglesAround(int v) const
{
  std::vector<int> result;
  const int start = this->VertexTriangle[v];
  if (start < 0 || !this->Triangles[start].alive)
  {
    return result;
  }
  // Counter-clockwise: across the edge v -> next, i.e. the edge opposite prev.
  int t = start;
  do
  {
    result.push_back(t);
    const Triangle& tri = this->Triangles[t];
    const int i = static_cast<int>(std::find(tri.v.begin(), tri.v.end(), v) - tri.v.begin());
    t = tri.n[(i + 2) % 3];
  } while (t >= 0 && t != start && result.size() < 100000);
  if (t == start)
  {
    return result;
  }
  // Open fan: walk the other way from start.
  t = start;
  while (true)
  {
    const Triangle& tri = this->Triangles[t];
    const int i = static_cast<int>(std::find(tri.v.begin(), tri.v.end(), v) - tri.v.begin());
    t = tri.n[(i + 1) % 3];
    if (t < 0 || t == start || result.size() >= 100000)
    {
      break;
    }
    result.push_back(t);
  }
  return result;
}

std::array<int, 2> LogicalTriangulation::findEdge(int a, int b) const
{
  for (int t : this->trianglesAround(a))
  {
    const Triangle& tri = this->Triangles[t];
    for (int i = 0; i < 3; ++i)
    {
      const int p = tri.v[(i + 1) % 3];
      const int q = tri.v[(i + 2) % 3];
      if ((p == a && q == b) || (p == b && q == a))
      {
        return { { t, i } };
      }
    }
  }
  return { { -1, -1 } };
}

void LogicalTriangulation::markSegment(int s)
{
  const Segment& seg = this->Segments[s];
  const std::array<int, 2> e = this->findEdge(seg.a, seg.b);
  if (e[0] < 0)
  {
    return;
  }
  Triangle& t = this->Triangles[e[0]];
  t.segment[e[1]] = s;
  const int u = t.n[e[1]];
  if (u >= 0)
  {
    Triangle& other = this->Triangles[u];
    for (int j = 0; j < 3; ++j)
    {
      if (other.n[j] == e[0])
      {
        other.segment[j] = s;
      }
    }
  }
}

void LogicalTriangulation::unmarkSegment(int s)
{
  const Segment& seg = this->Segments[s];
  const std::array<int, 2> e = this->findEdge(seg.a, seg.b);
  if (e[0] < 0)
  {
    return;
  }
  Triangle& t = this->Triangles[e[0]];
  t.segment[e[1]] = -1;
  const int u = t.n[e[1]];
  if (u >= 0)
  {
    Triangle& other = this->Triangles[u];
    for (int j = 0; j < 3; ++j)
    {
      if (other.n[j] == e[0])
      {
        other.segment[j] = -1;
      }
    }
  }
}

// --- Point location ----------------------------------------------------------------------

LogicalTriangulation::Located LogicalTriangulation::locate(const Point2& p, int start) const
{
  Located result;
  int t = (start >= 0 && start < static_cast<int>(this->Triangles.size()) &&
            this->Triangles[start].alive)
    ? start
    : -1;
  if (t < 0)
  {
    for (std::size_t k = 0; k < this->Triangles.size(); ++k)
    {
      if (this->Triangles[k].alive)
      {
        t = static_cast<int>(k);
        break;
      }
    }
  }
  if (t < 0)
  {
    return result;
  }
  const std::size_t budget = 4 * this->Triangles.size() + 100;
  for (std::size_t step = 0; step < budget; ++step)
  {
    const Triangle& tri = this->Triangles[t];
    // Remembering stochastic walk: a random first edge avoids cycles.
    this->WalkSeed = this->WalkSeed * 1664525u + 1013904223u;
    const int first = static_cast<int>((this->WalkSeed >> 16) % 3);
    int next = -2;
    std::array<Sign, 3> signs{};
    for (int k = 0; k < 3; ++k)
    {
      const int i = (first + k) % 3;
      signs[i] = orient2d(this->Vertices[tri.v[(i + 1) % 3]].position,
        this->Vertices[tri.v[(i + 2) % 3]].position, p);
      if (signs[i] == Sign::Negative)
      {
        next = tri.n[i];
        if (next < 0)
        {
          result.where = Location::Outside;
          result.triangle = t;
          result.slot = i;
          return result;
        }
        break;
      }
    }
    if (next >= 0)
    {
      t = next;
      continue;
    }
    result.triangle = t;
    int zeros = 0;
    int zeroSlot = -1;
    for (int i = 0; i < 3; ++i)
    {
      if (signs[i] == Sign::Zero)
      {
        ++zeros;
        zeroSlot = i;
      }
    }
    if (zeros == 0)
    {
      result.where = Location::InTriangle;
    }
    else if (zeros == 1)
    {
      result.where = Location::OnEdge;
      result.slot = zeroSlot;
    }
    else
    {
      result.where = Location::OnVertex;
      for (int i = 0; i < 3; ++i)
      {
        if (this->Vertices[tri.v[i]].position == p)
        {
          result.slot = i;
        }
      }
    }
    return result;
  }
  return result;
}

LogicalTriangulation::Located LogicalTriangulation::walkTowards(
  int from, const Point2& p, int& segmentHit) const
{
  segmentHit = -1;
  Located result;
  const Triangle& start = this->Triangles[from];
  const Point2 s = (this->Vertices[start.v[0]].position + this->Vertices[start.v[1]].position +
                     this->Vertices[start.v[2]].position) /
    3.0;
  int t = from;
  int came = -1;
  const std::size_t budget = 4 * this->Triangles.size() + 100;
  for (std::size_t step = 0; step < budget; ++step)
  {
    const Triangle& tri = this->Triangles[t];
    int exit = -1;
    for (int i = 0; i < 3 && exit < 0; ++i)
    {
      if (tri.n[i] == came && came >= 0)
      {
        continue;
      }
      const Point2& a = this->Vertices[tri.v[(i + 1) % 3]].position;
      const Point2& b = this->Vertices[tri.v[(i + 2) % 3]].position;
      if (orient2d(a, b, p) != Sign::Negative)
      {
        continue;
      }
      const Sign oa = orient2d(s, p, a);
      const Sign ob = orient2d(s, p, b);
      if (oa != ob || oa == Sign::Zero)
      {
        exit = i;
      }
    }
    if (exit < 0)
    {
      // p is in t, or the walk lost the line (rounding cannot happen, degeneracy can):
      // finish with the visibility walk, which cannot see segments.
      const Located here = this->locate(p, t);
      return here;
    }
    if (tri.segment[exit] >= 0)
    {
      segmentHit = tri.segment[exit];
      return result;
    }
    if (tri.n[exit] < 0)
    {
      result.where = Location::Outside;
      result.triangle = t;
      return result;
    }
    came = t;
    t = tri.n[exit];
  }
  return result;
}

// --- Insertion and flips -----------------------------------------------------------------

void LogicalTriangulation::flip(int t, int slot)
{
  // t = (p, a, b) with the edge (a, b) opposite p; u = (q, b, a) across it.
  Triangle T = this->Triangles[t];
  const int u = T.n[slot];
  Triangle U = this->Triangles[u];
  const int p = T.v[slot];
  const int a = T.v[(slot + 1) % 3];
  const int b = T.v[(slot + 2) % 3];
  int j = 0;
  while (U.n[j] != t)
  {
    ++j;
  }
  const int q = U.v[j];
  // Outer neighbours and their segments.
  const int tPA = T.n[(slot + 2) % 3], sPA = T.segment[(slot + 2) % 3]; // (p, a)
  const int tBP = T.n[(slot + 1) % 3], sBP = T.segment[(slot + 1) % 3]; // (b, p)
  // In U = (q, b, a): edge (a, q) is opposite b (slot j + 1), (q, b) opposite a (slot j + 2).
  const int uAQ = U.n[(j + 1) % 3], sAQ = U.segment[(j + 1) % 3];
  const int uQB = U.n[(j + 2) % 3], sQB = U.segment[(j + 2) % 3];

  Triangle& nt = this->Triangles[t];
  nt.v = { { p, a, q } };
  nt.n = { { uAQ, u, tPA } };
  nt.segment = { { sAQ, -1, sPA } };
  Triangle& nu = this->Triangles[u];
  nu.v = { { p, q, b } };
  nu.n = { { uQB, tBP, t } };
  nu.segment = { { sQB, sBP, -1 } };
  if (uAQ >= 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->Triangles[uAQ].n[k] == u)
      {
        this->Triangles[uAQ].n[k] = t;
      }
    }
  }
  if (tBP >= 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->Triangles[tBP].n[k] == t)
      {
        this->Triangles[tBP].n[k] = u;
      }
    }
  }
  this->refreshVertexTriangles(u);
  this->refreshVertexTriangles(t);
}

// Lawson: t has the new vertex at v[slot]; the edge opposite is tested against the
// triangle across it, and flipped (never a segment) while the incircle test fails.
void LogicalTriangulation::legalise(int t0, int slot0, Touched* touched)
{
  std::vector<std::array<int, 2>> stack{ { { t0, slot0 } } };
  std::size_t flips = 0;
  while (!stack.empty() && flips < 10000000)
  {
    const auto [t, slot] = stack.back();
    stack.pop_back();
    const Triangle& T = this->Triangles[t];
    const int u = T.n[slot];
    if (u < 0 || T.segment[slot] >= 0)
    {
      continue;
    }
    const Triangle& U = this->Triangles[u];
    int j = 0;
    while (U.n[j] != t)
    {
      ++j;
    }
    const Point2& p = this->Vertices[T.v[0]].position;
    const Point2& a = this->Vertices[T.v[1]].position;
    const Point2& b = this->Vertices[T.v[2]].position;
    const Point2& q = this->Vertices[U.v[j]].position;
    if (incircle(p, a, b, q) != Sign::Positive)
    {
      continue;
    }
    this->flip(t, slot);
    ++flips;
    if (touched)
    {
      touched->triangles.push_back(t);
      touched->triangles.push_back(u);
    }
    // New vertex stays at slot 0 of both: their far edges are slot 0.
    stack.push_back({ { t, 0 } });
    stack.push_back({ { u, 0 } });
  }
}

int LogicalTriangulation::insertPoint(const Point2& p, int start, Touched* touched)
{
  const Located where = this->locate(p, start);
  if (where.where == Location::InTriangle)
  {
    const int t = where.triangle;
    const Triangle T = this->Triangles[t];
    const int v = this->addVertex(p);
    // (v, v1, v2) keeps t; (v0, v, v2) -> t1 and (v0, v1, v) -> t2, rotated so v is slot 0.
    const int t1 = this->newTriangle(v, T.v[2], T.v[0]);
    const int t2 = this->newTriangle(v, T.v[0], T.v[1]);
    this->Triangles[t1].objectId = T.objectId;
    this->Triangles[t2].objectId = T.objectId;
    Triangle& nt = this->Triangles[t];
    nt.v = { { v, T.v[1], T.v[2] } };
    this->setNeighbour(t, 0, T.n[0], T.segment[0]);
    this->setNeighbour(t, 1, t1, -1);
    this->setNeighbour(t, 2, t2, -1);
    this->setNeighbour(t1, 0, T.n[1], T.segment[1]);
    this->setNeighbour(t1, 1, t2, -1);
    this->setNeighbour(t1, 2, t, -1);
    this->setNeighbour(t2, 0, T.n[2], T.segment[2]);
    this->setNeighbour(t2, 1, t, -1);
    this->setNeighbour(t2, 2, t1, -1);
    for (const auto& [tri, old] : { std::pair<int, int>{ t1, 1 }, { t2, 2 } })
    {
      const int outer = T.n[old];
      if (outer >= 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (this->Triangles[outer].n[k] == t)
          {
            this->Triangles[outer].n[k] = tri;
          }
        }
      }
    }
    this->refreshVertexTriangles(t);
    if (touched)
    {
      touched->triangles.insert(touched->triangles.end(), { t, t1, t2 });
    }
    for (int tri : { t, t1, t2 })
    {
      this->legalise(tri, 0, touched);
    }
    return v;
  }
  if (where.where == Location::OnEdge)
  {
    if (this->Triangles[where.triangle].segment[where.slot] >= 0)
    {
      return -1; // never on a segment: the caller splits segments by knot insertion
    }
    return this->insertIntoEdge(where.triangle, where.slot, p, touched);
  }
  return -1;
}

int LogicalTriangulation::insertIntoEdge(int t, int slot, const Point2& p, Touched* touched)
{
  {
    const Triangle T = this->Triangles[t];
    const int u = T.n[slot];
    const int v = this->addVertex(p);
    const int c = T.v[slot];
    const int a = T.v[(slot + 1) % 3];
    const int b = T.v[(slot + 2) % 3];
    // t = (c, a, b) -> (v, b, c) [t] and (v, c, a) [t1].
    const int t1 = this->newTriangle(v, c, a);
    this->Triangles[t1].objectId = T.objectId;
    std::vector<int> created{ t, t1 };
    const int nCA = T.n[(slot + 2) % 3], sCA = T.segment[(slot + 2) % 3]; // (c, a)
    const int nBC = T.n[(slot + 1) % 3], sBC = T.segment[(slot + 1) % 3]; // (b, c)
    int u1 = -1;
    int nAD = -1, sAD = -1, nDB = -1, sDB = -1, d = -1;
    if (u >= 0)
    {
      const Triangle U = this->Triangles[u];
      int j = 0;
      while (U.n[j] != t)
      {
        ++j;
      }
      d = U.v[j]; // U = (d, b, a)
      nAD = U.n[(j + 1) % 3];
      sAD = U.segment[(j + 1) % 3];
      nDB = U.n[(j + 2) % 3];
      sDB = U.segment[(j + 2) % 3];
      u1 = this->newTriangle(v, d, b);
      this->Triangles[u1].objectId = U.objectId;
      created.push_back(u);
      created.push_back(u1);
    }
    Triangle& nt = this->Triangles[t];
    nt.v = { { v, b, c } };
    this->setNeighbour(t, 0, nBC, sBC);
    this->setNeighbour(t, 1, t1, -1);
    this->setNeighbour(t, 2, u1, -1);
    this->setNeighbour(t1, 0, nCA, sCA);
    this->setNeighbour(t1, 1, u, -1);
    this->setNeighbour(t1, 2, t, -1);
    auto relink = [this](int outer, int from, int to)
    {
      if (outer >= 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (this->Triangles[outer].n[k] == from)
          {
            this->Triangles[outer].n[k] = to;
          }
        }
      }
    };
    relink(nCA, t, t1);
    if (u >= 0)
    {
      // u = (d, b, a) -> (v, a, d) [u] and (v, d, b) [u1].
      Triangle& nu = this->Triangles[u];
      nu.v = { { v, a, d } };
      this->setNeighbour(u, 0, nAD, sAD);
      this->setNeighbour(u, 1, u1, -1);
      this->setNeighbour(u, 2, t1, -1);
      this->setNeighbour(u1, 0, nDB, sDB);
      this->setNeighbour(u1, 1, t, -1);
      this->setNeighbour(u1, 2, u, -1);
      relink(nDB, u, u1);
      this->refreshVertexTriangles(u);
    }
    this->refreshVertexTriangles(t);
    if (touched)
    {
      touched->triangles.insert(touched->triangles.end(), created.begin(), created.end());
    }
    for (int tri : created)
    {
      this->legalise(tri, 0, touched);
    }
    return v;
  }
}

// --- Boundary ----------------------------------------------------------------------------

int LogicalTriangulation::splitSegment(int s)
{
  if (s < 0 || s >= static_cast<int>(this->Segments.size()) || !this->Segments[s].alive)
  {
    throw InputError("LogicalTriangulation::splitSegment: segment " + std::to_string(s) +
      " does not exist or was split already");
  }
  const Segment seg = this->Segments[s];
  const double t = this->splitParameter(seg);
  // Knot insertion on a copy, committed only once the point is in the mesh.
  QuadraticBSpline spline = this->Curves[seg.loop].curves[seg.curve];
  const int knot = spline.insertKnot(t);
  const Point2 m = spline.knotPoint(knot);
  const std::array<int, 2> edge = this->findEdge(seg.a, seg.b);
  this->unmarkSegment(s);
  // Inside the mesh: plain Delaunay insertion (the chord is no constraint any more). Beyond
  // the domain's outer edge (a piece bulging outwards, nothing meshed there): split the
  // chord's edge, m as the apex of the triangles on either side of it, if they stay
  // counter-clockwise.
  int v = -1;
  const int start = edge[0] >= 0 ? edge[0] : this->VertexTriangle[seg.a];
  const Located where = this->locate(m, start);
  if (where.where == Location::InTriangle ||
    (where.where == Location::OnEdge && this->Triangles[where.triangle].segment[where.slot] < 0))
  {
    v = this->insertPoint(m, where.triangle, nullptr);
  }
  else if (where.where == Location::Outside && edge[0] >= 0 &&
    this->Triangles[edge[0]].n[edge[1]] < 0)
  {
    const Triangle& T = this->Triangles[edge[0]];
    const int slot = edge[1];
    const Point2& c = this->Vertices[T.v[slot]].position;
    const Point2& a = this->Vertices[T.v[(slot + 1) % 3]].position;
    const Point2& b = this->Vertices[T.v[(slot + 2) % 3]].position;
    if (orient2d(b, c, m) == Sign::Positive && orient2d(c, a, m) == Sign::Positive)
    {
      v = this->insertIntoEdge(edge[0], slot, m, nullptr);
    }
  }
  if (v < 0)
  {
    // Only for a knot point on another segment or an existing vertex (the lens invariant
    // rules that out); nothing has changed.
    this->markSegment(s);
    return -1;
  }
  this->removeSliverOutsideCurve(seg.a, seg.b, v);
  this->Curves[seg.loop].curves[seg.curve] = std::move(spline);
  this->Segments[s].alive = false;
  this->Vertices[v].boundary = true;
  Segment first = seg;
  first.b = v;
  first.t1 = t;
  Segment second = seg;
  second.a = v;
  second.t0 = t;
  this->Segments.push_back(first);
  this->markSegment(static_cast<int>(this->Segments.size()) - 1);
  this->Segments.push_back(second);
  this->markSegment(static_cast<int>(this->Segments.size()) - 1);
  return v;
}

// A piece bulging into the meshed domain, split at v after the regions were classified:
// the triangle (a, b, v) between the old chord and the curve lies outside the curved
// domain (the chord is on the domain's outer boundary), so it goes.
void LogicalTriangulation::removeSliverOutsideCurve(int a, int b, int v)
{
  const std::array<int, 2> chord = this->findEdge(a, b);
  if (chord[0] < 0 || this->Triangles[chord[0]].n[chord[1]] >= 0 ||
    this->Triangles[chord[0]].v[chord[1]] != v)
  {
    return;
  }
  const int sliver = chord[0];
  Triangle& dead = this->Triangles[sliver];
  dead.alive = false;
  for (int i = 0; i < 3; ++i)
  {
    const int u = dead.n[i];
    if (u < 0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (this->Triangles[u].n[k] == sliver)
      {
        this->Triangles[u].n[k] = -1;
      }
    }
    this->refreshVertexTriangles(u);
  }
}

std::vector<int> LogicalTriangulation::segmentsNear(int v) const
{
  std::vector<int> result;
  std::vector<int> ring = this->trianglesAround(v);
  std::vector<int> all = ring;
  for (int t : ring)
  {
    for (int u : this->Triangles[t].n)
    {
      if (u >= 0)
      {
        all.push_back(u);
      }
    }
  }
  for (int t : all)
  {
    for (int s : this->Triangles[t].segment)
    {
      if (s >= 0)
      {
        result.push_back(s);
      }
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

bool LogicalTriangulation::segmentNeedsSplit(
  int s, const RefinementSettings& settings, bool checkSize) const
{
  const Segment& seg = this->Segments[s];
  const std::array<int, 2> e = this->findEdge(seg.a, seg.b);
  if (e[0] < 0)
  {
    return true;
  }
  const Point2& a = this->Vertices[seg.a].position;
  const Point2& b = this->Vertices[seg.b].position;
  if (this->segmentTurn(s) > settings.maxBoundaryTurn)
  {
    return true;
  }
  if (checkSize && (b - a).norm() > this->sizeBound(settings, 0.5 * (a + b)))
  {
    return true;
  }
  // Vertices of the two rings around the edge (a Delaunay neighbourhood holds any vertex
  // in the lens: the lens lies in the circumdisks of the triangles next to the chord).
  std::vector<int> tris{ e[0] };
  const int other = this->Triangles[e[0]].n[e[1]];
  if (other >= 0)
  {
    tris.push_back(other);
  }
  const std::size_t firstRing = tris.size();
  for (std::size_t k = 0; k < firstRing; ++k)
  {
    for (int u : this->Triangles[tris[k]].n)
    {
      if (u >= 0)
      {
        tris.push_back(u);
      }
    }
  }
  for (int t : tris)
  {
    for (int v : this->Triangles[t].v)
    {
      if (v != seg.a && v != seg.b && this->encroaches(s, this->Vertices[v].position))
      {
        return true;
      }
    }
  }
  return false;
}

int LogicalTriangulation::splitAndQueue(
  int s, std::deque<int>& queue, Touched* touched, long& splits)
{
  const int first = static_cast<int>(this->Segments.size());
  const int v = this->splitSegment(s);
  if (v < 0)
  {
    return -1;
  }
  ++splits;
  queue.push_back(first);
  queue.push_back(first + 1);
  for (int near : this->segmentsNear(v))
  {
    if (this->encroaches(near, this->Vertices[v].position))
    {
      queue.push_back(near);
    }
  }
  if (touched)
  {
    for (int t : this->trianglesAround(v))
    {
      touched->triangles.push_back(t);
      for (int u : this->Triangles[t].n)
      {
        if (u >= 0)
        {
          touched->triangles.push_back(u);
        }
      }
    }
  }
  return v;
}

Status LogicalTriangulation::recoverBoundary(
  const RefinementSettings& settings, long& insertions, long& splits)
{
  std::deque<int> queue;
  for (std::size_t s = 0; s < this->Segments.size(); ++s)
  {
    queue.push_back(static_cast<int>(s));
  }
  while (!queue.empty())
  {
    const int s = queue.front();
    queue.pop_front();
    if (!this->Segments[s].alive)
    {
      continue;
    }
    if (!this->segmentNeedsSplit(s, settings, false))
    {
      this->markSegment(s);
      continue;
    }
    if (insertions >= settings.maxInsertions)
    {
      return Status::error(StatusCode::BudgetExhausted,
        "triangulate: boundary recovery ran out of its insertion budget (" +
          std::to_string(settings.maxInsertions) + ")");
    }
    if (this->splitAndQueue(s, queue, nullptr, splits) < 0)
    {
      return Status::error(StatusCode::Degenerate,
        "triangulate: boundary recovery could not insert a knot point of loop " +
          std::to_string(this->Segments[s].loop));
    }
    ++insertions;
  }
  // Every alive segment is an edge now; mark all (later splits may have unmarked none, but
  // marking is idempotent).
  for (std::size_t s = 0; s < this->Segments.size(); ++s)
  {
    if (this->Segments[s].alive)
    {
      if (this->findEdge(this->Segments[s].a, this->Segments[s].b)[0] < 0)
      {
        return Status::error(StatusCode::Degenerate,
          "triangulate: a boundary piece of loop " + std::to_string(this->Segments[s].loop) +
            " could not be recovered");
      }
      this->markSegment(static_cast<int>(s));
    }
  }
  return Status::ok();
}

// --- Regions -----------------------------------------------------------------------------

void LogicalTriangulation::classifyRegions(bool allEnclosed)
{
  const int count = static_cast<int>(this->Triangles.size());
  std::vector<int> depth(count, -1);
  std::vector<int> innermost(count, -1);
  // Regions form a tree (the loops are disjoint closed curves): a breadth-first fill from
  // the outside reaches each region first through its outer loop.
  std::deque<int> regionSeeds;
  int seed = -1;
  for (int t = 0; t < count && seed < 0; ++t)
  {
    if (this->Triangles[t].alive)
    {
      for (int v : this->Triangles[t].v)
      {
        if (this->Vertices[v].auxiliary)
        {
          seed = t;
        }
      }
    }
  }
  depth[seed] = 0;
  regionSeeds.push_back(seed);
  while (!regionSeeds.empty())
  {
    const int start = regionSeeds.front();
    regionSeeds.pop_front();
    std::vector<int> stack{ start };
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const int u = this->Triangles[t].n[i];
        if (u < 0 || depth[u] >= 0)
        {
          continue;
        }
        if (this->Triangles[t].segment[i] < 0)
        {
          depth[u] = depth[t];
          innermost[u] = innermost[t];
          stack.push_back(u);
        }
        else
        {
          depth[u] = depth[t] + 1;
          innermost[u] = this->Segments[this->Triangles[t].segment[i]].loop;
          regionSeeds.push_back(u);
        }
      }
    }
  }
  for (int t = 0; t < count; ++t)
  {
    Triangle& tri = this->Triangles[t];
    if (!tri.alive)
    {
      continue;
    }
    const bool meshed = depth[t] > 0 && (allEnclosed || depth[t] % 2 == 1);
    if (meshed)
    {
      tri.objectId = innermost[t];
    }
    else
    {
      tri.alive = false;
    }
  }
  for (int t = 0; t < count; ++t)
  {
    Triangle& tri = this->Triangles[t];
    if (!tri.alive)
    {
      continue;
    }
    for (int i = 0; i < 3; ++i)
    {
      if (tri.n[i] >= 0 && !this->Triangles[tri.n[i]].alive)
      {
        tri.n[i] = -1;
      }
    }
    this->refreshVertexTriangles(t);
  }
}

// --- Refinement --------------------------------------------------------------------------

bool LogicalTriangulation::isBad(int t, const RefinementSettings& settings, bool& inputAngle) const
{
  inputAngle = false;
  const Triangle& tri = this->Triangles[t];
  const Point2& a = this->Vertices[tri.v[0]].position;
  const Point2& b = this->Vertices[tri.v[1]].position;
  const Point2& c = this->Vertices[tri.v[2]].position;
  const double longest = std::max({ (b - a).norm(), (c - b).norm(), (a - c).norm() });
  if (longest > this->sizeBound(settings, (a + b + c) / 3.0))
  {
    return true;
  }
  const std::array<double, 3> angles = triangleAngles(a, b, c);
  const int k = static_cast<int>(std::min_element(angles.begin(), angles.end()) - angles.begin());
  if (angles[k] >= settings.minAngle)
  {
    return false;
  }
  // The small angle at corner k lies between edges (k, k+1) and (k+2, k): slots k+2, k+1.
  if (tri.segment[(k + 1) % 3] >= 0 && tri.segment[(k + 2) % 3] >= 0)
  {
    inputAngle = true;
    return false;
  }
  // Shortest edge (opposite k) joining two curves that end at a common corner with a small
  // angle: the lopped corner's triangle, which refinement cannot improve.
  const int p = tri.v[(k + 1) % 3];
  const int q = tri.v[(k + 2) % 3];
  if (this->Vertices[p].boundary && this->Vertices[q].boundary)
  {
    const int apex = tri.v[k];
    if (this->Vertices[apex].corner)
    {
      auto onCurveAt = [this](int v, int corner)
      {
        for (int s : this->segmentsNear(v))
        {
          const Segment& seg = this->Segments[s];
          if (seg.alive && (seg.a == v || seg.b == v))
          {
            const std::array<int, 2>& ends = this->CurveEnds[seg.loop][seg.curve];
            if (ends[0] == corner || ends[1] == corner)
            {
              return seg.curve;
            }
          }
        }
        return -1;
      };
      const int cp = onCurveAt(p, apex);
      const int cq = onCurveAt(q, apex);
      if (cp >= 0 && cq >= 0 && cp != cq)
      {
        inputAngle = true;
        return false;
      }
    }
  }
  return true;
}

// Segments on the edges of the triangles whose circumcircle holds p (reached from t without
// crossing a segment), and of their neighbours.
std::vector<int> LogicalTriangulation::cavitySegments(int t, const Point2& p) const
{
  std::vector<int> cavity{ t };
  IdMarks seen(this->Triangles.size(), false);
  seen.mark(t);
  for (std::size_t k = 0; k < cavity.size() && cavity.size() < 10000; ++k)
  {
    const Triangle& tri = this->Triangles[cavity[k]];
    for (int i = 0; i < 3; ++i)
    {
      const int u = tri.n[i];
      if (u < 0 || seen.has(u) || tri.segment[i] >= 0)
      {
        continue;
      }
      const Triangle& other = this->Triangles[u];
      if (incircle(this->Vertices[other.v[0]].position, this->Vertices[other.v[1]].position,
            this->Vertices[other.v[2]].position, p) == Sign::Positive)
      {
        seen.mark(u);
        cavity.push_back(u);
      }
    }
  }
  std::vector<int> result;
  const std::size_t inner = cavity.size();
  for (std::size_t k = 0; k < inner; ++k)
  {
    for (int u : this->Triangles[cavity[k]].n)
    {
      if (u >= 0 && !seen.has(u))
      {
        seen.mark(u);
        cavity.push_back(u);
      }
    }
  }
  for (int c : cavity)
  {
    for (int s : this->Triangles[c].segment)
    {
      if (s >= 0)
      {
        result.push_back(s);
      }
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

long LogicalTriangulation::inputAngleTriangles(const RefinementSettings& settings) const
{
  long count = 0;
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    bool inputAngle = false;
    if (this->Triangles[t].alive && !this->isBad(static_cast<int>(t), settings, inputAngle) &&
      inputAngle)
    {
      ++count;
    }
  }
  return count;
}

void RefinementSettings::setInsertionBudget(long insertions)
{
  constexpr long most = std::numeric_limits<long>::max();
  this->maxInsertions = insertions;
  this->maxIterations =
    insertions > most / IterationsPerInsertion ? most : IterationsPerInsertion * insertions;
}

RefinementReport LogicalTriangulation::refine(const RefinementSettings& settings)
{
  RefinementReport report;
  std::deque<int> segmentQueue;
  for (std::size_t s = 0; s < this->Segments.size(); ++s)
  {
    if (this->Segments[s].alive)
    {
      segmentQueue.push_back(static_cast<int>(s));
    }
  }
  // Bad triangles are queued with their corners, so a queued id whose triangle was since
  // replaced is recognised as stale.
  std::deque<std::pair<int, std::array<int, 3>>> triangleQueue;
  auto enqueue = [&](int t)
  {
    bool inputAngle = false;
    if (this->Triangles[t].alive && this->isBad(t, settings, inputAngle))
    {
      triangleQueue.push_back({ t, this->Triangles[t].v });
    }
  };
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    enqueue(static_cast<int>(t));
  }
  long insertions = 0;
  auto budgetLeft = [&]()
  {
    if (insertions >= settings.maxInsertions || report.iterations >= settings.maxIterations)
    {
      report.budgetHit = true;
      return false;
    }
    return true;
  };
  auto touchedToQueue = [&](const Touched& touched)
  {
    for (int t : touched.triangles)
    {
      enqueue(t);
    }
  };
  while (budgetLeft() && (!segmentQueue.empty() || !triangleQueue.empty()))
  {
    ++report.iterations;
    if (!segmentQueue.empty())
    {
      const int s = segmentQueue.front();
      segmentQueue.pop_front();
      if (!this->Segments[s].alive || !this->segmentNeedsSplit(s, settings, true))
      {
        continue;
      }
      Touched touched;
      if (this->splitAndQueue(s, segmentQueue, &touched, report.boundarySplits) >= 0)
      {
        ++insertions;
        touchedToQueue(touched);
      }
      continue;
    }
    const auto [t, corners] = triangleQueue.front();
    triangleQueue.pop_front();
    const Triangle& tri = this->Triangles[t];
    bool inputAngle = false;
    if (!tri.alive || tri.v != corners || !this->isBad(t, settings, inputAngle))
    {
      continue;
    }
    const Point2 c = circumcentre(this->Vertices[tri.v[0]].position,
      this->Vertices[tri.v[1]].position, this->Vertices[tri.v[2]].position);
    int hit = -1;
    const Located where = this->walkTowards(t, c, hit);
    std::vector<int> encroached;
    if (hit >= 0)
    {
      encroached.push_back(hit);
    }
    else if (where.where == Location::InTriangle || where.where == Location::OnEdge)
    {
      for (int s : this->cavitySegments(where.triangle, c))
      {
        if (this->encroaches(s, c))
        {
          encroached.push_back(s);
        }
      }
    }
    else
    {
      continue; // outside without a segment (cannot happen after classifyRegions) or on a vertex
    }
    if (!encroached.empty())
    {
      Touched touched;
      for (int s : encroached)
      {
        if (this->Segments[s].alive && budgetLeft())
        {
          if (this->splitAndQueue(s, segmentQueue, &touched, report.boundarySplits) >= 0)
          {
            ++insertions;
          }
        }
      }
      touchedToQueue(touched);
      if (this->Triangles[t].alive && this->Triangles[t].v == corners)
      {
        triangleQueue.push_back({ t, corners });
      }
      continue;
    }
    Touched touched;
    const int v = this->insertPoint(c, where.triangle, &touched);
    if (v >= 0)
    {
      ++insertions;
      ++report.circumcentres;
      touchedToQueue(touched);
    }
  }
  report.skippedInputAngle = this->inputAngleTriangles(settings);
  if (report.budgetHit)
  {
    report.status = Status::error(StatusCode::BudgetExhausted,
      "refine: budget exhausted after " + std::to_string(insertions) + " insertions and " +
        std::to_string(report.iterations) + " iterations; the mesh is consistent but may "
        "keep triangles below the quality bound");
  }
  return report;
}

} // namespace bezmesh
