#pragma once
// The Slurm engine of emusim_sweep: the sweep's pending runs as one Slurm job array. Slurm
// schedules, requeues and reports; this only writes the batch script and calls sbatch. Each
// array task runs `emusim_sweep --output DIR --runs LIST` on its chunk of runs: the same code
// path as the local engine, so the collected results are the same bit for bit.
//
// Files, under DIR/slurm/: array.sh (the batch script), chunks.txt (one line per array index:
// the run list of that chunk), and Slurm's per-task logs <jobid>_<index>.out.
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

struct SlurmOptions {
  std::size_t runsPerTask = 1;  // runs per array task (chunk size), >= 1
  bool wait = true;             // sbatch --wait: return when the whole array has finished
  int cpusPerTask = 1;          // --cpus-per-task, and the threads each array task uses
  std::string partition;        // --partition; empty: the cluster's default ([A-Za-z0-9_.,-] only)
  std::size_t maxRunning = 0;   // array tasks running at once (--array=...%N); 0: as Slurm schedules
  std::string sbatch = "sbatch";
};

struct SlurmSubmission {
  std::string jobId;
  std::size_t arrayTasks = 0;
  std::string script;  // path of array.sh
};

// Sorted run ids -> chunks of at most `runsPerTask` consecutive runs, each "A-B" ("0-3", "7-7").
std::vector<std::string> chunkRunLists(const std::vector<std::size_t>& runs, std::size_t runsPerTask);

// Writes the script for `pendingRuns` of the prepared sweep in `outputDir` and submits it.
// `sweepTool`: the emusim_sweep executable the array tasks run (absolute path). Throws
// emusim::Error with sbatch's own message if the submission fails; with wait, also if sbatch
// reports a failed array task (a run that fails inside emusim_sweep is recorded, not a failure).
SlurmSubmission submitSlurmSweep(const std::string& outputDir, const std::vector<std::size_t>& pendingRuns,
                                 const std::string& sweepTool, const SlurmOptions& options);

}  // namespace emusim
