#pragma once
// A task as a task file describes it (TaskFile.h): the task, the conditions to run it under,
// and the run options the file sets. Task types:
//   payload_translation  (PayloadTranslationTask: a payload welded to both hands, pulled along a path)
//   module_extraction    (ModuleExtractionTask: a module pulled out along guide rails)
//   handwheel            (HandwheelTask: a wheel turned by one hand)
// Every file also names `task_type`, `driven_body` (what the drive moves: payload, module,
// wheel; checked against the type, which fixes it) and may name `conditions` (default: all four), `locks` and `holds` (coordinates
// locked or held at zero speed in the kinematic phase).
#include "emusim/tasks/Task.h"

#include <memory>
#include <string>
#include <vector>

namespace emusim {

struct TaskDefinition {
  std::string file;
  std::string type;
  std::shared_ptr<const Task> task;
  std::vector<std::string> conditions;
};

// Reads and checks a task file; the task is named after the file (its stem). Throws
// emusim::Error naming the file, line and value (unknown task type or parameter, missing
// parameter, wrong unit, unknown coordinate or condition, a value out of range).
TaskDefinition loadTaskFile(const std::string& path);

// The known task types, e.g. for a usage message.
const std::vector<std::string>& taskTypes();

}  // namespace emusim
