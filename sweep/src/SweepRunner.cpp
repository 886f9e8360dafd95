#include "emusim/sweep/SweepRunner.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/OneLine.h"
#include "emusim/foundation/FolderLock.h"
#include "emusim/sweep/RunFolderCheck.h"
#include "emusim/sweep/SweepLock.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepParameter.h"
#include "emusim/sweep/SweepRunAnalysis.h"
#include "emusim/sweep/SweepRunFolder.h"
#include "emusim/sweep/SweepText.h"
#include "emusim/tasks/TaskBatch.h"
#include "emusim/tasks/TaskDefinition.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

namespace emusim {
namespace {

// A run's lock (runs/<id>.lock), held from the check that it needs doing until its folder is written.
class RunLock {
public:
  explicit RunLock(int fd) : fd_(fd) {}
  ~RunLock() { release(); }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  void release() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

private:
  int fd_;
};

struct PendingRun {
  std::size_t index = 0;  // into the manifest's runs
  std::vector<SweepConditionRun> conditions;
  std::size_t finished = 0;
  std::unique_ptr<RunLock> lock;
};

// A killed sweep leaves its half-built run folders (runs/<id>.tmp-...): those of the runs about
// to run again are removed (another process's runs, e.g. another array task's, are left alone).
void removeStaleFolders(const std::string& dir, const std::set<std::string>& ids) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/runs", ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t tmp = name.find(".tmp-");
    if (tmp != std::string::npos && ids.count(name.substr(0, tmp))) stale.push_back(e.path());
  }
  for (const auto& p : stale) std::filesystem::remove_all(p, ec);
}

TaskOptions runOptions(const SweepManifest& m, const SweepRun& run, const std::string& condition, const TaskDefinition& def) {
  TaskOptions o;
  o.astronautDir = def.astronautDir;
  o.condition = TaskCondition::fromName(condition);
  o.recordInterval_s = m.recordInterval_s;
  o.equilibriumStart = m.equilibriumStart;
  for (std::size_t p = 0; p < m.parameters.size(); ++p) {
    const SweepParameter sp = sweepParameter(m.parameters[p], m.taskType);
    if (sp.target == SweepParameter::Target::Scaling) sp.applyTo(o.scaling, run.values[p]);
  }
  return o;
}

// The run's task file without its comment lines (the first names the run).
std::string taskTextWithoutComments(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  for (std::string line; std::getline(in, line);)
    if (line.empty() || line[0] != '#') text += line + "\n";
  return text;
}

// Everything a condition's simulation depends on: the condition, the sweep's recording interval
// and start, the run's task file (the base task with the run's task-file values) and the run's
// scaling values; for an unsuited condition without the suit-only ones (SweepParameter::suitOnly:
// an unsuited astronaut has no suit joints). Two jobs with one key are the same simulation.
std::string conditionKey(const SweepManifest& m, const SweepRun& run, const std::string& condition, const std::string& taskText) {
  const bool suited = TaskCondition::fromName(condition).suited;
  std::string key = condition + "\n" + shortNumberText(m.recordInterval_s) + (m.equilibriumStart ? " eq\n" : " no-eq\n") + taskText;
  for (std::size_t p = 0; p < m.parameters.size(); ++p) {
    const SweepParameter sp = sweepParameter(m.parameters[p], m.taskType);
    if (sp.target != SweepParameter::Target::Scaling || (!suited && sp.suitOnly())) continue;
    key += m.parameters[p] + "=" + shortNumberText(run.values[p]) + "\n";
  }
  return key;
}

}  // namespace

