#pragma once
// The shipped major-loop files of the suit joints, under the models folder (ModelFiles.h).
#include <string>

namespace emusim {

// The major-loop file of a named suit joint ("elbow", "shoulder", "knee", "ankle":
// models/emu/<joint>.csv) or, if `joint` contains a '/' or ends in ".csv", `joint` itself.
// Unknown names get an error listing the known ones.
std::string majorLoopFileForJoint(const std::string& joint);

}  // namespace emusim
