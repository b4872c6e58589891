// SPDX-License-Identifier: BSD-3-Clause
// The failures of bezmesh that the user can fix: each is printed as one line on stderr,
// and its code is the exit status (see --help).
#ifndef bezmesh_cli_Failure_h
#define bezmesh_cli_Failure_h

#include <stdexcept>
#include <string>

namespace bezmesh_cli
{

// A failure the user can fix: printed as one line, exit status 1 (2 for usage errors).
struct Failure : std::runtime_error
{
  Failure(const std::string& message, int code = 1)
    : std::runtime_error(message)
    , Code(code)
  {
  }
  int Code;
};

} // namespace bezmesh_cli

#endif
