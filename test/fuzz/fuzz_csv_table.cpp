// Fuzz target: the CSV reader every data file goes through (CsvTable), and every accessor.
#include "FuzzSupport.h"
#include "emusim/foundation/CsvTable.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::CsvTable t = emusim::CsvTable::parse(emusim::fuzz::text(data, size), "fuzz.csv");
    for (const std::string& name : t.header()) {
      (void)t.textColumn(name);
      emusim::fuzz::expectCleanRejection([&] { (void)t.column(name); });
    }
    (void)t.columnIndex("angle_deg");
  });
  return 0;
}
