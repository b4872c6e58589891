// SPDX-License-Identifier: BSD-3-Clause
// The simulation state a bezmesh frame holds, read from the frame's bytes: what --restart
// continues from once Restart.h has chosen and checked the frame.
#ifndef bezmesh_cli_SavedState_h
#define bezmesh_cli_SavedState_h

#include "Mesh/CurvedMesh.h"

#include <string>

namespace bezmesh_cli
{

struct SavedState
{
  bezmesh::CurvedMesh mesh; // every triangle certified valid
  double time = 0.0;
  long step = 0;
};

// The state in `bytes`, a .vtu frame as bezmesh writes it (vtkBezmeshConversion::
// GridFromMesh with Time and Step): the mesh (vtkBezmeshConversion::MeshFromGrid) with
// every cell certified valid (vtkBezmeshInputValidity), and its time and step. Anything
// else throws Failure (status 1) with one line naming the frame `path`.
SavedState readSavedState(const std::string& bytes, const std::string& path);

} // namespace bezmesh_cli

#endif
