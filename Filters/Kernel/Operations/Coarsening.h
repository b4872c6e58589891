// SPDX-License-Identifier: BSD-3-Clause
// Mesh coarsening (paper 5.2.5): function-based coarsening after Miller, Talmor and Teng
// ("Optimal coarsening of unstructured meshes", J. Algorithms 31, 1999).
//
// 1. Boundary vertices (paper: "We run the Douglas-Peucker algorithm on the control polygon
//    of our B-spline boundaries to determine a subset of the control points to be kept").
//    Douglas-Peucker runs on the de Boor polygon of every boundary curve with tolerance
//    options.boundaryTolerance times the diagonal of that polygon's bounding box. The
//    vertex at knot u_i is the knot point on the de Boor leg (d_{i-1}, d_i) (closed
//    numbering), and removing that knot replaces d_{i-1} and d_i by one new point; so the
//    rule is: a boundary vertex is a removal candidate only when BOTH de Boor points of its
//    leg were dropped by Douglas-Peucker. Every kept de Boor point keeps the two knots of
//    its piece, hence survives (as the middle point of a piece). Corners, ends of open
//    curves and boundary vertices not tagged on a curve are always kept.
//    boundaryTolerance = 0 keeps every boundary vertex (the curves come out bit-identical).
//    Figures (default options, unit circle, 16 de Boor points, maxSize 0.05): 178 -> 128
//    boundary vertices (50 candidates, all removed), largest removal deviation 1.8e-5
//    (relative), final curve within 1.9e-6 of the old one, area change -4.0e-7.
//    Candidates are removed by removeBoundaryVertex (knot removal with a least-squares
//    refit, Operations/BoundaryDeletion.h), which refuses deviations above
//    options.boundaryDeletion.maxDeviation.
// 2. A spacing function f gives the wanted distance between vertices. Default (the paper's
//    "geometric spacing function that increases the distance to the nearest neighbour"):
//      f(p) = max(mean length of the logical edges at p,
//                 g * distance from p to the nearest boundary vertex),
//    g = options.grading (default 0.5): the mesh's own spacing near the boundary, growing
//    inside with slope g (a g-Lipschitz estimate of the local feature size). Every vertex
//    gets a ball of radius beta f(p) / 2 (beta = options.spacingScale, default 1).
//    Figures (boundaryTolerance = 0, unit circle, 16 de Boor points, maxSize 0.05: 3088
//    interior vertices, min logical angle 0.514 rad): g = 1: 115 interior left, min angle 0.175; g = 0.5: 269,
//    0.274; g = 0.3: 441, 0.272; g = 0: 1062, 0.272. Deletion does not refine, so the angle
//    bound is the refinement's job afterwards.
// 3. A maximal subset of vertices whose balls do not meet (open balls: touching is allowed)
//    is selected greedily: the boundary vertices Douglas-Peucker keeps first, then the
//    boundary candidates, then interior vertices, each group by increasing f (ties by id),
//    so that the small spacing near the boundary survives.
// 4. The vertices not selected are removed one by one (boundary ones first, then interior,
//    each by ascending id) with removeVertex (interior: deleteVertex; boundary:
//    removeBoundaryVertex), or with options.remove when set; refused ones stay, counted.
//    With deletion.minAngle and boundaryDeletion.minAngle set, a deletion that would leave
//    an angle below the bound that no flip can repair is refused (skipped), so that the
//    refinement after the coarsening does not have to put a vertex back.
#ifndef bezmesh_Coarsening_h
#define bezmesh_Coarsening_h

#include "Mesh/CurvedMesh.h"
#include "Operations/BoundaryDeletion.h"
#include "Operations/VertexDeletion.h"
#include "Status.h"

#include <functional>
#include <vector>

namespace bezmesh
{

struct CoarseningOptions
{
  // beta: the balls have radius beta f(p) / 2. Must be finite and > 0.
  double spacingScale = 1.0;
  // g in the default spacing f(p) = max(mean edge length at p, g * distance to the nearest
  // boundary vertex). Must be finite and >= 0 (0: the mesh's own spacing everywhere).
  double grading = 0.5;
  // Optional spacing function replacing the default f; must return finite values > 0.
  std::function<double(const Point2&)> spacing;
  // When > 0, f (default or given) is at most this. A mesh refined to a size bound h
  // coarsened with maxSpacing h / 2 loses only vertices nearer than h / 2 to a kept one,
  // so that refinement does not put them back (coarsenMesh sets it so). Finite and >= 0.
  double maxSpacing = 0.0;
  // Most deletions attempted (refused ones included). Must be >= 0.
  int maxDeletions = 1000000;
  VertexDeletionOptions deletion;
  // Douglas-Peucker tolerance on the boundary de Boor polygons, relative to each polygon's
  // bounding-box diagonal. Must be finite and >= 0; 0 keeps every boundary vertex. 1e-3:
  // a dropped de Boor point lies within 2.8e-3 of the kept polygon on the unit circle,
  // the size of maxDeviation's bound; on a 178-piece circle 50 knots go (see above).
  double boundaryTolerance = 1e-3;
  // When set, decides which boundary vertices are removal candidates instead of
  // Douglas-Peucker (boundaryTolerance is then unused); called for vertices tagged on a
  // curve that are not corners.
  std::function<bool(const CurvedMesh&, VertexId)> boundaryCandidate;
  BoundaryDeletionOptions boundaryDeletion;
  // When set, called instead of removeVertex for every vertex selected for removal; returns
  // true when it removed the vertex (the maintenance uses it to carry point fields).
  std::function<bool(CurvedMesh&, VertexId)> remove;
};

struct CoarseningResult
{
  Status status; // Ok, or BudgetExhausted when maxDeletions stopped it
  int verticesBefore = 0;
  int verticesAfter = 0;
  int boundaryVertices = 0;
  int selected = 0; // vertices kept by the ball selection (boundary ones included)
  int removed = 0;
  int refused = 0;  // selected for removal, refused by deleteVertex
  // Of refused: refused for the angle bound (deletion.minAngle, boundaryDeletion.minAngle).
  int angleRefused = 0;
  // Of removed / refused: boundary vertices (knot removals).
  int boundaryRemoved = 0;
  int boundaryRefused = 0;
  int boundaryCandidates = 0;   // boundary vertices Douglas-Peucker lets go
  double maxDeviation = 0.0;    // largest relativeDeviation of the built-in knot removals
};

// The built-in removal: deleteVertex for an interior vertex, removeBoundaryVertex for a
// vertex tagged on a boundary curve (refused with BoundaryVertex for an untagged boundary
// vertex), with the options' deletion settings.
VertexDeletionResult removeVertex(CurvedMesh& mesh, VertexId v, const CoarseningOptions& options);

// Boundary vertices that are removal candidates under the Douglas-Peucker rule above
// (ascending id). Throws InputError for a negative or non-finite tolerance.
std::vector<VertexId> boundaryCandidates(const CurvedMesh& mesh, double tolerance);

// The default spacing f at vertex v (see above).
double defaultSpacing(const CurvedMesh& mesh, VertexId v, double grading = 0.5);

// Throws InputError for bad options (spacingScale <= 0 or not finite, grading < 0 or not
// finite, maxSpacing < 0 or not finite, maxDeletions < 0, boundaryTolerance < 0 or not finite,
// a spacing function value that is not finite and > 0).
CoarseningResult coarsen(CurvedMesh& mesh, const CoarseningOptions& options = CoarseningOptions());

} // namespace bezmesh

#endif
