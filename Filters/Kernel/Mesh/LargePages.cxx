// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/LargePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bezmesh
{

void adviseHugePages(void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t HugePage = std::uintptr_t(2) << 20;
  if (bytes < 2 * HugePage)
  {
    return;
  }
  const auto start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (start + HugePage - 1) & ~(HugePage - 1);
  const std::uintptr_t last = (start + bytes) & ~(HugePage - 1);
  if (last > first)
  {
    // Advice only: a kernel without transparent huge pages refuses it, and nothing changes.
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#else
  (void)p;
  (void)bytes;
#endif
}

} // namespace bezmesh
