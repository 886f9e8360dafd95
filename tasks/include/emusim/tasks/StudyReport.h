#pragma once
// report.md of the payload study: the thesis's Tables 4.1-4.3 with its values and ours side by
// side, and each qualitative finding of its sections 4.2 and 5.2-5.3 marked reproduced or not,
// with the rule used and a discussion of what rests on which estimate.
#include "emusim/tasks/StudyFiles.h"

#include <string>
#include <vector>

namespace emusim {

struct ConditionOutcome {
  std::string lowerBody, suit;          // "rigid"/"compliant", "unsuited"/"suited"
  const PayloadTaskResult* result = nullptr;
  std::vector<JointSummary> joints;     // summarizeJoints()
  double payloadDisplacement_m = 0, maxHandError_mm = 0, maxConstraintError = 0, maxPayloadResidual_N = 0;
  double replayMaxAngleError_deg = -1;  // < 0: not run
};

// thesisWorkCsv, thesisDifferentialCsv: models/tasks/spartan_thesis_*.csv.
std::string studyReportMarkdown(const std::vector<ConditionOutcome>& outcomes, const std::string& thesisWorkCsv,
                                const std::string& thesisDifferentialCsv, const std::string& setupText);

// checks.csv text: lower_body,suit,payload_displacement_m,max_hand_position_error_mm,
// max_constraint_error,max_payload_residual_N,replay_max_angle_error_deg
std::string checksCsv(const std::vector<ConditionOutcome>& outcomes);

}  // namespace emusim
