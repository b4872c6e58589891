// SPDX-License-Identifier: BSD-3-Clause
#include "Progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace bezmesh_cli
{

Progress::Progress(double start, double end)
  : Start(start)
  , End(end)
  , Terminal(::isatty(2) != 0)
  , Last(std::chrono::steady_clock::now())
{
}

void Progress::update(long step, double time, int triangles, double residual, long refused)
{
  const double fraction =
    this->End > this->Start ? (time - this->Start) / (this->End - this->Start) : 1.0;
  if (this->Terminal)
  {
    const int width = 40;
    const int filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr,
      "\r[%s%s] %3d%%  step %ld  t = %.6g  %d triangles  residual %.1e  refused %ld ",
      std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
      static_cast<int>(100.0 * fraction + 0.5), step, time, triangles, residual, refused);
    std::fflush(stderr);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - this->Last >= std::chrono::seconds(5) || fraction >= 1.0)
  {
    std::fprintf(stderr,
      "bezmesh: step %ld, t = %.6g (%d%%), %d triangles, boundary residual %.1e, refused %ld\n",
      step, time, static_cast<int>(100.0 * fraction + 0.5), triangles, residual, refused);
    this->Last = now;
  }
}

void Progress::finish()
{
  if (this->Terminal)
  {
    std::fprintf(stderr, "\n");
  }
}

} // namespace bezmesh_cli
