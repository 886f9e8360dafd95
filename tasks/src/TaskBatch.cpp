#include "emusim/tasks/TaskBatch.h"

#include "emusim/foundation/Error.h"
#include "emusim/tasks/TaskRunner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace emusim {

std::vector<TaskRun> runTasks(const std::vector<TaskJob>& jobs, int threads, bool replay,
                              const std::function<void(std::size_t, const TaskRun&)>& onDone) {
  if (threads < 1) throw Error("task runs: jobs must be >= 1");
  const std::size_t n = jobs.size();
  std::vector<TaskRun> runs(n);
  std::vector<std::string> failures(n);
  // Longest first (compliant before rigid, suited before unsuited: measured run times), so the
  // threads finish together.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  const auto cost = [&](std::size_t k) {
    const TaskCondition& c = jobs[k].options.condition;
    return 2 * (c.lowerBody == LowerBody::Compliant) + c.suited;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  std::atomic<std::size_t> next{0};
  std::mutex building, reporting;
  auto worker = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      const std::size_t k = order[i];
      try {
        std::unique_ptr<TaskRunner> runner;
        {
          const std::lock_guard<std::mutex> lock(building);
          runner = std::make_unique<TaskRunner>(*jobs[k].task, jobs[k].options);
        }
        TaskRun& run = runs[k];
        run.result = runner->run();
        if (replay) {
          const auto t0 = std::chrono::steady_clock::now();
          const TaskRunner::ReplayCheck check = runner->replayCheck(run.result);
          run.replayMaxAngleError_deg = check.maxAngleError_deg;
          run.replayMaxDriveError = check.maxDriveError;
          run.replayWall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        if (onDone) {
          const std::lock_guard<std::mutex> lock(reporting);
          onDone(k, run);
        }
      } catch (const std::exception& e) {
        failures[k] = e.what();
      } catch (...) {
        failures[k] = "task run " + std::to_string(k) + ": unknown failure";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(threads, static_cast<int>(n)); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (const std::string& f : failures)
    if (!f.empty()) throw Error(f);
  return runs;
}

}  // namespace emusim
