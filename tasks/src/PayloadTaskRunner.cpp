#include "emusim/tasks/PayloadTaskRunner.h"

#include "emusim/foundation/Error.h"
#include "emusim/tasks/PayloadTranslationTask.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

namespace emusim {

std::string conditionName(LowerBody lowerBody, bool suited) {
  return std::string(lowerBody == LowerBody::Rigid ? "rigid" : "compliant") + (suited ? "_suited" : "_unsuited");
}

const std::vector<std::string>& studyConditions() {
  static const std::vector<std::string> c{"rigid_unsuited", "rigid_suited", "compliant_unsuited", "compliant_suited"};
  return c;
}

PayloadTaskOptions conditionOptions(const PayloadTaskOptions& base, const std::string& condition) {
  const auto& known = studyConditions();
  if (std::find(known.begin(), known.end(), condition) == known.end())
    throw Error("unknown condition '" + condition + "' (known: rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited)");
  PayloadTaskOptions o = base;
  o.lowerBody = condition.rfind("rigid", 0) == 0 ? LowerBody::Rigid : LowerBody::Compliant;
  o.suited = condition.find("_suited") != std::string::npos;
  return o;
}

std::vector<PayloadRun> runPayloadTasks(const std::vector<PayloadTaskOptions>& options, int jobs, bool replay,
                                        const std::function<void(std::size_t, const PayloadRun&)>& onDone) {
  if (jobs < 1) throw Error("payload tasks: jobs must be >= 1");
  const std::size_t n = options.size();
  std::vector<PayloadRun> runs(n);
  std::vector<std::string> failures(n);
  // Longest first (compliant before rigid, suited before unsuited: measured run times), so the
  // threads finish together.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  const auto cost = [&](std::size_t k) { return 2 * (options[k].lowerBody == LowerBody::Compliant) + options[k].suited; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  std::atomic<std::size_t> next{0};
  std::mutex building, reporting;
  auto worker = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      const std::size_t k = order[i];
      try {
        std::unique_ptr<PayloadTranslationTask> task;
        {
          const std::lock_guard<std::mutex> lock(building);
          task = std::make_unique<PayloadTranslationTask>(options[k]);
        }
        PayloadRun& run = runs[k];
        run.result = task->run();
        if (replay) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto q = task->replayWithJointTorques(run.result);
          run.replayWall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          double worst = 0;
          for (std::size_t f = 0; f < q.size(); ++f)
            for (std::size_t c = 0; c < q[f].size(); ++c) worst = std::max(worst, std::abs(q[f][c] - run.result.q_rad[f][c]));
          run.replayMaxAngleError_deg = worst * 180.0 / M_PI;
        }
        if (onDone) {
          const std::lock_guard<std::mutex> lock(reporting);
          onDone(k, run);
        }
      } catch (const std::exception& e) {
        failures[k] = e.what();
      } catch (...) {
        failures[k] = "payload task " + std::to_string(k) + ": unknown failure";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(n)); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (const std::string& f : failures)
    if (!f.empty()) throw Error(f);
  return runs;
}

}  // namespace emusim
