// SPDX-License-Identifier: BSD-3-Clause
// The series file of a run (a ParaView data collection, .pvd): one DataSet entry per
// frame, with its time, its file (relative to the series file's folder), and the size and
// checksum of the file as it was written:
//
//   <DataSet timestep="0.5" part="0" file="frame_000005.vtu" bytes="103601"
//            checksum="fnv1a64:5b1d0c5f3a2e9d47"/>            (on one line)
//
// ParaView reads the time and file and ignores the other attributes. The checksum is the
// 64-bit FNV-1a hash of the file's bytes, in hexadecimal; a reader of the run compares it
// with the file's to tell a frame that is whole from one that is not (checkFrame).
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
  long long bytes = -1; // the file's size when written (-1: not recorded)
  std::string checksum; // frameChecksum of its bytes (empty: not recorded)
};

// "fnv1a64:" and the 16 hexadecimal digits of the hash of `bytes`.
std::string frameChecksum(const std::string& bytes);

// The whole file: an XML collection of the entries, in order, times with 17 significant
// digits.
std::string seriesText(const std::vector<FrameEntry>& entries);

// The entries of such a file, in order (lines that are not DataSet entries are skipped).
std::vector<FrameEntry> parseSeries(const std::string& text);

} // namespace bezmesh_outputs

#endif
