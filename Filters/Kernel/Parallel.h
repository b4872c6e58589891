// SPDX-License-Identifier: BSD-3-Clause
// ParallelFor: how the kernel runs independent pieces of work at once, given by its caller
// (the VTK filters pass vtkSMPTools::For, the kernel's own callers threadedFor).
#ifndef bezmesh_Parallel_h
#define bezmesh_Parallel_h

#include <functional>

namespace bezmesh
{

// Runs body(i) for every i in [0, count), in any order, perhaps several at once on other
// threads, and returns when all are done. Empty: the caller runs the loop itself.
using ParallelFor = std::function<void(int count, const std::function<void(int)>& body)>;

// body(i) for i in [0, count) on parallelFor, or in order on this thread when it is empty.
inline void forEachIndex(
  const ParallelFor& parallelFor, int count, const std::function<void(int)>& body)
{
  if (parallelFor)
  {
    parallelFor(count, body);
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    body(i);
  }
}

} // namespace bezmesh

#endif
