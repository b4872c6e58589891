// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/Advection.h"

#include "Geometry/BoundaryMarkers.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Predicates/ExactPredicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh
{
namespace
{

// One tagged boundary curve of the mesh and where its samples sit in the batch.
struct CurvePlan
{
  QuadraticBSpline spline;
  std::vector<EdgeId> edges;
  std::vector<std::array<VertexId, 2>> ends; // each edge's vertices
  std::vector<double> parameters; // the markers'
  std::vector<double> checks;     // the check points', checkPointsPerPiece a piece
  std::size_t firstSample = 0;    // the markers, then the check points
};

struct MoveOutcome
{
  Status status;
  SampleStatus fieldStatus = SampleStatus::Ok;
  bool valid = false;
  double refitResidual = 0.0;
  std::vector<PieceResidual> pieceResiduals;
};

// The points moved, in the memory of `storage`.
BatchAdvance advancePoints(const VelocityField& field, const PointList& points, double t,
  double h, const AdvectionOptions& options, PointList& storage)
{
  if (options.integrator == AdvectionIntegrator::Adaptive)
  {
    return integrateAdaptive(field, points, t, h, options.adaptive, std::move(storage));
  }
  return rk4Step(field, points, t, h, std::move(storage));
}

std::vector<CurvePlan> planCurves(const CurvedMesh& mesh)
{
  const CurvedMesh::CurveEdges curves = mesh.allBoundaryEdges();
  std::vector<CurvePlan> plans;
  for (std::size_t l = 0; l < curves.size(); ++l)
  {
    for (std::size_t c = 0; c < curves[l].size(); ++c)
    {
      if (curves[l][c].empty())
      {
        continue;
      }
      CurvePlan plan{ mesh.boundaryCurve(static_cast<int>(l), static_cast<int>(c), curves[l][c]),
        curves[l][c], {}, {}, {}, 0 };
      for (const EdgeId e : plan.edges)
      {
        plan.ends.push_back(mesh.edge(e).vertices);
      }
      plan.parameters = markerParameters(plan.spline);
      plan.checks = checkParameters(plan.spline);
      plans.push_back(std::move(plan));
    }
  }
  return plans;
}

// The piece of marker k (markerParameters' order).
int markerPiece(const QuadraticBSpline& spline, std::size_t k)
{
  const int index = static_cast<int>(k) - (spline.isClosed() ? 0 : 1);
  return std::clamp(index, 0, spline.pieceCount() - 1);
}

// The refit's residuals at the plan's check points: each one's distance from the refitted
// curve, against the distance the curve's fastest check point moved (Advection.h,
// PieceResidual).
void measureRefit(const CurvePlan& plan, const QuadraticBSpline& refitted, const PointList& points,
  const PointList& positions, MoveOutcome& outcome)
{
  const double size = curveSize(refitted);
  // Below this a residual is rounding (a few ulps of the coordinates).
  double magnitude = 0.0;
  for (const Point2& p : refitted.deBoorPoints())
  {
    magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  }
  const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
  const std::size_t first = plan.firstSample + plan.parameters.size();
  std::vector<double> residuals(plan.edges.size(), 0.0);
  double displacement = 0.0; // of the curve's fastest check point
  for (std::size_t piece = 0; piece < plan.edges.size(); ++piece)
  {
    for (int k = 0; k < checkPointsPerPiece; ++k)
    {
      const std::size_t index = piece * checkPointsPerPiece + static_cast<std::size_t>(k);
      const Point2& image = positions[first + index];
      residuals[piece] = std::max(residuals[piece],
        (image - refitted.evaluateOnPiece(static_cast<int>(piece), plan.checks[index])).norm());
      displacement = std::max(displacement, (image - points[first + index]).norm());
    }
    outcome.refitResidual = std::max(outcome.refitResidual, residuals[piece] / size);
  }
  for (std::size_t piece = 0; piece < plan.edges.size(); ++piece)
  {
    const double residual = residuals[piece];
    outcome.pieceResiduals.push_back({ plan.edges[piece],
      residual > rounding && displacement > 0.0 ? residual / displacement : 0.0,
      plan.ends[piece] });
  }
}

// The mesh moved from `from` over [t, t + h] into `to`, certified.
MoveOutcome moveMesh(const CurvedMesh& from, const VelocityField& field, double t, double h,
  const AdvectionOptions& options, AdvectionCache& cache, CurvedMesh& to)
{
  MoveOutcome outcome;
  std::vector<CurvePlan> plans = planCurves(from);

  // Vertices placed by a refit: knot points of closed curves, inner knots of open ones.
  std::vector<char> onCurve(from.vertexIdEnd(), 0);
  for (const CurvePlan& plan : plans)
  {
    for (std::size_t k = plan.spline.isClosed() ? 0 : 1; k < plan.edges.size(); ++k)
    {
      onCurve[from.edge(plan.edges[k]).vertices[0]] = 1;
    }
  }

  // Sized once: grown by doubling, the batch of a 1e6-triangle mesh (tens of MB) would move
  // and fault in fresh pages some twenty times a sub-step.
  std::size_t samples = 0;
  for (const CurvePlan& plan : plans)
  {
    samples += plan.parameters.size() + plan.checks.size();
  }
  PointList& points = cache.points();
  points.clear();
  points.reserve(static_cast<std::size_t>(from.vertexCount() + from.edgeCount()) + samples);
  std::vector<VertexId> movedVertices;
  movedVertices.reserve(from.vertexCount());
  for (const VertexId v : from.vertexIds())
  {
    if (!onCurve[v])
    {
      movedVertices.push_back(v);
      points.push_back(from.position(v));
    }
  }
  std::vector<EdgeId> movedEdges;
  movedEdges.reserve(from.edgeCount());
  for (const EdgeId e : from.edgeIds())
  {
    const MeshEdge& edge = from.edge(e);
    if (!edge.boundary.isTagged())
    {
      movedEdges.push_back(e);
      points.push_back(0.25 * (from.position(edge.vertices[0]) +
        from.position(edge.vertices[1])) + 0.5 * edge.controlPoint);
    }
  }
  for (CurvePlan& plan : plans)
  {
    plan.firstSample = points.size();
    for (std::size_t k = 0; k < plan.parameters.size(); ++k)
    {
      points.push_back(
        plan.spline.evaluateOnPiece(markerPiece(plan.spline, k), plan.parameters[k]));
    }
    for (std::size_t k = 0; k < plan.checks.size(); ++k)
    {
      points.push_back(plan.spline.evaluateOnPiece(
        static_cast<int>(k) / checkPointsPerPiece, plan.checks[k]));
    }
  }

  BatchAdvance moved = advancePoints(field, points, t, h, options, cache.positions());
  // Its memory back to the cache once the positions are used (on every return).
  struct GiveBack
  {
    PointList& positions;
    PointList& into;
    ~GiveBack() { this->into = std::move(this->positions); }
  } giveBack{ moved.positions, cache.positions() };
  if (!moved.status.isOk())
  {
    outcome.status = moved.status;
    outcome.fieldStatus = moved.fieldStatus;
    return outcome;
  }

  // The moved mesh is built from unchecked edits and certified below, triangle by triangle.
  CurvedMeshBuilder build(to);
  build.copyFrom(from);
  for (std::size_t k = 0; k < movedVertices.size(); ++k)
  {
    build.setVertexPosition(movedVertices[k], moved.positions[k]);
  }
  for (std::size_t c = 0; c < plans.size(); ++c)
  {
    const CurvePlan& plan = plans[c];
    const PointList samples(moved.positions.begin() + plan.firstSample,
      moved.positions.begin() + plan.firstSample + plan.parameters.size());
    const ControlPointFit fit =
      cache.fitterFor(c, plan.spline, plan.parameters).fit(samples);
    if (!fit.status.isOk())
    {
      outcome.status = Status::error(StatusCode::Degenerate,
        "advect: the refit of a boundary curve failed: " + fit.status.message());
      return outcome;
    }
    QuadraticBSpline spline = fit.spline;
    if (!spline.isClosed())
    {
      // The corners were advected as points; the clamped ends must meet them exactly.
      PointList deBoor = spline.deBoorPoints();
      deBoor.front() = to.position(from.edge(plan.edges.front()).vertices[0]);
      deBoor.back() = to.position(from.edge(plan.edges.back()).vertices[1]);
      spline = QuadraticBSpline(std::move(deBoor), spline.knots(), false);
    }
    measureRefit(plan, spline, points, moved.positions, outcome);
    for (std::size_t k = 0; k < plan.edges.size(); ++k)
    {
      const int piece = static_cast<int>(k);
      build.setEdgeControlPoint(plan.edges[k], spline.deBoorPoint(spline.middlePointIndex(piece)));
      if (spline.isClosed() || k > 0)
      {
        build.setVertexPosition(from.edge(plan.edges[k]).vertices[0], spline.knotPoint(piece));
      }
    }
  }
  const std::size_t edgeOffset = movedVertices.size();
  for (std::size_t k = 0; k < movedEdges.size(); ++k)
  {
    const MeshEdge& edge = to.edge(movedEdges[k]);
    const Point2 chordMid = 0.5 * (to.position(edge.vertices[0]) + to.position(edge.vertices[1]));
    build.setEdgeControlPoint(movedEdges[k], 2.0 * moved.positions[edgeOffset + k] - chordMid);
  }

  outcome.valid = true;
  for (const TriangleId tri : to.triangleIds())
  {
    // The mesh also needs its logical triangles counter-clockwise (a curved element can be
    // valid with a clockwise corner triangle when its edges bulge strongly).
    const std::array<Point2, 3> corners = to.logicalTriangle(tri);
    if (orient2d(corners[0], corners[1], corners[2]) != Sign::Positive ||
      !to.isCertifiedValid(tri))
    {
      outcome.valid = false;
      break;
    }
  }
  return outcome;
}

// The residuals of a sub-step added to those of the step: the largest per piece (edge ids
// stay through the maintenance between sub-steps, which changes no boundary edge).
void mergePieceResiduals(std::vector<PieceResidual>& into, const std::vector<PieceResidual>& more)
{
  into.insert(into.end(), more.begin(), more.end());
  std::sort(into.begin(), into.end(),
    [](const PieceResidual& a, const PieceResidual& b)
    {
      return a.edge != b.edge ? a.edge < b.edge
                              : a.residualPerDisplacement > b.residualPerDisplacement;
    });
  into.erase(std::unique(into.begin(), into.end(),
               [](const PieceResidual& a, const PieceResidual& b) { return a.edge == b.edge; }),
    into.end());
}

void requireOptions(const AdvectionOptions& options)
{
  if (options.maxSubSteps < 1 || options.maxBisections < 1)
  {
    throw InputError("advect: maxSubSteps and maxBisections must be >= 1");
  }
  if (!(options.subStepBackoff > 0.0 && options.subStepBackoff <= 1.0))
  {
    throw InputError("advect: subStepBackoff must lie in (0, 1]");
  }
  if (!(options.minFraction > 0.0 && options.minFraction <= 1.0))
  {
    throw InputError("advect: minFraction must lie in (0, 1]");
  }
}

} // namespace

AdvectionResult advect(CurvedMesh& mesh, const VelocityField& field, double t, double dt,
  const AdvectionOptions& options)
{
  return advect(mesh, mesh, field, t, dt, options);
}

void AdvectionCache::releasePoints()
{
  PointList().swap(this->Points);
  PointList().swap(this->Positions);
}

const ControlPointFitter& AdvectionCache::fitterFor(
  std::size_t index, const QuadraticBSpline& spline, const std::vector<double>& parameters)
{
  if (index >= this->Fitters.size())
  {
    this->Fitters.resize(index + 1);
  }
  std::optional<ControlPointFitter>& fitter = this->Fitters[index];
  if (!fitter || !fitter->fits(spline, parameters))
  {
    fitter.emplace(spline, parameters);
  }
  return *fitter;
}

AdvectionResult advect(const CurvedMesh& from, CurvedMesh& to, const VelocityField& field,
  double t, double dt, const AdvectionOptions& options)
{
  AdvectionCache cache;
  return advect(from, to, field, t, dt, options, cache);
}

AdvectionResult advect(const CurvedMesh& from, CurvedMesh& to, const VelocityField& field,
  double t, double dt, const AdvectionOptions& options, AdvectionCache& cache)
{
  if (!std::isfinite(t))
  {
    throw InputError("advect: the time t is NaN or infinite");
  }
  if (!std::isfinite(dt) || dt <= 0.0)
  {
    throw InputError("advect: dt must be finite and > 0 (got " + std::to_string(dt) + ")");
  }
  requireOptions(options);

  AdvectionResult result;
  result.timeReached = t;
  const double end = t + dt;
  CurvedMesh candidate;
  CurvedMesh best;
  // The mesh at result.timeReached: `from` until a sub-step is accepted, then `to`.
  const CurvedMesh* current = &from;
  auto keepCurrent = [&]()
  {
    if (current != &to)
    {
      to = *current;
    }
  };
  auto fail = [&](const MoveOutcome& outcome)
  {
    result.status = outcome.status;
    result.fieldStatus = outcome.fieldStatus;
    keepCurrent();
    return result;
  };

  while (result.timeReached < end)
  {
    if (result.subSteps >= options.maxSubSteps)
    {
      result.status = Status::error(StatusCode::BudgetExhausted,
        "advect: " + std::to_string(options.maxSubSteps) + " sub-steps reached t = " +
          std::to_string(result.timeReached) + " of " + std::to_string(end));
      keepCurrent();
      return result;
    }
    const double remaining = end - result.timeReached;
    ++result.attempts;
    // Straight into `to` while it is not the mesh moved from: a caller's `to` that holds
    // an earlier step's storage is then overwritten in place (copying the mesh into fresh
    // memory would fault in new pages for the whole mesh every step).
    CurvedMesh& target = current != &to ? to : candidate;
    MoveOutcome outcome =
      moveMesh(*current, field, result.timeReached, remaining, options, cache, target);
    if (!outcome.status.isOk())
    {
      return fail(outcome);
    }
    if (outcome.valid)
    {
      if (&target != &to)
      {
        std::swap(to, candidate);
      }
      current = &to;
      result.maxRefitResidual = std::max(result.maxRefitResidual, outcome.refitResidual);
      mergePieceResiduals(result.pieceResiduals, outcome.pieceResiduals);
      result.smallestFraction = std::min(result.smallestFraction, remaining / dt);
      result.timeReached = end;
      ++result.subSteps;
      break;
    }

    // Largest valid fraction of the remaining interval, by bisection.
    double lo = 0.0;
    double hi = 1.0;
    MoveOutcome bestOutcome;
    for (int k = 0; k < options.maxBisections; ++k)
    {
      const double mid = 0.5 * (lo + hi);
      ++result.attempts;
      outcome = moveMesh(
        *current, field, result.timeReached, mid * remaining, options, cache, candidate);
      if (!outcome.status.isOk())
      {
        return fail(outcome);
      }
      if (outcome.valid)
      {
        lo = mid;
        std::swap(best, candidate);
        bestOutcome = std::move(outcome);
      }
      else
      {
        hi = mid;
      }
    }
    // The largest valid fraction leaves some element at the brink of inversion (the long
    // trial step's own error put it there); backing off leaves room for the next sub-step.
    if (lo > 0.0 && options.subStepBackoff < 1.0)
    {
      ++result.attempts;
      outcome = moveMesh(*current, field, result.timeReached,
        options.subStepBackoff * lo * remaining, options, cache, candidate);
      if (!outcome.status.isOk())
      {
        return fail(outcome);
      }
      if (outcome.valid)
      {
        lo *= options.subStepBackoff;
        std::swap(best, candidate);
        bestOutcome = std::move(outcome);
      }
    }
    const double step = lo * remaining;
    if (lo == 0.0 || step < options.minFraction * dt)
    {
      result.status = Status::error(StatusCode::Degenerate,
        "advect: no valid sub-step of at least " + std::to_string(options.minFraction) +
          " dt from t = " + std::to_string(result.timeReached) +
          " (an element would be inverted); the last valid mesh is kept");
      keepCurrent();
      return result;
    }
    std::swap(to, best);
    current = &to;
    result.maxRefitResidual = std::max(result.maxRefitResidual, bestOutcome.refitResidual);
    mergePieceResiduals(result.pieceResiduals, bestOutcome.pieceResiduals);
    result.smallestFraction = std::min(result.smallestFraction, step / dt);
    result.timeReached += step;
    ++result.subSteps;
    if (options.betweenSubSteps)
    {
      options.betweenSubSteps(to, result.timeReached);
    }
  }
  keepCurrent(); // t + dt rounding to t leaves no step to take
  return result;
}

} // namespace bezmesh
