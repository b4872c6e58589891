// SPDX-License-Identifier: BSD-3-Clause
#include "RunOutputs.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdio>
#include <cstdlib>

namespace bezmesh_outputs
{

std::string RunLayout::frameName(long step) const
{
  char digits[64];
  std::snprintf(digits, sizeof digits, "%0*ld", this->frameDigits, step);
  return this->framePrefix + digits + ".vtu";
}

RunOutputs::RunOutputs(RunLayout layout, int objects)
  : Layout(std::move(layout))
  , Objects(objects)
{
}

void RunOutputs::start()
{
  removeFile(this->Layout.path(this->Layout.seriesFile));
  removeFile(this->Layout.path(this->Layout.statisticsFile));
  this->removePartialFiles();
  this->Series.clear();
  this->Table = statisticsHeader(this->Objects);
  this->LastFrameStep = -1;
}

void RunOutputs::resume(long step)
{
  const std::string tablePath = this->Layout.path(this->Layout.statisticsFile);
  std::string text;
  if (!readFile(tablePath, text))
  {
    throw OutputError("cannot read " + tablePath);
  }
  const std::string header = statisticsHeader(this->Objects);
  if (text.compare(0, header.size(), header) != 0)
  {
    throw OutputError(tablePath + " is not the table of a run of " + std::to_string(this->Objects) +
      " objects (its header differs)");
  }
  // Whole rows up to the step's, which must be there.
  std::size_t end = header.size();
  bool found = false;
  for (std::size_t line = end; line < text.size();)
  {
    const std::size_t newline = text.find('\n', line);
    if (newline == std::string::npos)
    {
      break;
    }
    const long rowStep = std::strtol(text.c_str() + line, nullptr, 10);
    if (rowStep > step)
    {
      break;
    }
    found = rowStep == step;
    end = newline + 1;
    line = newline + 1;
  }
  if (!found)
  {
    throw OutputError(tablePath + " has no row of step " + std::to_string(step));
  }
  this->Table = text.substr(0, end);
  this->Series.clear();
  for (const FrameEntry& entry : readSeries(this->Layout))
  {
    const long listed = frameStep(this->Layout, entry.file);
    if (listed >= 0 && listed <= step)
    {
      this->Series.push_back(entry);
    }
  }
  this->LastFrameStep = step;
  // The series first: the table never lacks a row of a listed frame.
  writeFileAtomically(this->Layout.path(this->Layout.seriesFile), seriesText(this->Series));
  writeFileAtomically(tablePath, this->Table);
  this->removePartialFiles();
}

void RunOutputs::removePartialFiles() const
{
  bezmesh_outputs::removePartialFiles(this->Layout.directory);
  bezmesh_outputs::removePartialFiles(directoryOf(this->Layout.path(this->Layout.frameName(0))));
}

void RunOutputs::addRow(const StatisticsRow& row)
{
  this->Table += statisticsLine(row, this->Objects);
}

void RunOutputs::addFrame(vtkUnstructuredGrid* grid, double time, long step)
{
  const std::string name = this->Layout.frameName(step);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1)
  {
    throw OutputError("cannot write " + this->Layout.path(name));
  }
  FrameEntry entry;
  entry.time = time;
  entry.file = name;
  const std::string bytes = writer->GetOutputString();
  entry.bytes = static_cast<long long>(bytes.size());
  entry.checksum = frameChecksum(bytes);
  // The commit: frame, table, series (see the file comment).
  writeFileAtomically(this->Layout.path(name), bytes);
  writeFileAtomically(this->Layout.path(this->Layout.statisticsFile), this->Table);
  this->Series.push_back(entry);
  writeFileAtomically(this->Layout.path(this->Layout.seriesFile), seriesText(this->Series));
  this->LastFrameStep = step;
}

std::vector<FrameEntry> readSeries(const RunLayout& layout)
{
  const std::string path = layout.path(layout.seriesFile);
  std::string text;
  if (!readFile(path, text))
  {
    throw OutputError("cannot read " + path);
  }
  return parseSeries(text);
}

long frameStep(const RunLayout& layout, const std::string& file)
{
  const std::string& prefix = layout.framePrefix;
  const std::string suffix = ".vtu";
  if (file.size() <= prefix.size() + suffix.size() || file.compare(0, prefix.size(), prefix) != 0 ||
    file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
  {
    return -1;
  }
  const std::string digits =
    file.substr(prefix.size(), file.size() - prefix.size() - suffix.size());
  char* end = nullptr;
  const long step = std::strtol(digits.c_str(), &end, 10);
  return *end == '\0' && digits.find_first_not_of("0123456789") == std::string::npos ? step : -1;
}

CheckedFrame checkFrame(const RunLayout& layout, const FrameEntry& entry)
{
  CheckedFrame frame;
  frame.path = layout.path(entry.file);
  const std::string named = "frame '" + frame.path + "'";
  const std::string series = "'" + layout.path(layout.seriesFile) + "'";
  if (!exists(frame.path))
  {
    frame.state = FrameState::Missing;
    frame.problem = named + " is missing";
    return frame;
  }
  if (!readFile(frame.path, frame.bytes))
  {
    frame.state = FrameState::Missing;
    frame.problem = named + " cannot be read";
    return frame;
  }
  const long long size = static_cast<long long>(frame.bytes.size());
  if (entry.bytes < 0 || entry.checksum.empty())
  {
    frame.state = FrameState::Unrecorded;
    frame.problem = named + " has no size and checksum in " + series +
      " to check it against (written by a bezmesh that did not record them)";
  }
  else if (size < entry.bytes)
  {
    frame.state = FrameState::Incomplete;
    frame.problem = named + " is incomplete (" + std::to_string(size) + " of " +
      std::to_string(entry.bytes) + " bytes)";
  }
  else if (size != entry.bytes || frameChecksum(frame.bytes) != entry.checksum)
  {
    frame.state = FrameState::Changed;
    frame.problem = named + " was changed after it was written (its " +
      (size != entry.bytes ? "size" : "checksum") + " is not the one " + series + " records)";
  }
  else
  {
    frame.state = FrameState::Complete;
  }
  return frame;
}

} // namespace bezmesh_outputs
