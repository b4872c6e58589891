// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/Maintenance.h"

#include "Geometry/Constants.h"
#include "Mesh/LawsonFlips.h"
#include "Mesh/PointLocation.h"
#include "Operations/MaintainerInternal.h"
#include "Operations/Refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace maintenance
{
namespace
{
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

// A star whose det J falls below this fraction of its straight value gets its interior
// edges straightened (smoothIfNeeded): what the flow did there, smoothing did not undo.
constexpr double nearInversion = 0.05;

// A removal doubles a piece; its refit residuals grow about 8 times (third order), and
// twice that leaves a margin below the tolerance of the tracking splits.
constexpr double mergedResidualGrowth = 16.0;

// The residual per displacement of piece e, or -1 when refitResiduals does not have it.
double residualOf(
  const std::vector<PieceResidual>& refitResiduals, const CurvedMesh& mesh, EdgeId e)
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
  return angleBetween(chord, mesh.controlPoint(ending) - a) <= maxTurn &&
    angleBetween(chord, b - mesh.controlPoint(starting)) <= maxTurn;
}

} // namespace

bool isRemovableKnot(const MeshVertex& vertex)
{
  return !vertex.corner && vertex.boundary.isBoundary() && vertex.boundary.curve >= 0;
}

bool knotRemovalLeavesPieceUnsplit(const CurvedMesh& mesh, VertexId v, double sizeBound,
  double maxBoundaryTurn, double tolerance, const std::vector<PieceResidual>* refitResiduals)
{
  return mergedPieceStaysUnsplit(mesh, v, 0.5 * sizeBound, 0.5 * maxBoundaryTurn, refitResiduals,
    tolerance / mergedResidualGrowth);
}

Maintainer::Maintainer(CurvedMesh& mesh, const MaintenanceSettings& settings, NodeFields* fields,
  const std::vector<PieceResidual>* refitResiduals)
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

void Maintainer::flipToDelaunay(std::vector<EdgeId> seeds, std::vector<TriangleId>* touched)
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

void Maintainer::smoothCurvedStars()
{
  this->Need.assign(this->Mesh.triangleIdEnd(), Unknown);
  for (const EdgeId e : this->Mesh.edgeIds())
  {
    this->smoothIfNeeded(e);
  }
}

void Maintainer::smoothStarsChangedByRefinement()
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

bool Maintainer::changedTopology() const
{
  return this->Report.circumcentres + this->Report.boundarySplits > 0;
}

bool Maintainer::triangleNeeds(TriangleId t)
{
  if (this->Need[t] == Unknown)
  {
    this->Need[t] =
      triangleNeedsSmoothing(this->Mesh.bezierTriangle(t), this->NeedOptions) ? Yes : No;
  }
  return this->Need[t] == Yes;
}

bool Maintainer::smoothIfNeeded(EdgeId e)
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

bool Maintainer::straightenEdge(EdgeId e)
{
  const MeshEdge& edge = this->Mesh.edge(e);
  const Point2 chordMid =
    0.5 * (this->Mesh.position(edge.vertices[0]) + this->Mesh.position(edge.vertices[1]));
  return edge.controlPoint != chordMid && this->Mesh.moveEdgeControlPoint(e, chordMid).done();
}

bool Maintainer::nearlyInverted(const std::array<TriangleId, 2>& star) const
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

void Maintainer::exhausted(const std::string& what)
{
  this->Report.status =
    Status::error(StatusCode::BudgetExhausted, "maintainMesh: " + what + " reached");
}

bool Maintainer::hasFixedControlPoint(EdgeId e) const
{
  return this->Mesh.isBoundaryEdge(e) || this->Mesh.edge(e).boundary.isTagged();
}

FlipResult Maintainer::flip(EdgeId e)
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

bool Maintainer::straightenSides(EdgeId e, const std::vector<TriangleId>& quad)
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
} // namespace maintenance

using maintenance::knotRemovalLeavesPieceUnsplit;
using maintenance::Maintainer;
using maintenance::removalDeviation;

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
  this->skippedDeletions += other.skippedDeletions;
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
  require(
    std::isfinite(settings.maxSize) && settings.maxSize >= 0.0, "maxSize must be finite and >= 0");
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
  // A deletion may leave angles down to half the bound, which the refinement after the
  // coarsening repairs with circumcentres near the triangles (the circumradius of such a
  // triangle is at most 1 / (2 sin(minAngle / 2)), about 2.2, of its shortest edge for
  // the default bound); not below, where the repair would insert far from the triangle
  // and put back what coarsening removed.
  options.deletion.minAngle = 0.5 * settings.minAngle;
  options.boundaryDeletion.minAngle = options.deletion.minAngle;
  if (settings.boundaryTolerance == 0.0)
  {
    options.boundaryTolerance = 0.0; // every boundary vertex stays
    return options;
  }
  const double size =
    settings.maxSize > 0.0 ? settings.maxSize : std::numeric_limits<double>::infinity();
  const double turn = settings.maxBoundaryTurn;
  const double tolerance = settings.boundaryTolerance;
  options.boundaryCandidate = [size, turn, tolerance, refitResiduals](
                                const CurvedMesh& mesh, VertexId v)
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
  report.skippedDeletions = coarsened.angleRefused;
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
    const double lowest = smallestAngle(p[0], p[1], p[2]);
    if (lowest < smallest)
    {
      smallest = lowest;
      aboveSmallest = AngleLowerBound(smallest);
    }
  }
  return smallest;
}

} // namespace bezmesh
