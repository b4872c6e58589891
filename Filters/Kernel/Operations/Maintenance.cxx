#include "Operations/Maintenance.h"

#include "Geometry/Constants.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/LawsonFlips.h"
#include "Mesh/PointLocation.h"
#include "Operations/BoundaryDeletion.h"
#include "Operations/DelaunayRefinement.h"
#include "Operations/FieldTransfer.h"
#include "Operations/KnotSliding.h"
#include "Operations/Refinement.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/ProtectiveLens.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{
template <std::size_t N>
std::vector<TriangleId> aliveOnly(const std::array<TriangleId, N>& ids)
{
  std::vector<TriangleId> alive;
  for (const TriangleId t : ids)
  {
    if (t != NoId)
    {
      alive.push_back(t);
    }
  }
  return alive;
}

// Carries point fields through one local operation: the triangles it replaces are captured
// before, the nodes it creates or moves are interpolated in them after. Every operation
// that changes the mesh hands it the triangles it changed, so it also records them for
// the smoothing after refinement.
class FieldCarrier
{
public:
  FieldCarrier(const CurvedMesh& mesh, NodeFields* fields, MaintenanceReport& report)
    : Mesh(mesh)
    , Fields(fields)
    , Report(report)
  {
  }

  void capture(const std::vector<TriangleId>& before)
  {
    if (this->Fields)
    {
      this->Patch = captureFieldPatch(this->Mesh, *this->Fields, before);
    }
  }

  // From now on, transfer appends its triangles to *changed (none when nullptr).
  void recordChangesInto(std::vector<TriangleId>* changed) { this->Changed = changed; }

  void transfer(const std::vector<TriangleId>& after)
  {
    if (this->Changed)
    {
      this->Changed->insert(this->Changed->end(), after.begin(), after.end());
    }
    if (this->Fields && this->Patch)
    {
      const FieldTransferReport moved =
        transferFieldPatch(this->Mesh, *this->Fields, *this->Patch, after);
      this->Report.fieldNodesInterpolated += moved.nodesInterpolated + moved.nodesExtrapolated;
      this->Patch.reset();
    }
  }

private:
  const CurvedMesh& Mesh;
  NodeFields* Fields;
  MaintenanceReport& Report;
  std::optional<FieldPatch> Patch;
  std::vector<TriangleId>* Changed = nullptr;
};

// Diagonal of the vertices' bounding box.
double extent(const CurvedMesh& mesh)
{
  Point2 low = Point2::Constant(std::numeric_limits<double>::infinity());
  Point2 high = -low;
  for (const VertexId v : mesh.vertexIds())
  {
    low = low.cwiseMin(mesh.position(v));
    high = high.cwiseMax(mesh.position(v));
  }
  return mesh.vertexCount() > 0 ? (high - low).norm() : 0.0;
}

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

// A star whose det J falls below this fraction of its straight value gets its interior
// edges straightened (smoothIfNeeded): what the flow did there, smoothing did not undo.
constexpr double nearInversion = 0.05;

// A boundary vertex whose shorter piece is below this fraction of its longer one crowds the
// curve (thinCrowdedKnots): three tracking halvings make pieces an eighth of a neighbour.
constexpr double crowdedFraction = 1.0 / 16.0;

// The most one knot removal may change the curve, relative to its size, for a boundary
// tolerance tol: half of it. The markers keep the tracking's errors from adding up from
// step to step, but removals at one place add up over the coarsenings and thinnings of a
// run; a smaller share keeps more knots, and more triangles along the boundary.
constexpr double removalDeviation(double tolerance)
{
  return tolerance / 2.0;
}

// A removal doubles a piece; its refit residuals grow about 8 times (third order), and
// twice that leaves a margin below the tolerance of the tracking splits.
constexpr double mergedResidualGrowth = 16.0;

// The residual per displacement of piece e, or -1 when refitResiduals does not have it.
double residualOf(const std::vector<PieceResidual>& refitResiduals, const CurvedMesh& mesh, EdgeId e)
{
  const PieceResidual* found = findPieceResidual(refitResiduals, mesh, e);
  return found ? found->residualPerDisplacement : -1.0;
}

