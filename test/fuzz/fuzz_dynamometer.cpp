// Fuzz target: a dynamometer recording (time_s,angle_deg,torque_Nm) through the reader, the
// identification (reversals, branch fits, exponent, surface) and a replay of the result.
#include "FuzzSupport.h"
#include "emusim/suitmodel/RecordingReplay.h"
#include "emusim/suitmodel/SuitJointIdentification.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = emusim::fuzz::scratchFile(data, size, "dynamometer.csv");
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::DynamometerRecording rec = emusim::DynamometerRecording::readFile(path);
    emusim::IdentificationOptions options;
    // Same cap as the surfaces of the other targets (see cappedSpacing_deg).
    double lo = rec.angle_rad.front(), hi = lo;
    for (double a : rec.angle_rad) lo = std::min(lo, a), hi = std::max(hi, a);
    options.gridSpacing_deg = emusim::fuzz::cappedSpacing_deg(lo, hi);
    const emusim::SuitJointIdentification id = emusim::SuitJointIdentification::fromRecording(rec, options);
    const emusim::PreisachModel model(id.surface());
    emusim::fuzz::trace(model);
    (void)emusim::RecordingReplay::run(model, rec, id.initialBranch());
  });
  return 0;
}
