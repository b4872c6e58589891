// SPDX-License-Identifier: BSD-3-Clause
// Point location in a CurvedMesh (paper section 5.1.1).
//
// A remembering stochastic walk (Devillers, Pion, Teillaud, "Walking in a triangulation",
// 2002) on the logical mesh with exact orient2d: from the current triangle, cross an edge
// whose line separates it from p, trying the edges in a random rotation and never going
// straight back; the randomness avoids the cycles a deterministic visibility walk can fall
// into on non-Delaunay meshes. Points on edges and vertices are handled by the exact
// signs (a zero sign is not a reason to cross). The walk ends in the logical triangle
// containing p, or at a domain boundary edge that separates p (p is then outside the
// logical domain, but may still lie in a bulging boundary edge's carrier region).
//
// Curved correction: near curved edges a point in a logical triangle may belong to a
// neighbour (the shared edge bulges into the triangle), and a point outside every logical
// triangle may lie in a curved one. The candidate logical triangle and its neighbours
// (the vertex stars of its corners) are tested with pointInCurvedTriangle, whose answers
// are exact up to eps near the curves. When no candidate contains p, every triangle is
// tested (a brute-force fallback, reported in the result); Outside is returned only after
// that fallback found none.
#ifndef bezmesh_PointLocation_h
#define bezmesh_PointLocation_h

#include "Geometry/BezierTriangle.h"
#include "Geometry/Point.h"
#include "Mesh/CurvedMesh.h"
#include "Status.h"

#include <cstdint>

namespace bezmesh
{

enum class LocationStatus
{
  Found,   // p is in triangle (inside, or on its boundary within eps)
  Outside, // p is in no triangle of the mesh
  Failed   // the inversion B(xi) = p did not converge in the triangle found
};

struct LocationResult
{
  LocationStatus status = LocationStatus::Failed;
  TriangleId triangle = NoId;
  Barycentric coords;          // B(coords) = p in triangle, from invert
  bool onBoundary = false;     // within eps of the curved triangle's boundary
  bool usedBruteForce = false; // the walk did not end in the answer's neighbourhood
  int steps = 0;               // triangles the walk crossed
  Status inversion;            // status of invert (Ok when Found)
};

struct LocationOptions
{
  // Most walk steps before the brute-force fallback; 0 means 4 * triangleCount() + 16.
  int maxSteps = 0;
  // Distance under which a point counts as on a curved boundary; 0 means 1e-12 times the
  // mesh's extent (raised where needed above each edge's curveSideResolution).
  double eps = 0.0;
  // Seed of the walk's random choices (the walk is deterministic for a given seed).
  std::uint32_t seed = 12345u;
  bool bruteForceFallback = true;
};

// The eps locate uses when LocationOptions::eps is 0: 1e-12 times the mesh's extent (the
// largest |coordinate| of a vertex or control point), at least 1e-12. It takes a pass over
// the mesh, so a caller that locates many points computes it once and passes it.
double defaultLocationEps(const CurvedMesh& mesh);

// Finds the curved triangle of mesh containing p, starting the walk at hint (any alive
// triangle when hint is NoId or dead). Throws InputError if p is not finite, the mesh is
// empty, or the options are malformed (negative maxSteps, non-finite or negative eps).
LocationResult locate(const CurvedMesh& mesh, const Point2& p, TriangleId hint = NoId,
  const LocationOptions& options = LocationOptions());

// The walk alone, on the logical mesh: the logical triangle containing p (inside or on its
// boundary), or Outside with the last triangle visited when one of its domain boundary
// edges separates it from p (p is then outside a convex domain; in a non-convex one, or one
// with holes, p may lie elsewhere in it: locate falls back to testing every triangle). Exposed for tests and for callers that need only the straight mesh (e.g. the
// Delaunay insertion of a triangulator before any edge is curved).
struct WalkResult
{
  LocationStatus status = LocationStatus::Failed; // Failed: the step budget ran out
  TriangleId triangle = NoId;
  int steps = 0;
};
WalkResult walkLogical(const CurvedMesh& mesh, const Point2& p, TriangleId hint = NoId,
  const LocationOptions& options = LocationOptions());

} // namespace bezmesh

#endif
