// Fuzz target: a measured reversal-curve file (reversal_angle_deg,angle_deg,torque_Nm) through
// the family checks, both surface interpolations and a short trace.
#include "FuzzSupport.h"
#include "emusim/suitmodel/PreisachModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "curves.csv");
  for (auto interpolation : {emusim::SurfaceInterpolation::Bilinear, emusim::SurfaceInterpolation::SmoothMonotone}) {
    emusim::fuzz::expectCleanRejection([&] {
      emusim::SurfaceOptions surface;
      surface.interpolation = interpolation;
      const emusim::PreisachModel m = emusim::PreisachModel::fromReversalCurveFile(path, surface);
      const double lo = m.surface().minAngle_rad(), hi = m.surface().maxAngle_rad();
      emusim::PreisachHistory h = m.makeHistory(emusim::InitialBranch::Descending, hi);
      for (double s : {0.3, 0.8, 0.1, 1.0}) (void)m.advance(h, lo + s * (hi - lo));
    });
  }
  return 0;
}
