// SPDX-License-Identifier: BSD-3-Clause
// Numbers in the outputs' text files.
#ifndef bezmesh_outputs_ExactText_h
#define bezmesh_outputs_ExactText_h

#include <cstdio>
#include <string>

namespace bezmesh_outputs
{

// Text that reads back to the same double (17 significant digits).
inline std::string exactText(double value)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

} // namespace bezmesh_outputs

#endif
