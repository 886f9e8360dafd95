#pragma once
// report.md of the payload study. It opens with a five-line headline (findings reproduced, how
// robust, what rests on estimates, the suit's premium of the two totals, the premium form), from
// the same findings and totals as the body; then the thesis's Tables 4.1-4.3 with its values as printed and
// ours side by side, each qualitative finding of its sections 4.2 and 5.2-5.3 tested by a stated
// rule, the start-up evidence, and a discussion of what rests on which estimate. Optionally the
// sensitivity of every finding to the estimated parameters (SensitivityStudy.h).
#include "emusim/spartan/StudyFiles.h"

#include <string>
#include <vector>

namespace emusim {

struct ConditionOutcome {
  std::string lowerBody, suit;          // "rigid"/"compliant", "unsuited"/"suited"
  const TaskResult* result = nullptr;
  std::vector<JointSummary> joints;     // summarizeJoints()
  double payloadDisplacement_m = 0, maxHandError_mm = 0, maxConstraintError = 0, maxPayloadResidual_N = 0;
  double replayMaxAngleError_deg = -1;  // < 0: not run
};

// Summaries and self-checks of one condition's result (which must outlive the outcome).
ConditionOutcome makeConditionOutcome(const TaskResult& result, const std::string& lowerBody,
                                      const std::string& suit);

// One qualitative finding of the thesis, tested on our numbers by a stated rule.
struct Finding {
  int number = 0;       // 1..10, fixed whatever conditions ran
  std::string thesis;   // what the thesis says, with its section
  std::string rule;     // the rule applied to our numbers
  std::string ours;     // our numbers
  bool holds = false;
};
// The findings whose conditions are present in `outcomes`, by number.
std::vector<Finding> evaluateFindings(const std::vector<ConditionOutcome>& outcomes);

// Work summed over the thesis's joints: Table "4.1" = shoulder + elbow, "4.3" = ankle, knee,
// hip, shoulder, elbow, wrist (right side; the lumbar is in neither thesis total).
double thesisTotalWork_J(const ConditionOutcome& outcome, const std::string& table);

// Below this the premium of a work value is not formed ("--"): the thesis prints work to 0.01 J.
constexpr double kPremiumBaseThreshold_J = 0.01;
// The suit's premium, the report's one form of it: the ratio suited / unsuited ("14.8x"; below 1x
// the suited condition does less work), or "--" if either value is below the threshold.
std::string premiumText(double suited, double unsuited, double threshold);

// Start-up evidence of one condition: the largest |joint torque| over all coordinates in the
// first `window_s` and after it, and the work (reported joints, integral |P|) in the window and
// in total.
struct StartUpCheck {
  double maxTorqueEarly_Nm = 0, maxTorqueLate_Nm = 0;
  std::string worstCoordinate;           // the coordinate with the largest early/late ratio
  double worstRatio = 0;                 // its max early / max late (coordinates above the floor)
  double workEarly_J = 0, workTotal_J = 0;
  double maxAbsUDotAtStart = 0;          // rad/s^2 over the human coordinates, frame 0
  double maxStartShift_deg = 0;          // largest |start - thesis posture| over the coordinates
  std::string maxStartShiftCoordinate;
};
// Coordinates whose late maximum is below floor_Nm are left out of the ratio (a ratio of two
// near-zero torques says nothing).
StartUpCheck checkStartUp(const ConditionOutcome& outcome, double window_s = 0.5, double floor_Nm = 0.05);

struct SensitivitySummary;  // SensitivityStudy.h
struct StudyBreakPoints;    // StudyBreakPoints.h: with it, each finding's break points and their table

// thesisWorkCsv, thesisDifferentialCsv, thesisTorqueRangeCsv: models/tasks/spartan_thesis_*.csv
// (the last may be empty: no torque-range table). sensitivity may be null (the robustness column
// then says "not run"). leadingSections (markdown, e.g. StudyStarts.h's) follow the introduction.
std::string studyReportMarkdown(const std::vector<ConditionOutcome>& outcomes, const std::string& thesisWorkCsv,
                                const std::string& thesisDifferentialCsv, const std::string& setupText,
                                const SensitivitySummary* sensitivity = nullptr,
                                const std::string& thesisTorqueRangeCsv = "", const std::string& leadingSections = "",
                                const StudyBreakPoints* breakPoints = nullptr);

// checks.csv text: lower_body,suit,payload_displacement_m,max_hand_position_error_mm,
// max_constraint_error,max_payload_residual_N,replay_max_angle_error_deg,
// max_torque_first_0_5s_Nm,max_torque_after_0_5s_Nm,work_first_0_5s_J,work_total_J,
// max_abs_udot_t0_rad_per_s2,max_start_shift_deg
std::string checksCsv(const std::vector<ConditionOutcome>& outcomes);

}  // namespace emusim
