// The series file of a run (a ParaView data collection, .pvd): one DataSet entry per
// frame, with its time and file (relative to the series file's folder).
#ifndef bezmesh_outputs_FrameSeries_h
#define bezmesh_outputs_FrameSeries_h

#include <string>
#include <vector>

namespace bezmesh_outputs
{

struct FrameEntry
{
  double time = 0.0;
  std::string file;
};

// The whole file: an XML collection of the entries, in order, times with 17 significant
// digits.
std::string seriesText(const std::vector<FrameEntry>& entries);

// The entries of such a file, in order (lines that are not DataSet entries are skipped).
std::vector<FrameEntry> parseSeries(const std::string& text);

} // namespace bezmesh_outputs

#endif
