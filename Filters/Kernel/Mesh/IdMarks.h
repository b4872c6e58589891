// SPDX-License-Identifier: BSD-3-Clause
// IdMarks: a set of record ids (edges queued for a flip test, triangles seen by a search)
// that costs what it holds, not what the mesh holds.
//
// Local operations (an insertion's flips, a deletion's flips, a cavity search) mark a few
// ids of a mesh of millions: an array of one flag per id, zeroed for every call, made
// each of them a pass over the mesh. A pass over all ids uses the array, which is then
// the cheaper one.
#ifndef bezmesh_IdMarks_h
#define bezmesh_IdMarks_h

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace bezmesh
{

class IdMarks
{
public:
  // Flags for ids 0..range-1 when `dense` (grown on demand), a hash set otherwise.
  IdMarks(std::size_t range, bool dense)
  {
    if (dense)
    {
      this->Dense.assign(range, 0);
    }
    this->IsDense = dense;
  }

  bool has(std::int32_t id) const
  {
    if (this->IsDense)
    {
      return static_cast<std::size_t>(id) < this->Dense.size() && this->Dense[id] != 0;
    }
    return this->Sparse.count(id) > 0;
  }

  void mark(std::int32_t id)
  {
    if (!this->IsDense)
    {
      this->Sparse.insert(id);
      return;
    }
    if (static_cast<std::size_t>(id) >= this->Dense.size())
    {
      this->Dense.resize(static_cast<std::size_t>(id) + 1, 0);
    }
    this->Dense[id] = 1;
  }

  void unmark(std::int32_t id)
  {
    if (!this->IsDense)
    {
      this->Sparse.erase(id);
    }
    else if (static_cast<std::size_t>(id) < this->Dense.size())
    {
      this->Dense[id] = 0;
    }
  }

private:
  bool IsDense = false;
  std::vector<char> Dense;
  std::unordered_set<std::int32_t> Sparse;
};

} // namespace bezmesh

#endif
