#pragma once
// emusim's figure scripts and the one Python that runs them. The interpreter is the one found at
// configure time that imports matplotlib (cmake/EmusimPython.cmake); the scripts lie beside the
// programs, in build/bin or <prefix>/bin, copied there with that interpreter in their first line.
#include <string>
#include <vector>

namespace emusim {

// The absolute path of the configured Python interpreter (e.g. /usr/bin/python3).
std::string pythonInterpreter();

// The absolute path of `fileName` (e.g. "plot_task.py") in the running program's own folder.
// Throws emusim::Error naming the file and the folder if it is not there.
std::string scriptBesideProgram(const std::string& fileName);

// Runs pythonInterpreter() on `script` with `arguments`, without a shell, and waits. Throws
// emusim::Error if it cannot start or does not exit 0; the message names the script and ends
// with `skipHint` (e.g. "use --no-figures to skip the figures").
void runPythonScript(const std::string& script, const std::vector<std::string>& arguments,
                     const std::string& skipHint);

}  // namespace emusim
