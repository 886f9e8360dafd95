#pragma once
// Internal to emusim::foundation: the table readers' one read of a whole file into memory.
#include <cstdio>
#include <string>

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
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (size > 0) text.reserve(static_cast<std::size_t>(size));
    std::rewind(f);
  }
  char chunk[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) text.append(chunk, n);
  std::fclose(f);
  return true;
}

}  // namespace detail
}  // namespace emusim
