#pragma once
// The report of an identification (identify_suit_joint): a Markdown page for a reader and a
// CSV `quantity,value,unit,meaning` of the same numbers for a script.
#include "emusim/suitmodel/IdentificationOptions.h"
#include "emusim/suitmodel/RecordingReplay.h"
#include "emusim/suitmodel/SuitJointIdentification.h"

#include <string>

namespace emusim {

struct IdentificationReport {
  std::string joint, dataFile, majorLoopFile, reversalCurveFile;  // file names as written
  IdentificationOptions options;
  const SuitJointIdentification* identification = nullptr;
  RecordingReplay replay;  // of the model read back from the written files

  // One sentence on the model's origin (measured exponent or generated family); also printed.
  std::string modelSummary() const;
  std::string markdown() const;
  std::string csv() const;
};

}  // namespace emusim
