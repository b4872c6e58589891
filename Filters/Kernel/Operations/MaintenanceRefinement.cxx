// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/MaintainerInternal.h"

#include "Geometry/Constants.h"
#include "Mesh/LawsonFlips.h"
#include "Mesh/PointLocation.h"
#include "Operations/BoundaryDeletion.h"
#include "Operations/KnotSliding.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/ProtectiveLens.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bezmesh
{
namespace maintenance
{
namespace
{
std::array<VertexId, 3> sortedCorners(const MeshTriangle& t)
{
  std::array<VertexId, 3> key = t.v;
  std::sort(key.begin(), key.end());
  return key;
}

std::pair<VertexId, VertexId> sortedEnds(const MeshEdge& e)
{
  return std::minmax(e.vertices[0], e.vertices[1]);
}

// A point inserted into a triangle with a barycentric coordinate below this splits the
// edge it is near instead (insertAt).
constexpr double nearEdgeCoordinate = 0.05;

// A triangle with an angle above this (90 degrees) counts as a cap: its circumcentre lies
// beyond its long edge, so while that edge cannot be flipped no insertion removes it.
constexpr double capAngle = 1.5707963267948966;
// Most places one maintenance call avoids after deleting a cap's apex it had inserted, and
// how near (times the clearance of insertAt) a point must be to one to be refused:
// near enough to be the same insertion again, not a neighbour's.
constexpr std::size_t maxAvoidedPoints = 256;
constexpr double avoidedFraction = 0.1;

// A boundary vertex whose shorter piece is below this fraction of its longer one crowds the
// curve (thinCrowdedKnots): three tracking halvings make pieces an eighth of a neighbour.
constexpr double crowdedFraction = 1.0 / 16.0;

} // namespace

void Maintainer::refine()
{
  this->Carrier.recordChangesInto(&this->Changed);
  this->refineUntilDone();
  this->Carrier.recordChangesInto(nullptr);
}

void Maintainer::splitForTracking()
{
  const double tolerance = this->Settings.boundaryTolerance;
  if (tolerance <= 0.0 || !this->RefitResiduals)
  {
    return;
  }
  // A halving of a piece lowers its residual about 8 times (third order).
  std::vector<std::pair<EdgeId, int>> work;
  std::vector<std::array<VertexId, 2>> ends; // work[k]'s piece's vertices
  for (const PieceResidual& piece : *this->RefitResiduals)
  {
    if (piece.residualPerDisplacement > tolerance &&
      findPieceResidual(*this->RefitResiduals, this->Mesh, piece.edge) == &piece)
    {
      ends.push_back(piece.ends);
      const double halvings =
        std::ceil(std::log(piece.residualPerDisplacement / tolerance) / std::log(8.0));
      work.emplace_back(piece.edge, std::clamp(static_cast<int>(halvings), 1, maxTrackingHalvings));
    }
  }
  for (std::size_t k = 0; k < work.size() && this->Report.status.isOk(); ++k)
  {
    const auto [e, halvings] = work[k];
    if (!this->Mesh.isEdgeAlive(e) || !this->Mesh.edge(e).boundary.isTagged() ||
      this->Mesh.edge(e).vertices != ends[k] ||
      this->GivenUpPieces.count(sortedEnds(this->Mesh.edge(e))))
    {
      continue;
    }
    const std::optional<std::array<EdgeId, 2>> halves = this->splitPiece(e);
    if (halves && halvings > 1)
    {
      for (const EdgeId half : *halves)
      {
        work.emplace_back(half, halvings - 1);
        ends.push_back(this->Mesh.edge(half).vertices);
      }
    }
  }
}

void Maintainer::refineUntilDone()
{
  this->splitForTracking();
  this->thinCrowdedKnots();
  for (const EdgeId e : this->Mesh.edgeIds())
  {
    if (this->Mesh.edge(e).boundary.isTagged())
    {
      this->Pieces.push_back(e);
    }
  }
  this->KnotRemovalsLeft = static_cast<int>(this->Pieces.size());
  const std::vector<TriangleId> all = this->Mesh.triangleIds();
  this->Triangles.assign(all.begin(), all.end());
  refineDelaunay(*this);
}

std::optional<EdgeId> Maintainer::nextPiece()
{
  if (this->Pieces.empty())
  {
    return std::nullopt;
  }
  const EdgeId e = this->Pieces.front();
  this->Pieces.pop_front();
  return e;
}

void Maintainer::refinePiece(EdgeId e)
{
  if (this->Mesh.isEdgeAlive(e) && this->Mesh.edge(e).boundary.isTagged() &&
    this->pieceNeedsSplit(e) && !(this->tooShortToSplit(e) && this->removeKnotOf(e)))
  {
    this->splitPiece(e);
  }
}

std::optional<TriangleId> Maintainer::nextTriangle()
{
  if (this->Triangles.empty())
  {
    return std::nullopt;
  }
  const TriangleId t = this->Triangles.front();
  this->Triangles.pop_front();
  return t;
}

bool Maintainer::needsCircumcentre(TriangleId t)
{
  if (!this->Mesh.isTriangleAlive(t) ||
    this->GivenUpTriangles.count(sortedCorners(this->Mesh.triangle(t))))
  {
    return false;
  }
  const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
  const double longest =
    std::max({ (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm() });
  if (longest <= this->sizeBound() && this->MinAngle.clearlyHolds(p[0], p[1], p[2]))
  {
    return false; // most triangles: neither skinny nor large, decided without atan2
  }
  const std::array<double, 3> angles = triangleAngles(p[0], p[1], p[2]);
  const int apex =
    static_cast<int>(std::min_element(angles.begin(), angles.end()) - angles.begin());
  const bool skinny = angles[apex] < this->Settings.minAngle;
  if (!skinny && longest <= this->sizeBound())
  {
    return false;
  }
  return !(skinny && (this->handledAsInputAngle(t, apex) || this->removedCapApex(t, angles)));
}

Point2 Maintainer::circumcentre(TriangleId t) const
{
  const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
  return bezmesh::circumcentre(p[0], p[1], p[2]);
}

RefinementWalk<EdgeId> Maintainer::walkTowards(TriangleId t, const Point2& c) const
{
  RefinementWalk<EdgeId> walk;
  walk.host = this->walkTowards(t, c, walk.blocking);
  return walk;
}

std::vector<EdgeId> Maintainer::encroachedPieces(TriangleId host, const Point2& c) const
{
  const EdgeId encroached = this->encroachedPieceAround(host, c);
  return encroached == NoId ? std::vector<EdgeId>() : std::vector<EdgeId>{ encroached };
}

void Maintainer::splitInstead(TriangleId t, const std::vector<EdgeId>& pieces)
{
  this->splitPieceFor(t, pieces.front());
}

void Maintainer::insertCircumcentre(TriangleId t, TriangleId host, const Point2& c)
{
  // Half the shortest edge s: a circumcentre is at least the circumradius R from the
  // vertices of a Delaunay mesh, and R = s / (2 sin(smallest angle)) >= s / 2.
  const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
  const double clearance =
    0.5 * std::min({ (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm() });
  if (this->insertAt(c, host, clearance) || this->insertTowards(t, c, clearance))
  {
    return;
  }
  const EdgeId piece = this->boundaryPieceOf(t);
  if (piece != NoId)
  {
    this->splitPieceFor(t, piece);
    return;
  }
  this->giveUp(t);
}

double Maintainer::sizeBound() const
{
  return this->Settings.maxSize > 0.0 ? this->Settings.maxSize
                                      : std::numeric_limits<double>::infinity();
}

bool Maintainer::pieceEncroached(EdgeId e) const
{
  const MeshEdge& edge = this->Mesh.edge(e);
  const Point2& a = this->Mesh.position(edge.vertices[0]);
  const Point2& b = this->Mesh.position(edge.vertices[1]);
  const bool atCorner =
    this->Mesh.vertex(edge.vertices[0]).corner || this->Mesh.vertex(edge.vertices[1]).corner;
  for (const TriangleId t : edge.triangles)
  {
    if (t == NoId)
    {
      continue;
    }
    const VertexId opposite = this->Mesh.oppositeVertex(t, this->Mesh.edgeSlot(t, e));
    if (atCorner && this->Mesh.vertex(opposite).boundary.isBoundary())
    {
      continue;
    }
    if (encroachesLens(a, edge.controlPoint, b, this->Mesh.position(opposite)))
    {
      return true;
    }
  }
  return false;
}

bool Maintainer::pieceNeedsSplit(EdgeId e) const
{
  const MeshEdge& edge = this->Mesh.edge(e);
  if (this->GivenUpPieces.count(sortedEnds(edge)))
  {
    return false;
  }
  const Point2& a = this->Mesh.position(edge.vertices[0]);
  const Point2& b = this->Mesh.position(edge.vertices[1]);
  return pieceTurn(a, edge.controlPoint, b) > this->Settings.maxBoundaryTurn ||
    (b - a).norm() > this->sizeBound() || this->pieceEncroached(e);
}

bool Maintainer::insertionBudgetLeft()
{
  if (this->Report.circumcentres + this->Report.boundarySplits >= this->Settings.maxInsertions)
  {
    this->exhausted("insertion budget of " + std::to_string(this->Settings.maxInsertions));
    return false;
  }
  return true;
}

void Maintainer::afterNewVertex(VertexId v, const std::vector<TriangleId>& created)
{
  this->Inserted.insert(v);
  this->afterChange(created, this->Mesh.trianglesAround(v));
}

void Maintainer::afterChange(const std::vector<TriangleId>& changed, std::vector<TriangleId> around)
{
  std::vector<EdgeId> seeds;
  for (const TriangleId t : changed)
  {
    if (!this->Mesh.isTriangleAlive(t))
    {
      continue;
    }
    for (const EdgeId e : this->Mesh.triangle(t).e)
    {
      seeds.push_back(e);
    }
  }
  std::vector<TriangleId> touched;
  this->flipToDelaunay(seeds, &touched);
  for (const TriangleId t : around)
  {
    touched.push_back(t);
  }
  for (const TriangleId t : touched)
  {
    if (!this->Mesh.isTriangleAlive(t))
    {
      continue;
    }
    this->Triangles.push_back(t);
    for (const EdgeId e : this->Mesh.triangle(t).e)
    {
      if (this->Mesh.edge(e).boundary.isTagged())
      {
        this->Pieces.push_back(e);
      }
    }
  }
}

void Maintainer::thinCrowdedKnots()
{
  const double tolerance = this->Settings.boundaryTolerance;
  if (tolerance <= 0.0)
  {
    return;
  }
  const double size = this->sizeBound();
  const auto crowded = [&](VertexId v)
  {
    if (!isRemovableKnot(this->Mesh.vertex(v)))
    {
      return false;
    }
    double shortest = std::numeric_limits<double>::infinity();
    double longest = 0.0;
    for (const EdgeId e : this->Mesh.edgesAround(v))
    {
      const MeshEdge& edge = this->Mesh.edge(e);
      if (edge.boundary.isTagged())
      {
        const double chord =
          (this->Mesh.position(edge.vertices[1]) - this->Mesh.position(edge.vertices[0])).norm();
        shortest = std::min(shortest, chord);
        longest = std::max(longest, chord);
      }
    }
    return shortest < crowdedFraction * longest &&
      knotRemovalLeavesPieceUnsplit(
        this->Mesh, v, size, this->Settings.maxBoundaryTurn, tolerance, this->RefitResiduals);
  };
  std::vector<VertexId> candidates;
  for (const VertexId v : this->Mesh.vertexIds())
  {
    if (crowded(v))
    {
      candidates.push_back(v);
    }
  }
  for (const VertexId v : candidates)
  {
    if (this->Report.status.isOk() && this->Mesh.isVertexAlive(v) && crowded(v))
    {
      this->removeBoundaryKnot(v);
    }
  }
}

bool Maintainer::tooShortToSplit(EdgeId e) const
{
  const MeshEdge& edge = this->Mesh.edge(e);
  return (this->Mesh.position(edge.vertices[0]) - this->Mesh.position(edge.vertices[1])).norm() <
    this->ShortestPiece;
}

bool Maintainer::removeKnotOf(EdgeId piece)
{
  if (this->Settings.boundaryTolerance <= 0.0 || this->KnotRemovalsLeft <= 0)
  {
    return false;
  }
  const std::array<VertexId, 2> ends = this->Mesh.edge(piece).vertices;
  for (const VertexId v : ends)
  {
    if (this->removeBoundaryKnot(v))
    {
      --this->KnotRemovalsLeft;
      return true;
    }
  }
  return false;
}

bool Maintainer::removeBoundaryKnot(VertexId v)
{
  if (!isRemovableKnot(this->Mesh.vertex(v)))
  {
    return false;
  }
  BoundaryDeletionOptions options;
  options.maxDeviation = removalDeviation(this->Settings.boundaryTolerance);
  options.restoreDelaunay = false; // afterChange's flips carry the fields
  if (!this->removeAndRepair(
        v, [&] { return removeBoundaryVertex(this->Mesh, v, options).done(); }))
  {
    return false;
  }
  ++this->Report.boundaryDeletions;
  return true;
}

template <typename Remove>
bool Maintainer::removeAndRepair(VertexId v, const Remove& remove)
{
  const std::vector<VertexId> ring = this->Mesh.verticesAround(v);
  std::vector<VertexId> region = ring;
  region.push_back(v);
  this->Carrier.capture(trianglesTouching(this->Mesh, region));
  if (!remove())
  {
    return false;
  }
  ++this->Report.deletions;
  const std::vector<TriangleId> changed = trianglesTouching(this->Mesh, ring);
  this->Carrier.transfer(changed);
  this->afterChange(changed, changed);
  return true;
}

std::optional<std::array<EdgeId, 2>> Maintainer::splitPiece(EdgeId e)
{
  if (!this->insertionBudgetLeft())
  {
    return std::nullopt;
  }
  const MeshEdge& edge = this->Mesh.edge(e);
  const std::pair<VertexId, VertexId> ends = sortedEnds(edge);
  // A floor against cascades the angle rules cannot stop (near small input angles).
  if (this->tooShortToSplit(e))
  {
    ++this->Report.refusedInsertions;
    this->GivenUpPieces.insert(ends);
    return std::nullopt;
  }
  this->Carrier.capture(aliveOnly(edge.triangles));
  const SplitEdgeResult split = this->Mesh.splitEdge(e, 0.5);
  if (!split.done())
  {
    ++this->Report.refusedInsertions;
    this->GivenUpPieces.insert(ends);
    return std::nullopt;
  }
  ++this->Report.boundarySplits;
  const std::vector<TriangleId> created = aliveOnly(split.triangles);
  this->Carrier.transfer(created);
  this->Pieces.push_back(split.halves[0]);
  this->Pieces.push_back(split.halves[1]);
  this->afterNewVertex(split.vertex, created);
  return split.halves;
}

void Maintainer::giveUp(TriangleId t)
{
  if (this->GivenUpTriangles.insert(sortedCorners(this->Mesh.triangle(t))).second)
  {
    ++this->Report.refusedInsertions;
  }
}

void Maintainer::requeue(TriangleId t)
{
  if (this->Mesh.isTriangleAlive(t))
  {
    this->Triangles.push_back(t);
  }
}

EdgeId Maintainer::boundaryPieceOf(TriangleId t) const
{
  EdgeId piece = NoId;
  double longest = 0.0;
  for (const EdgeId e : this->Mesh.triangle(t).e)
  {
    const MeshEdge& edge = this->Mesh.edge(e);
    const double length =
      (this->Mesh.position(edge.vertices[1]) - this->Mesh.position(edge.vertices[0])).norm();
    if (edge.boundary.isTagged() && length > longest)
    {
      piece = e;
      longest = length;
    }
  }
  return piece;
}

bool Maintainer::insertTowards(TriangleId t, const Point2& c, double clearance)
{
  const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
  const Point2 centroid = (p[0] + p[1] + p[2]) / 3.0;
  for (const double fraction : { 0.5, 0.25 })
  {
    const Point2 x = centroid + fraction * (c - centroid);
    EdgeId blocking = NoId;
    const TriangleId host = this->walkTowards(t, x, blocking);
    if (blocking != NoId || host == NoId || this->encroachedPieceAround(host, x) != NoId)
    {
      continue;
    }
    if (this->insertAt(x, host, clearance))
    {
      return true;
    }
  }
  return false;
}

bool Maintainer::removedCapApex(TriangleId t, const std::array<double, 3>& angles)
{
  const int wide =
    static_cast<int>(std::max_element(angles.begin(), angles.end()) - angles.begin());
  const MeshTriangle& tri = this->Mesh.triangle(t);
  const VertexId apex = tri.v[wide];
  const EdgeId opposite = tri.e[nextSlot(wide)];
  const bool inserted = this->Inserted.count(apex) > 0;
  if (angles[wide] < capAngle || (inserted && this->Avoided.size() >= maxAvoidedPoints) ||
    isBoundaryVertex(this->Mesh, apex) || this->Mesh.isConstraint(opposite) ||
    this->Mesh.isLocallyDelaunay(opposite))
  {
    return false;
  }
  const Point2 where = this->Mesh.position(apex);
  if (!this->removeAndRepair(apex, [&] { return deleteVertex(this->Mesh, apex).done(); }))
  {
    return false;
  }
  if (inserted)
  {
    this->Avoided.push_back(where);
  }
  return true;
}

bool Maintainer::handledAsInputAngle(TriangleId t, int apex)
{
  const MeshTriangle& tri = this->Mesh.triangle(t);
  const EdgeId first = tri.e[apex];
  const EdgeId second = tri.e[previousSlot(apex)];
  if (!this->Mesh.edge(first).boundary.isTagged() || !this->Mesh.edge(second).boundary.isTagged())
  {
    return false;
  }
  if (this->Mesh.vertex(tri.v[apex]).corner)
  {
    if (!this->snapCorner(tri.v[apex]))
    {
      ++this->Report.skippedInputAngle;
    }
    return true;
  }
  const BezierCurve a = this->Mesh.edgeCurve(first);
  const BezierCurve b = this->Mesh.edgeCurve(second);
  const EdgeId longer = (a.controlPoints().back() - a.controlPoints().front()).norm() >=
      (b.controlPoints().back() - b.controlPoints().front()).norm()
    ? first
    : second;
  this->splitPieceFor(t, longer);
  return true;
}

bool Maintainer::snapCorner(VertexId corner)
{
  if (!this->SnappedCorners.insert(corner).second)
  {
    return false;
  }
  std::vector<VertexId> region{ corner };
  for (const VertexId near : this->Mesh.verticesAround(corner))
  {
    region.push_back(near);
    for (const VertexId far : this->Mesh.verticesAround(near))
    {
      region.push_back(far);
    }
  }
  this->Carrier.capture(trianglesTouching(this->Mesh, region));
  KnotSlideOptions options;
  options.restoreDelaunay = false; // the flips below carry the fields
  const KnotSlideResult snap = snapCornerSecants(this->Mesh, corner, options);
  if (!snap.done() || !snap.slid)
  {
    return false;
  }
  ++this->Report.knotSlides;
  const std::vector<TriangleId> changed = trianglesTouching(this->Mesh, region);
  this->Carrier.transfer(changed);
  std::vector<EdgeId> seeds;
  for (const TriangleId t : changed)
  {
    for (const EdgeId e : this->Mesh.triangle(t).e)
    {
      seeds.push_back(e);
    }
  }
  std::vector<TriangleId> touched;
  this->flipToDelaunay(seeds, &touched);
  touched.insert(touched.end(), changed.begin(), changed.end());
  for (const TriangleId t : touched)
  {
    this->requeue(t);
  }
  return true;
}

void Maintainer::splitPieceFor(TriangleId t, EdgeId piece)
{
  if (piece == NoId || !this->Mesh.edge(piece).boundary.isTagged())
  {
    this->giveUp(t);
    return;
  }
  const std::array<VertexId, 3> key = sortedCorners(this->Mesh.triangle(t));
  if (this->tooShortToSplit(piece) && this->removeKnotOf(piece))
  {
    this->requeue(t);
    return;
  }
  if (this->splitPiece(piece))
  {
    this->requeue(t);
  }
  else if (this->Report.status.isOk())
  {
    this->GivenUpTriangles.insert(key); // counted by splitPiece
  }
}

TriangleId Maintainer::walkTowards(TriangleId t, const Point2& c, EdgeId& blocking) const
{
  const std::array<Point2, 3> start = this->Mesh.logicalTriangle(t);
  const Point2 s = (start[0] + start[1] + start[2]) / 3.0;
  const int budget = 4 * this->Mesh.triangleCount() + 16;
  TriangleId current = t;
  for (int step = 0; step < budget; ++step)
  {
    const MeshTriangle& tri = this->Mesh.triangle(current);
    int exit = -1;
    for (int k = 0; k < 3 && exit < 0; ++k)
    {
      const Point2& a = this->Mesh.position(tri.v[k]);
      const Point2& b = this->Mesh.position(tri.v[nextSlot(k)]);
      if (orient2d(a, b, c) == Sign::Negative && orient2d(s, c, a) != orient2d(s, c, b))
      {
        exit = k;
      }
    }
    for (int k = 0; k < 3 && exit < 0; ++k)
    {
      if (orient2d(this->Mesh.position(tri.v[k]), this->Mesh.position(tri.v[nextSlot(k)]), c) ==
        Sign::Negative)
      {
        exit = k;
      }
    }
    if (exit < 0)
    {
      return current;
    }
    if (this->Mesh.isConstraint(tri.e[exit]))
    {
      blocking = tri.e[exit];
      return NoId;
    }
    current = tri.n[exit];
  }
  return NoId;
}

EdgeId Maintainer::encroachedPieceAround(TriangleId host, const Point2& c) const
{
  constexpr std::size_t maxCavity = 4096;
  std::vector<TriangleId> cavity{ host };
  std::set<TriangleId> seen{ host };
  for (std::size_t i = 0; i < cavity.size() && cavity.size() < maxCavity; ++i)
  {
    const MeshTriangle& tri = this->Mesh.triangle(cavity[i]);
    for (int k = 0; k < 3; ++k)
    {
      const MeshEdge& edge = this->Mesh.edge(tri.e[k]);
      if (edge.boundary.isTagged() &&
        encroachesLens(this->Mesh.position(edge.vertices[0]), edge.controlPoint,
          this->Mesh.position(edge.vertices[1]), c))
      {
        return tri.e[k];
      }
      const TriangleId next = tri.n[k];
      if (next == NoId || this->Mesh.isConstraint(tri.e[k]) || seen.count(next))
      {
        continue;
      }
      const std::array<Point2, 3> q = this->Mesh.logicalTriangle(next);
      if (incircle(q[0], q[1], q[2], c) == Sign::Positive)
      {
        seen.insert(next);
        cavity.push_back(next);
      }
    }
  }
  return NoId;
}

bool Maintainer::clearOfVertices(const Point2& c, TriangleId t, double clearance) const
{
  const MeshTriangle& tri = this->Mesh.triangle(t);
  for (const TriangleId near : { t, tri.n[0], tri.n[1], tri.n[2] })
  {
    if (near == NoId)
    {
      continue;
    }
    for (const VertexId v : this->Mesh.triangle(near).v)
    {
      if ((this->Mesh.position(v) - c).norm() < clearance)
      {
        return false;
      }
    }
  }
  return true;
}

bool Maintainer::insertAt(const Point2& c, TriangleId hint, double clearance, bool straighten)
{
  if (!this->insertionBudgetLeft())
  {
    return true; // not the triangle's fault; the budget ends the loop
  }
  LocationOptions options;
  options.eps = this->LocationEps; // once per pass: the default costs a pass over the mesh
  const LocationResult located = locate(this->Mesh, c, hint, options);
  if (located.status != LocationStatus::Found)
  {
    return false;
  }
  const TriangleId t = located.triangle;
  const MeshTriangle& tri = this->Mesh.triangle(t);
  if (!this->clearOfVertices(c, t, clearance))
  {
    return false;
  }
  for (const Point2& avoided : this->Avoided)
  {
    if ((avoided - c).norm() < avoidedFraction * clearance)
    {
      return false;
    }
  }
  std::vector<TriangleId> region{ t };
  for (const TriangleId n : tri.n)
  {
    if (n != NoId)
    {
      region.push_back(n);
    }
  }
  this->Carrier.capture(region);
  // The edge opposite the smallest coordinate. A point on it, or near it (a thin sliver
  // between it and the edge, which the flips after may not be allowed to remove), splits
  // it instead.
  const std::array<double, 3> w{ { located.coords.u, located.coords.v, located.coords.w } };
  const int low = static_cast<int>(std::min_element(w.begin(), w.end()) - w.begin());
  if (w[low] >= nearEdgeCoordinate)
  {
    InsertResult inserted = this->Mesh.insertAtCoordinates(t, located.coords);
    if (inserted.done())
    {
      ++this->Report.circumcentres;
      const std::vector<TriangleId> created = aliveOnly(inserted.triangles);
      this->Carrier.transfer(created);
      this->afterNewVertex(inserted.vertex, created);
      return true;
    }
    if (inserted.refusal != Refusal::OnEdge)
    {
      return straighten && this->straightenSides(NoId, { t }) &&
        this->insertAt(c, t, clearance, false);
    }
  }
  const EdgeId e = tri.e[nextSlot(low)];
  if (this->Mesh.isConstraint(e))
  {
    return this->Mesh.edge(e).boundary.isTagged() && this->splitPiece(e);
  }
  const SplitEdgeResult split = this->Mesh.splitEdgeAtPoint(e, c);
  if (!split.done())
  {
    return false;
  }
  ++this->Report.circumcentres;
  const std::vector<TriangleId> created = aliveOnly(split.triangles);
  this->Carrier.transfer(created);
  this->afterNewVertex(split.vertex, created);
  return true;
}
} // namespace maintenance
} // namespace bezmesh
