// SPDX-License-Identifier: BSD-3-Clause
#include "Restart.h"

#include "Failure.h"
#include "RunOutputs.h"

#include <iostream>
#include <vector>

namespace bezmesh_cli
{
namespace
{
using namespace bezmesh_outputs;

// The frame --restart names, or the folder's last complete one (see Restart.h).
CheckedFrame chooseFrame(const std::string& restart, const RunLayout& layout, bool folder)
{
  const std::string seriesPath = layout.path(layout.seriesFile);
  if (!exists(seriesPath))
  {
    throw Failure("--restart: '" + seriesPath + "' is missing: no frame of a run to continue from");
  }
  std::vector<FrameEntry> entries;
  try
  {
    entries = readSeries(layout);
  }
  catch (const OutputError& error)
  {
    throw Failure(std::string("--restart: ") + error.what());
  }
  if (!folder)
  {
    const std::string name = nameOf(restart);
    for (const FrameEntry& entry : entries)
    {
      if (entry.file == name)
      {
        CheckedFrame frame = checkFrame(layout, entry);
        if (frame.state != FrameState::Complete)
        {
          throw Failure("--restart: " + frame.problem);
        }
        return frame;
      }
    }
    throw Failure("--restart: '" + restart + "' is not a frame that '" + seriesPath + "' lists");
  }
  for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry)
  {
    CheckedFrame frame = checkFrame(layout, *entry);
    if (frame.state == FrameState::Complete)
    {
      return frame;
    }
    if (frame.state != FrameState::Missing && frame.state != FrameState::Incomplete)
    {
      throw Failure("--restart: " + frame.problem);
    }
    std::cerr << "bezmesh: " << frame.problem << "; trying the frame before it\n";
  }
  throw Failure("--restart: '" + seriesPath + "' lists no complete frame");
}
} // namespace

RestartFrame readRestartFrame(const std::string& restart)
{
  if (!exists(restart))
  {
    throw Failure("--restart: no such frame or folder '" + restart + "'");
  }
  const bool folder = isDirectory(restart);
  RunLayout layout;
  layout.directory = folder ? restart : directoryOf(restart);
  while (layout.directory.size() > 1 && layout.directory.back() == '/')
  {
    layout.directory.pop_back();
  }
  const CheckedFrame frame = chooseFrame(restart, layout, folder);

  RestartFrame from;
  static_cast<SavedState&>(from) = readSavedState(frame.bytes, frame.path);
  from.directory = layout.directory;
  from.path = frame.path;
  return from;
}

} // namespace bezmesh_cli
