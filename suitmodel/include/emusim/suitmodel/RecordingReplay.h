#pragma once
// A suit-joint model replayed along a recording's angle sequence (PreisachModel::advance over
// every sample, from the given initial branch at the first angle) and its torque error.
#include "emusim/suitmodel/DynamometerRecording.h"
#include "emusim/suitmodel/PreisachModel.h"

#include <cstddef>
#include <vector>

namespace emusim {

struct RecordingReplay {
  std::vector<double> modelTorque_Nm;  // one per sample
  double rms_Nm = 0;                   // RMS of model - measured over all samples
  double max_Nm = 0;                   // largest |model - measured|
  std::size_t maxIndex = 0;            // sample of the largest error

  static RecordingReplay run(const PreisachModel& model, const DynamometerRecording& rec, InitialBranch initial);
};

}  // namespace emusim
