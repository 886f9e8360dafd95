#include "emusim/tasks/TaskBatch.h"

#include "emusim/foundation/Error.h"
#include "emusim/tasks/TaskRunner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace emusim {

namespace {

// Longest first (compliant before rigid, suited before unsuited: measured run times), so the
// threads finish together.
std::vector<std::size_t> jobOrder(const std::vector<TaskJob>& jobs, bool longestFirst) {
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (!longestFirst) return order;
  const auto cost = [&](std::size_t k) {
    const TaskCondition& c = jobs[k].options.condition;
    return 2 * (c.lowerBody == LowerBody::Compliant) + c.suited;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  return order;
}

TaskRun runOne(const TaskJob& job, bool replay, std::mutex& building, Progress* progress, std::size_t k,
               const StopRequest* stop) {
  std::unique_ptr<TaskRunner> runner;
  {
    const std::lock_guard<std::mutex> lock(building);
    runner = std::make_unique<TaskRunner>(*job.task, job.options);
  }
  TaskRun run;
  const double runShare = replay ? 0.8 : 1.0;  // the replay, a second simulation, takes the rest
  std::function<void(double)> onProgress;
  if (progress || stop)
    onProgress = [&](double f) {
      if (stop) stop->throwIfRequested();
      if (progress) progress->itemProgress(k, runShare * f);
    };
  run.result = runner->run(onProgress);
  if (stop) stop->throwIfRequested();
  if (replay) {
    const auto t0 = std::chrono::steady_clock::now();
    const TaskRunner::ReplayCheck check = runner->replayCheck(run.result);
    run.replayMaxAngleError_deg = check.maxAngleError_deg;
    run.replayMaxDriveError = check.maxDriveError;
    run.replayWall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return run;
}

}  // namespace

void runTaskJobs(const std::vector<TaskJob>& jobs, int threads, bool replay,
                 const std::function<void(std::size_t, TaskRun&)>& onDone,
                 const std::function<void(std::size_t, const std::string&)>& onFailed, bool longestFirst,
                 Progress* progress, const StopRequest* stop) {
  if (threads < 1) throw Error("task runs: jobs must be >= 1");
  const std::size_t n = jobs.size();
  const std::vector<std::size_t> order = jobOrder(jobs, longestFirst);
  std::atomic<std::size_t> next{0};
  std::mutex building, reporting;
  auto worker = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      const std::size_t k = order[i];
      if (stop && stop->requested()) return;
      std::string failure;
      try {
        TaskRun run = runOne(jobs[k], replay, building, progress, k, stop);
        const std::lock_guard<std::mutex> lock(reporting);
        if (onDone) onDone(k, run);
      } catch (const Stopped&) {
        return;  // neither done nor failed: the caller learns of the stop below
      } catch (const std::exception& e) {
        failure = e.what();
      } catch (...) {
        failure = "task run " + std::to_string(k) + ": unknown failure";
      }
      if (!failure.empty() && onFailed) {
        const std::lock_guard<std::mutex> lock(reporting);
        onFailed(k, failure);
      }
      if (progress) progress->itemDone(k);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(threads, static_cast<int>(n)); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (stop) stop->throwIfRequested();
}

std::vector<TaskRun> runTasks(const std::vector<TaskJob>& jobs, int threads, bool replay,
                              const std::function<void(std::size_t, const TaskRun&)>& onDone, Progress* progress,
                              const StopRequest* stop) {
  std::vector<TaskRun> runs(jobs.size());
  std::vector<std::string> failures(jobs.size());
  runTaskJobs(
      jobs, threads, replay,
      [&](std::size_t k, TaskRun& run) {
        runs[k] = std::move(run);
        if (onDone) onDone(k, runs[k]);
      },
      [&](std::size_t k, const std::string& message) { failures[k] = message; }, true, progress, stop);
  for (const std::string& f : failures)
    if (!f.empty()) throw Error(f);
  return runs;
}

}  // namespace emusim
