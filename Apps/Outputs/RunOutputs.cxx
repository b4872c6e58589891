#include "RunOutputs.h"

#include "Files.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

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
  const std::string path = this->Layout.path(this->Layout.statisticsFile);
  std::ofstream csv(path, std::ios::trunc);
  csv << statisticsHeader(this->Objects);
  if (!csv)
  {
    throw OutputError("cannot write " + path);
  }
}

void RunOutputs::resume(long step)
{
  const std::string csvPath = this->Layout.path(this->Layout.statisticsFile);
  std::ifstream in(csvPath);
  if (!in)
  {
    throw OutputError("--restart: cannot read " + csvPath);
  }
  std::vector<std::string> kept;
  std::string line;
  while (std::getline(in, line))
  {
    if (kept.empty() || std::strtol(line.c_str(), nullptr, 10) <= step)
    {
      kept.push_back(line);
    }
  }
  in.close();
  std::ofstream csv(csvPath, std::ios::trunc);
  for (const std::string& row : kept)
  {
    csv << row << "\n";
  }
  std::ifstream pvd(this->Layout.path(this->Layout.seriesFile));
  std::ostringstream text;
  text << pvd.rdbuf();
  const std::string& prefix = this->Layout.framePrefix;
  for (const FrameEntry& entry : parseSeries(text.str()))
  {
    if (entry.file.compare(0, prefix.size(), prefix) == 0 &&
      std::strtol(entry.file.c_str() + prefix.size(), nullptr, 10) <= step)
    {
      this->Series.push_back(entry);
    }
  }
}

void RunOutputs::addRow(const StatisticsRow& row)
{
  std::ofstream csv(this->Layout.path(this->Layout.statisticsFile), std::ios::app);
  csv << statisticsLine(row, this->Objects);
}

void RunOutputs::addFrame(vtkUnstructuredGrid* grid, double time, long step)
{
  const std::string name = this->Layout.frameName(step);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(this->Layout.path(name).c_str());
  writer->SetInputData(grid);
  if (writer->Write() != 1)
  {
    throw OutputError("cannot write " + this->Layout.path(name));
  }
  this->Series.push_back({ time, name });
  std::ofstream pvd(this->Layout.path(this->Layout.seriesFile), std::ios::trunc);
  pvd << seriesText(this->Series);
}

} // namespace bezmesh_outputs
