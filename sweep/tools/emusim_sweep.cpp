// emusim_sweep: runs a sweep file (sweep/include/emusim/sweep/SweepFile.h: a base task and what
// varies) as many task runs, each in its own folder DIR/runs/<id>/, and collects them into one
// tidy DIR/sweep.csv. The local engine is --prepare, then every run on --jobs threads, then
// --collect; the three steps are also offered one by one for a cluster engine (a job array runs
// --runs A-B on each node, then --collect). --engine slurm is that: one Slurm job array
// (SlurmEngine.h) over the runs not yet complete.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/ShippedFiles.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/spartan/BreakPoints.h"
#include "emusim/spartan/SpartanSweepAnalysis.h"
#include "emusim/sweep/RunFolderCheck.h"
#include "emusim/sweep/SlurmEngine.h"
#include "emusim/sweep/SweepCollect.h"
#include "emusim/sweep/SweepLock.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepRunner.h"
#include "emusim/sweep/SweepSummary.h"
#include "emusim/tasks/TaskPluginLoader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace {

using emusim::UsageError;

const char* kWhat = "emusim_sweep: runs a sweep file (a base task and what varies) as task runs, one folder each, "
                    "and collects them into DIR/sweep.csv";
const char* kModes =
    "Modes:\n"
    "  emusim_sweep --sweep FILE --output DIR [--jobs N] [--engine local]   prepare, run every run, collect\n"
    "  emusim_sweep --sweep FILE --output DIR --engine slurm [--runs-per-task N] [--cpus-per-task N]\n"
    "               [--partition P] [--max-running N] [--no-wait]   the same as a Slurm job array (sbatch)\n"
    "  emusim_sweep --sweep FILE --output DIR --prepare                     validate, expand, write DIR; run nothing\n"
    "  emusim_sweep --output DIR --runs A-B [--jobs N]                      run runs A..B of a prepared DIR\n"
    "  emusim_sweep --collect DIR                                           DIR/sweep.csv from the run folders\n"
    "  emusim_sweep --breakpoints FILE --output DIR [--resolution R] [--jobs N | --engine slurm ...]\n"
    "               break points of the payload study's findings: FILE's scan: rows as a sweep into DIR, then\n"
    "               rounds of bisection (DIR/rounds/<k>/, one sweep each) to R; DIR/breakpoints.csv,\n"
    "               breakpoints.md (plot: plot_breakpoints.py DIR, beside this program); rerunning the same command\n"
    "               continues from the finished rounds (e.g. after slurm --no-wait)\n"
    "Exit status: 0 done, every run ok; 3 done (tables written), but some runs failed, are missing or\n"
    "  damaged (the local engine, slurm with waiting, and --collect; each run's status is in\n"
    "  DIR/sweep.csv); 1 an error (e.g. DIR in use by another emusim_sweep); 2 a usage error.\n"
    "  --prepare, --runs and slurm --no-wait exit 0 when they did their part.\n";

// The sweep finished but not every run is ok (distinct from 1, an error, and 2, a usage error).
constexpr int kSomeRunsNotOk = 3;

struct Arguments {
  std::string sweep, output, collect, engine = "local", breakpoints;
  double resolution = emusim::kBreakPointResolution;
  bool resolutionGiven = false;
  bool prepare = false, haveRuns = false;
  std::size_t first = 0, last = 0;
  int jobs = std::max(1u, std::thread::hardware_concurrency());
  emusim::SlurmOptions slurm;
  bool slurmOption = false;  // a slurm-only option was given
  std::vector<std::string> plugins;
};

std::size_t index(const std::string& text) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end || text[0] == '-') throw UsageError{"--runs needs A-B with whole numbers, got '" + text + "'"};
  return static_cast<std::size_t>(v);
}

void parseRuns(Arguments& a, const std::string& v) {
  const std::size_t dash = v.find('-');
  a.first = index(v.substr(0, dash));
  a.last = dash == std::string::npos ? a.first : index(v.substr(dash + 1));
  if (a.last < a.first) throw UsageError{"--runs A-B needs A <= B, got '" + v + "'"};
  a.haveRuns = true;
}

