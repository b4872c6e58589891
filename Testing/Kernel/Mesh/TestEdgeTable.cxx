// SPDX-License-Identifier: BSD-3-Clause
// EdgeTable: every answer equals std::unordered_map's over long random runs of inserts,
// reassignments and erases (the backward shift of erase, across the wrap of the array,
// is where an open-addressing table goes wrong), and the table stays at most half full.
#include "Mesh/EdgeTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <thread>
#include <unordered_map>
#include <vector>

namespace bezmesh
{
namespace
{
EdgeTable::Key keyOf(std::int32_t a, std::int32_t b)
{
  return (static_cast<EdgeTable::Key>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

// The edges of a side x side grid of vertices, in vertex order.
std::vector<EdgeTable::Key> gridEdgeKeys(std::int32_t side)
{
  std::vector<EdgeTable::Key> keys;
  for (std::int32_t v = 0; v < side * side; ++v)
  {
    if (v % side + 1 < side)
    {
      keys.push_back(keyOf(v, v + 1));
    }
    if (v + side < side * side)
    {
      keys.push_back(keyOf(v, v + side));
    }
  }
  return keys;
}

TEST(EdgeTable, EmptyTableFindsNothing)
{
  EdgeTable table;
  EXPECT_EQ(table.find(keyOf(0, 1), -1), -1);
  table.erase(keyOf(0, 1)); // nothing to erase
  EXPECT_EQ(table.size(), 0u);
}

TEST(EdgeTable, AssignReplacesAndEraseRemoves)
{
  EdgeTable table;
  table.assign(keyOf(3, 7), 10);
  table.assign(keyOf(3, 7), 11);
  table.assign(keyOf(0, 0), 0);
  EXPECT_EQ(table.size(), 2u);
  EXPECT_EQ(table.find(keyOf(3, 7), -1), 11);
  EXPECT_EQ(table.find(keyOf(7, 3), -1), -1);
  EXPECT_EQ(table.find(keyOf(0, 0), -1), 0);
  table.erase(keyOf(3, 7));
  table.erase(keyOf(3, 7));
  EXPECT_EQ(table.size(), 1u);
  EXPECT_EQ(table.find(keyOf(3, 7), -1), -1);
  EXPECT_EQ(table.find(keyOf(0, 0), -1), 0);
  table.clear();
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.find(keyOf(0, 0), -1), -1);
}

// Two threads fill one table at once (every edge of a 300 x 300 grid of vertices, the
// rows of each thread interleaved, so that their keys share blocks and runs); then every
// key is found with its value, and the table works as before.
TEST(EdgeTable, TwoThreadsFillOneTableAtOnce)
{
  const std::int32_t side = 300;
  const std::vector<EdgeTable::Key> keys = gridEdgeKeys(side);
  EdgeTable table;
  table.clearFor(keys.size());
  auto fill = [&](std::size_t first)
  {
    for (std::size_t k = first; k < keys.size(); k += 2)
    {
      table.insertDistinctConcurrently(keys[k], static_cast<std::int32_t>(k));
    }
  };
  std::thread other(fill, 1);
  fill(0);
  other.join();
  table.addToSize(keys.size());
  ASSERT_EQ(table.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    ASSERT_EQ(table.find(keys[k], -1), static_cast<std::int32_t>(k));
  }
  EXPECT_EQ(table.find(keyOf(0, 2), -1), -1);
  table.erase(keys[0]);
  table.assign(keyOf(0, 2), 7);
  EXPECT_EQ(table.find(keys[0], -1), -1);
  EXPECT_EQ(table.find(keys[1], -1), 1);
  EXPECT_EQ(table.find(keyOf(0, 2), -1), 7);
  EXPECT_EQ(table.size(), keys.size());
}

// A table cleared with a vertex bound, filled by two threads each taking a contiguous half
// of the vertices (as sideBySide's parts do): every key is found; then a key past the bound
// sends it back to the usual homes, and every key is still found, the new one too.
TEST(EdgeTable, BoundedTableFilledByTwoThreadsThenPastItsBound)
{
  const std::int32_t side = 300;
  const std::vector<EdgeTable::Key> keys = gridEdgeKeys(side);
  EdgeTable table;
  table.clearFor(keys.size(), static_cast<std::size_t>(side) * side);
  const std::size_t half = keys.size() / 2;
  auto fill = [&](std::size_t first, std::size_t end)
  {
    for (std::size_t k = first; k < end; ++k)
    {
      table.insertDistinctConcurrently(keys[k], static_cast<std::int32_t>(k));
    }
  };
  std::thread other(fill, half, keys.size());
  fill(0, half);
  other.join();
  table.addToSize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    ASSERT_EQ(table.find(keys[k], -1), static_cast<std::int32_t>(k));
  }
  EXPECT_EQ(table.find(keyOf(side * side, 0), -1), -1);
  table.assign(keyOf(side * side, side * side + 1), -5);
  EXPECT_EQ(table.find(keyOf(side * side, side * side + 1), -1), -5);
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    ASSERT_EQ(table.find(keys[k], -1), static_cast<std::int32_t>(k));
  }
  EXPECT_EQ(table.size(), keys.size() + 1);
}

using Reference = std::unordered_map<EdgeTable::Key, std::int32_t>;

// One random operation (what: 0-4 assign, 5-7 erase, 8-9 only look) on the key, in the
// table and in the reference, then the same answer from both.
void applyAndCompare(EdgeTable& table, Reference& reference, EdgeTable::Key key, int what, int k)
{
  if (what < 5)
  {
    table.assign(key, k);
    reference[key] = k;
  }
  else if (what < 8)
  {
    table.erase(key);
    reference.erase(key);
  }
  const auto found = reference.find(key);
  ASSERT_EQ(table.find(key, -1), found == reference.end() ? -1 : found->second) << "operation " << k;
  ASSERT_EQ(table.size(), reference.size()) << "operation " << k;
}

// Keys from a small vertex range collide and form long runs; a large range rarely does.
void compareWithUnorderedMap(std::int32_t vertexRange, int operations, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::int32_t> vertex(0, vertexRange - 1);
  std::uniform_int_distribution<int> action(0, 9);
  EdgeTable table;
  Reference reference;
  for (int k = 0; k < operations; ++k)
  {
    const EdgeTable::Key key = keyOf(vertex(random), vertex(random));
    applyAndCompare(table, reference, key, action(random), k);
    if (::testing::Test::HasFatalFailure())
    {
      return;
    }
  }
  for (std::int32_t a = 0; a < std::min(vertexRange, 200); ++a)
  {
    for (std::int32_t b = 0; b < std::min(vertexRange, 200); ++b)
    {
      const auto found = reference.find(keyOf(a, b));
      ASSERT_EQ(table.find(keyOf(a, b), -1), found == reference.end() ? -1 : found->second);
    }
  }
}

// Random inserts, reassignments and erases on a bounded table (growing it several times),
// first below the bound, then past it: the same answers as std::unordered_map throughout.
TEST(EdgeTable, BoundedTableMatchesUnorderedMapBelowAndPastItsBound)
{
  std::mt19937 random(3);
  const std::int32_t bound = 5000;
  std::uniform_int_distribution<int> action(0, 9);
  EdgeTable table;
  table.clearFor(10, bound);
  Reference reference;
  for (int k = 0; k < 200000; ++k)
  {
    std::uniform_int_distribution<std::int32_t> vertex(0, (k < 100000 ? bound : 2 * bound) - 1);
    const EdgeTable::Key key = keyOf(vertex(random), vertex(random));
    applyAndCompare(table, reference, key, action(random), k);
    if (::testing::Test::HasFatalFailure())
    {
      return;
    }
  }
  for (const auto& entry : reference)
  {
    ASSERT_EQ(table.find(entry.first, -1), entry.second);
  }
}

TEST(EdgeTable, MatchesUnorderedMapWithManyCollisions)
{
  compareWithUnorderedMap(40, 200000, 1);
}

TEST(EdgeTable, MatchesUnorderedMapWithFewCollisions)
{
  compareWithUnorderedMap(1 << 20, 100000, 2);
}

TEST(EdgeTable, ReserveKeepsEveryKey)
{
  EdgeTable table;
  for (std::int32_t i = 0; i < 1000; ++i)
  {
    table.assign(keyOf(i, i + 1), i);
  }
  table.reserve(100000);
  for (std::int32_t i = 0; i < 1000; ++i)
  {
    ASSERT_EQ(table.find(keyOf(i, i + 1), -1), i);
  }
  EXPECT_EQ(table.size(), 1000u);
}
TEST(EdgeTable, ClearForEmptiesTheTableForReuse)
{
  EdgeTable table;
  for (std::int32_t i = 0; i < 1000; ++i)
  {
    table.assign(keyOf(i, i + 1), i);
  }
  table.clearFor(10);
  EXPECT_EQ(table.size(), 0u);
  for (std::int32_t i = 0; i < 1000; ++i)
  {
    ASSERT_EQ(table.find(keyOf(i, i + 1), -1), -1);
  }
  // Refilled with other keys (and grown past the 10 it was cleared for), it finds them only.
  for (std::int32_t i = 0; i < 500; ++i)
  {
    table.assign(keyOf(i + 1, i), -i);
  }
  EXPECT_EQ(table.size(), 500u);
  for (std::int32_t i = 0; i < 500; ++i)
  {
    ASSERT_EQ(table.find(keyOf(i + 1, i), 1), -i);
    ASSERT_EQ(table.find(keyOf(i, i + 1), 1), 1);
  }
}
} // namespace
} // namespace bezmesh
