// SPDX-License-Identifier: BSD-3-Clause
// Deletion of a boundary vertex by knot removal (paper 5.2.5: coarsening removes boundary
// vertices that Douglas-Peucker does not keep).
//
// v is the knot point q_i = C(u_i) of a boundary B-spline (closed, or open with v strictly
// inside it: not a corner, not an end). Removing the knot u_i merges the pieces (a, v) and
// (v, b) into one piece (a, b). For a quadratic spline the two middle de Boor points of
// those pieces (d_{i-1}, d_i in the closed numbering) are replaced by ONE new point d*;
// every other de Boor point stays fixed, bit for bit, in particular the two neighbours
// d_{i-2} and d_{i+1} that also shape the merged piece's neighbours. So the curve changes
// only on the support of d*, the four old pieces [u_{i-2}, u_{i+2}] (three new pieces:
// (a', a), (a, b), (b, b') where a' and b' keep their places). d* is the least-squares
// fit of the new curve to samples of the OLD curve at the same parameters over that span
// (16 per old piece, ends included), a 1 x 1 normal equation per coordinate. When the old
// curve lies in the smaller space (the knot came from knot insertion, e.g. splitEdge), the
// fit reproduces it exactly up to rounding.
//
// The vertices a and b move to the new curve's knot points (C1 on their new legs); the
// ends of an open curve stay (they are de Boor points). Then v's star, a fan of triangles
// (v, w_j, w_{j+1}) from the boundary edge (v, b = w_0) to (a = w_k, v), is replaced by an
// ear-clipped triangulation of the polygon (w_0, ..., w_k) (Delaunay ears first, straight
// diagonals), the new boundary edge (a, b) carrying d* and the curve's tag; the pieces of
// the curve are renumbered (for the seam vertex of a closed curve, b becomes the seam).
// Certified Lawson flips seeded by the edges around a and b and in the hole follow.
//
// Refused, the mesh left exactly as it was (rolled back from a checkpoint of the records
// the removal changes, as deleteVertex does), when:
// - v is a corner or an end of an open curve, or on a teardrop (an open curve ending where
//   it starts);
// - the curve would have fewer than 3 pieces (closed) or 3 de Boor points (open), or a and
//   b are already joined by an edge outside the star;
// - the deviation, max |C_old(t) - C_new(t)| over the samples (an upper bound of the
//   Hausdorff distance between the two curves up to sampling), exceeds maxDeviation times
//   the diagonal of the bounding box of the old curve's de Boor points;
// - a triangle created or changed (the new ones and every triangle around a and b) is not
//   certified Valid (certifyValidity with the mesh's options) or its logical triangle is
//   not counter-clockwise;
// - with options.minAngle > 0, a triangle created or changed has a logical angle below
//   min(minAngle, the smallest logical angle of the triangles around v, a and b before),
//   tested before the Lawson flips (a removal is then skipped rather than left to the
//   flips and the refinement after it);
// - the new curve meets itself or another boundary curve (exact-predicate subdivision
//   search). Together with certified elements this makes the new mesh an embedding: with
//   a positive Jacobian everywhere and simple, disjoint boundary curves, the number of
//   preimages of a point equals the boundary's winding number, 0 or 1. Only the three
//   pieces around d* change, so the search is over the pairs with one of them, and over
//   the curves whose box meets the box of d*'s neighbourhood (the curves must not have
//   met before, which the simulation checks after every step).
#ifndef bezmesh_BoundaryDeletion_h
#define bezmesh_BoundaryDeletion_h

#include "Mesh/CurvedMesh.h"
#include "Operations/VertexDeletion.h"
#include "Status.h"

#include <Eigen/Geometry>

#include <vector>

namespace bezmesh
{

// Why a boundary deletion was refused (finer than VertexDeletionResult::refusal).
enum class BoundaryRefusal
{
  None,
  Corner,         // a corner, an end of an open curve, or a teardrop curve
  TooFewPieces,   // the curve would drop below 3 pieces / de Boor points
  Deviation,      // the new curve is farther than maxDeviation from the old one
  Blocked,        // the star could not be re-triangulated, or (a, b) is already an edge
  InvalidElement, // a created or changed triangle is not certified valid
  Crossing,       // the new curve meets itself or another boundary curve
  AngleBound      // a created or changed triangle would have an angle below the bound
};
const char* boundaryRefusalName(BoundaryRefusal refusal);

struct BoundaryDeletionOptions
{
  // Largest deviation allowed, relative to the diagonal of the bounding box of the curve's
  // de Boor points. Must be finite and >= 0. 1e-3: a thousandth of the curve's size (on
  // the unit circle 2.8e-3), far above the error of merging two pieces of a resolved
  // curve, far below a visible change of the shape.
  double maxDeviation = 1e-3;
  // Lawson flips after the deletion (the mesh stays logically Delaunay), with this policy;
  // off for a caller that flips itself (one that carries point fields through the flips).
  bool restoreDelaunay = true;
  FlipPolicy policy = FlipPolicy::Straighten;
  // Radians: refuse a removal that leaves an angle below min(minAngle, the smallest angle
  // around v, a and b before) (see above). 0: no angle test. Finite, in [0, pi / 3].
  double minAngle = 0.0;
};

struct BoundaryDeletionResult : VertexDeletionResult
{
  // refusal (base) is BoundaryVertex for Corner and TooFewPieces, Blocked for Deviation
  // and Blocked, InvalidElement for InvalidElement and Crossing, AngleBound for AngleBound.
  BoundaryRefusal boundaryRefusal = BoundaryRefusal::None;
  int loop = -1;
  int curve = -1;
  double deviation = 0.0;         // max |C_old(t) - C_new(t)| on the samples (absolute)
  double relativeDeviation = 0.0; // deviation / the curve's de Boor bounding-box diagonal
  Point2 deBoorPoint = Point2::Zero(); // the fitted d*
  VertexId a = NoId;              // the vertices joined by the new boundary edge
  VertexId b = NoId;
};

// The boundary curves of a mesh, each with the box of its de Boor points and one of its
// vertices, for the crossing test of removeBoundaryVertex. Built in one pass over the
// edges; the removals it is given keep it up to date, so that removing many boundary
// vertices (coarsening) does not scan the whole mesh for each. It stays right while the
// boundary changes only by those removals (interior deletions and flips do not change it).
struct BoundaryCurveIndex
{
  struct Curve
  {
    int loop = -1;
    int curve = -1;
    VertexId vertex = NoId; // a vertex with an edge on the curve
    Eigen::AlignedBox2d box;
  };
  explicit BoundaryCurveIndex(const CurvedMesh& mesh);
  std::vector<Curve> curves;
};

// Throws InputError for a dead or out-of-range id, a vertex that is not tagged on a
// boundary curve, or a bad maxDeviation or minAngle. Without an index, one is built for the call.
BoundaryDeletionResult removeBoundaryVertex(CurvedMesh& mesh, VertexId v,
  const BoundaryDeletionOptions& options = BoundaryDeletionOptions());
BoundaryDeletionResult removeBoundaryVertex(CurvedMesh& mesh, VertexId v,
  const BoundaryDeletionOptions& options, BoundaryCurveIndex& curves);

} // namespace bezmesh

#endif
