// SPDX-License-Identifier: BSD-3-Clause
// The outputs of a run in its folder, shared by bezmesh and the examples: frames (one
// .vtu each), the series file listing them (FrameSeries.h) and the statistics table
// (StatisticsTable.h).
//
// Crash safety. Each file is written aside and renamed (Files.h), and a frame is
// committed in this order: the frame file, the table with every row so far, the series
// with the frame's entry (its size and checksum). Rows between two frames wait in memory
// for the next frame. So a process killed at any instant leaves whole files (and at most
// one partial file, ".NAME.partial", which the next start or resume removes), of which
// - the series lists only frames that are on disk exactly as written (checkFrame
//   verifies one against its entry);
// - the table ends with the row of the series' last frame or, killed between the last
//   two renames of a commit, with the row of the frame being committed (on disk, whole,
//   not yet listed): it never lacks a row of a listed frame.
// A restart continues from the series' last frame and cuts the table there (resume).
#ifndef bezmesh_outputs_RunOutputs_h
#define bezmesh_outputs_RunOutputs_h

#include "Files.h"
#include "FrameSeries.h"
#include "StatisticsTable.h"

#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace bezmesh_outputs
{

// Where a run's outputs go: the folder, and the names in it.
struct RunLayout
{
  std::string directory;
  std::string seriesFile = "bezmesh.pvd";
  std::string statisticsFile = "stats.csv";
  // Frame of step s: framePrefix, s with at least frameDigits digits, ".vtu" (the prefix
  // may hold a subfolder, which must exist).
  std::string framePrefix = "frame_";
  int frameDigits = 6;

  std::string frameName(long step) const;
  std::string path(const std::string& name) const { return this->directory + "/" + name; }
};

class RunOutputs
{
public:
  // A run of `objects` boundary loops (the table's area and marker columns).
  RunOutputs(RunLayout layout, int objects);

  // A fresh run: the series and then the table of an earlier run in the folder are
  // removed (a run killed before its first frame leaves no series to restart from), and
  // so are partial files; the table starts with its header. Nothing is written until the
  // first frame.
  void start();
  // A restart from the frame of `step`, which the folder's series lists: the series and
  // then the table are cut after that step and written again, and partial files are
  // removed. Throws OutputError when the table is not one of `objects` loops or has no
  // row of `step`.
  void resume(long step);

  // A row of the table, written with the next frame.
  void addRow(const StatisticsRow& row);
  // Commits `grid` as the frame of `step`, listed at `time` (see the file comment).
  void addFrame(vtkUnstructuredGrid* grid, double time, long step);

  // The step of the last committed frame (-1: none yet).
  long lastFrameStep() const { return this->LastFrameStep; }

private:
  // Those of the folder and of the frames' folder.
  void removePartialFiles() const;

  RunLayout Layout;
  int Objects;
  std::vector<FrameEntry> Series;
  std::string Table; // the whole table, its pending rows included
  long LastFrameStep = -1;
};

// The entries of the folder's series file; throws OutputError when it cannot be read.
std::vector<FrameEntry> readSeries(const RunLayout& layout);

// The step of a frame file named by `layout` (-1 for another name).
long frameStep(const RunLayout& layout, const std::string& file);

// A frame read back and compared with its series entry.
enum class FrameState
{
  Complete,   // the bytes written, exactly
  Missing,    // no such file
  Incomplete, // fewer bytes than written
  Changed,    // other bytes than written (edited or damaged)
  Unrecorded  // the entry has no size and checksum to compare with
};
struct CheckedFrame
{
  FrameState state = FrameState::Missing;
  std::string path;
  std::string bytes;   // the file's bytes (when it could be read)
  std::string problem; // what is wrong, naming the file (empty when Complete)
};
CheckedFrame checkFrame(const RunLayout& layout, const FrameEntry& entry);

} // namespace bezmesh_outputs

#endif
