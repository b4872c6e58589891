// SPDX-License-Identifier: BSD-3-Clause
// The Delaunay refinement loop (Ruppert, with curved boundary pieces: paper sections 5.2.1
// and 7), the one both refinements run: the triangulator's, on its straight working
// triangulation (Operations/Refinement.h), and the maintenance's, on the curved mesh of a
// moving simulation (Operations/Maintenance.h).
//
// Boundary pieces come first: a queued piece that is encroached, turns too much or is too
// long is split. Then each queued triangle that needs refinement (skinny or too large, and
// not left alone for a reason of the caller's, such as an input angle) gets its logical
// circumcentre c, unless a boundary piece is in the way: the straight walk from the
// triangle towards c crosses a piece, or c lies in the protective lens of a piece around
// the cavity c would make. Those pieces are split instead (splitting a piece never makes a
// worse triangle than the one it serves, which is Ruppert's termination argument).
//
// What differs between the two meshes is the Refiner's, a type with:
//   using Piece                           the id of a boundary piece
//   bool keepGoing()                      false ends the loop (budgets, status); called
//                                         once per visit of a piece or a triangle
//   std::optional<Piece> nextPiece()      a queued piece, or none
//   void refinePiece(Piece)               splits the piece when it needs it
//   std::optional<TriangleId> nextTriangle()     a queued triangle, or none (the loop ends)
//   bool needsCircumcentre(TriangleId)    skinny or large, and not dealt with otherwise
//   Point2 circumcentre(TriangleId)       of its logical (straight) triangle
//   Walk walkTowards(TriangleId, Point2)  {host: the triangle holding c, blocking: the
//                                         piece the walk meets first}, NoId for none
//   std::vector<Piece> encroachedPieces(TriangleId host, Point2 c)
//   void splitInstead(TriangleId, const std::vector<Piece>&)
//   void noPlaceFor(TriangleId)           c is not finite, or the walk found nothing
//   void insertCircumcentre(TriangleId, TriangleId host, Point2 c)
#ifndef bezmesh_DelaunayRefinement_h
#define bezmesh_DelaunayRefinement_h

#include "Geometry/Point.h"
#include "Mesh/MeshIds.h"

#include <optional>
#include <vector>

namespace bezmesh
{

// What a walk towards a circumcentre found.
template <typename Piece>
struct RefinementWalk
{
  TriangleId host = NoId;
  Piece blocking = NoId;
};

template <typename Refiner>
void refineDelaunay(Refiner& refiner)
{
  using Piece = typename Refiner::Piece;
  while (refiner.keepGoing())
  {
    if (const std::optional<Piece> piece = refiner.nextPiece())
    {
      refiner.refinePiece(*piece);
      continue;
    }
    const std::optional<TriangleId> next = refiner.nextTriangle();
    if (!next)
    {
      return;
    }
    const TriangleId t = *next;
    if (!refiner.needsCircumcentre(t))
    {
      continue;
    }
    const Point2 c = refiner.circumcentre(t);
    if (!isFinite(c))
    {
      refiner.noPlaceFor(t);
      continue;
    }
    const RefinementWalk<Piece> walk = refiner.walkTowards(t, c);
    if (walk.blocking != NoId)
    {
      refiner.splitInstead(t, { walk.blocking });
      continue;
    }
    if (walk.host == NoId)
    {
      refiner.noPlaceFor(t);
      continue;
    }
    const std::vector<Piece> encroached = refiner.encroachedPieces(walk.host, c);
    if (!encroached.empty())
    {
      refiner.splitInstead(t, encroached);
      continue;
    }
    refiner.insertCircumcentre(t, walk.host, c);
  }
}

} // namespace bezmesh

#endif
