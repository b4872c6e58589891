// SPDX-License-Identifier: BSD-3-Clause
// Constants and index helpers shared by the whole kernel.
#ifndef bezmesh_Constants_h
#define bezmesh_Constants_h

namespace bezmesh
{

inline constexpr double Pi = 3.14159265358979323846;

// The slots of a triangle's corners and sides, counter-clockwise: side i of a triangle
// joins corner i and corner nextSlot(i), and lies opposite corner previousSlot(i).
constexpr int nextSlot(int i)
{
  return i == 2 ? 0 : i + 1;
}
constexpr int previousSlot(int i)
{
  return i == 0 ? 2 : i - 1;
}

} // namespace bezmesh

#endif
