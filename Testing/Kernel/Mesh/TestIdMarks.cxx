// SPDX-License-Identifier: BSD-3-Clause
// IdMarks: the dense and the hashed forms hold the same set through marks and unmarks,
// ids past the dense range included.
#include "Mesh/IdMarks.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace bezmesh
{
namespace
{
TEST(IdMarks, DenseAndHashedHoldTheSameSet)
{
  std::mt19937 random(3);
  std::uniform_int_distribution<int> id(0, 499);
  IdMarks dense(100, true); // ids up to 499: grown on demand
  IdMarks hashed(100, false);
  std::set<int> reference;
  for (int k = 0; k < 20000; ++k)
  {
    const int i = id(random);
    if (k % 3 == 0)
    {
      dense.unmark(i);
      hashed.unmark(i);
      reference.erase(i);
    }
    else
    {
      dense.mark(i);
      hashed.mark(i);
      reference.insert(i);
    }
    const int probe = id(random);
    ASSERT_EQ(dense.has(probe), reference.count(probe) > 0) << k;
    ASSERT_EQ(hashed.has(probe), reference.count(probe) > 0) << k;
  }
  EXPECT_FALSE(dense.has(100000));
  dense.unmark(100000); // beyond the range: nothing to do
  EXPECT_FALSE(hashed.has(-1));
}
} // namespace
} // namespace bezmesh