void checkModes(const Arguments& a) {
  const int modes = !a.collect.empty() + a.haveRuns + a.prepare;
  if (modes > 1) throw UsageError{"--prepare, --runs and --collect are separate steps: give one"};
  if (a.resolutionGiven && a.breakpoints.empty()) throw UsageError{"--resolution needs --breakpoints"};
  if (!a.breakpoints.empty() && !a.collect.empty()) throw UsageError{"--breakpoints FILE is its own mode: not with --collect"};
  if (!a.collect.empty()) return;
  if (a.output.empty()) throw UsageError{"--output DIR is required"};
  if (!a.breakpoints.empty() && (a.haveRuns || a.prepare || !a.sweep.empty()))
    throw UsageError{"--breakpoints FILE is its own mode: not with --sweep, --prepare or --runs"};
  if (!a.haveRuns && a.sweep.empty() && a.breakpoints.empty()) throw UsageError{"--sweep FILE is required"};
  if (a.engine != "local" && a.engine != "slurm") throw UsageError{"unknown --engine '" + a.engine + "' (local or slurm)"};
  if (a.slurmOption && (a.engine != "slurm" || a.haveRuns || a.prepare))
    throw UsageError{"--runs-per-task, --cpus-per-task, --partition, --max-running and --no-wait need --engine slurm"};
  if (a.engine == "slurm") emusim::validateSlurmOptions(a.slurm);  // before DIR is prepared
}

Arguments parse(int argc, char** argv, std::optional<int>& exitNow) {
  Arguments a;
  auto app = emusim::makeCommandLine("emusim_sweep", kWhat, kModes);
  std::string runs;
  bool noWait = false;
  app->add_option("--sweep", a.sweep, "a sweep file (models/sweeps/*.csv), or the name of a shipped one (spartan_workspace_map)")
      ->type_name("FILE");
  app->add_option("--output", a.output, "the sweep folder; rerunning the same sweep skips complete runs and redoes the others")
      ->type_name("DIR");
  app->add_option("--collect", a.collect, "write DIR/sweep.csv from the run folders of a prepared DIR")->type_name("DIR");
  app->add_option("--breakpoints", a.breakpoints,
                  "break points of the payload study's findings: a break-point file, or a shipped one (spartan_breakpoints)")
      ->type_name("FILE");
  emusim::addNumber(*app, "--resolution", a.resolution, emusim::numberIn(0, 1, true), "R",
                    "with --breakpoints: the bisection's resolution, a fraction of the multiplier");
  app->add_option("--engine", a.engine, "local (threads of this process) or slurm (one Slurm job array)")
      ->type_name("local|slurm")->capture_default_str();
  app->add_option("--plugin", a.plugins,
                  "load a plugin's task types first (repeatable; also EMUSIM_PLUGIN_PATH, a ':'-separated list of plugin "
                  "files or folders, and a sweep file's plugin row); every run of every engine loads them")
      ->type_name("LIB")->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_flag("--prepare", a.prepare, "validate, expand and write DIR; run nothing");
  app->add_option("--runs", runs,
                  "run indices (0-based, inclusive; a single A is A-A) of a prepared DIR; exit 0 even if runs failed (a "
                  "Slurm array task's success is that its runs are recorded); skips a run another process is doing")
      ->type_name("A-B");
  emusim::addNumber(*app, "--jobs", a.jobs, emusim::integerIn(1, 64), "N", "threads", "all cores");
  emusim::addNumber(*app, "--runs-per-task", a.slurm.runsPerTask, emusim::integerIn(1, 100000), "N",
                    "slurm: runs per array task");
  emusim::addNumber(*app, "--cpus-per-task", a.slurm.cpusPerTask, emusim::integerIn(1, 64), "N",
                    "slurm: CPUs (and threads) per array task");
  app->add_option("--partition", a.slurm.partition, "slurm: the partition ([A-Za-z0-9_.,-])")
      ->type_name("P")->default_str("the cluster's default");
  app->add_flag("--no-wait", noWait, "slurm: return once submitted (then: emusim_sweep --collect DIR)");
  emusim::addNumber(*app, "--max-running", a.slurm.maxRunning, emusim::integerIn(1, 100000), "N",
                    "slurm: at most N array tasks at once (--array=...%N)", "no limit");
  if ((exitNow = emusim::parseCommandLine(*app, argc, argv))) return a;
  a.resolutionGiven = app->count("--resolution") > 0;
  if (app->count("--runs")) parseRuns(a, runs);
  a.slurm.wait = !noWait;
  for (const char* o : {"--runs-per-task", "--cpus-per-task", "--partition", "--no-wait", "--max-running"})
    a.slurmOption = a.slurmOption || app->count(o) > 0;
  checkModes(a);
  return a;
}

// The studies plugged into the sweep (SweepRunAnalysis.h): the Spartan study's files in each
// payload run's folder and in the collected tables.
const emusim::SweepRunAnalyses& analyses() {
  static const emusim::SweepRunAnalyses a{emusim::spartanSweepAnalysis()};
  return a;
}

