#pragma once
// The replay scene of one task run (emusim_task's or the Spartan study's condition): the
// astronaut of the run's model folder posed at every recorded frame (AstronautNodes.h), the EMU
// on suited conditions, the foot restraint and the task's bodies (TaskBodyNodes.h).
#include "emusim/replay/ReplayScene.h"
#include "emusim/tasks/TaskResult.h"

#include <string>

namespace emusim {

// taskFile: the task file the run used (sizes of its bodies); astronautDir: the model folder it
// ran on (empty: models/astronaut). Throws emusim::Error naming the file, coordinate or point
// that does not fit the result.
ReplayScene taskReplayScene(const TaskResult& result, const std::string& taskFile, const std::string& astronautDir = "");

}  // namespace emusim
