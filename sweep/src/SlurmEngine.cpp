#include "emusim/sweep/SlurmEngine.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace emusim {

namespace {

// Single quotes for the shell: the paths go into the script verbatim.
std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string batchScript(const std::string& dir, const std::string& chunks, const std::string& tool,
                        const SlurmOptions& o) {
  std::string s = "#!/bin/bash\n# Written by emusim_sweep --engine slurm: one array task per line of " +
                  std::filesystem::path(chunks).filename().string() + ".\n";
  s += "#SBATCH --job-name=emusim_sweep\n";
  // The array, the log path and the partition are sbatch arguments (no shell, no quoting).
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpusPerTask) + "\n";
  s += "#SBATCH --requeue\n";
  s += "set -euo pipefail\n";
  // No --output pattern can name a folder with a backslash (see slurmLogPattern): the task
  // writes the same log itself, through a shell-quoted path.
  if (slurmLogPattern(dir + "/slurm").empty())
    s += "exec > " + shellQuoted(dir + "/slurm/") + "\"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}.out\" 2>&1\n";
  s += "runs=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shellQuoted(chunks) + ")\n";
  s += "exec " + shellQuoted(tool) + " --output " + shellQuoted(dir) + " --runs \"$runs\" --jobs " +
       std::to_string(o.cpusPerTask) + "\n";
  return s;
}

// True if `program` (a path, or a name looked up in PATH as posix_spawnp does) can be run.
bool runnable(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');)
    if (access(((d.empty() ? "." : d) + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

// Creates DIR/slurm/chunks-N.txt for the first N past every existing one, with O_EXCL: a
// submission never rewrites the file an earlier array (maybe still queued) reads.
std::string claimChunksFile(const std::string& slurmDir, const std::string& lines, std::size_t& number) {
  number = 0;
  for (const auto& e : std::filesystem::directory_iterator(slurmDir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 11 && name.compare(0, 7, "chunks-") == 0 && name.compare(name.size() - 4, 4, ".txt") == 0) {
      const std::string digits = name.substr(7, name.size() - 11);
      if (digits.find_first_not_of("0123456789") == std::string::npos && digits.size() < 10)
        number = std::max<std::size_t>(number, std::stoul(digits));
    }
  }
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const std::string path = slurmDir + "/chunks-" + std::to_string(++number) + ".txt";
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0 && errno == EEXIST) continue;  // a concurrent submission took N
    if (fd < 0) throw Error(path + ": cannot create (" + std::strerror(errno) + ")");
    const bool written = write(fd, lines.data(), lines.size()) == static_cast<ssize_t>(lines.size());
    if (close(fd) != 0 || !written) throw Error(path + ": write failed");
    return path;
  }
  throw Error(slurmDir + ": no free chunks-N.txt name after 1000 tries");
}

// Runs argv, returns its exit status and what it wrote to stdout; stderr goes to `errorFile`.
int runCapturing(const std::vector<std::string>& args, const std::string& errorFile, std::string& output) {
  int fd[2];
  if (pipe(fd) != 0) throw Error("cannot create a pipe for " + args[0]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, errorFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addclose(&actions, fd[0]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fd[1]);
  if (spawned != 0) {
    close(fd[0]);
    throw Error("cannot start " + args[0] + " (is Slurm installed and SLURM_CONF set?)");
  }
  char buffer[4096];
  for (ssize_t n; (n = read(fd[0], buffer, sizeof buffer)) > 0;) output.append(buffer, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

std::vector<std::string> chunkRunLists(const std::vector<std::size_t>& runs, std::size_t runsPerTask) {
  if (runsPerTask < 1) throw Error("slurm engine: runs per array task must be >= 1");
  // Each chunk is one contiguous range A-B (what `emusim_sweep --runs` takes), at most
  // runsPerTask long: a resumed sweep's pending runs may have gaps.
  std::vector<std::string> chunks;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1 && j + 1 - i < runsPerTask) ++j;
    chunks.push_back(std::to_string(runs[i]) + "-" + std::to_string(runs[j]));
    i = j + 1;
  }
  return chunks;
}

void validateSlurmOptions(const SlurmOptions& options) {
  if (options.runsPerTask < 1) throw Error("slurm engine: runs per array task must be >= 1");
  if (options.cpusPerTask < 1) throw Error("slurm engine: cpus per task must be >= 1");
  for (char c : options.partition)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.' && c != ',')
      throw Error("slurm engine: a partition name has letters, digits and _ - . , only, got '" +
                  printable(options.partition) + "'");
  if (options.sbatch.empty() || !runnable(options.sbatch))
    throw Error("slurm engine: cannot run '" + printable(options.sbatch) + "' (is Slurm installed and on PATH?)");
}

std::string slurmLogPattern(const std::string& slurmDir) {
  if (slurmDir.find('\\') != std::string::npos) return "";
  std::string pattern;
  for (char c : slurmDir) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  return pattern + "/%A_%a.out";
}

SlurmSubmission submitSlurmSweep(const std::string& outputDir, const std::vector<std::size_t>& pendingRuns,
                                 const std::string& sweepTool, const SlurmOptions& options) {
  // Everything is checked before the first file is written.
  if (pendingRuns.empty()) throw Error("slurm engine: no runs to submit");
  validateSlurmOptions(options);
  const std::string dir = std::filesystem::absolute(outputDir).lexically_normal().string();
  const std::vector<std::string> chunks = chunkRunLists(pendingRuns, options.runsPerTask);
  std::string lines;
  for (const std::string& c : chunks) lines += c + "\n";
  std::filesystem::create_directories(dir + "/slurm");
  SlurmSubmission sub;
  std::size_t number = 0;
  sub.chunks = claimChunksFile(dir + "/slurm", lines, number);
  sub.arrayTasks = chunks.size();
  sub.script = dir + "/slurm/array-" + std::to_string(number) + ".sh";
  writeFileAtomically(sub.script, batchScript(dir, sub.chunks, sweepTool, options));
  chmod(sub.script.c_str(), 0755);
  // Slurm writes the logs where a pattern can name the folder. Else the script writes them and
  // Slurm's own lines (a cancel notice) go to /dev/null: any path we could give it would have
  // its backslashes stripped, a different folder.
  const std::string logPattern = slurmLogPattern(dir + "/slurm");
  std::string array = "--array=0-" + std::to_string(chunks.size() - 1);
  if (options.maxRunning > 0) array += "%" + std::to_string(options.maxRunning);
  const std::string output = "--output=" + (logPattern.empty() ? std::string("/dev/null") : logPattern);
  std::vector<std::string> args{options.sbatch, "--parsable", array, output};
  if (!options.partition.empty()) args.push_back("--partition=" + options.partition);
  if (options.wait) args.push_back("--wait");
  args.push_back(sub.script);
  std::string out;
  const std::string errorFile = dir + "/slurm/sbatch-" + std::to_string(number) + ".err";
  const int rc = runCapturing(args, errorFile, out);
  std::stringstream err;
  err << std::ifstream(errorFile).rdbuf();
  // --parsable prints "jobid" or "jobid;cluster" first.
  const std::string first = out.substr(0, out.find_first_of(";\n"));
  if (first.empty() || first.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch did not submit " + sub.script + ": " + err.str() + out);
  sub.jobId = first;
  if (rc != 0)
    throw Error("Slurm job " + sub.jobId + " ended with a failed array task (sbatch exit " + std::to_string(rc) +
                "); logs in " + dir + "/slurm/; rerun the sweep to redo what is missing");
  return sub;
}

}  // namespace emusim
