// SPDX-License-Identifier: BSD-3-Clause
// Progress of a bezmesh run on stderr: a bar redrawn at every step on a terminal, else a
// line every 5 seconds and at the end.
#ifndef bezmesh_cli_Progress_h
#define bezmesh_cli_Progress_h

#include <chrono>

namespace bezmesh_cli
{

class Progress
{
public:
  Progress(double start, double end);

  // residual: the step's largest boundary refit residual (relative); refused: its flips
  // and insertions that no certified operation could do.
  void update(long step, double time, int triangles, double residual, long refused);

  void finish();

private:
  double Start;
  double End;
  bool Terminal;
  std::chrono::steady_clock::time_point Last;
};

} // namespace bezmesh_cli

#endif
