#include "emusim/suitmodel/ModelFiles.h"

#include "emusim/Error.h"

#include <cstdlib>
#include <fstream>
#include <vector>

namespace emusim {
namespace {
bool exists(const std::string& path) { return std::ifstream(path).good(); }

const std::vector<std::string>& knownJoints() {
  static const std::vector<std::string> joints{"elbow", "shoulder", "knee", "ankle"};
  return joints;
}
}  // namespace

std::string modelsDirectory() {
  if (const char* env = std::getenv("EMUSIM_MODELS_DIR"); env && *env) return env;
  if (exists(std::string(EMUSIM_INSTALL_MODELS_DIR) + "/emu/elbow.csv")) return EMUSIM_INSTALL_MODELS_DIR;
  return EMUSIM_SOURCE_MODELS_DIR;
}

std::string modelFile(const std::string& relativePath) {
  const std::string path = modelsDirectory() + "/" + relativePath;
  if (!exists(path))
    throw Error("model file '" + relativePath + "' not found at " + path +
                " (set EMUSIM_MODELS_DIR to the models directory)");
  return path;
}

std::string majorLoopFileForJoint(const std::string& joint) {
  const bool isPath = joint.find('/') != std::string::npos ||
                      (joint.size() > 4 && joint.compare(joint.size() - 4, 4, ".csv") == 0);
  if (isPath) return joint;
  for (const auto& known : knownJoints())
    if (joint == known) return modelFile("emu/" + joint + ".csv");
  std::string list;
  for (const auto& known : knownJoints()) list += (list.empty() ? "" : ", ") + known;
  throw Error("unknown suit joint '" + printable(joint) + "' (known: " + list + ", or a path to a major-loop CSV)");
}

}  // namespace emusim
