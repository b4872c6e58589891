// SPDX-License-Identifier: BSD-3-Clause
// CountedHeap: a program's global operator new and delete, counting the heap bytes live
// and their peak (malloc_usable_size: what the allocator really holds for each block).
// Linking CountedHeap.cxx into a program counts its allocations: BenchmarkStep's figures
// of memory per triangle, TestSimulationMemory's tests of what a simulation holds.
#ifndef bezmesh_CountedHeap_h
#define bezmesh_CountedHeap_h

namespace bezmesh
{
namespace heap
{
long long liveBytes();
// The most bytes live at once since the last resetPeak (or the start).
long long peakBytes();
// The peak starts again from the bytes live now.
void resetPeak();
// While off, allocations and releases are not counted (two threads updating one counter
// slow each other): a block allocated before and released meanwhile stays counted.
void setCounting(bool on);
} // namespace heap
} // namespace bezmesh

#endif
