#include "emusim/suitmodel/MajorLoopFile.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"

#include <vector>

namespace emusim {
namespace {
const std::vector<std::string>& knownJoints() {
  static const std::vector<std::string> joints{"elbow", "shoulder", "knee", "ankle"};
  return joints;
}
}  // namespace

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
