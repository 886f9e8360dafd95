#pragma once
// The one way emusim reads an input file (tables, task, sweep and model files, URDF and XML):
// all of it into memory, after checking that it is a text file emusim can read, so that a bad
// path gets one error naming the file and what is wrong instead of a parser's guess.
#include <cstddef>
#include <string>

namespace emusim {

// The largest input file read (bytes): 512 MiB. The largest inputs are recorded or generated
// motion files of tens of MB (the shipped models are all under 1 MB); a table is held in memory
// about twice over while parsed, so this bounds a run's memory to a few GB, and a device or a
// runaway file (e.g. /dev/zero behind a symlink) is refused instead of filling memory.
constexpr std::size_t kMaxTextFileBytes = std::size_t{512} << 20;

// All of `path` (a symlink to a regular file is followed). `what` names the file's role in the
// messages ("CSV file", "URDF file"). Throws emusim::Error "<path>: the <what> ..." when the file
// cannot be opened, is not a regular file (a directory, a device, a pipe), is larger than
// kMaxTextFileBytes, is empty, contains a NUL byte (line given: text files have none) or uses
// CR-only line endings (old Mac OS). LF and CRLF files are read as they are.
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace emusim
