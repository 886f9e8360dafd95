#pragma once
// Writes a whole file or nothing: the text goes to `<path>.partial`, which is renamed
// onto `path` only once complete, so a failed run never leaves a half-written result.
#include <string>

namespace emusim {

// Throws emusim::Error naming the path if the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace emusim
