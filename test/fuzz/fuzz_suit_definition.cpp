// Fuzz target: a suit definition (models/emu/suit.csv) beside copies of the shipped loops, so
// that its loop file names resolve.
#include "FuzzSupport.h"
#include "emusim/suitmodel/SuitDefinition.h"

#include <filesystem>

namespace {
std::string folder() {
  static const std::string dir = [] {
    const std::string d = "/tmp/emusim_fuzz_suit_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    for (const char* loop : {"elbow.csv", "shoulder.csv", "knee.csv", "ankle.csv"})
      std::filesystem::copy_file(std::string(EMUSIM_FUZZ_MODELS_DIR) + "/emu/" + loop, d + "/" + loop,
                                 std::filesystem::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "suit.csv", folder());
  emusim::fuzz::expectCleanRejection([&] { (void)emusim::SuitDefinition::readFile(path); });
  return 0;
}
