// SPDX-License-Identifier: BSD-3-Clause
// Files and folders of a run's outputs, and the error their writers throw.
//
// Every output file is written aside and renamed (writeFileAtomically): a process killed
// at any instant leaves each file either as it was or as it is meant to be, never a part
// of it. The rename makes a file whole in the folder's listing; the bytes are not synced
// to the disk, so a power loss or a crash of the system (not of the process) may still
// lose the latest files.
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
bool isDirectory(const std::string& path);

// mkdir -p; throws OutputError naming `path` when a folder cannot be made.
void makeDirectory(const std::string& path);

// The folder part of a path ("." for a bare name), and the name after it.
std::string directoryOf(const std::string& path);
std::string nameOf(const std::string& path);

// The whole file; false when it cannot be read.
bool readFile(const std::string& path, std::string& contents);

// Replaces `path` by `contents` (see the file comment): the bytes go to
// partialPath(path), which is then renamed to `path`. Throws OutputError naming `path`.
void writeFileAtomically(const std::string& path, const std::string& contents);

// Removes `path` if it exists; throws OutputError when it exists and cannot be removed.
void removeFile(const std::string& path);

// Where writeFileAtomically puts the bytes of `path` first: ".NAME.partial" in its folder
// (hidden, and named so that no reader of the outputs takes it for one).
std::string partialPath(const std::string& path);

// Removes the partial files of `directory` (not of its subfolders), which only a writer
// killed before its rename leaves.
void removePartialFiles(const std::string& directory);

} // namespace bezmesh_outputs

#endif
