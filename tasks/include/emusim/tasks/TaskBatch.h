#pragma once
// Runs many task runs (conditions, sensitivity variants, tasks) on a pool of threads. Scenes
// are built one at a time (model files, urdfdom's global console handler) and run concurrently,
// the longest expected first. Results keep the input order and do not depend on the number of
// threads (every run is deterministic).
#include "emusim/tasks/Task.h"
#include "emusim/tasks/TaskOptions.h"
#include "emusim/tasks/TaskResult.h"

#include "emusim/foundation/Progress.h"
#include "emusim/foundation/StopRequest.h"

#include <functional>
#include <memory>
#include <vector>

namespace emusim {

struct TaskJob {
  std::shared_ptr<const Task> task;
  TaskOptions options;
};

struct TaskRun {
  TaskResult result;
  double replayMaxAngleError_deg = -1;  // forward-dynamics round trip, < 0: not run
  double replayMaxDriveError = -1;      // the drive in that round trip (m or rad), < 0: not run
  double replayWall_s = 0;
};

// jobs >= 1 threads. replay: also run each job's ID -> FD round trip. onDone(index, run) is
// called (serialized) as each job finishes. Throws emusim::Error with the first failure (by
// input order) after every job has stopped. progress (none by default): job k is its item k,
// advanced as its simulation and inverse dynamics go (TaskRunner::run's fraction; with replay
// that is the first 80 %) and done when the job ends, finished or failed. stop (none by default):
// once requested, no job starts and the running ones end at their next progress point; then
// runTasks throws Stopped (StopRequest.h).
std::vector<TaskRun> runTasks(const std::vector<TaskJob>& jobs, int threads, bool replay = false,
                              const std::function<void(std::size_t, const TaskRun&)>& onDone = {},
                              Progress* progress = nullptr, const StopRequest* stop = nullptr);

// The pool under runTasks, for callers that record failures instead of stopping (a sweep): it
// keeps no results and throws for no job. onDone(index, run) receives each finished job's run
// (it may move from it) and onFailed(index, one-line message) each job that threw (onDone
// throwing counts as the job's failure); both serialized. longestFirst: as runTasks; false runs
// the jobs in input order (a sweep finishes its runs one after another). progress: as runTasks.
// stop: as runTasks; a job ended by it reaches neither onDone nor onFailed, and runTaskJobs
// throws Stopped once every thread has ended.
void runTaskJobs(const std::vector<TaskJob>& jobs, int threads, bool replay,
                 const std::function<void(std::size_t, TaskRun&)>& onDone,
                 const std::function<void(std::size_t, const std::string&)>& onFailed, bool longestFirst = true,
                 Progress* progress = nullptr, const StopRequest* stop = nullptr);

}  // namespace emusim
