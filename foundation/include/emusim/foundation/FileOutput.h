#pragma once
// Writes a whole file or nothing: the text goes to a hidden temporary file beside `path`
// (.<name>.emusim-partial-<pid>-<n>, created exclusively, so no file of the user's is ever
// truncated), which is renamed onto `path` only once complete; a failed run never leaves a
// half-written result.
#include <string>
#include <utility>
#include <vector>

namespace emusim {

// Throws emusim::Error naming the path if the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

// For a tool's single output file (`option` PATH, e.g. --output run.sto): throws emusim::Error
// unless PATH is absent or a regular file (not a link) whose first 4 KiB contain `signature`, a
// text only this tool writes into its files; and unless PATH is none of `inputs` (option, path):
// an output may never overwrite an input, nor a file the tool did not write.
void requireReplaceableFile(const std::string& option, const std::string& path, const std::string& signature,
                            const std::vector<std::pair<std::string, std::string>>& inputs);

}  // namespace emusim
