// SPDX-License-Identifier: BSD-3-Clause
#include "Mesh/EdgeTable.h"

#include <algorithm>
#include <utility>

namespace bezmesh
{

namespace
{
constexpr std::size_t MinimumSlots = 16;
constexpr int BlockBits = 4; // a block of 16 slots per vertex id
constexpr int ScaleBits = 16; // the fixed point of the slots per id under a vertex bound

// At most 70% of the slots hold a key: linear probing then reads 2.2 slots on average for
// a key that is there.
bool overloaded(std::size_t count, std::size_t slots)
{
  return 10 * count > 7 * slots;
}

std::size_t slotsFor(std::size_t count)
{
  std::size_t slots = MinimumSlots;
  while (overloaded(count, slots))
  {
    slots *= 2;
  }
  return slots;
}
} // namespace

std::size_t EdgeTable::home(Key key) const
{
  // The low vertex's block, at a hash of the high vertex inside it (neighbouring high ids
  // then spread over the block). Ids past the table's end wrap around, so several vertices
  // share a block in a large mesh, and the table's average fill holds for each block.
  const auto low = static_cast<std::size_t>(key >> 32);
  const Key mixed = ((key & 0xFFFFFFFFull) ^ 0x5bd1e995ull) * 0x9E3779B97F4A7C15ull;
  const auto offset = static_cast<std::size_t>(mixed >> (64 - BlockBits));
  // With a bound, a key's low * Scale < Slots.size() * 2^16: no wrap, no overflow (a
  // lookup of a vertex past the bound, which no key has, may wrap: unsigned, harmless).
  const std::size_t block = this->VertexBound != 0
    ? static_cast<std::size_t>((static_cast<std::uint64_t>(low) * this->Scale) >> ScaleBits)
    : low << BlockBits;
  return (block + offset) & (this->Slots.size() - 1);
}

EdgeTable::Value EdgeTable::find(Key key, Value missing) const
{
  if (this->Count == 0)
  {
    return missing;
  }
  for (std::size_t slot = this->home(key);; slot = this->next(slot))
  {
    const Slot& s = this->Slots[slot];
    if (s.key() == key)
    {
      return s.value;
    }
    if (s.empty())
    {
      return missing;
    }
  }
}

void EdgeTable::assign(Key key, Value value)
{
  if (this->VertexBound != 0 && (key >> 32) >= this->VertexBound)
  {
    this->VertexBound = 0; // past the bound: the usual homes, for every key
    this->rehash(this->Slots.size());
  }
  if (overloaded(this->Count + 1, this->Slots.size()))
  {
    this->rehash(slotsFor(this->Count + 1));
  }
  std::size_t slot = this->home(key);
  while (!this->Slots[slot].empty() && this->Slots[slot].key() != key)
  {
    slot = this->next(slot);
  }
  if (this->Slots[slot].empty())
  {
    ++this->Count;
  }
  this->Slots[slot] = slotOf(key, value);
}

void EdgeTable::insertDistinctConcurrently(Key key, Value value)
{
  // A slot is claimed by its low half, which no key leaves empty (vertex ids are below
  // 2^31); the other halves are written by the claimer alone, and read after the threads
  // are joined.
  const auto low = static_cast<std::uint32_t>(key >> 32);
  const std::uint32_t emptyLow = ~std::uint32_t(0);
  for (std::size_t slot = this->home(key);; slot = this->next(slot))
  {
    Slot& s = this->Slots[slot];
    std::uint32_t expected = emptyLow;
    if (__atomic_load_n(&s.low, __ATOMIC_RELAXED) == emptyLow &&
      __atomic_compare_exchange_n(
        &s.low, &expected, low, false, __ATOMIC_RELAXED, __ATOMIC_RELAXED))
    {
      s.high = static_cast<std::uint32_t>(key);
      s.value = value;
      return;
    }
  }
}

void EdgeTable::erase(Key key)
{
  if (this->Count == 0)
  {
    return;
  }
  std::size_t hole = this->home(key);
  while (this->Slots[hole].key() != key)
  {
    if (this->Slots[hole].empty())
    {
      return;
    }
    hole = this->next(hole);
  }
  // Backward shift: move up every later key of the run that the hole would cut off from
  // its home slot, so that lookups never need a tombstone.
  const std::size_t mask = this->Slots.size() - 1;
  for (std::size_t slot = this->next(hole); !this->Slots[slot].empty(); slot = this->next(slot))
  {
    const std::size_t distanceFromHome = (slot - this->home(this->Slots[slot].key())) & mask;
    const std::size_t distanceToHole = (slot - hole) & mask;
    if (distanceFromHome >= distanceToHole)
    {
      this->Slots[hole] = this->Slots[slot];
      hole = slot;
    }
  }
  this->Slots[hole] = Slot();
  --this->Count;
}

void EdgeTable::clear()
{
  this->Slots.clear();
  this->Count = 0;
  this->VertexBound = 0;
}

void EdgeTable::reserve(std::size_t count)
{
  if (overloaded(count, this->Slots.size()))
  {
    this->rehash(slotsFor(count));
  }
}

void EdgeTable::clearFor(std::size_t count, std::size_t vertexBound)
{
  this->VertexBound = vertexBound;
  this->emptySlots(slotsFor(count));
}

void EdgeTable::emptySlots(std::size_t slotCount)
{
  this->Slots.assign(slotCount, Slot());
  this->Count = 0;
  if (this->VertexBound != 0)
  {
    this->Scale = std::max<std::uint64_t>(
      1, (static_cast<std::uint64_t>(slotCount) << ScaleBits) / this->VertexBound);
  }
}

void EdgeTable::rehash(std::size_t slotCount)
{
  RecordVector<Slot> old;
  std::swap(old, this->Slots);
  this->emptySlots(slotCount);
  for (const Slot& s : old)
  {
    if (!s.empty())
    {
      this->assign(s.key(), s.value);
    }
  }
}

} // namespace bezmesh
