// SPDX-License-Identifier: BSD-3-Clause
// LargePageAllocator: a record array of a few MB is advised huge pages (the kernel marks
// its memory "hg" in /proc/self/smaps), and behaves as an std::vector otherwise.
#include "Mesh/LargePages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace bezmesh
{
namespace
{
// The VmFlags line of the mapping that holds `address`, from /proc/self/smaps.
std::string vmFlagsAt(const void* address)
{
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line))
  {
    std::uintptr_t begin = 0;
    std::uintptr_t end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-' && line.find(':') > line.find(' '))
    {
      inside = begin <= a && a < end;
    }
    else if (inside && line.rfind("VmFlags:", 0) == 0)
    {
      return line;
    }
  }
  return std::string();
}

TEST(LargePages, ALargeRecordArrayIsAdvisedHugePages)
{
  RecordVector<std::uint64_t> records(std::size_t(3) << 20, 7); // 24 MiB
  // The middle of the array lies in one of its whole 2 MiB pages.
  const std::string flags = vmFlagsAt(records.data() + records.size() / 2);
  ASSERT_FALSE(flags.empty()) << "no mapping found in /proc/self/smaps";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
}

TEST(LargePages, RecordVectorsCopyAndSwapAsVectors)
{
  RecordVector<int> small{ 1, 2, 3 };
  RecordVector<int> large(std::size_t(2) << 20, 5);
  RecordVector<int> copy = large;
  EXPECT_EQ(copy, large);
  std::swap(copy, small);
  EXPECT_EQ(copy.size(), 3u);
  EXPECT_EQ(small.size(), large.size());
  copy = large; // into storage too small: reallocated
  EXPECT_EQ(copy.back(), 5);
  EXPECT_TRUE(LargePageAllocator<int>() == LargePageAllocator<double>());
}
} // namespace
} // namespace bezmesh
