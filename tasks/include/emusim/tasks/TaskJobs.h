#pragma once
// The jobs of a task file's run under chosen conditions, with the run choices emusim_task offers
// (and the Python module's run_task): one place, so both run exactly the same jobs.
#include "emusim/tasks/TaskBatch.h"
#include "emusim/tasks/TaskDefinition.h"
#include "emusim/tasks/TaskOptions.h"

#include <string>
#include <vector>

namespace emusim {

struct TaskRunChoices {
  double recordInterval_s = 0.01;
  bool thesisStart = false;  // start in the file's posture as it is, not in static equilibrium
  TaskOptions::SplitMinimises splitMinimises = TaskOptions::SplitMinimises::ActiveTorque;
  // The split's joint-strength weights: empty, equal weights; "shipped", the astronaut folder's
  // joint_strength.csv; else a file.
  std::string strength;
};

// One job per condition name, in the order given; throws emusim::Error naming an unknown condition.
std::vector<TaskJob> taskJobs(const TaskDefinition& def, const std::vector<std::string>& conditions,
                              const TaskRunChoices& choices);

}  // namespace emusim
