#pragma once
// Where emusim finds its data files (models/...): $EMUSIM_MODELS_DIR if set and not empty (an
// empty value counts as unset, for the astronaut too: HumanModel::findModelsDir), else the
// installed share/emusim/models, else the source tree the library was built from.
#include <string>

namespace emusim {

// The models directory in use (without trailing slash).
std::string modelsDirectory();

// Path of a file under the models directory, e.g. modelFile("emu/elbow.csv"); throws
// emusim::Error naming the places searched if it does not exist.
std::string modelFile(const std::string& relativePath);

// The major-loop file of a named suit joint ("elbow", "shoulder", "knee") or, if `joint`
// contains a '/' or ends in ".csv", `joint` itself. Unknown names get an error listing the
// known ones.
std::string majorLoopFileForJoint(const std::string& joint);

}  // namespace emusim
