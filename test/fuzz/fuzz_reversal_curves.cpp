// Fuzz target: a measured reversal-curve file (reversal_angle_deg,angle_deg,torque_Nm) through
// the family checks, both surface interpolations and a short trace.
#include "FuzzSupport.h"
#include "emusim/suitmodel/PreisachModel.h"

#include <memory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "curves.csv");
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::TransitionFamily family = emusim::TransitionFamily::fromCsvFile(path);
    for (auto interpolation : {emusim::SurfaceInterpolation::Bilinear, emusim::SurfaceInterpolation::SmoothMonotone}) {
      emusim::fuzz::expectCleanRejection([&] {
        emusim::SurfaceOptions surface;
        surface.interpolation = interpolation;
        surface.nodeSpacing_deg = emusim::fuzz::cappedSpacing_deg(family.minAngle_rad(), family.maxAngle_rad());
        const emusim::PreisachModel m(
            std::make_shared<const emusim::EverettSurface>(emusim::EverettSurface::fromFamily(family, surface)),
            emusim::HistoryOptions{});
        emusim::fuzz::trace(m);
      });
    }
  });
  return 0;
}