// Whether the piece that removing boundary vertex v's knot would leave is well inside the
// refinement's split rules, so that the next maintenance does not split it again: its
// chord at most maxChord, its turn at most maxTurn (its control point estimated as the
// meeting point of the curve's tangents at its ends, the pieces' legs there), and, with
// refitResiduals, both pieces at v known there with a residual per displacement at most
// maxResidual.
bool mergedPieceStaysUnsplit(const CurvedMesh& mesh, VertexId v, double maxChord, double maxTurn,
  const std::vector<PieceResidual>* refitResiduals, double maxResidual)
{
  EdgeId ending = NoId;
  EdgeId starting = NoId;
  for (const EdgeId e : mesh.edgesAround(v))
  {
    const MeshEdge& edge = mesh.edge(e);
    if (edge.boundary.isTagged())
    {
      (edge.vertices[1] == v ? ending : starting) = e;
    }
  }
  if (ending == NoId || starting == NoId)
  {
    return false;
  }
  if (refitResiduals)
  {
    for (const EdgeId piece : { ending, starting })
    {
      const double residual = residualOf(*refitResiduals, mesh, piece);
      if (residual < 0.0 || residual > maxResidual)
      {
        return false;
      }
    }
  }
  const Point2& a = mesh.position(mesh.edge(ending).vertices[0]);
  const Point2& b = mesh.position(mesh.edge(starting).vertices[1]);
  const Point2 chord = b - a;
  if (chord.norm() > maxChord)
  {
    return false;
  }
  auto angle = [](const Point2& x, const Point2& y)
  { return std::atan2(std::abs(cross(x, y)), x.dot(y)); };
  return angle(chord, mesh.controlPoint(ending) - a) <= maxTurn &&
    angle(chord, b - mesh.controlPoint(starting)) <= maxTurn;
}

// A boundary vertex at a knot of one curve, not a corner: knot removal may take it.
bool isRemovableKnot(const MeshVertex& vertex)
{
  return !vertex.corner && vertex.boundary.isBoundary() && vertex.boundary.curve >= 0;
}

// The rule coarsening and the per-step thinning share for removing boundary vertex v's
// knot: the merged piece stays well inside the splits' bounds (half the size bound, half
// the turn bound) and, with refitResiduals, both pieces' residuals are below the tracking
// tolerance divided by mergedResidualGrowth.
bool knotRemovalLeavesPieceUnsplit(const CurvedMesh& mesh, VertexId v, double sizeBound,
  double maxBoundaryTurn, double tolerance, const std::vector<PieceResidual>* refitResiduals)
{
  return mergedPieceStaysUnsplit(mesh, v, 0.5 * sizeBound, 0.5 * maxBoundaryTurn,
    refitResiduals, tolerance / mergedResidualGrowth);
}

// One maintenance pass over a mesh; the steps of the file comment of Maintenance.h.
class Maintainer
{
public:
  Maintainer(CurvedMesh& mesh, const MaintenanceSettings& settings, NodeFields* fields,
    const std::vector<PieceResidual>* refitResiduals = nullptr)
    : Mesh(mesh)
    , Settings(settings)
    , RefitResiduals(refitResiduals)
    , Carrier(mesh, fields, this->Report)
    , ShortestPiece(1e-6 * extent(mesh))
    , LocationEps(defaultLocationEps(mesh))
    , MinAngle(settings.minAngle)
  {
    this->NeedOptions = settings.smoothing;
    this->NeedOptions.validity = mesh.validityOptions();
  }

  MaintenanceReport Report;

  // Lawson flips from the seeds (every edge when empty); flipped triangles go to touched.
  void flipToDelaunay(std::vector<EdgeId> seeds, std::vector<TriangleId>* touched)
  {
    if (!this->Report.status.isOk())
    {
      return;
    }
    bezmesh::flipToDelaunay(this->Mesh, std::move(seeds),
      [&](EdgeId e) -> std::optional<FlipResult>
      {
        if (this->Report.flips >= this->Settings.maxFlips)
        {
          this->exhausted("flip budget of " + std::to_string(this->Settings.maxFlips));
          return std::nullopt;
        }
        const FlipResult flip = this->flip(e);
        if (flip.done() && touched)
        {
          touched->insert(touched->end(), flip.triangles.begin(), flip.triangles.end());
        }
        if (!this->Report.status.isOk())
        {
          return std::nullopt;
        }
        return flip;
      });
  }

  // Smoothing of every edge whose star needs it, deciding each triangle once (it is in
  // three stars) and again only after a smoothing moved one of its control points.
  void smoothCurvedStars()
  {
    this->Need.assign(this->Mesh.triangleIdEnd(), Unknown);
    for (const EdgeId e : this->Mesh.edgeIds())
    {
      this->smoothIfNeeded(e);
    }
  }

