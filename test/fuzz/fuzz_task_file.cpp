// Fuzz target: the Spartan task definition (models/tasks/spartan_payload.csv) through its
// public loader, PayloadTaskOptions::fromTaskFile (emusim::tasks; this target only calls it).
#include "FuzzSupport.h"
#include "emusim/tasks/PayloadTaskOptions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "task.csv");
  emusim::fuzz::expectCleanRejection([&] { (void)emusim::PayloadTaskOptions::fromTaskFile(path); });
  return 0;
}
