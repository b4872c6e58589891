// SPDX-License-Identifier: BSD-3-Clause
// EdgeTable: the map from an edge's two vertices to its id that CurvedMesh::edgeBetween
// answers from.
//
// Open addressing with linear probing in one flat array (a power of two of 12-byte slots,
// at most 70% full) and backward-shift deletion, so there are no tombstones: a lookup reads
// one or two neighbouring slots instead of chasing an std::unordered_map node, a copy of
// the mesh is one array copy, and an edge costs 17-34 bytes instead of about 32 and a heap
// block. A key's home slot is near its low vertex's (16 slots per vertex id), so the
// edges of vertices with neighbouring ids share cache lines: building a table in vertex
// order writes it nearly in order, and walking a mesh numbered in space order (Morton,
// canonical) reads it nearly in order. The table is never iterated, so its slot order
// cannot change any result.
//
// Sixteen slots per vertex id are more than a table has (4.3-8.6), so the homes wrap
// around the array, and two threads filling the keys of two ranges of vertices (the parts
// of CurvedMesh::sideBySide) would write the same cache lines. A table cleared with a
// bound on its low vertex ids spreads them over the whole array instead (slots / bound per
// id, no wrap), so that such threads write apart.
#ifndef bezmesh_EdgeTable_h
#define bezmesh_EdgeTable_h

#include "Mesh/LargePages.h"

#include <cstddef>
#include <cstdint>

namespace bezmesh
{

class EdgeTable
{
public:
  using Key = std::uint64_t;
  using Value = std::int32_t;
  // No key is this: keys pack two vertex ids >= 0 as (low << 32) | high.
  static constexpr Key EmptyKey = ~Key(0);

  // The value stored for key, or `missing`.
  Value find(Key key, Value missing) const;
  // Stores value for key (replacing the one there).
  void assign(Key key, Value value);
  // Removes key; nothing if it is absent.
  void erase(Key key);
  std::size_t size() const { return this->Count; }
  void clear();
  // Room for `count` keys without growing.
  void reserve(std::size_t count);
  // Empties the table and makes room for `count` keys, in the storage it has when that
  // is large enough (a table refilled every step then touches no fresh memory). With
  // vertexBound > 0, the homes are spread for low vertex ids below it (see above) until a
  // key at or above it is assigned, which rehashes the table into the usual homes.
  void clearFor(std::size_t count, std::size_t vertexBound = 0);

  // Filling the table from several threads at once: after clearFor(n, bound), each call
  // stores a key that no other call stores and that is not in the table, with at most n
  // keys in all (and their low vertex below the bound, if one was given), safely alongside
  // other calls of insertDistinctConcurrently (and of nothing else); then addToSize(the
  // number stored) makes size() right.
  void insertDistinctConcurrently(Key key, Value value);
  void addToSize(std::size_t count) { this->Count += count; }

private:
  // The key in two halves: 12 bytes a slot rather than an aligned 16.
  struct Slot
  {
    std::uint32_t low = ~std::uint32_t(0);
    std::uint32_t high = ~std::uint32_t(0);
    Value value = 0;
    Key key() const { return (Key(this->low) << 32) | this->high; }
    bool empty() const { return this->key() == EmptyKey; }
  };
  static Slot slotOf(Key key, Value value)
  {
    return Slot{ static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), value };
  }
  std::size_t home(Key key) const;
  std::size_t next(std::size_t slot) const { return (slot + 1) & (this->Slots.size() - 1); }
  void rehash(std::size_t slotCount);
  void emptySlots(std::size_t slotCount); // slotCount a power of 2

  RecordVector<Slot> Slots;
  std::size_t Count = 0;
  // Low vertex ids are below VertexBound (0: no bound, the usual homes); Scale is then
  // Slots.size() / VertexBound slots per id, in 16-bit fixed point.
  std::size_t VertexBound = 0;
  std::uint64_t Scale = 0;
};

} // namespace bezmesh

#endif
