// Fuzz target: task files (models/tasks/*.csv) through their public loader, loadTaskFile
// (emusim::tasks; this target only reads and checks the file, it builds no scene).
#include "FuzzSupport.h"
#include "emusim/tasks/TaskDefinition.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "task.csv");
  emusim::fuzz::expectCleanRejection([&] { (void)emusim::loadTaskFile(path); });
  return 0;
}
