// The output folder every tool writes through (emusim/foundation/OutputFolder.h): what it will
// and will not replace, the put-back on failure, a run killed between each two steps of a commit
// (a child process that ends itself there, so the kernel releases its lock as after a SIGKILL),
// the lock, and the single-file rule (FileOutput.h).
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/OutputFolder.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using emusim::OutputFolder;
using Step = OutputFolder::CommitStep;

fs::path freshFolder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("emusim_output_folder_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A result of `tool` in `dir`: result.txt holding `text`, and a sub-folder with a file.
void writeResult(const fs::path& dir, const std::string& text, const std::string& tool = "tool_a") {
  OutputFolder out(dir.string(), tool);
  emusim::writeFileAtomically(out.path("result.txt"), text);
  fs::create_directory(out.path("condition"));
  emusim::writeFileAtomically(out.path("condition/data.csv"), "x\n" + text + "\n");
  out.commit();
}

// The names beside `dir` in its parent other than dir itself (staging, old or lock files).
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    if (e.path().filename() != dir.filename()) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("An output folder is written whole, and replaced by the tool that wrote it") {
  const fs::path dir = freshFolder("whole") / "out";
  writeResult(dir, "first");
  CHECK(readText(dir / "result.txt") == "first");
  CHECK(readText(dir / "condition/data.csv") == "x\nfirst\n");
  CHECK(fs::exists(dir / OutputFolder::markerName()));
  CHECK(leftovers(dir).empty());
  writeResult(dir, "second");
  CHECK(readText(dir / "result.txt") == "second");
  CHECK(leftovers(dir).empty());
  // "out/" names the same folder.
  writeResult(dir.string() + "/", "third");
  CHECK(readText(dir / "result.txt") == "third");
}

TEST_CASE("A folder the tool did not write, or that was changed since, is refused and left as it is") {
  const fs::path base = freshFolder("refuse");
  SECTION("a user's folder without a marker") {
    fs::create_directories(base / "out" / "figures");
    writeText(base / "out" / "report.md", "my notes");
    writeText(base / "out" / "figures" / "my_plot.png", "png");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"),
                      Catch::Contains("was not written by tool_a") && Catch::Contains("no emusim marker"));
    CHECK(readText(base / "out" / "report.md") == "my notes");
  }
  SECTION("an earlier emusim's marker, even empty, proves nothing") {
    fs::create_directories(base / "out");
    writeText(base / "out" / "thesis.tex", "\\documentclass{book}");
    writeText(base / "out" / ".emusim-task", "");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("marker .emusim-task of an earlier emusim"));
    CHECK(fs::exists(base / "out" / "thesis.tex"));
  }
  SECTION("an empty or hand-made marker") {
    fs::create_directories(base / "out");
    writeText(base / "out" / "thesis.tex", "x");
    writeText(base / "out" / ".emusim-output", "");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("is damaged or was not written by emusim"));
    writeText(base / "out" / ".emusim-output", "emusim output folder\ntool tool_a\nrun 1\nfile 1 0000000000000000 thesis.tex\ncheck 0000000000000000\n");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("is damaged or was not written by emusim"));
    CHECK(fs::exists(base / "out" / "thesis.tex"));
  }
  SECTION("a file the user added to an earlier output") {
    writeResult(base / "out", "first");
    writeText(base / "out" / "NOTES.md", "my notes");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("holds NOTES.md, which tool_a did not write"));
    CHECK(readText(base / "out" / "NOTES.md") == "my notes");
    CHECK(readText(base / "out" / "result.txt") == "first");
  }
  SECTION("a file the user edited") {
    writeResult(base / "out", "first");
    writeText(base / "out" / "condition" / "data.csv", "x\nedited\n");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("condition/data.csv was changed after tool_a wrote it"));
  }
  SECTION("a file replaced by a link") {
    writeResult(base / "out", "first");
    fs::remove(base / "out" / "result.txt");
    fs::create_symlink("/etc/hostname", base / "out" / "result.txt");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("result.txt is now a symbolic link"));
  }
  SECTION("another tool's output") {
    writeResult(base / "out", "first", "tool_b");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("was written by tool_b, not by tool_a"));
  }
  SECTION("a link to a folder, a plain file, the root") {
    writeResult(base / "real", "first");
    fs::create_directory_symlink(base / "real", base / "out");
    CHECK_THROWS_WITH(OutputFolder((base / "out").string(), "tool_a"), Catch::Contains("is a symbolic link"));
    writeText(base / "file", "x");
    CHECK_THROWS_WITH(OutputFolder((base / "file").string(), "tool_a"), Catch::Contains("exists and is not a folder"));
    CHECK_THROWS_WITH(OutputFolder("/", "tool_a"), Catch::Contains("must name a folder below the root"));
    CHECK_THROWS_WITH(OutputFolder("", "tool_a"), Catch::Contains("--output is empty"));
    CHECK_THROWS_WITH(OutputFolder("..", "tool_a"), Catch::Contains("must name a folder below the root"));
    CHECK_THROWS_WITH(OutputFolder("sub/..", "tool_a"), Catch::Contains("must name a folder below the root"));
    CHECK_THROWS_WITH(OutputFolder(".", "tool_a"), Catch::Contains("must name a folder below the root"));
    CHECK(readText(base / "real" / "result.txt") == "first");
  }
  SECTION("a deleted file is no reason to refuse") {
    writeResult(base / "out", "first");
    fs::remove(base / "out" / "result.txt");
    writeResult(base / "out", "second");
    CHECK(readText(base / "out" / "result.txt") == "second");
  }
}

