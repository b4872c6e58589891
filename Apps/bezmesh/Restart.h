// SPDX-License-Identifier: BSD-3-Clause
// Where a bezmesh restart begins (--restart FRAME or --restart DIR): a frame of a run
// folder that its series lists, checked against the size and checksum recorded there
// (bezmesh_outputs::checkFrame) and read back as the simulation's state (SavedState.h).
//
// - FRAME: that frame; one that is not listed, missing, incomplete or changed is refused.
// - DIR: the last frame the folder's series lists. One that is missing or incomplete
//   (which bezmesh's own writing never leaves) is passed over, with a line on stderr, for
//   the one before it; one that was changed is refused, as continuing from an earlier
//   frame would drop the change unseen.
// Refusals throw Failure (status 1) with one line naming the frame.
#ifndef bezmesh_cli_Restart_h
#define bezmesh_cli_Restart_h

#include "SavedState.h"

#include <string>

namespace bezmesh_cli
{

struct RestartFrame : SavedState
{
  std::string directory; // the run folder
  std::string path;      // the frame
};

// `restart` is the value of --restart: a frame or a run folder.
RestartFrame readRestartFrame(const std::string& restart);

} // namespace bezmesh_cli

#endif
