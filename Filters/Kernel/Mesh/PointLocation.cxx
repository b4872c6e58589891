// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/PointLocation.h"

#include "Geometry/BezierCurve.h"
#include "Geometry/Constants.h"
#include "Predicates/CurveSide.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/PointInCurvedTriangle.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace bezmesh
{

namespace
{

void requireLocationInput(
  const CurvedMesh& mesh, const Point2& p, const LocationOptions& options, const char* where)
{
  if (!isFinite(p))
  {
    throw InputError(std::string(where) + ": NaN or infinite point");
  }
  if (mesh.triangleCount() == 0)
  {
    throw InputError(std::string(where) + ": the mesh has no triangle");
  }
  if (options.maxSteps < 0 || !std::isfinite(options.eps) || options.eps < 0.0)
  {
    throw InputError(
      std::string(where) + ": maxSteps must be >= 0 and eps finite and >= 0");
  }
}

TriangleId startTriangle(const CurvedMesh& mesh, TriangleId hint)
{
  if (mesh.isTriangleAlive(hint))
  {
    return hint;
  }
  for (TriangleId t = 0; t < mesh.triangleIdEnd(); ++t)
  {
    if (mesh.isTriangleAlive(t))
    {
      return t;
    }
  }
  return NoId;
}

// Largest coordinate magnitude of the mesh's points (vertices and control points).
double meshExtent(const CurvedMesh& mesh)
{
  double extent = 0.0;
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    if (mesh.isVertexAlive(v))
    {
      extent = std::max(extent, mesh.position(v).cwiseAbs().maxCoeff());
    }
  }
  for (EdgeId e = 0; e < mesh.edgeIdEnd(); ++e)
  {
    if (mesh.isEdgeAlive(e))
    {
      extent = std::max(extent, mesh.controlPoint(e).cwiseAbs().maxCoeff());
    }
  }
  return extent;
}

// eps raised above every edge's resolution (pointInCurvedTriangle's precondition).
double usableEps(const QuadraticTriangle& q, double eps)
{
  constexpr int from[3] = { 0, 1, 2 };
  constexpr int to[3] = { 1, 2, 0 };
  for (int i = 0; i < 3; ++i)
  {
    const BezierCurve edge(PointList{ q[from[i]], q[3 + i], q[to[i]] });
    eps = std::max(eps, 2.0 * curveSideResolution(edge));
  }
  return eps;
}

struct Candidate
{
  TriangleId triangle = NoId;
  bool onBoundary = false;
};

// Tests the candidates; an Inside answer wins over an OnBoundary one.
Candidate firstContaining(const CurvedMesh& mesh, const std::vector<TriangleId>& candidates,
  const Point2& p, double eps)
{
  Candidate boundary;
  for (const TriangleId t : candidates)
  {
    const QuadraticTriangle q = mesh.bezierTriangle(t);
    const PointInTriangleResult membership = pointInCurvedTriangle(q, p, usableEps(q, eps));
    if (membership.membership == TriangleMembership::Inside)
    {
      return Candidate{ t, false };
    }
    if (membership.membership == TriangleMembership::OnBoundary && boundary.triangle == NoId)
    {
      boundary = Candidate{ t, true };
    }
  }
  return boundary;
}

// t and the triangles around its corners, t first, without repeats.
std::vector<TriangleId> neighbourhood(const CurvedMesh& mesh, TriangleId t)
{
  std::vector<TriangleId> result{ t };
  for (const VertexId v : mesh.triangle(t).v)
  {
    for (const TriangleId around : mesh.trianglesAround(v))
    {
      if (std::find(result.begin(), result.end(), around) == result.end())
      {
        result.push_back(around);
      }
    }
  }
  return result;
}

} // namespace

WalkResult walkLogical(
  const CurvedMesh& mesh, const Point2& p, TriangleId hint, const LocationOptions& options)
{
  requireLocationInput(mesh, p, options, "walkLogical");
  const int maxSteps = options.maxSteps > 0 ? options.maxSteps : 4 * mesh.triangleCount() + 16;
  std::mt19937 random(options.seed);
  std::uniform_int_distribution<int> firstEdge(0, 2);
  WalkResult result;
  TriangleId t = startTriangle(mesh, hint);
  TriangleId previous = NoId;
  while (true)
  {
    const MeshTriangle& tri = mesh.triangle(t);
    const int start = firstEdge(random);
    // A separating edge to cross; an interior one is preferred over the domain's boundary,
    // so a walk in a non-convex domain goes around rather than stopping early.
    int cross = -1;
    for (int i = 0; i < 3 && (cross < 0 || tri.n[cross] == NoId); ++i)
    {
      const int slot = (start + i) % 3;
      // The edge we came through has p on this side already (remembering walk).
      if (tri.n[slot] != NoId && tri.n[slot] == previous)
      {
        continue;
      }
      // Zero (p on the edge's line) is no reason to cross: p is then in the closed triangle
      // as far as this edge is concerned.
      if (orient2d(mesh.position(tri.v[slot]), mesh.position(tri.v[nextSlot(slot)]), p) ==
        Sign::Negative)
      {
        if (cross < 0 || tri.n[slot] != NoId)
        {
          cross = slot;
        }
      }
    }
    if (cross < 0)
    {
      result.status = LocationStatus::Found;
      result.triangle = t;
      return result;
    }
    if (tri.n[cross] == NoId)
    {
      result.status = LocationStatus::Outside;
      result.triangle = t;
      return result;
    }
    if (result.steps >= maxSteps)
    {
      result.status = LocationStatus::Failed;
      result.triangle = t;
      return result;
    }
    previous = t;
    t = tri.n[cross];
    ++result.steps;
  }
}

double defaultLocationEps(const CurvedMesh& mesh)
{
  return 1e-12 * std::max(meshExtent(mesh), 1.0);
}

LocationResult locate(
  const CurvedMesh& mesh, const Point2& p, TriangleId hint, const LocationOptions& options)
{
  requireLocationInput(mesh, p, options, "locate");
  const double eps = options.eps > 0.0 ? options.eps : defaultLocationEps(mesh);
  const WalkResult walk = walkLogical(mesh, p, hint, options);
  LocationResult result;
  result.steps = walk.steps;
  Candidate found = firstContaining(mesh, neighbourhood(mesh, walk.triangle), p, eps);
  if (found.triangle == NoId && options.bruteForceFallback)
  {
    result.usedBruteForce = true;
    found = firstContaining(mesh, mesh.triangleIds(), p, eps);
  }
  if (found.triangle == NoId)
  {
    result.status = LocationStatus::Outside;
    return result;
  }
  result.triangle = found.triangle;
  result.onBoundary = found.onBoundary;
  const InversionResult inversion = invert(toBezierTriangle(mesh.bezierTriangle(found.triangle)), p);
  result.coords = inversion.coords;
  result.inversion = inversion.status;
  result.status = inversion.status.isOk() ? LocationStatus::Found : LocationStatus::Failed;
  return result;
}

} // namespace bezmesh
