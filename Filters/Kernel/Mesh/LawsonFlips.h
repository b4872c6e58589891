// SPDX-License-Identifier: BSD-3-Clause
// Lawson's flip loop, the one every triangulation of the kernel runs (the triangulator's
// working triangulation, CurvedMesh::restoreDelaunay and the maintenance).
//
// An edge is taken from a stack (last in, first out); when it needs a flip, flip is called
// and pushes the edges the flip exposed (the outer sides of the flipped quad). The loop
// ends when the stack is empty, or when flip returns false (a budget ran out). With the
// exact incircle test it terminates: every flip of a failing edge lowers the lifted
// (paraboloid) triangulation, so no sequence of flips repeats; a refused flip changes
// nothing.
#ifndef bezmesh_LawsonFlips_h
#define bezmesh_LawsonFlips_h

#include "Mesh/CurvedMesh.h"
#include "Mesh/IdMarks.h"

#include <optional>
#include <utility>
#include <vector>

namespace bezmesh
{

// needsFlip(edge) -> bool; flip(edge, stack) -> bool (false ends the loop).
template <typename Edge, typename NeedsFlip, typename Flip>
void lawsonFlips(std::vector<Edge> stack, NeedsFlip&& needsFlip, Flip&& flip)
{
  while (!stack.empty())
  {
    const Edge e = stack.back();
    stack.pop_back();
    if (needsFlip(e) && !flip(e, stack))
    {
      return;
    }
  }
}

// The loop over a curved mesh's edges, from seeds (every edge when empty), each edge on the
// stack at most once at a time: an alive edge that fails CurvedMesh::isLocallyDelaunay is
// handed to flip(edge) -> std::optional<FlipResult> (nullopt ends the loop); after a done
// flip, the other edges of its two triangles are pushed.
template <typename Flip>
void flipToDelaunay(const CurvedMesh& mesh, std::vector<EdgeId> seeds, Flip&& flip)
{
  const bool all = seeds.empty();
  std::vector<EdgeId> stack = all ? mesh.edgeIds() : std::move(seeds);
  IdMarks queued(mesh.edgeIdEnd(), all);
  for (const EdgeId e : stack)
  {
    queued.mark(e);
  }
  lawsonFlips(
    std::move(stack),
    [&](EdgeId e)
    {
      queued.unmark(e);
      return mesh.isEdgeAlive(e) && !mesh.isLocallyDelaunay(e);
    },
    [&](EdgeId e, std::vector<EdgeId>& pending)
    {
      const std::optional<FlipResult> result = flip(e);
      if (!result)
      {
        return false;
      }
      if (result->done())
      {
        for (const TriangleId t : result->triangles)
        {
          for (const EdgeId outer : mesh.triangle(t).e)
          {
            if (outer != e && !queued.has(outer))
            {
              queued.mark(outer);
              pending.push_back(outer);
            }
          }
        }
      }
      return true;
    });
}

} // namespace bezmesh

#endif
