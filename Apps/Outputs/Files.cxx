#include "Files.h"

#include <sys/stat.h>

namespace bezmesh_outputs
{

bool exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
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

} // namespace bezmesh_outputs
