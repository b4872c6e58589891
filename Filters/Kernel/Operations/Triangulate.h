// SPDX-License-Identifier: BSD-3-Clause
// The curved triangulator (paper sections 5.2.1 and 7): from boundary loops of
// quadratic B-splines to a quality mesh of quadratic Bezier triangles.
//
// Steps:
// 1. Input checks (checkTriangulationInput): every loop one closed curve or a cyclic chain
//    of open curves meeting exactly at its corners; no curve meets itself or another curve
//    (exact-predicate subdivision of the Bezier pieces); no two knot points closer than
//    1e-12 of the boundary's extent; no loop of (near) zero area; settings in range (a min
//    angle above maxTerminatingMinAngle = 0.6 rad is refused: refinement would not end).
//    Any failure: InvalidInput with a message, and an empty mesh.
// 2. Delaunay triangulation of all knot points inside an enclosing triangle, by
//    incremental insertion with exact orient2d / incircle (Operations/Refinement.h).
// 3. Conforming boundary recovery: a piece whose chord is not an edge, whose protective
//    lens holds a vertex, or which turns more than maxBoundaryTurn is split at its knot
//    interval's midpoint by knot insertion (the curve does not change, the new vertex lies
//    on it), until every piece is an edge.
// 4. Regions: a flood fill across non-boundary edges from the enclosing triangle gives every
//    triangle its nesting depth and innermost loop. RegionRule::NestingParity meshes the
//    regions inside an odd number of loops (an annulus, an obstacle with a hole, and an
//    island inside that hole again); RegionRule::AllEnclosed meshes every bounded region (a
//    channel with a cell inside: the fluid and the cell). A meshed triangle's object id is
//    the index of the loop that bounds its region from outside. The rest goes, with the
//    enclosing triangle.
// 5. Ruppert refinement with lenses, corner lopping and budgets (Refinement.h). When a
//    budget ends it early, Status is BudgetExhausted and a repair pass refines for the
//    angle bound only (no size bound), on the default budgets, so that the mesh returned
//    is still certified valid.
// 6. Curving, smoothing and certification: boundary edges carry their de Boor points as
//    control points, interior edges start straight (control point at the chord midpoint).
//    Each triangle is certified (certifyValidity). For a triangle not certified Valid:
//    a. the control points of its interior edges (untagged, with a triangle on each side)
//       are smoothed one at a time (Operations/Smoothing.h, smoothEdge: untangle by
//       maximising the minimum det J coefficient and kernel area, then tau, in the kernel
//       of the star; a position is accepted only when the whole star is certified valid);
//       sweeps repeat while they move something (at most 3);
//    b. if it is still not certified, its curved boundary pieces are split and the mesh
//       refined again from step 5 (at most maxValidityRounds rounds; smoothing is redone
//       on the new mesh).
//    Interior edges are therefore curved only in the stars of triangles that were not
//    valid straight (report.smoothedEdges counts them in the returned mesh). The result
//    has every triangle certified valid, or the call fails (Degenerate) with an empty mesh.
//
// The result's mesh (CurvedMesh::fromTriangles) has boundary edges tagged with loop,
// curve, piece and knots, so mesh.boundary() rebuilds the refined input B-splines exactly.
#ifndef bezmesh_Triangulate_h
#define bezmesh_Triangulate_h

#include "Geometry/BoundaryLoop.h"
#include "Mesh/CurvedMesh.h"
#include "Operations/Refinement.h"
#include "Predicates/TriangleValidity.h"
#include "Status.h"

namespace bezmesh
{

enum class RegionRule
{
  NestingParity, // inside an odd number of loops
  AllEnclosed    // inside at least one loop
};

struct TriangulationSettings
{
  RefinementSettings refinement; // min angle, size, boundary turn, budgets
  RegionRule regionRule = RegionRule::NestingParity;
  // Rounds of "split the curved pieces of uncertified triangles, refine again".
  int maxValidityRounds = 20;
  // Budget of every validity certificate.
  SubdivisionOptions certification;
};

struct TriangulationReport
{
  int triangles = 0;
  int vertices = 0;
  int boundaryPieces = 0;
  double minAngle = 0.0;         // smallest logical angle, radians
  double minJacobianLower = 0.0; // certified lower bound of min det J over all triangles
  double maxBoundaryChord = 0.0;
  long circumcentres = 0;
  long boundarySplits = 0;       // recovery, refinement and validity rounds together
  long skippedInputAngle = 0;    // triangles below minAngle whose small angle is the input's
  int validityRounds = 0;
  int smoothedEdges = 0;         // interior edges curved by control-point smoothing (step 6)
  bool budgetHit = false;
};

struct TriangulationResult
{
  // Ok; BudgetExhausted (mesh valid, quality bound perhaps not reached everywhere);
  // InvalidInput or Degenerate (mesh empty).
  Status status;
  CurvedMesh mesh;
  TriangulationReport report;
};

// Step 1 alone: Ok, or InvalidInput with a message naming the loop / curve at fault.
Status checkTriangulationInput(const Boundary& boundary, const TriangulationSettings& settings);

// Never throws on well-formed C++ input (a Boundary's splines are valid by construction).
TriangulationResult triangulate(
  const Boundary& boundary, const TriangulationSettings& settings = TriangulationSettings());

} // namespace bezmesh

#endif