  // smoothCurvedStars again after refinement, visiting only the edges a whole pass could
  // smooth, in the same (ascending) order: the edges of the triangles refinement changed
  // (every operation hands them to the carrier) or the first pass did not find fine, then
  // those of triangles a smoothing here changes. A triangle the first pass found fine and
  // nothing changed since is still fine, so the result is the whole pass's.
  void smoothStarsChangedByRefinement()
  {
    std::vector<char> visit(this->Mesh.edgeIdEnd(), 0);
    auto visitEdgesOf = [&](TriangleId t, EdgeId after)
    {
      for (const EdgeId e : this->Mesh.triangle(t).e)
      {
        visit[e] = visit[e] || e > after;
      }
    };
    for (const TriangleId t : this->Changed)
    {
      if (static_cast<std::size_t>(t) < this->Need.size())
      {
        this->Need[t] = Unknown;
      }
    }
    this->Need.resize(this->Mesh.triangleIdEnd(), Unknown);
    for (TriangleId t = 0; t < this->Mesh.triangleIdEnd(); ++t)
    {
      if (this->Mesh.isTriangleAlive(t) && this->Need[t] != No)
      {
        visitEdgesOf(t, NoId);
      }
    }
    for (EdgeId e = 0; e < static_cast<EdgeId>(visit.size()); ++e)
    {
      if (visit[e] && this->smoothIfNeeded(e))
      {
        for (const TriangleId t : aliveOnly(this->Mesh.edge(e).triangles))
        {
          visitEdgesOf(t, e);
        }
      }
    }
  }

  // Ruppert refinement on the logical mesh; see Maintenance.h, step 3.
  void refine()
  {
    this->Carrier.recordChangesInto(&this->Changed);
    this->refineUntilDone();
    this->Carrier.recordChangesInto(nullptr);
  }

  // Knot insertion where the last advection's refit residual per distance travelled is
  // above the tolerance; see Maintenance.h, step 3a.
  void splitForTracking()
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
        work.emplace_back(
          piece.edge, std::clamp(static_cast<int>(halvings), 1, maxTrackingHalvings));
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

  void refineUntilDone()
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

  // --- The curved mesh's side of refineDelaunay (Operations/DelaunayRefinement.h) ---------
  using Piece = EdgeId;

  bool keepGoing() const { return this->Report.status.isOk(); }

  std::optional<EdgeId> nextPiece()
  {
    if (this->Pieces.empty())
    {
      return std::nullopt;
    }
    const EdgeId e = this->Pieces.front();
    this->Pieces.pop_front();
    return e;
  }

  // A piece too short to split loses a knot instead (removeKnotOf).
  void refinePiece(EdgeId e)
  {
    if (this->Mesh.isEdgeAlive(e) && this->Mesh.edge(e).boundary.isTagged() &&
      this->pieceNeedsSplit(e) && !(this->tooShortToSplit(e) && this->removeKnotOf(e)))
    {
      this->splitPiece(e);
    }
  }

  std::optional<TriangleId> nextTriangle()
  {
    if (this->Triangles.empty())
    {
      return std::nullopt;
    }
    const TriangleId t = this->Triangles.front();
    this->Triangles.pop_front();
    return t;
  }

  // Skinny or large, not given up in this call, and not dealt with otherwise: a small
  // angle between two boundary pieces (handledAsInputAngle) or a cap whose apex goes
  // (removedCapApex).
  bool needsCircumcentre(TriangleId t)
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

  Point2 circumcentre(TriangleId t) const
  {
    const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
    return bezmesh::circumcentre(p[0], p[1], p[2]);
  }

  RefinementWalk<EdgeId> walkTowards(TriangleId t, const Point2& c) const
  {
    RefinementWalk<EdgeId> walk;
    walk.host = this->walkTowards(t, c, walk.blocking);
    return walk;
  }

  std::vector<EdgeId> encroachedPieces(TriangleId host, const Point2& c) const
  {
    const EdgeId encroached = this->encroachedPieceAround(host, c);
    return encroached == NoId ? std::vector<EdgeId>() : std::vector<EdgeId>{ encroached };
  }

  void splitInstead(TriangleId t, const std::vector<EdgeId>& pieces)
  {
    this->splitPieceFor(t, pieces.front());
  }

  void noPlaceFor(TriangleId t) { this->giveUp(t); }

