#pragma once
// Where emusim finds its data files (the models/ folder: suit loops, the astronaut, task
// files). This is the one lookup of the whole suite; HumanModel::findModelsDir() uses it too,
// so the suit and the astronaut always come from the same folder. The order:
//   1. $EMUSIM_MODELS_DIR, if set and not empty (an empty value counts as unset);
//   2. the models folder of the installation this library belongs to:
//      <folder of libemusim_foundation.so>/<libdir-to-datadir>/emusim/models, i.e.
//      <prefix>/share/emusim/models for the default layout. It is found relative to the
//      library file, so an installed prefix that is moved elsewhere still finds its own models;
//   3. the source tree the library was built from (<source>/models), for use from a build tree.
// The first folder that exists is used; no file in it is checked until it is asked for.
#include <string>

namespace emusim {

// The models directory in use (without trailing slash).
std::string modelsDirectory();

// Path of a file under the models directory, e.g. modelFile("emu/elbow.csv"); throws
// emusim::Error naming the path tried if it does not exist.
std::string modelFile(const std::string& relativePath);

}  // namespace emusim
