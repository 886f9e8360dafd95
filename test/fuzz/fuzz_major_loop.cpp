// Fuzz target: a major-loop file (models/emu/<joint>.csv) through both generated families,
// the Everett surface and a short trace.
#include "FuzzSupport.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/PreisachModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "loop.csv");
  for (auto construction : {emusim::FamilyConstruction::PowerLaw, emusim::FamilyConstruction::ThesisAppendixA}) {
    emusim::fuzz::expectCleanRejection([&] {
      emusim::FamilyOptions family;
      family.construction = construction;
      const emusim::PreisachModel m = emusim::PreisachModel::fromMajorLoopFile(path, family);
      const double lo = m.surface().minAngle_rad(), hi = m.surface().maxAngle_rad();
      emusim::PreisachHistory h = m.makeHistory(emusim::InitialBranch::Ascending, lo);
      for (double s : {0.5, 0.2, 0.9, 0.4, 1.0, 0.0}) (void)m.advance(h, lo + s * (hi - lo));
    });
  }
  return 0;
}