TEST_CASE("A run that fails before its commit leaves the old output and no staging folder") {
  const fs::path dir = freshFolder("fail") / "out";
  writeResult(dir, "first");
  try {
    OutputFolder out(dir.string(), "tool_a");
    emusim::writeFileAtomically(out.path("result.txt"), "half");
    throw emusim::Error("the simulation diverged");
  } catch (const emusim::Error&) {
  }
  CHECK(readText(dir / "result.txt") == "first");
  CHECK(leftovers(dir).empty());
}

TEST_CASE("The current folder, or one that holds it, is never an output") {
  const fs::path base = freshFolder("cwd");
  fs::create_directories(base / "inside" / "deeper");
  const fs::path before = fs::current_path();
  fs::current_path(base / "inside" / "deeper");
  CHECK_THROWS_WITH(OutputFolder((base / "inside" / "deeper").string(), "tool_a"), Catch::Contains("is the current folder or holds it"));
  CHECK_THROWS_WITH(OutputFolder((base / "inside").string(), "tool_a"), Catch::Contains("is the current folder or holds it"));
  CHECK_NOTHROW(OutputFolder((base / "inside" / "deeper" / "out").string(), "tool_a"));
  fs::current_path(before);
}

TEST_CASE("A staging folder stopped in its commit, before its marker, is still removed by the next run") {
  const fs::path dir = freshFolder("stopped") / "out";
  // A staging folder as a stop during the commit's scan leaves it: its files and the staging
  // marker, no output marker.
  const fs::path stale = dir.parent_path() / ".out.emusim-staging-99999";
  fs::create_directories(stale);
  writeText(stale / ".emusim-staging", "tool_a 1\n");
  writeText(stale / "result.txt", "half");
  writeResult(dir, "first");
  CHECK(leftovers(dir).empty());
}

TEST_CASE("The folders a failed run created above its output are removed again") {
  const fs::path base = freshFolder("parents");
  {
    OutputFolder out((base / "a" / "b" / "out").string(), "tool_a");
    CHECK(fs::is_directory(base / "a" / "b"));
  }  // not committed
  CHECK_FALSE(fs::exists(base / "a"));
  CHECK(fs::is_directory(base));
  writeResult(base / "a" / "b" / "out", "first");
  CHECK(readText(base / "a" / "b" / "out" / "result.txt") == "first");
}

TEST_CASE("A failed move-in puts the old output back") {
  const fs::path dir = freshFolder("putback") / "out";
  writeResult(dir, "first");
  OutputFolder out(dir.string(), "tool_a");
  emusim::writeFileAtomically(out.path("result.txt"), "second");
  // The old output is aside; the staging folder vanishes, so the move-in fails.
  out.afterStepForTesting = [&](Step s) {
    if (s == Step::OldMovedAside) fs::remove_all(out.stagingFolder());
  };
  CHECK_THROWS_WITH(out.commit(), Catch::Contains("cannot move the new output into place") &&
                                      Catch::Contains("the earlier output is back in place"));
  CHECK(readText(dir / "result.txt") == "first");
}

TEST_CASE("A file saved into the output while the tool ran stops the commit, and the new result is kept") {
  // Saved before the final check (MarkerWritten), or between that check and the move aside
  // (TargetChecked: found once the old folder is aside, which is then moved back).
  for (Step when : {Step::MarkerWritten, Step::TargetChecked}) {
    const fs::path dir = freshFolder("late" + std::to_string(static_cast<int>(when))) / "out";
    writeResult(dir, "first");
    {
      OutputFolder out(dir.string(), "tool_a");
      emusim::writeFileAtomically(out.path("result.txt"), "second");
      out.afterStepForTesting = [&](Step s) {
        if (s == when) writeText(dir / "NOTES.md", "saved meanwhile");
      };
      CHECK_THROWS_WITH(out.commit(), Catch::Contains("holds NOTES.md") && Catch::Contains("the new result is kept in") &&
                                          Catch::Contains("emusim never removes it"));
    }
    CHECK(readText(dir / "NOTES.md") == "saved meanwhile");
    CHECK(readText(dir / "result.txt") == "first");
    const fs::path kept = dir.parent_path() / (".out.emusim-kept-" + std::to_string(::getpid()));
    CHECK(readText(kept / "result.txt") == "second");
    // The next run is refused (NOTES.md) and leaves the kept result alone.
    CHECK_THROWS_WITH(OutputFolder(dir.string(), "tool_a"), Catch::Contains("holds NOTES.md"));
    CHECK(readText(kept / "result.txt") == "second");
  }
}

