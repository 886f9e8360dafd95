// Fuzz target: a major-loop file (models/emu/<joint>.csv) through both generated families,
// the Everett surface and a short trace.
#include "FuzzSupport.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/PreisachModel.h"

#include <algorithm>
#include <memory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "loop.csv");
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::MajorLoop loop = emusim::MajorLoop::fromCsvFile(path);
    for (auto construction : {emusim::FamilyConstruction::PowerLaw, emusim::FamilyConstruction::ThesisAppendixA}) {
      emusim::fuzz::expectCleanRejection([&] {
        emusim::FamilyOptions family;
        family.construction = construction;
        emusim::SurfaceOptions surface;
        surface.nodeSpacing_deg = emusim::fuzz::cappedSpacing_deg(loop.minAngle_rad(), loop.maxAngle_rad());
        family.curveSpacing_deg = surface.nodeSpacing_deg;
        const emusim::PreisachModel m(std::make_shared<const emusim::EverettSurface>(emusim::EverettSurface::fromFamily(
                                          emusim::TransitionFamily::generate(loop, family), surface)),
                                      emusim::HistoryOptions{});
        emusim::fuzz::trace(m);
      });
    }
  });
  return 0;
}
