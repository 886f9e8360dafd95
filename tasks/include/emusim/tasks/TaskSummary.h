#pragma once
// The console summary of task runs that emusim_task prints when it ends: one row per condition,
// the numbers of its summary.csv and checks.csv gathered and rounded (ConsoleTable.h's rule):
//   condition, verdict (checks.csv), peak_abs_torque_Nm and peak_joint (the largest |net torque|
//   of any coordinate and frame, summary.csv's max/min_torque_Nm), work_J (summary.csv's work_J
//   summed over the coordinates: the joint work, int |tau qdot| dt), suit_work_J (its suit_work_J
//   summed), premium_J (a suited row's work_J minus that of the unsuited condition of the same
//   lower body; n/a on an unsuited row or without that condition).
#include "emusim/foundation/ConsoleTable.h"
#include "emusim/tasks/TaskBatch.h"

#include <string>
#include <vector>

namespace emusim {

struct ConditionSummary {
  std::string condition, verdict, peakJoint;
  double peakAbsTorque_Nm = 0, work_J = 0, suitWork_J = 0;
  bool hasPremium = false;
  double premium_J = 0;
};

std::vector<ConditionSummary> summarizeConditions(const std::vector<TaskRun>& runs);
ConsoleTable conditionSummaryTable(const std::vector<ConditionSummary>& rows);

}  // namespace emusim
