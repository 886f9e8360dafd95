#pragma once
// Paths of the fixtures and bundled model files for the humanmodel tests.
#include <string>

namespace emusim_test {
inline std::string dataFile(const std::string& name) {
  return std::string(EMUSIM_TEST_DATA_DIR) + "/humanmodel/" + name;
}
inline std::string astronautFile(const std::string& name) {
  return std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/astronaut/" + name;
}
}  // namespace emusim_test
