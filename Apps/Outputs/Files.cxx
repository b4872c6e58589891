// SPDX-License-Identifier: BSD-3-Clause
#include "Files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace bezmesh_outputs
{
namespace
{
const char* const PartialSuffix = ".partial";

bool endsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// Writes all of `contents` to the open descriptor; false (errno set) on an error.
bool writeAll(int descriptor, const std::string& contents)
{
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0)
  {
    const ssize_t written = ::write(descriptor, data, left);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}
} // namespace

bool exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

bool isDirectory(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

void makeDirectory(const std::string& path)
{
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1))
  {
    const std::string prefix = path.substr(0, slash);
    if (!prefix.empty() && !exists(prefix) && ::mkdir(prefix.c_str(), 0777) != 0)
    {
      throw OutputError("cannot create the output folder '" + path + "'");
    }
    if (slash == std::string::npos)
    {
      return;
    }
  }
}

std::string directoryOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string nameOf(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool readFile(const std::string& path, std::string& contents)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  contents = bytes.str();
  return !in.bad();
}

std::string partialPath(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  return folder + "." + nameOf(path) + PartialSuffix;
}

void writeFileAtomically(const std::string& path, const std::string& contents)
{
  const std::string partial = partialPath(path);
  std::string failure;
  const int descriptor = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (descriptor < 0)
  {
    failure = std::strerror(errno);
  }
  else
  {
    if (!writeAll(descriptor, contents))
    {
      failure = std::strerror(errno);
    }
    if (::close(descriptor) != 0 && failure.empty())
    {
      failure = std::strerror(errno);
    }
  }
  if (failure.empty() && ::rename(partial.c_str(), path.c_str()) != 0)
  {
    failure = std::strerror(errno);
  }
  if (!failure.empty())
  {
    ::unlink(partial.c_str());
    throw OutputError("cannot write " + path + ": " + failure);
  }
}

void removeFile(const std::string& path)
{
  if (::unlink(path.c_str()) != 0 && errno != ENOENT)
  {
    throw OutputError("cannot remove " + path + ": " + std::strerror(errno));
  }
}

void removePartialFiles(const std::string& directory)
{
  DIR* folder = ::opendir(directory.c_str());
  if (!folder)
  {
    return;
  }
  std::vector<std::string> partial;
  while (const dirent* entry = ::readdir(folder))
  {
    const std::string name = entry->d_name;
    if (name.size() > 1 && name[0] == '.' && endsWith(name, PartialSuffix))
    {
      partial.push_back(name);
    }
  }
  ::closedir(folder);
  for (const std::string& name : partial)
  {
    removeFile(directory + "/" + name);
  }
}

} // namespace bezmesh_outputs