SweepRunStats runSweepRuns(const std::string& dir, std::size_t first, std::size_t last, int threads,
                           const std::function<void(const std::string&, const std::string&)>& onRun,
                           const SweepRunAnalyses& analyses, const Progress::Options* progressOptions,
                           const StopRequest* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const SweepManifest m = SweepManifest::read(dir);
  if (first > last || last >= m.runs.size())
    throw Error(dir + ": runs " + std::to_string(first) + "-" + std::to_string(last) + " are outside its runs 0-" +
                std::to_string(m.runs.size() - 1));
  SweepRunStats stats;
  stats.selected = last - first + 1;
  std::vector<PendingRun> pending;
  std::vector<TaskJob> jobs;
  // job -> the (pending run, condition) pairs it stands for: the first is its own, the others are
  // conditions with the same effective inputs (conditionKey), run once and written into each.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> targetsOf;
  std::map<std::string, std::size_t> jobOfKey;
  // Each analysis's files are written if it applies to every run done here.
  std::vector<bool> applies(analyses.size(), true);
  for (std::size_t k = first; k <= last; ++k) {
    int fd = -1;
    if (!FolderLock::tryLock(runLockFile(dir, m.runs[k].id), FolderLock::Mode::Exclusive, fd)) {
      ::close(fd);
      stats.busy.push_back(m.runs[k].id);
      continue;
    }
    auto lock = std::make_unique<RunLock>(fd);
    const RunFolderCheck check = verifyRunFolder(dir, m, m.runs[k]);
    if (check.state == RunFolderCheck::State::Ok) {
      ++stats.skipped;
      continue;
    }
    if (check.state == RunFolderCheck::State::Damaged) stats.damaged.push_back({m.runs[k].id, check.reason});
    const std::string taskPath = dir + "/tasks/" + m.runs[k].id + ".csv";
    const TaskDefinition def = loadTaskFile(taskPath);
    for (std::size_t a = 0; a < analyses.size(); ++a) applies[a] = applies[a] && analyses[a]->appliesTo(def);
    PendingRun p;
    p.index = k;
    const std::string taskText = taskTextWithoutComments(taskPath);
    for (std::size_t c = 0; c < m.conditions.size(); ++c) {
      p.conditions.push_back({m.conditions[c], false, "", {}});
      const std::string key = conditionKey(m, m.runs[k], m.conditions[c], taskText);
      const auto [at, fresh] = jobOfKey.emplace(key, jobs.size());
      if (!fresh) {
        targetsOf[at->second].emplace_back(pending.size(), c);
        ++stats.reused;
        continue;
      }
      jobs.push_back({def.task, runOptions(m, m.runs[k], m.conditions[c], def)});
      targetsOf.push_back({{pending.size(), c}});
    }
    p.lock = std::move(lock);
    pending.push_back(std::move(p));
  }
  std::set<std::string> ids;
  for (const PendingRun& p : pending) ids.insert(m.runs[p.index].id);
  removeStaleFolders(dir, ids);
  std::vector<const SweepRunAnalysis*> applying;
  for (std::size_t a = 0; a < analyses.size(); ++a)
    if (applies[a]) applying.push_back(analyses[a].get());
  stats.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::unique_ptr<Progress> progress;
  if (progressOptions && !jobs.empty()) progress = std::make_unique<Progress>("emusim_sweep", jobs.size(), "simulations", *progressOptions);
  std::string writeError;  // a folder that cannot be written stops the sweep (after the pool)
  const auto finish = [&](std::size_t pendingIndex) {
    PendingRun& p = pending[pendingIndex];
    if (++p.finished != p.conditions.size()) return;
    const SweepRun& run = m.runs[p.index];
    const auto w0 = std::chrono::steady_clock::now();
    try {
      writeRunFolder(dir, m, run, p.conditions, applying);
      stats.folderWrite_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    } catch (const std::exception& e) {
      if (writeError.empty()) writeError = e.what();
      return;
    }
    for (SweepConditionRun& c : p.conditions) c.result = TaskResult();  // the results are on disk now
    // The folder just written must pass the check every reader applies.
    const RunFolderCheck check = verifyRunFolder(dir, m, run);
    p.lock->release();
    if (check.state != RunFolderCheck::State::Ok && check.state != RunFolderCheck::State::Failed) {
      if (writeError.empty()) writeError = "run folder " + dir + "/runs/" + run.id + " fails its check once written: " + check.reason;
      return;
    }
    ++stats.ran;
    stats.failed += check.state == RunFolderCheck::State::Failed;
    if (onRun) {
      if (progress) progress->whilePrinting([&] { onRun(run.id, check.name()); });
      else onRun(run.id, check.name());
    }
  };
  runTaskJobs(
      jobs, threads, false,
      [&](std::size_t j, TaskRun& r) {
        const auto& targets = targetsOf[j];
        for (std::size_t t = 0; t < targets.size(); ++t) {  // the last one may take the result itself
          SweepConditionRun& c = pending[targets[t].first].conditions[targets[t].second];
          c.ok = true;
          c.result = t + 1 == targets.size() ? std::move(r.result) : r.result;
        }
        for (const auto& [run, condition] : targets) finish(run);
      },
      [&](std::size_t j, const std::string& message) {
        for (const auto& [run, condition] : targetsOf[j]) {
          SweepConditionRun& c = pending[run].conditions[condition];
          c.ok = false;
          c.error = oneLine(message);
        }
        for (const auto& [run, condition] : targetsOf[j]) finish(run);
      },
      false, progress.get(), stop);
  if (progress) progress->finish();
  if (!writeError.empty()) throw Error(writeError);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace emusim