// A shipped sweep's name, or a path (`option`: --sweep or --breakpoints, for the error).
std::string sweepPath(const std::string& s, const std::string& option = "--sweep") {
  return emusim::shippedFileOrPath(option, s, "sweeps", "sweep");
}

void runRange(const std::string& dir, std::size_t first, std::size_t last, int jobs) {
  std::size_t done = 0;
  const emusim::Progress::Options progress = emusim::Progress::onStderr(30);  // a Slurm log: a line every 30 s
  const emusim::SweepRunStats s = emusim::runSweepRuns(dir, first, last, jobs, [&](const std::string& id, const std::string& status) {
    std::printf("  %s %s (%zu)\n", id.c_str(), status.c_str(), ++done);
    std::fflush(stdout);
  }, analyses(), &progress);
  for (const auto& [id, reason] : s.damaged) std::printf("  run %s was damaged (%s): redone\n", id.c_str(), reason.c_str());
  for (const std::string& id : s.busy) std::printf("  run %s is being done by another process: skipped\n", id.c_str());
  std::printf("runs %zu-%zu: %zu skipped (complete), %zu ran, %zu of them failed", first, last, s.skipped, s.ran, s.failed);
  if (!s.busy.empty()) std::printf("; %zu skipped (in use by another process)", s.busy.size());
  if (s.reused) std::printf("; %zu conditions reused (same inputs as another run's)", s.reused);
  std::printf("; %.1f s on %d thread(s)\n", s.wall_s, jobs);
  std::printf("sweep's own time: %.3f s reading the manifest and task files, %.3f s writing the run folders\n", s.setup_s,
              s.folderWrite_s);
}

