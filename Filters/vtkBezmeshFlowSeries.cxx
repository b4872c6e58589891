// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshFlowSeries.h"

#include "vtkBezmeshVelocityFields.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <utility>

namespace
{
// A step of a series on disk: its time and file.
struct StepFile
{
  double Time;
  std::string FileName;
};

// A time as it reads best: 6 significant digits when they give it back exactly, else 17.
std::string readable(double value)
{
  std::ostringstream s;
  s << value;
  if (std::strtod(s.str().c_str(), nullptr) != value)
  {
    s.str("");
    s.precision(std::numeric_limits<double>::max_digits10);
    s << value;
  }
  return s.str();
}

bool exists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The folder part of a path with its slash ("" for a bare name).
std::string folderOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// A dataset file read (XML or legacy .vtk), or nullptr with a message.
vtkSmartPointer<vtkDataSet> readDataSet(const std::string& path, std::string& error)
{
  if (!exists(path))
  {
    error = "no such file '" + path + "'";
    return nullptr;
  }
  vtkSmartPointer<vtkDataSet> data;
  if (endsWith(path, ".vtk"))
  {
    vtkNew<vtkDataSetReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = vtkDataSet::SafeDownCast(reader->GetOutput());
  }
  if (!data || data->GetNumberOfCells() == 0)
  {
    error = "'" + path + "' could not be read as a dataset with cells";
    return nullptr;
  }
  return data;
}

// The steps a .pvd lists, or false with a message.
bool stepsOfCollection(const std::string& path, std::vector<StepFile>& steps, std::string& error)
{
  if (!exists(path))
  {
    error = "no such file '" + path + "'";
    return false;
  }
  // The parser's own messages are not printed: the one below says what went wrong.
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<vtkCallbackCommand> quiet;
  parser->AddObserver(vtkCommand::ErrorEvent, quiet);
  parser->SetFileName(path.c_str());
  vtkXMLDataElement* root = parser->Parse() ? parser->GetRootElement() : nullptr;
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!collection)
  {
    error = "'" + path + "' is not a .pvd collection (no VTKFile/Collection element)";
    return false;
  }
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* entry = collection->GetNestedElement(i);
    if (!entry->GetName() || std::string(entry->GetName()) != "DataSet")
    {
      continue;
    }
    const char* file = entry->GetAttribute("file");
    double time = 0.0;
    if (!file || !entry->GetScalarAttribute("timestep", time) || !std::isfinite(time))
    {
      error = "'" + path + "': DataSet entry " + std::to_string(i) +
        " needs a file and a finite timestep attribute";
      return false;
    }
    const std::string name(file);
    steps.push_back({ time, !name.empty() && name[0] == '/' ? name : folderOf(path) + name });
  }
  if (steps.empty())
  {
    error = "'" + path + "' lists no DataSet";
    return false;
  }
  return true;
}

// A pattern's one integer conversion "%d", "%4d" or "%04d": the text around it and the
// zero-padded width; false when `pattern` has no '%' or is not such a pattern.
bool splitPattern(
  const std::string& pattern, std::string& prefix, int& width, bool& zeros, std::string& suffix)
{
  const std::size_t percent = pattern.find('%');
  if (percent == std::string::npos)
  {
    return false;
  }
  std::size_t i = percent + 1;
  zeros = i < pattern.size() && pattern[i] == '0';
  std::size_t digits = i;
  while (digits < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[digits])))
  {
    ++digits;
  }
  if (digits >= pattern.size() || pattern[digits] != 'd' ||
    pattern.find('%', digits) != std::string::npos)
  {
    return false;
  }
  width = digits > i ? std::atoi(pattern.substr(i, digits - i).c_str()) : 0;
  prefix = pattern.substr(0, percent);
  suffix = pattern.substr(digits + 1);
  return true;
}

std::string numbered(
  const std::string& prefix, int width, bool zeros, const std::string& suffix, long number)
{
  std::string digits = std::to_string(number);
  if (static_cast<int>(digits.size()) < width)
  {
    digits.insert(0, width - digits.size(), zeros ? '0' : ' ');
  }
  return prefix + digits + suffix;
}

