// SPDX-License-Identifier: BSD-3-Clause
// Storage for the mesh's record arrays that asks Linux for transparent huge pages.
//
// At 1e6 triangles each record array of a mesh is tens of MB, and a step copies the mesh
// (the working copy, the advected candidate, the canonical renumbering). Through 4 KiB
// pages every copy faults each 4 KiB and then misses the TLB at nearly every record, a
// large share of a step at that size. Huge pages (2 MiB), which
// the kernel grants to memory that asks for them (Debian's transparent_hugepage default
// is "madvise"), cut both. Elsewhere, or for small arrays, this is std::allocator.
#ifndef bezmesh_LargePages_h
#define bezmesh_LargePages_h

#include <cstddef>
#include <memory>
#include <vector>

namespace bezmesh
{

// Asks for huge pages over the whole 2 MiB pages inside [p, p + bytes), for a block of
// at least 4 MiB; nothing elsewhere (and the kernel may still say no: it is advice).
void adviseHugePages(void* p, std::size_t bytes);

// std::allocator, with adviseHugePages on every block it hands out.
template <typename T>
struct LargePageAllocator
{
  using value_type = T;

  LargePageAllocator() = default;
  template <typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    T* p = std::allocator<T>().allocate(n);
    adviseHugePages(p, n * sizeof(T));
    return p;
  }
  void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>().deallocate(p, n); }

  template <typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

// A record array of a mesh.
template <typename T>
using RecordVector = std::vector<T, LargePageAllocator<T>>;

} // namespace bezmesh

#endif