// Collects DIR (the caller holds its lock exclusively); kSomeRunsNotOk unless every run is ok.
// `notDone` (may be null): set to the number of missing and damaged runs.
int collect(const std::string& dir, std::size_t* notDone = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  const emusim::SweepCollectStats s = emusim::collectSweep(dir, analyses());
  std::size_t missingShown = 0;
  for (const emusim::SweepRunProblem& p : s.notCollected) {
    if (p.state == "damaged") std::printf("  run %s damaged: %s\n", p.id.c_str(), p.reason.c_str());
    else if (++missingShown <= 10) std::printf("  run %s missing: %s\n", p.id.c_str(), p.reason.c_str());
  }
  if (missingShown > 10) std::printf("  ... and %zu more runs missing\n", missingShown - 10);
  std::printf("collected %zu runs (%zu ok, %zu failed, %zu missing, %zu damaged) into %s/sweep.csv in %.3f s\n", s.runs, s.ok,
              s.failed, s.missing, s.damaged, dir.c_str(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (notDone) *notDone = s.missing + s.damaged;
  // The summary for people (ConsoleTable's rounding); sweep.csv holds the full-precision numbers.
  std::cout << "\n" << emusim::sweepSummaryTable(dir + "/sweep.csv").text() << "\nwrote: " << dir << "/sweep.csv\n" << std::flush;
  if (s.ok == s.runs) return 0;
  std::fflush(stdout);
  if (s.missing + s.damaged == 0)
    std::fprintf(stderr, "%zu of %zu runs failed: see %s/sweep.csv\n", s.failed, s.runs, dir.c_str());
  else
    std::fprintf(stderr, "%zu of %zu runs are not ok (%zu failed, %zu missing, %zu damaged): see %s/sweep.csv\n",
                 s.runs - s.ok, s.runs, s.failed, s.missing, s.damaged, dir.c_str());
  return kSomeRunsNotOk;
}

// The Slurm engine: the runs not yet complete as one job array; Slurm schedules them. `lock` is
// DIR's exclusive lock from prepare. The array tasks run `--runs`, which takes DIR's lock shared:
// this process must not hold it exclusively meanwhile, or every task would fail. So it trades it
// for a shared one before submitting (another local sweep or collect on DIR still fails at
// once, the array tasks share it), and takes it exclusively again to collect once they are done.
// `dir` is the sweep folder (a.output, or a break-point round's); `lock` is held exclusively
// again on return, unless the submission did not wait. `notDone` as collect's (not collected:
// every run).
int runOnSlurm(const Arguments& a, const std::string& dir, const emusim::SweepManifest& manifest,
               std::unique_ptr<emusim::FolderLock>& lock, std::size_t* notDone = nullptr) {
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < manifest.runs.size(); ++k)
    if (!emusim::runComplete(dir, manifest, manifest.runs[k])) pending.push_back(k);
  const std::size_t complete = manifest.runs.size() - pending.size();
  std::printf("slurm: %zu of %zu runs to run (%zu complete, skipped)\n", pending.size(), manifest.runs.size(), complete);
  if (pending.empty()) return collect(dir, notDone);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::fflush(stdout);
  lock.reset();
  lock = emusim::lockSweepFolder(dir, emusim::FolderLock::Mode::Shared);
  const emusim::SlurmSubmission s = emusim::submitSlurmSweep(dir, pending, self, a.slurm);
  std::printf("Slurm job %s: %zu array tasks of at most %zu runs (%s)\n", s.jobId.c_str(), s.arrayTasks,
              a.slurm.runsPerTask, s.script.c_str());
  if (!a.slurm.wait) {
    if (a.breakpoints.empty()) std::printf("submitted; when it is done: emusim_sweep --collect %s\n", dir.c_str());
    if (notDone) *notDone = pending.size();
    return 0;
  }
  lock.reset();
  lock = emusim::lockSweepFolder(dir, emusim::FolderLock::Mode::Exclusive);
  return collect(dir, notDone);
}

// --breakpoints: the scan as a sweep into DIR, then the bisection rounds (BreakPoints.h), each
// round prepared, run and collected by the chosen engine exactly as a --sweep is. DIR's lock is
// kept from the scan's prepare to the last file written.
int runBreakPoints(const Arguments& a) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<emusim::FolderLock> dirLock;
  bool someFailed = false;
  const auto round = [&](const std::string& file, const std::string& dir, int k) -> bool {
    emusim::PreparedSweep p = emusim::prepareSweep(file, dir);
    const std::size_t n = p.manifest.runs.size();
    std::printf("break points, round %d (%s): %zu runs x %zu conditions, %s %s\n", k, k == 0 ? "the scan" : "bisection", n,
                p.manifest.conditions.size(), p.existed ? "resuming in" : "prepared in", dir.c_str());
    std::fflush(stdout);
    std::size_t notDone = 0;
    int status = 0;
    if (a.engine == "slurm") {
      status = runOnSlurm(a, dir, p.manifest, p.lock, &notDone);
    } else {
      runRange(dir, 0, n - 1, a.jobs);
      status = collect(dir, &notDone);
    }
    someFailed = someFailed || status == kSomeRunsNotOk;
    if (k == 0) dirLock = std::move(p.lock);  // DIR (the scan's folder) stays locked
    if (notDone == 0) return true;
    std::printf("break points: round %d is not done yet (%zu runs to go); rerun the same command to continue from it\n", k, notDone);
    return false;
  };
  const emusim::BreakPointResult r = emusim::runBreakPointSearch(sweepPath(a.breakpoints, "--breakpoints"), a.output, a.resolution, round);
  if (!r.complete) return 0;
  std::printf("break points: %d rounds, %zu task runs (%zu failed), resolution %g; wrote %s/breakpoints.csv, "
              "breakpoints_ranges.csv, breakpoints.md (%.1f s)\n", r.rounds, r.runs, r.failedRuns, a.resolution, a.output.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::printf("figure: plot_breakpoints.py %s (the script lies beside emusim_sweep)\n", a.output.c_str());
  return someFailed ? kSomeRunsNotOk : 0;
}

int run(int argc, char** argv) {
  std::optional<int> exitNow;
  const Arguments a = parse(argc, argv, exitNow);
  if (exitNow) return *exitNow;  // --help, --version
  emusim::loadTaskPlugins(a.plugins);  // before any sweep or task file is read
  if (!a.collect.empty()) {
    emusim::SweepManifest::read(a.collect);  // "not a prepared sweep folder" before any lock file
    const auto lock = emusim::lockSweepFolder(a.collect, emusim::FolderLock::Mode::Exclusive);
    return collect(a.collect);
  }
  if (a.haveRuns) {
    emusim::SweepManifest::read(a.output);
    const auto lock = emusim::lockSweepFolder(a.output, emusim::FolderLock::Mode::Shared);
    runRange(a.output, a.first, a.last, a.jobs);
    return 0;
  }
  if (!a.breakpoints.empty()) return runBreakPoints(a);
  const auto t0 = std::chrono::steady_clock::now();
  emusim::PreparedSweep p = emusim::prepareSweep(sweepPath(a.sweep), a.output);  // holds DIR's lock
  const std::size_t n = p.manifest.runs.size();
  std::printf("sweep %s: %zu runs x %zu conditions, %s %s (%.3f s)\n", a.sweep.c_str(), n, p.manifest.conditions.size(),
              p.existed ? "resuming in" : "prepared in", a.output.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (a.prepare) return 0;
  if (a.engine == "slurm") return runOnSlurm(a, a.output, p.manifest, p.lock);
  runRange(a.output, 0, n - 1, a.jobs);
  return collect(a.output);
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