// The files a pattern matches (from 0, or from 1 without a file 0, to the first gap).
bool filesOfPattern(const std::string& pattern, std::vector<std::string>& files, std::string& error)
{
  std::string prefix, suffix;
  int width = 0;
  bool zeros = false;
  if (!splitPattern(pattern, prefix, width, zeros, suffix))
  {
    error =
      "'" + pattern + "' is not a file pattern with one integer conversion such as %04d or %d";
    return false;
  }
  long number = exists(numbered(prefix, width, zeros, suffix, 0)) ? 0 : 1;
  for (std::string file; exists(file = numbered(prefix, width, zeros, suffix, number)); ++number)
  {
    files.push_back(file);
  }
  if (files.empty())
  {
    error = "no file matches the pattern '" + pattern + "' (looked for '" +
      numbered(prefix, width, zeros, suffix, 0) + "' and '" +
      numbered(prefix, width, zeros, suffix, 1) + "')";
    return false;
  }
  return true;
}

// The field data array TimeValue of a dataset, or false.
bool timeValueOf(vtkDataSet* data, double& time)
{
  vtkDataArray* array =
    data->GetFieldData() ? data->GetFieldData()->GetArray("TimeValue") : nullptr;
  if (!array || array->GetNumberOfTuples() < 1 || array->GetNumberOfComponents() < 1)
  {
    return false;
  }
  time = array->GetComponent(0, 0);
  return std::isfinite(time);
}
} // namespace

vtkBezmeshFlowSeries::vtkBezmeshFlowSeries() = default;
vtkBezmeshFlowSeries::~vtkBezmeshFlowSeries() = default;

std::unique_ptr<vtkBezmeshFlowSeries> vtkBezmeshFlowSeries::FromDataSets(
  const std::vector<vtkDataSet*>& steps, const std::vector<double>& times,
  const std::string& arrayName, std::string& error)
{
  std::vector<std::string> labels;
  for (const double t : times)
  {
    labels.push_back("the step at t = " + readable(t));
  }
  return Make(steps, times, labels, arrayName, error);
}

std::unique_ptr<vtkBezmeshFlowSeries> vtkBezmeshFlowSeries::Make(
  const std::vector<vtkDataSet*>& steps, const std::vector<double>& times,
  const std::vector<std::string>& labels, const std::string& arrayName, std::string& error)
{
  if (steps.empty() || steps.size() != times.size())
  {
    error = "a flow series needs one time per step and at least one step";
    return nullptr;
  }
  for (std::size_t k = 0; k < times.size(); ++k)
  {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
    {
      error = "the times of a flow series must be finite and increasing: " + labels[k] +
        (k > 0 ? " comes after " + labels[k - 1] : std::string(" is not finite"));
      return nullptr;
    }
  }
  std::unique_ptr<vtkBezmeshFlowSeries> series(new vtkBezmeshFlowSeries);
  series->Times = times;
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    std::unique_ptr<vtkBezmeshDataSetField> field =
      vtkBezmeshDataSetField::Create(steps[k], arrayName, error);
    if (!field)
    {
      if (steps.size() > 1)
      {
        error = labels[k] + ": " + error;
      }
      return nullptr;
    }
    series->Steps.push_back(std::move(field));
  }
  return series;
}

std::unique_ptr<vtkBezmeshFlowSeries> vtkBezmeshFlowSeries::FromFile(const std::string& fileName,
  const std::vector<double>& patternTimes, const std::string& arrayName, std::string& error)
{
  const bool collection = endsWith(fileName, ".pvd");
  const bool pattern = !collection && fileName.find('%') != std::string::npos;
  if (!patternTimes.empty() &&
    (!pattern || patternTimes.size() != 2 || !std::isfinite(patternTimes[0]) ||
      !std::isfinite(patternTimes[1]) || !(patternTimes[1] > 0.0)))
  {
    error = pattern ? "the times of a pattern are t0,dt with dt > 0 and both finite"
                    : "times are given for a file pattern only, not for '" + fileName + "'";
    return nullptr;
  }
  std::vector<StepFile> files;
  if (collection)
  {
    if (!stepsOfCollection(fileName, files, error))
    {
      return nullptr;
    }
    std::stable_sort(files.begin(), files.end(),
      [](const StepFile& a, const StepFile& b) { return a.Time < b.Time; });
    for (std::size_t k = 1; k < files.size(); ++k)
    {
      if (files[k].Time == files[k - 1].Time)
      {
        error = "'" + fileName + "' has two DataSet entries at the time " +
          readable(files[k].Time) + " ('" + files[k - 1].FileName + "', '" + files[k].FileName +
          "'): a step of several parts is not supported";
        return nullptr;
      }
    }
  }
  else if (pattern)
  {
    std::vector<std::string> names;
    if (!filesOfPattern(fileName, names, error))
    {
      return nullptr;
    }
    for (std::size_t k = 0; k < names.size(); ++k)
    {
      const double time = patternTimes.empty() ? std::numeric_limits<double>::quiet_NaN()
                                               : patternTimes[0] + k * patternTimes[1];
      files.push_back({ time, names[k] });
    }
  }
  else
  {
    files.push_back({ 0.0, fileName });
  }

  std::vector<vtkSmartPointer<vtkDataSet>> data;
  std::vector<double> times;
  for (const StepFile& file : files)
  {
    vtkSmartPointer<vtkDataSet> step = readDataSet(file.FileName, error);
    if (!step)
    {
      return nullptr;
    }
    double time = file.Time;
    if (pattern && patternTimes.empty() && !timeValueOf(step, time))
    {
      error = "'" + file.FileName +
        "' has no finite TimeValue field data: give the pattern's times as t0,dt";
      return nullptr;
    }
    data.push_back(step);
    times.push_back(time);
  }
  std::vector<vtkDataSet*> steps;
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < data.size(); ++k)
  {
    steps.push_back(data[k]);
    labels.push_back("'" + files[k].FileName + "' (t = " + readable(times[k]) + ")");
  }
  return Make(steps, times, labels, arrayName, error);
}

