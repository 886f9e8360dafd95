#include "emusim/foundation/ShippedFiles.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/UsageError.h"

#include <algorithm>
#include <filesystem>

namespace emusim {

std::vector<std::string> shippedNames(const std::string& folder) {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(fs::path(modelsDirectory()) / folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".csv") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string shippedFileOrPath(const std::string& option, const std::string& value, const std::string& folder,
                              const std::string& what) {
  if (value.find('/') != std::string::npos || value.find(".csv") != std::string::npos) return value;
  const std::string dir = modelsDirectory() + "/" + folder;
  const std::vector<std::string> names = shippedNames(folder);
  if (names.empty())
    throw Error(option + " " + printable(value) + ": no shipped " + what + " files in " + dir +
                " (set EMUSIM_MODELS_DIR to the models directory, or give a path)");
  if (std::find(names.begin(), names.end(), value) != names.end()) return dir + "/" + value + ".csv";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw UsageError{option + " '" + printable(value) + "' is neither a file path nor a shipped " + what + "; shipped " +
                   what + "s: " + list};
}

}  // namespace emusim
