#include "emusim/suitmodel/RecordingReplay.h"

#include <cmath>

namespace emusim {

RecordingReplay RecordingReplay::run(const PreisachModel& model, const DynamometerRecording& rec, InitialBranch initial) {
  RecordingReplay r;
  PreisachHistory history = model.makeHistory(initial, rec.angle_rad.front());
  double sum = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const double torque = model.advance(history, rec.angle_rad[i]);
    const double error = torque - rec.torque_Nm[i];
    r.modelTorque_Nm.push_back(torque);
    sum += error * error;
    if (std::abs(error) > r.max_Nm) r.max_Nm = std::abs(error), r.maxIndex = i;
  }
  r.rms_Nm = std::sqrt(sum / static_cast<double>(rec.size()));
  return r;
}

}  // namespace emusim