std::string vtkBezmeshFlowSeries::CheckTimes(double begin, double end) const
{
  if (this->isSteady() || (begin >= this->Times.front() && end <= this->Times.back()))
  {
    return std::string();
  }
  return "the flow is needed over [" + readable(begin) + ", " + readable(end) +
    "], outside the time steps [" + readable(this->Times.front()) + ", " +
    readable(this->Times.back()) + "] of its time series (a series is not extrapolated)";
}

void vtkBezmeshFlowSeries::Interval(double t, std::size_t& k, double& s) const
{
  const std::size_t last = this->Times.size() - 1;
  const std::size_t upper = static_cast<std::size_t>(
    std::upper_bound(this->Times.begin(), this->Times.end(), t) - this->Times.begin());
  k = std::min(upper == 0 ? 0 : upper - 1, last - 1);
  s = (t - this->Times[k]) / (this->Times[k + 1] - this->Times[k]);
}

namespace
{
// The sample of the blend (1 - s) a + s b: the first failed sample, if any, as it is.
bezmesh::FieldSample blend(const bezmesh::FieldSample& a, const bezmesh::FieldSample& b, double s)
{
  if (a.status != bezmesh::SampleStatus::Ok)
  {
    return a;
  }
  if (b.status != bezmesh::SampleStatus::Ok)
  {
    return b;
  }
  bezmesh::FieldSample out;
  out.velocity = (1.0 - s) * a.velocity + s * b.velocity;
  return out;
}

bezmesh::FieldSample outsideTimes(double t)
{
  bezmesh::FieldSample out;
  out.velocity = bezmesh::Point2::Constant(std::numeric_limits<double>::quiet_NaN());
  out.status =
    std::isfinite(t) ? bezmesh::SampleStatus::OutOfDomain : bezmesh::SampleStatus::NonFinite;
  return out;
}
} // namespace

bezmesh::FieldSample vtkBezmeshFlowSeries::sample(const bezmesh::Point2& x, double t) const
{
  bezmesh::FieldSample out;
  this->sampleBatch(&x, 1, t, &out);
  return out;
}

void vtkBezmeshFlowSeries::sampleBatch(
  const bezmesh::Point2* x, std::size_t n, double t, bezmesh::FieldSample* out) const
{
  if (this->isSteady())
  {
    this->Steps[0]->sampleBatch(x, n, t, out);
    return;
  }
  if (!(t >= this->Times.front() && t <= this->Times.back()))
  {
    std::fill(out, out + n, outsideTimes(t));
    return;
  }
  std::size_t k = 0;
  double s = 0.0;
  this->Interval(t, k, s);
  this->Steps[k]->sampleBatch(x, n, t, out);
  if (s == 0.0)
  {
    return; // u_k itself
  }
  std::vector<bezmesh::FieldSample> next(n);
  this->Steps[k + 1]->sampleBatch(x, n, t, next.data());
  for (std::size_t i = 0; i < n; ++i)
  {
    out[i] = blend(out[i], next[i], s);
  }
}

bezmesh::Point2 vtkBezmeshFlowSeries::velocity(const bezmesh::Point2& x, double t) const
{
  return this->sample(x, t).velocity;
}
