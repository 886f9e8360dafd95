// Fuzz target: an OpenSim .sto/.mot file (StorageTable), read and written back.
#include "FuzzSupport.h"
#include "emusim/foundation/StorageTable.h"

#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::StorageTable t = emusim::StorageTable::parse(emusim::fuzz::text(data, size), "fuzz.sto");
    for (const std::string& l : t.labels) (void)t.columnIndex(l);
    // What was read must be written back and read again identically, or refused cleanly.
    const std::string path = emusim::fuzz::scratchFile(nullptr, 0, "out.sto");
    emusim::fuzz::expectCleanRejection([&] {
      t.writeFile(path);
      const emusim::StorageTable back = emusim::StorageTable::readFile(path);
      if (back.rows != t.rows || back.labels != t.labels || back.inDegrees != t.inDegrees) __builtin_trap();
    });
    std::remove(path.c_str());
  });
  return 0;
}
