// The outputs of a run in its folder, shared by bezmesh and the examples: frames (one
// .vtu each), the series file listing them (FrameSeries.h) and the statistics table
// (StatisticsTable.h).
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

  // A fresh run: the table with its header, an empty series.
  void start();
  // A restart at `step`: the table's rows and the series' entries up to that step kept.
  void resume(long step);

  void addRow(const StatisticsRow& row);
  // Writes `grid` as the frame of `step` and lists it at `time` in the series.
  void addFrame(vtkUnstructuredGrid* grid, double time, long step);

  const RunLayout& layout() const { return this->Layout; }

private:
  RunLayout Layout;
  int Objects;
  std::vector<FrameEntry> Series;
};

} // namespace bezmesh_outputs

#endif
