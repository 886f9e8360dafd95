// The Slurm engine's files and sbatch arguments, against a stand-in sbatch that records its
// arguments and prints a job id (no cluster needed; test/slurm/ runs a real one).
#include "emusim/foundation/Error.h"
#include "emusim/sweep/SlurmEngine.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// A fresh folder per test case, and in it a fake sbatch writing one argument a line to args.txt.
struct Bench {
  fs::path root;
  emusim::SlurmOptions options;
  explicit Bench(const std::string& name) {
    root = fs::temp_directory_path() / ("emusim_slurm_script_" + std::to_string(::getpid())) / name;
    fs::remove_all(root);
    fs::create_directories(root);
    options.sbatch = (root / "sbatch").string();
    std::ofstream(options.sbatch) << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"$(dirname \"$0\")/args.txt\"\necho 4242\n";
    chmod(options.sbatch.c_str(), 0755);
    options.wait = false;
  }
  std::string args() const { return read(root / "args.txt"); }
};

const std::string kTool = "/opt/emusim/bin/emusim_sweep";

}  // namespace

TEST_CASE("slurm: a '%' in the folder is doubled in --output, so %A_%a still name each task's log") {
  Bench b("percent");
  const std::string dir = (b.root / "sweep 50% o'k").string();
  const emusim::SlurmSubmission s = emusim::submitSlurmSweep(dir, {0, 1, 2}, kTool, b.options);
  REQUIRE(s.jobId == "4242");
  REQUIRE(b.args().find("\n--output=" + (b.root / "sweep 50%% o'k").string() + "/slurm/%A_%a.out\n") != std::string::npos);
  REQUIRE(b.args().find('\\') == std::string::npos);  // a backslash would turn every pattern off
  REQUIRE(read(s.script).find("exec >") == std::string::npos);  // Slurm writes the log itself
}

TEST_CASE("slurm: a folder with a backslash gets its logs from the script, not from an --output pattern") {
  REQUIRE(emusim::slurmLogPattern("/data/a\\b/slurm").empty());
  REQUIRE(emusim::slurmLogPattern("/data/5%/slurm") == "/data/5%%/slurm/%A_%a.out");
  Bench b("backslash");
  const std::string dir = (b.root / "c\\d 5%").string();
  const emusim::SlurmSubmission s = emusim::submitSlurmSweep(dir, {0, 1}, kTool, b.options);
  REQUIRE(b.args().find("\n--output=/dev/null\n") != std::string::npos);
  // The script opens DIR/slurm/<job>_<index>.out through a shell-quoted path (backslash kept).
  const std::string script = read(s.script);
  const std::string redirect = "exec > '" + dir + "/slurm/'\"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}.out\" 2>&1\n";
  REQUIRE(script.find(redirect) != std::string::npos);
  REQUIRE(script.find("--output '" + dir + "' --runs") != std::string::npos);
}

TEST_CASE("slurm: each submission has its own chunks file, and an earlier one is never rewritten") {
  Bench b("resubmit");
  const std::string dir = (b.root / "out").string();
  const emusim::SlurmSubmission first = emusim::submitSlurmSweep(dir, {0, 1, 2, 3}, kTool, b.options);
  b.options.runsPerTask = 2;
  const emusim::SlurmSubmission second = emusim::submitSlurmSweep(dir, {1, 2, 3}, kTool, b.options);
  REQUIRE(first.chunks == dir + "/slurm/chunks-1.txt");
  REQUIRE(second.chunks == dir + "/slurm/chunks-2.txt");
  REQUIRE(first.script == dir + "/slurm/array-1.sh");
  REQUIRE(second.script == dir + "/slurm/array-2.sh");
  REQUIRE(read(first.chunks) == "0-0\n1-1\n2-2\n3-3\n");
  REQUIRE(read(second.chunks) == "1-2\n3-3\n");
  // Each script reads its own chunks file: the first array, if still queued, runs what it was given.
  REQUIRE(read(first.script).find("'" + first.chunks + "'") != std::string::npos);
  REQUIRE(read(second.script).find("'" + second.chunks + "'") != std::string::npos);
  REQUIRE(b.args().find("--array=0-1\n") != std::string::npos);
  REQUIRE_FALSE(fs::exists(dir + "/slurm/chunks.txt"));
}

TEST_CASE("slurm: a bad option is an error before anything is written") {
  Bench b("invalid");
  const std::string dir = (b.root / "out").string();
  emusim::SlurmOptions bad = b.options;
  bad.partition = "gpu;rm";
  REQUIRE_THROWS_WITH(emusim::submitSlurmSweep(dir, {0, 1}, kTool, bad),
                      "slurm engine: a partition name has letters, digits and _ - . , only, got 'gpu;rm'");
  bad = b.options;
  bad.cpusPerTask = 0;
  REQUIRE_THROWS_WITH(emusim::submitSlurmSweep(dir, {0, 1}, kTool, bad), "slurm engine: cpus per task must be >= 1");
  bad = b.options;
  bad.runsPerTask = 0;
  REQUIRE_THROWS_WITH(emusim::submitSlurmSweep(dir, {0, 1}, kTool, bad),
                      "slurm engine: runs per array task must be >= 1");
  bad = b.options;
  bad.sbatch = (b.root / "no-such-sbatch").string();
  REQUIRE_THROWS_WITH(emusim::submitSlurmSweep(dir, {0, 1}, kTool, bad),
                      "slurm engine: cannot run '" + bad.sbatch + "' (is Slurm installed and on PATH?)");
  REQUIRE_FALSE(fs::exists(dir));  // no slurm/ folder, no chunks, no script
  REQUIRE_FALSE(fs::exists(b.root / "args.txt"));  // sbatch never ran
  REQUIRE_NOTHROW(emusim::validateSlurmOptions(b.options));
}
