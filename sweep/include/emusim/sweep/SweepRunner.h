#pragma once
// Runs runs [first, last] of a prepared sweep folder (SweepManifest.h) on a pool of threads:
// every (run, condition) is one job of runTaskJobs (TaskBatch.h), in run order, each run's
// folder written as soon as its last condition is done. Complete runs (those that pass
// verifyRunFolder, RunFolderCheck.h, and say ok) are skipped; a failed, missing or damaged run is
// run again. A failing condition is recorded in its run's folder and the sweep goes on. Each run
// is done under its lock (SweepLock.h): a run another process holds is skipped and listed.
// Conditions with the same effective inputs among the selected runs are simulated once and the
// result written into each run's folder: the same condition, task file text (without its comment
// lines) and scaling values, where an unsuited condition ignores the suit-only parameters
// (SweepParameter::suitOnly). So a suit-only change's unsuited conditions are the baseline's run
// when both are in the range (a Slurm task with one run per task reuses nothing).
#include "emusim/foundation/Progress.h"
#include "emusim/foundation/StopRequest.h"
#include "emusim/sweep/SweepRunAnalysis.h"

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace emusim {

struct SweepRunStats {
  std::size_t selected = 0, skipped = 0, ran = 0, failed = 0;
  std::size_t reused = 0;  // conditions not simulated again: another job had the same inputs
  std::vector<std::pair<std::string, std::string>> damaged;  // (id, reason): found damaged, redone
  std::vector<std::string> busy;  // runs another process was doing: not touched
  double wall_s = 0;
  // The sweep's own share of wall_s: reading the manifest and the run task files, and writing
  // the run folders (summary, the analyses' files, the condition files, the marker).
  double setup_s = 0, folderWrite_s = 0;
};

// `onRun(id, marker line)` (may be empty) is called, serialized, as each run's folder is written.
// `analyses`: the studies plugged in (SweepRunAnalysis.h); each run folder gets the files of those
// that apply to every run done here. Throws emusim::Error for a folder that is not prepared or a
// range outside its runs. progress (none by default): a Progress.h reporter with these options
// over the simulations to do ("emusim_sweep: 12/196 simulations, ..."); onRun's output does not
// break its terminal line. stop (none by default): once requested, no simulation starts and the
// running ones end at their next progress point; the runs written so far stay, the others are
// left as they were (missing: the next call does them), and runSweepRuns throws Stopped.
SweepRunStats runSweepRuns(const std::string& dir, std::size_t first, std::size_t last, int threads,
                           const std::function<void(const std::string&, const std::string&)>& onRun = {},
                           const SweepRunAnalyses& analyses = {}, const Progress::Options* progress = nullptr,
                           const StopRequest* stop = nullptr);

}  // namespace emusim
