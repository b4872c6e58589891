// SPDX-License-Identifier: BSD-3-Clause
#include "FrameSeries.h"

#include "ExactText.h"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace bezmesh_outputs
{
namespace
{
// The value of attribute `name` in an XML element's text, or empty.
std::string attribute(const std::string& element, const std::string& name)
{
  const std::string key = " " + name + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string::npos)
  {
    return std::string();
  }
  const std::size_t begin = at + key.size();
  const std::size_t end = element.find('"', begin);
  return end == std::string::npos ? std::string() : element.substr(begin, end - begin);
}
} // namespace

std::string frameChecksum(const std::string& bytes)
{
  std::uint64_t hash = 14695981039346656037ULL; // the FNV-1a offset basis and prime
  for (const char byte : bytes)
  {
    hash = (hash ^ static_cast<unsigned char>(byte)) * 1099511628211ULL;
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016" PRIx64, hash);
  return text;
}

std::string seriesText(const std::vector<FrameEntry>& entries)
{
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const FrameEntry& entry : entries)
  {
    pvd << "    <DataSet timestep=\"" << exactText(entry.time) << "\" part=\"0\" file=\""
        << entry.file << "\"";
    if (entry.bytes >= 0)
    {
      pvd << " bytes=\"" << entry.bytes << "\"";
    }
    if (!entry.checksum.empty())
    {
      pvd << " checksum=\"" << entry.checksum << "\"";
    }
    pvd << "/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  return pvd.str();
}

std::vector<FrameEntry> parseSeries(const std::string& text)
{
  std::vector<FrameEntry> entries;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.find("<DataSet ") == std::string::npos)
    {
      continue;
    }
    FrameEntry entry;
    entry.time = std::strtod(attribute(line, "timestep").c_str(), nullptr);
    entry.file = attribute(line, "file");
    const std::string bytes = attribute(line, "bytes");
    entry.bytes = bytes.empty() ? -1 : std::strtoll(bytes.c_str(), nullptr, 10);
    entry.checksum = attribute(line, "checksum");
    entries.push_back(entry);
  }
  return entries;
}

} // namespace bezmesh_outputs
