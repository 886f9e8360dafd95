#pragma once
// Internal to emusim::foundation: the table readers' one read of a whole file into memory.
#include <cstdio>
#include <string>

#include <sys/stat.h>

namespace emusim {
namespace detail {

// Reads all of `path` into `text` with one buffer sized from the file's length (a stream
// copied through an ostringstream costs two copies of a file of tens of megabytes). Returns
// false if the file cannot be opened. A read that fails part way (a directory) leaves what was
// read, as the stream copy did, so the parser's error says what is wrong with the text.
inline bool readWholeFile(const std::string& path, std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  text.clear();
  // A regular file's length sizes the string (a directory's or a pipe's says nothing).
  struct stat info {};
  if (fstat(fileno(f), &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0) {
    text.resize(static_cast<std::size_t>(info.st_size));  // read straight into it
    text.resize(std::fread(&text[0], 1, text.size(), f));
  }
  char chunk[1 << 16];  // what a file that grew, or has no length (a pipe), has beyond that
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) text.append(chunk, n);
  std::fclose(f);
  return true;
}

}  // namespace detail
}  // namespace emusim
