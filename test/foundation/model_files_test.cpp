// The one models-folder lookup (emusim/foundation/ModelFiles.h): $EMUSIM_MODELS_DIR first, an
// empty value counting as unset, then the installed folder beside the library, then the source
// tree. The installed case (and a moved prefix) is covered by the install test
// (foundation.install_tree_consumer_builds_and_runs); here the library runs from the build
// tree, where no share/emusim/models lies beside it.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/suitmodel/MajorLoopFile.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

namespace {

// Sets (or, with nullopt, unsets) EMUSIM_MODELS_DIR for one scope and restores it after.
class ModelsDirVariable {
public:
  explicit ModelsDirVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("EMUSIM_MODELS_DIR")) saved_ = old;
    if (value) ::setenv("EMUSIM_MODELS_DIR", value->c_str(), 1);
    else ::unsetenv("EMUSIM_MODELS_DIR");
  }
  ~ModelsDirVariable() {
    if (saved_) ::setenv("EMUSIM_MODELS_DIR", saved_->c_str(), 1);
    else ::unsetenv("EMUSIM_MODELS_DIR");
  }
  ModelsDirVariable(const ModelsDirVariable&) = delete;
  ModelsDirVariable& operator=(const ModelsDirVariable&) = delete;

private:
  std::optional<std::string> saved_;
};

namespace fs = std::filesystem;

const std::string kSourceModels = EMUSIM_MODELS_DIR_FOR_TESTS;

}  // namespace

TEST_CASE("Model lookup: without EMUSIM_MODELS_DIR a build tree uses its source tree's models",
          "[foundation]") {
  const ModelsDirVariable unset(std::nullopt);
  CHECK(fs::equivalent(emusim::modelsDirectory(), kSourceModels));
  CHECK(fs::equivalent(emusim::modelFile("emu/elbow.csv"), kSourceModels + "/emu/elbow.csv"));
}

TEST_CASE("Model lookup: EMUSIM_MODELS_DIR comes first, for the suit and the astronaut alike",
          "[foundation]") {
  // A copy with just the files asked for, so a hit cannot come from the source tree.
  const fs::path dir = fs::temp_directory_path() / ("emusim_models_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "emu");
  fs::create_directories(dir / "astronaut");
  fs::copy_file(kSourceModels + "/emu/elbow.csv", dir / "emu/elbow.csv");
  std::ofstream(dir / "astronaut/astronaut.urdf") << "<robot name='stub'/>\n";
  {
    const ModelsDirVariable set(dir.string());
    CHECK(emusim::modelsDirectory() == dir.string());
    CHECK(emusim::modelFile("emu/elbow.csv") == dir.string() + "/emu/elbow.csv");
    CHECK(emusim::majorLoopFileForJoint("elbow") == dir.string() + "/emu/elbow.csv");
    CHECK(emusim::HumanModel::findModelsDir() == dir.string());
    // The variable is taken as given: a file missing there is an error naming that folder,
    // not a silent fall-back to another tree.
    try {
      emusim::modelFile("emu/knee.csv");
      FAIL("expected an error for a file missing from EMUSIM_MODELS_DIR");
    } catch (const emusim::Error& e) {
      CHECK(std::string(e.what()).find(dir.string() + "/emu/knee.csv") != std::string::npos);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("Model lookup: an empty EMUSIM_MODELS_DIR counts as unset", "[foundation]") {
  std::string unsetDir;
  {
    const ModelsDirVariable unset(std::nullopt);
    unsetDir = emusim::modelsDirectory();
  }
  const ModelsDirVariable empty(std::string{});
  CHECK(emusim::modelsDirectory() == unsetDir);
  CHECK(emusim::HumanModel::findModelsDir() == unsetDir);
}
