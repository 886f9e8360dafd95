#pragma once
// The shipped files a program option may name instead of a path: `--task handwheel` is
// models/tasks/handwheel.csv, `--sweep spartan_workspace_map` models/sweeps/... (ModelFiles.h
// says which models folder). A mistyped name lists the shipped ones, so the user sees what
// exists instead of a hint about EMUSIM_MODELS_DIR.
#include <string>
#include <vector>

namespace emusim {

// The names (file names without .csv) of the CSV files in models/<folder>/, sorted; empty if
// the folder does not exist.
std::vector<std::string> shippedNames(const std::string& folder);

// `value` of option `option` (e.g. "--task"): a path (it holds a '/' or ".csv") as it is, else the
// shipped file models/<folder>/<value>.csv. An unknown name is a UsageError listing the shipped
// names (`what`, e.g. "task", names them); a missing models/<folder> an Error naming it.
std::string shippedFileOrPath(const std::string& option, const std::string& value, const std::string& folder,
                              const std::string& what);

}  // namespace emusim
