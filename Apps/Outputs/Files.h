// Files and folders of a run's outputs, and the error their writers throw.
#ifndef bezmesh_outputs_Files_h
#define bezmesh_outputs_Files_h

#include <stdexcept>
#include <string>

namespace bezmesh_outputs
{

// An output that cannot be written or read back; the message names the file.
struct OutputError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

bool exists(const std::string& path);

// mkdir -p; throws OutputError naming `path` when a folder cannot be made.
void makeDirectory(const std::string& path);

// The folder part of a path ("." for a bare name).
std::string directoryOf(const std::string& path);

} // namespace bezmesh_outputs

#endif
