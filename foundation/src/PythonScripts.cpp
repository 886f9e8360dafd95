#include "emusim/foundation/PythonScripts.h"

#include "emusim/foundation/Error.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace emusim {

namespace fs = std::filesystem;

std::string pythonInterpreter() { return EMUSIM_PYTHON_INTERPRETER; }

std::string scriptBesideProgram(const std::string& fileName) {
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot locate the running program (/proc/self/exe: " + ec.message() + ") to find " + fileName);
  const fs::path script = program.parent_path() / fileName;
  if (!fs::exists(script))
    throw Error(fileName + " not found beside the program, in " + program.parent_path().string() +
                " (the build copies the scripts into bin/; `cmake --install` installs them there)");
  return script.string();
}

void runPythonScript(const std::string& script, const std::vector<std::string>& arguments,
                     const std::string& skipHint) {
  const std::string python = pythonInterpreter();
  std::vector<std::string> words{python, script};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0)
    throw Error("cannot start " + python + " for " + script + " (" + std::strerror(spawned) + "); " + skipHint);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(script + " failed (run by " + python + "); " + skipHint);
}

}  // namespace emusim
