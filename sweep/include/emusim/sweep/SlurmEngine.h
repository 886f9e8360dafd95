#pragma once
// The Slurm engine of emusim_sweep: the sweep's pending runs as one Slurm job array. Slurm
// schedules, requeues and reports; this only writes the batch script and calls sbatch. Each
// array task runs `emusim_sweep --output DIR --runs LIST` on its chunk of runs: the same code
// path as the local engine, so the collected results are the same bit for bit.
//
// Files, under DIR/slurm/, per submission N (1, 2, ...; never rewritten, so a resubmission
// cannot change what an array still queued reads): array-N.sh (the batch script), chunks-N.txt
// (one line per array index: the run list of that chunk), sbatch-N.err; and the per-task logs
// <jobid>_<index>.out of every submission.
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
  std::string script;  // path of array-N.sh
  std::string chunks;  // path of chunks-N.txt, which the script reads
};

// Throws emusim::Error naming the option if any is invalid (chunk size or CPUs < 1, a partition
// name with other than [A-Za-z0-9_.,-], no sbatch to run). Call it before writing anything.
void validateSlurmOptions(const SlurmOptions& options);

// The sbatch --output pattern naming `slurmDir`/<jobid>_<index>.out: each '%' in the folder
// doubled ("%%" is sbatch's literal %). "" when the folder has a backslash: any backslash in
// the pattern turns every %A/%a off (sbatch(1), "filename pattern"), so there the batch script
// redirects its own output to that log instead.
std::string slurmLogPattern(const std::string& slurmDir);

// Sorted run ids -> chunks of at most `runsPerTask` consecutive runs, each "A-B" ("0-3", "7-7").
std::vector<std::string> chunkRunLists(const std::vector<std::size_t>& runs, std::size_t runsPerTask);

// Validates the options, then writes the next submission's chunks and script for `pendingRuns`
// of the prepared sweep in `outputDir` and submits it.
// `sweepTool`: the emusim_sweep executable the array tasks run (absolute path). Throws
// emusim::Error with sbatch's own message if the submission fails; with wait, also if sbatch
// reports a failed array task (a run that fails inside emusim_sweep is recorded, not a failure).
SlurmSubmission submitSlurmSweep(const std::string& outputDir, const std::vector<std::size_t>& pendingRuns,
                                 const std::string& sweepTool, const SlurmOptions& options);

}  // namespace emusim
