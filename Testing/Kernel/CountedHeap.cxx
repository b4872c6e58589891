// SPDX-License-Identifier: BSD-3-Clause
#include "CountedHeap.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
std::atomic<long long> live{ 0 };
std::atomic<long long> peak{ 0 };
std::atomic<bool> counting{ true };

void* countedAllocation(std::size_t size)
{
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p)
  {
    throw std::bad_alloc();
  }
  if (!counting.load(std::memory_order_relaxed))
  {
    return p;
  }
  const long long now = live += static_cast<long long>(malloc_usable_size(p));
  long long most = peak.load();
  while (now > most && !peak.compare_exchange_weak(most, now))
  {
  }
  return p;
}

void countedRelease(void* p) noexcept
{
  if (p && counting.load(std::memory_order_relaxed))
  {
    live -= static_cast<long long>(malloc_usable_size(p));
  }
  std::free(p);
}
} // namespace

namespace bezmesh
{
namespace heap
{
long long liveBytes()
{
  return live.load();
}

long long peakBytes()
{
  return peak.load();
}

void resetPeak()
{
  peak = live.load();
}

void setCounting(bool on)
{
  counting = on;
}
} // namespace heap
} // namespace bezmesh

// Every form that allocates with malloc: the nothrow ones too (std::stable_sort's buffer
// is one), or a sanitizer's own would allocate blocks that countedRelease frees.
void* operator new(std::size_t size)
{
  return countedAllocation(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  try
  {
    return countedAllocation(size);
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
  return operator new(size, std::nothrow);
}
void* operator new[](std::size_t size)
{
  return countedAllocation(size);
}
void operator delete(void* p) noexcept
{
  countedRelease(p);
}
void operator delete[](void* p) noexcept
{
  countedRelease(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  countedRelease(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  countedRelease(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept
{
  countedRelease(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  countedRelease(p);
}
