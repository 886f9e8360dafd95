#pragma once
// Runs many payload tasks (conditions, sensitivity variants) on a pool of threads. Each task
// owns its Simbody system; scenes are built one at a time (model files, urdfdom's global console
// handler) and run concurrently, the longest expected first. Results keep the input order and do
// not depend on the number of threads (every task is deterministic).
#include "emusim/tasks/PayloadTaskOptions.h"
#include "emusim/tasks/PayloadTaskResult.h"

#include <functional>
#include <string>
#include <vector>

namespace emusim {

struct PayloadRun {
  PayloadTaskResult result;
  double replayMaxAngleError_deg = -1;  // forward-dynamics round trip, < 0: not run
  double replayWall_s = 0;
};

// jobs >= 1 threads. replay: also run each task's ID -> FD round trip. onDone(index, run) is
// called (serialized) as each task finishes. Throws emusim::Error with the first failure (by
// input order) after every task has stopped.
std::vector<PayloadRun> runPayloadTasks(const std::vector<PayloadTaskOptions>& options, int jobs, bool replay = false,
                                        const std::function<void(std::size_t, const PayloadRun&)>& onDone = {});

// "rigid_suited" etc. <-> lower body and suit. conditionFromName throws emusim::Error naming the
// known conditions.
std::string conditionName(LowerBody lowerBody, bool suited);
PayloadTaskOptions conditionOptions(const PayloadTaskOptions& base, const std::string& condition);
// The four conditions of the thesis's study, in its order.
const std::vector<std::string>& studyConditions();

}  // namespace emusim
