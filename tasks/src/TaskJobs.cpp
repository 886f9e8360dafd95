#include "emusim/tasks/TaskJobs.h"

#include "emusim/foundation/ModelFiles.h"

namespace emusim {

std::vector<TaskJob> taskJobs(const TaskDefinition& def, const std::vector<std::string>& conditions,
                              const TaskRunChoices& choices) {
  std::vector<TaskJob> jobs;
  for (const std::string& c : conditions) {
    TaskOptions o;
    o.condition = TaskCondition::fromName(c);
    o.recordInterval_s = choices.recordInterval_s;
    o.equilibriumStart = !choices.thesisStart;
    o.splitMinimises = choices.splitMinimises;
    o.astronautDir = def.astronautDir;
    o.strengthFile = choices.strength != "shipped" ? choices.strength
                     : def.astronautDir.empty()    ? modelFile("astronaut/joint_strength.csv")
                                                   : def.astronautDir + "/joint_strength.csv";
    jobs.push_back({def.task, o});
  }
  return jobs;
}

}  // namespace emusim
