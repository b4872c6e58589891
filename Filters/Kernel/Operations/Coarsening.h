// Mesh coarsening (paper 5.2.5): function-based coarsening after Miller, Talmor and Teng
// ("Optimal coarsening of unstructured meshes", J. Algorithms 31, 1999).
//
// 1. Boundary vertices are all kept. The paper keeps the de Boor points that Douglas-Peucker
//    selects on each boundary control polygon and lets the others go, but deleting a
//    boundary vertex is knot removal (the curve changes), which deleteVertex does not
//    support; so the boundary curves come out identical.
// 2. A spacing function f gives the wanted distance between vertices. Default (the paper's
//    "geometric spacing function that increases the distance to the nearest neighbour"):
//      f(p) = max(mean length of the logical edges at p,
//                 g * distance from p to the nearest boundary vertex),
//    g = options.grading (default 0.5): the mesh's own spacing near the boundary, growing
//    inside with slope g (a g-Lipschitz estimate of the local feature size). Every vertex
//    gets a ball of radius beta f(p) / 2 (beta = options.spacingScale, default 1).
//    Figures (unit circle, 16 de Boor points, maxSize 0.05: 3088 interior vertices, min
//    logical angle 0.514 rad): g = 1: 115 interior left, min angle 0.175; g = 0.5: 269,
//    0.274; g = 0.3: 441, 0.272; g = 0: 1062, 0.272. Deletion does not refine, so the angle
//    bound is the refinement's job afterwards.
// 3. A maximal subset of vertices whose balls do not meet (open balls: touching is allowed)
//    is selected greedily: boundary vertices first, then interior vertices by increasing
//    f (ties by id), so that the small spacing near the boundary survives.
// 4. The other interior vertices are deleted one by one with deleteVertex (ascending id);
//    those it refuses stay and are counted.
#ifndef bezmesh_Coarsening_h
#define bezmesh_Coarsening_h

#include "Mesh/CurvedMesh.h"
#include "Operations/VertexDeletion.h"
#include "Status.h"

#include <functional>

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
  // Most deletions attempted (refused ones included). Must be >= 0.
  int maxDeletions = 1000000;
  VertexDeletionOptions deletion;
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
};

// The default spacing f at vertex v (see above).
double defaultSpacing(const CurvedMesh& mesh, VertexId v, double grading = 0.5);

// Throws InputError for bad options (spacingScale <= 0 or not finite, grading < 0 or not
// finite, maxDeletions < 0,
// a spacing function value that is not finite and > 0).
CoarseningResult coarsen(CurvedMesh& mesh, const CoarseningOptions& options = CoarseningOptions());

} // namespace bezmesh

#endif
