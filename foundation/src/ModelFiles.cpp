#include "emusim/foundation/ModelFiles.h"

#include "emusim/foundation/Error.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace emusim {
namespace {

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// An object of this library, whose address dladdr maps back to the library file.
const char libraryAnchor = 0;

// <folder of this shared library>/EMUSIM_LIBDIR_TO_MODELS if that folder exists, else "".
std::string modelsBesideLibrary() {
  Dl_info info{};
  if (dladdr(&libraryAnchor, &info) == 0 || !info.dli_fname || !*info.dli_fname) return "";
  std::error_code ec;
  const std::filesystem::path library = std::filesystem::absolute(info.dli_fname, ec);
  if (ec) return "";
  const std::filesystem::path models =
      (library.parent_path() / EMUSIM_LIBDIR_TO_MODELS).lexically_normal();
  return std::filesystem::is_directory(models, ec) ? models.string() : "";
}

}  // namespace

std::string modelsDirectory() {
  if (const char* env = std::getenv("EMUSIM_MODELS_DIR"); env && *env) return env;
  if (const std::string installed = modelsBesideLibrary(); !installed.empty()) return installed;
  return EMUSIM_SOURCE_MODELS_DIR;
}

std::string modelFile(const std::string& relativePath) {
  const std::string path = modelsDirectory() + "/" + relativePath;
  if (!exists(path))
    throw Error("model file '" + relativePath + "' not found at " + path +
                " (set EMUSIM_MODELS_DIR to the models directory)");
  return path;
}

}  // namespace emusim