  // The circumcentre, else points towards it (insertTowards), else the paper's fallback: a
  // boundary piece of the triangle is split.
  void insertCircumcentre(TriangleId t, TriangleId host, const Point2& c)
  {
    // Half the shortest edge s: a circumcentre is at least the circumradius R from the
    // vertices of a Delaunay mesh, and R = s / (2 sin(smallest angle)) >= s / 2.
    const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
    const double clearance = 0.5 *
      std::min({ (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm() });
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

  bool changedTopology() const
  {
    return this->Report.circumcentres + this->Report.boundarySplits > 0;
  }

private:
  enum Need : char
  {
    Unknown,
    No,
    Yes
  };

  bool triangleNeeds(TriangleId t)
  {
    if (this->Need[t] == Unknown)
    {
      this->Need[t] =
        triangleNeedsSmoothing(this->Mesh.bezierTriangle(t), this->NeedOptions) ? Yes : No;
    }
    return this->Need[t] == Yes;
  }

  // Smooths e's control point when a triangle of its star needs it; true when it moved.
  bool smoothIfNeeded(EdgeId e)
  {
    if (!this->Mesh.isEdgeAlive(e) || hasFixedControlPoint(e))
    {
      return false;
    }
    const std::array<TriangleId, 2> star = this->Mesh.edge(e).triangles;
    if (!this->triangleNeeds(star[0]) && !this->triangleNeeds(star[1]))
    {
      return false;
    }
    this->Carrier.capture(aliveOnly(star));
    const SmoothingResult smoothed = smoothEdge(this->Mesh, e, this->Settings.smoothing);
    bool moved = smoothed.moved;
    if (moved)
    {
      ++this->Report.smoothings;
    }
    // A star still at the brink of inversion (the flow curved its edges until no smoothing
    // helps): the edge straight, when that is certified. A triangle whose interior edges
    // all end straight is straight, hence valid while its logical triangle is.
    if (this->nearlyInverted(star) && this->straightenEdge(e))
    {
      ++this->Report.straightenings;
      moved = true;
    }
    if (!moved)
    {
      return false;
    }
    this->Carrier.transfer(aliveOnly(star));
    this->Need[star[0]] = this->Need[star[1]] = Unknown;
    return true;
  }

  // Moves e's control point to its chord's midpoint, certified by the mesh; true when it
  // moved (the caller carries the fields).
  bool straightenEdge(EdgeId e)
  {
    const MeshEdge& edge = this->Mesh.edge(e);
    const Point2 chordMid =
      0.5 * (this->Mesh.position(edge.vertices[0]) + this->Mesh.position(edge.vertices[1]));
    return edge.controlPoint != chordMid && this->Mesh.moveEdgeControlPoint(e, chordMid).done();
  }

  // Some triangle of the star has a certified det J lower bound below nearInversion times
  // its straight value (twice its logical area).
  bool nearlyInverted(const std::array<TriangleId, 2>& star) const
  {
    for (const TriangleId t : star)
    {
      if (t == NoId)
      {
        continue;
      }
      const std::array<Point2, 3> p = this->Mesh.logicalTriangle(t);
      const double straight = cross(p[1] - p[0], p[2] - p[0]);
      if (this->Mesh.certifiedLowerBound(t).lowerBound < nearInversion * straight)
      {
        return true;
      }
    }
    return false;
  }

  CurvedMesh& Mesh;
  const MaintenanceSettings& Settings;
  const std::vector<PieceResidual>* RefitResiduals;
  FieldCarrier Carrier;
  // Each triangle's last smoothing decision (with the mesh's validity options), and the
  // triangles refinement changed.
  SmoothingOptions NeedOptions;
  std::vector<char> Need;
  std::vector<TriangleId> Changed;
  std::deque<EdgeId> Pieces;
  std::deque<TriangleId> Triangles;
  std::set<std::array<VertexId, 3>> GivenUpTriangles;
  std::set<std::pair<VertexId, VertexId>> GivenUpPieces;
  std::set<VertexId> SnappedCorners;
  std::set<VertexId> Inserted; // by this call
  std::vector<Point2> Avoided;  // where this call deleted a cap's apex it had inserted
  double ShortestPiece;
  int KnotRemovalsLeft = 0;
  double LocationEps;
  AngleLowerBound MinAngle;

  void exhausted(const std::string& what)
  {
    this->Report.status =
      Status::error(StatusCode::BudgetExhausted, "maintainMesh: " + what + " reached");
  }

  // Edges whose control point is not the maintenance's to move: the domain's boundary,
  // and the boundary B-splines' de Boor points.
  bool hasFixedControlPoint(EdgeId e) const
  {
    return this->Mesh.isBoundaryEdge(e) || this->Mesh.edge(e).boundary.isTagged();
  }

  // The curved flip, with the new edge straight first, then with the old control point;
  // when both are refused, the quad's curved interior sides are straightened (each move
  // certified) and the straight flip tried once more: a skinny triangle whose flip the
  // curvature forbids would otherwise stay, and keep attracting insertions.
  FlipResult flip(EdgeId e)
  {
    const std::vector<TriangleId> quad = aliveOnly(this->Mesh.edge(e).triangles);
    this->Carrier.capture(quad);
    FlipResult flip = this->Mesh.flipEdge(e, FlipPolicy::Straighten);
    if (flip.refusal == Refusal::InvalidElement || flip.refusal == Refusal::UndecidedElement)
    {
      flip = this->Mesh.flipEdge(e, FlipPolicy::KeepControlPoint);
    }
    if ((flip.refusal == Refusal::InvalidElement || flip.refusal == Refusal::UndecidedElement) &&
      this->straightenSides(e, quad))
    {
      flip = this->Mesh.flipEdge(e, FlipPolicy::Straighten);
    }
    if (flip.done())
    {
      ++this->Report.flips;
      this->Carrier.transfer(aliveOnly(flip.triangles));
    }
    else if (flip.refusal != Refusal::NotConvex)
    {
      ++this->Report.refusedFlips;
    }
    return flip;
  }

  // Moves the control points of the quad's interior sides to their chords' midpoints
  // (each move certified by the mesh); true when one moved. A side whose move is refused
  // (the triangle across it would not be certified) is tried again once the free sides of
  // that triangle are straightened: the flow bends chains of neighbouring interior edges
  // alike, and one of them alone cannot be straightened. The fields are carried.
  bool straightenSides(EdgeId e, const std::vector<TriangleId>& quad)
  {
    const auto inQuad = [&quad](TriangleId t)
    { return std::find(quad.begin(), quad.end(), t) != quad.end(); };
    std::vector<EdgeId> sides;
    for (const TriangleId t : quad)
    {
      for (const EdgeId side : this->Mesh.triangle(t).e)
      {
        if (side != e && !this->hasFixedControlPoint(side))
        {
          sides.push_back(side);
        }
      }
    }
    std::vector<std::vector<EdgeId>> farSides(sides.size());
    std::vector<TriangleId> region;
    for (std::size_t i = 0; i < sides.size(); ++i)
    {
      for (const TriangleId across : aliveOnly(this->Mesh.edge(sides[i]).triangles))
      {
        region.push_back(across);
        if (inQuad(across))
        {
          continue;
        }
        for (const EdgeId far : this->Mesh.triangle(across).e)
        {
          if (far == sides[i] || this->hasFixedControlPoint(far))
          {
            continue;
          }
          farSides[i].push_back(far);
          for (const TriangleId n : aliveOnly(this->Mesh.edge(far).triangles))
          {
            region.push_back(n);
          }
        }
      }
    }
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    this->Carrier.capture(region);
    bool moved = false;
    for (std::size_t i = 0; i < sides.size(); ++i)
    {
      if (this->straightenEdge(sides[i]))
      {
        moved = true;
        continue;
      }
      bool farMoved = false;
      for (const EdgeId far : farSides[i])
      {
        farMoved = this->straightenEdge(far) || farMoved;
      }
      if (farMoved)
      {
        moved = true;
        this->straightenEdge(sides[i]);
      }
    }
    if (moved)
    {
      ++this->Report.straightenings;
      this->Carrier.transfer(region);
    }
    this->Carrier.capture(quad);
    return moved;
  }

  double sizeBound() const
  {
    return this->Settings.maxSize > 0.0 ? this->Settings.maxSize
                                        : std::numeric_limits<double>::infinity();
  }

  // The vertex opposite the piece lies in its lens. At a corner, the pieces of the two
  // curves encroach on each other whenever the input angle is small; splitting them for
  // it would never end (Ruppert's small-angle problem), so a boundary vertex opposite a
  // piece that ends at a corner does not count: secant snapping handles the corner.
  bool pieceEncroached(EdgeId e) const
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

  bool pieceNeedsSplit(EdgeId e) const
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

  bool insertionBudgetLeft()
  {
    if (this->Report.circumcentres + this->Report.boundarySplits >= this->Settings.maxInsertions)
    {
      this->exhausted("insertion budget of " + std::to_string(this->Settings.maxInsertions));
      return false;
    }
    return true;
  }

  // Flips after a new vertex, then everything around it is looked at again.
  void afterNewVertex(VertexId v, const std::vector<TriangleId>& created)
  {
    this->Inserted.insert(v);
    this->afterChange(created, this->Mesh.trianglesAround(v));
  }

  // Flips seeded by the edges of the changed triangles, then those triangles, the flipped
  // ones and `around` (and their boundary pieces) are looked at again.
  void afterChange(const std::vector<TriangleId>& changed, std::vector<TriangleId> around)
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

  // A boundary vertex whose shorter piece is below crowdedFraction of its longer one crowds
  // the curve (a converging flow brings boundary vertices together); its knot is removed
  // within the boundary tolerance when the merged piece would not be split again
  // (mergedPieceStaysUnsplit, as coarsening's candidates), at every maintenance, so that
  // no cluster of boundary vertices starts a refinement cascade between two coarsenings.
  void thinCrowdedKnots()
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
        knotRemovalLeavesPieceUnsplit(this->Mesh, v, size, this->Settings.maxBoundaryTurn,
          tolerance, this->RefitResiduals);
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

  // A piece shorter than the floor against cascades is not split.
  bool tooShortToSplit(EdgeId e) const
  {
    const MeshEdge& edge = this->Mesh.edge(e);
    return (this->Mesh.position(edge.vertices[0]) - this->Mesh.position(edge.vertices[1])).norm() <
      this->ShortestPiece;
  }

  // A piece too short to split: its ends crowd, and one of its knots is removed instead
  // (knot removal within the boundary tolerance, Operations/BoundaryDeletion.h), at most
  // once per boundary piece the call started with. True when one was removed; the
  // triangles around are flipped and looked at again.
  bool removeKnotOf(EdgeId piece)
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

  // Removes v's knot from its curve (knot removal within removalDeviation of the boundary
  // tolerance, Operations/BoundaryDeletion.h) when isRemovableKnot; true when removed,
  // the triangles around repaired as removeAndRepair does.
  bool removeBoundaryKnot(VertexId v)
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

  // Removes v by `remove` (true when it did), the fields carried from v's star to the
  // triangles around its old neighbours, which are then flipped and looked at again.
  template <typename Remove>
  bool removeAndRepair(VertexId v, const Remove& remove)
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

  // Knot insertion at the middle of the piece's knot interval; the two halves when done.
  std::optional<std::array<EdgeId, 2>> splitPiece(EdgeId e)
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

  // The triangle stays below the bound in this call (counted as a refused insertion).
  void giveUp(TriangleId t)
  {
    if (this->GivenUpTriangles.insert(sortedCorners(this->Mesh.triangle(t))).second)
    {
      ++this->Report.refusedInsertions;
    }
  }

  void requeue(TriangleId t)
  {
    if (this->Mesh.isTriangleAlive(t))
    {
      this->Triangles.push_back(t);
    }
  }

  // A tagged boundary edge of t (its longest), or NoId.
  EdgeId boundaryPieceOf(TriangleId t) const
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

  // When the circumcentre c of t cannot be inserted (a new element would not be certified,
  // typically where c falls near a curved edge of its host): points between t's centroid
  // and c, nearer t, inside t's circumcircle (the disc is convex), so that their insertion
  // and the flips after it destroy t too. True when one was inserted.
  bool insertTowards(TriangleId t, const Point2& c, double clearance)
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

  // A cap (an angle above capAngle) whose long edge Lawson's flips could not flip (the
  // curved flip was refused): no insertion removes it while that edge stays, so its apex is
  // deleted instead (deleteVertex, certified), when it is an interior vertex. An apex this
  // call inserted is deleted at most once there: no point is inserted again at its place
  // (insertAt), else insertion and deletion could take turns. True when deleted;
  // the triangles around are flipped and looked at again.
  bool removedCapApex(TriangleId t, const std::array<double, 3>& angles)
  {
    const int wide =
      static_cast<int>(std::max_element(angles.begin(), angles.end()) - angles.begin());
    const MeshTriangle& tri = this->Mesh.triangle(t);
    const VertexId apex = tri.v[wide];
    const EdgeId opposite = tri.e[(wide + 1) % 3];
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

  // A skinny angle between two boundary pieces: the input's at a corner (left alone), else
  // a sharp bend of the curve, where the longer piece is split.
  bool handledAsInputAngle(TriangleId t, int apex)
  {
    const MeshTriangle& tri = this->Mesh.triangle(t);
    const EdgeId first = tri.e[apex];
    const EdgeId second = tri.e[(apex + 2) % 3];
    if (!this->Mesh.edge(first).boundary.isTagged() ||
      !this->Mesh.edge(second).boundary.isTagged())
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

  // Secant-length snapping (section 7) at a corner, once per call: equal secants make the
  // triangle at the corner isosceles, the best its input angle allows.
  bool snapCorner(VertexId corner)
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

  // Splits the piece for t (or, when too short, removes one of its knots) and visits t
  // again; gives t up when the piece is not a boundary piece or cannot be split.
  void splitPieceFor(TriangleId t, EdgeId piece)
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

  // Straight walk on the logical mesh from t's centroid to c: the triangle containing c,
  // or (blocking set, NoId returned) the first constraint edge in the way.
  TriangleId walkTowards(TriangleId t, const Point2& c, EdgeId& blocking) const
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
        const Point2& b = this->Mesh.position(tri.v[(k + 1) % 3]);
        if (orient2d(a, b, c) == Sign::Negative && orient2d(s, c, a) != orient2d(s, c, b))
        {
          exit = k;
        }
      }
      for (int k = 0; k < 3 && exit < 0; ++k)
      {
        if (orient2d(this->Mesh.position(tri.v[k]), this->Mesh.position(tri.v[(k + 1) % 3]),
              c) == Sign::Negative)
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

  // A boundary piece on the border of c's Delaunay cavity whose lens holds c.
  EdgeId encroachedPieceAround(TriangleId host, const Point2& c) const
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

  // No vertex of t or of its neighbours is nearer than `clearance` to c.
  bool clearOfVertices(const Point2& c, TriangleId t, double clearance) const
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

  // Inserts c (a circumcentre, or insertTowards' point) in the curved mesh, located from
  // hint; false when refused, and when c lies nearer than `clearance` to a vertex of the
  // triangle it falls in or of that triangle's neighbours (clearOfVertices). In a Delaunay
  // mesh a circumcentre is at least its circumradius from every vertex; nearer, the mesh is
  // not Delaunay there (refused flips), and the new vertex would make triangles thinner
  // than the one it was meant to remove. straighten: when the split of the host is refused
  // (c in a bulge of a curved edge, where a sub-triangle's corners turn clockwise), the
  // host's interior edges are straightened (each move certified) and the insertion tried
  // once more.
  bool insertAt(const Point2& c, TriangleId hint, double clearance, bool straighten = true)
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
    const EdgeId e = tri.e[(low + 1) % 3];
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
};

} // namespace

const PieceResidual* findPieceResidual(
  const std::vector<PieceResidual>& refitResiduals, const CurvedMesh& mesh, EdgeId e)
{
  const auto found = std::lower_bound(refitResiduals.begin(), refitResiduals.end(), e,
    [](const PieceResidual& piece, EdgeId id) { return piece.edge < id; });
  if (found == refitResiduals.end() || found->edge != e || !mesh.isEdgeAlive(e))
  {
    return nullptr;
  }
  const MeshEdge& edge = mesh.edge(e);
  return edge.boundary.isTagged() && edge.vertices == found->ends ? &*found : nullptr;
}

void MaintenanceReport::add(const MaintenanceReport& other)
{
  if (this->status.isOk() && !other.status.isOk())
  {
    this->status = other.status;
  }
  this->flips += other.flips;
  this->refusedFlips += other.refusedFlips;
  this->smoothings += other.smoothings;
  this->circumcentres += other.circumcentres;
  this->boundarySplits += other.boundarySplits;
  this->refusedInsertions += other.refusedInsertions;
  this->skippedInputAngle += other.skippedInputAngle;
  this->knotSlides += other.knotSlides;
  this->straightenings += other.straightenings;
  this->deletions += other.deletions;
  this->boundaryDeletions += other.boundaryDeletions;
  this->fieldNodesInterpolated += other.fieldNodesInterpolated;
}

void validateMaintenanceSettings(const MaintenanceSettings& settings)
{
  auto require = [](bool ok, const std::string& what)
  {
    if (!ok)
    {
      throw InputError("maintainMesh: " + what);
    }
  };
  require(std::isfinite(settings.minAngle) && settings.minAngle > 0.0 &&
      settings.minAngle <= maxTerminatingMinAngle,
    "minAngle must be in (0, " + std::to_string(maxTerminatingMinAngle) + "] radians");
  require(std::isfinite(settings.maxSize) && settings.maxSize >= 0.0,
    "maxSize must be finite and >= 0");
  require(std::isfinite(settings.maxBoundaryTurn) && settings.maxBoundaryTurn > 0.0 &&
      settings.maxBoundaryTurn <= Pi / 4.0,
    "maxBoundaryTurn must be in (0, pi/4] radians");
  require(std::isfinite(settings.boundaryTolerance) && settings.boundaryTolerance >= 0.0,
    "boundaryTolerance must be finite and >= 0");
  require(settings.maxFlips >= 0, "maxFlips must be >= 0");
  require(settings.maxInsertions >= 0, "maxInsertions must be >= 0");
}

MaintenanceReport maintainMesh(CurvedMesh& mesh, const MaintenanceSettings& settings,
  NodeFields* fields, const std::vector<PieceResidual>* refitResiduals)
{
  validateMaintenanceSettings(settings);
  Maintainer maintainer(mesh, settings, fields, refitResiduals);
  if (settings.flip)
  {
    maintainer.flipToDelaunay({}, nullptr);
  }
  if (settings.smooth && maintainer.Report.status.isOk())
  {
    maintainer.smoothCurvedStars();
  }
  if (settings.refine && maintainer.Report.status.isOk())
  {
    maintainer.refine();
    if (settings.smooth && maintainer.changedTopology())
    {
      maintainer.smoothStarsChangedByRefinement();
    }
  }
  return maintainer.Report;
}

MaintenanceReport flipAndSmooth(
  CurvedMesh& mesh, const MaintenanceSettings& settings, NodeFields* fields)
{
  MaintenanceSettings light = settings;
  light.refine = false;
  return maintainMesh(mesh, light, fields);
}

CoarseningOptions coarseningWithinSizeBound(
  const MaintenanceSettings& settings, const std::vector<PieceResidual>* refitResiduals)
{
  CoarseningOptions options = settings.coarsening;
  if (settings.maxSize > 0.0 && options.maxSpacing == 0.0)
  {
    options.maxSpacing = 0.5 * settings.maxSize;
  }
  options.boundaryDeletion.maxDeviation = removalDeviation(settings.boundaryTolerance);
  if (settings.boundaryTolerance == 0.0)
  {
    options.boundaryTolerance = 0.0; // every boundary vertex stays
    return options;
  }
  const double size = settings.maxSize > 0.0 ? settings.maxSize
                                             : std::numeric_limits<double>::infinity();
  const double turn = settings.maxBoundaryTurn;
  const double tolerance = settings.boundaryTolerance;
  options.boundaryCandidate =
    [size, turn, tolerance, refitResiduals](const CurvedMesh& mesh, VertexId v)
  { return knotRemovalLeavesPieceUnsplit(mesh, v, size, turn, tolerance, refitResiduals); };
  return options;
}

MaintenanceReport coarsenMesh(CurvedMesh& mesh, const MaintenanceSettings& settings,
  NodeFields* fields, const std::vector<PieceResidual>* refitResiduals)
{
  validateMaintenanceSettings(settings);
  MaintenanceReport report;
  FieldTransferReport moved;
  const CoarseningOptions options = coarseningWithinSizeBound(settings, refitResiduals);
  const CoarseningResult coarsened =
    fields ? coarsenWithFields(mesh, *fields, options, &moved) : coarsen(mesh, options);
  report.fieldNodesInterpolated = moved.nodesInterpolated + moved.nodesExtrapolated;
  report.status = coarsened.status;
  report.deletions = coarsened.removed;
  report.boundaryDeletions = coarsened.boundaryRemoved;
  report.add(maintainMesh(mesh, settings, fields));
  return report;
}

double smallestLogicalAngle(const CurvedMesh& mesh)
{
  double smallest = mesh.triangleCount() > 0 ? Pi : 0.0;
  AngleLowerBound aboveSmallest(smallest);
  for (const TriangleId t : mesh.triangleIds())
  {
    const std::array<Point2, 3> p = mesh.logicalTriangle(t);
    if (aboveSmallest.clearlyHolds(p[0], p[1], p[2]))
    {
      continue; // cannot lower the smallest angle
    }
    const std::array<double, 3> angles = triangleAngles(p[0], p[1], p[2]);
    const double lowest = *std::min_element(angles.begin(), angles.end());
    if (lowest < smallest)
    {
      smallest = lowest;
      aboveSmallest = AngleLowerBound(smallest);
    }
  }
  return smallest;
}

} // namespace bezmesh