TEST_CASE("A run killed between any two steps of its commit loses nothing, and the next run tidies up") {
  for (Step killAt : {Step::MarkerWritten, Step::TargetChecked, Step::OldMovedAside, Step::NewMovedIn, Step::OldRemoved}) {
    const fs::path dir = freshFolder("kill" + std::to_string(static_cast<int>(killAt))) / "out";
    writeResult(dir, "first");
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        OutputFolder out(dir.string(), "tool_a");
        emusim::writeFileAtomically(out.path("result.txt"), "second");
        out.afterStepForTesting = [&](Step s) {
          if (s == killAt) ::_exit(9);  // as a SIGKILL: no destructor, no clean-up
        };
        out.commit();
      } catch (...) {
      }
      ::_exit(1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 9);
    const bool movedIn = killAt == Step::NewMovedIn || killAt == Step::OldRemoved;
    INFO("killed after step " << static_cast<int>(killAt));
    // Right after the kill: DIR is the old output, or absent (between the moves), or the new one.
    if (killAt == Step::OldMovedAside) CHECK_FALSE(fs::exists(dir));
    else CHECK(readText(dir / "result.txt") == (movedIn ? "second" : "first"));
    // The next run of the tool finds everything in order: the old output put back if it was
    // aside, every leftover gone, and it may replace the folder.
    {
      OutputFolder next(dir.string(), "tool_a");
      CHECK(readText(dir / "result.txt") == (movedIn ? "second" : "first"));
    }
    CHECK(leftovers(dir).empty());
  }
}

TEST_CASE("Two processes cannot write one output folder at once") {
  const fs::path dir = freshFolder("lock") / "out";
  OutputFolder first(dir.string(), "tool_a");
  CHECK_THROWS_WITH(OutputFolder(dir.string(), "tool_b"), Catch::Contains("is in use by another process (pid " + std::to_string(::getpid())));
}

TEST_CASE("An input inside the output folder is refused") {
  const fs::path base = freshFolder("inputs");
  writeResult(base / "out", "first");
  OutputFolder out((base / "out").string(), "tool_a");
  CHECK_THROWS_WITH(out.refuseInputsInside({{"--suit", (base / "out" / "result.txt").string()}}),
                    Catch::Contains("--suit " + (base / "out" / "result.txt").string() + " lies inside --output"));
  CHECK_NOTHROW(out.refuseInputsInside({{"--suit", (base / "outside.csv").string()}, {"--data", (base / "out2" / "x").string()}}));
}

TEST_CASE("A single output file replaces only a file this tool wrote, never an input") {
  const fs::path base = freshFolder("single");
  const std::string mine = (base / "run.sto").string(), theirs = (base / "theirs.sto").string(), input = (base / "motion.mot").string();
  writeText(mine, "Inverse Dynamics\nGeneralized forces from emusim inverse_dynamics\nendheader\n");
  writeText(theirs, "my own table\n");
  writeText(input, "Coordinates\nendheader\n");
  CHECK_NOTHROW(emusim::requireReplaceableFile("--output", mine, "emusim inverse_dynamics", {{"--kinematics", input}}));
  CHECK_NOTHROW(emusim::requireReplaceableFile("--output", (base / "new.sto").string(), "emusim inverse_dynamics", {{"--kinematics", input}}));
  CHECK_THROWS_WITH(emusim::requireReplaceableFile("--output", theirs, "emusim inverse_dynamics", {}),
                    Catch::Contains("was not written by this tool"));
  CHECK_THROWS_WITH(emusim::requireReplaceableFile("--output", input, "Coordinates", {{"--kinematics", input}}),
                    Catch::Contains("is the input of --kinematics"));
  // The same file by another name.
  fs::create_symlink(input, base / "alias.mot");
  CHECK_THROWS_WITH(emusim::requireReplaceableFile("--output", input, "Coordinates", {{"--kinematics", (base / "alias.mot").string()}}),
                    Catch::Contains("is the input of --kinematics"));
}

TEST_CASE("Writing a file never truncates a user's file of the temporary name") {
  const fs::path base = freshFolder("partial");
  writeText(base / "out.csv.partial", "a user's file");
  emusim::writeFileAtomically((base / "out.csv").string(), "a,b\n");
  CHECK(readText(base / "out.csv") == "a,b\n");
  CHECK(readText(base / "out.csv.partial") == "a user's file");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(base)) entries += !e.path().empty();
  CHECK(entries == 2);
}
