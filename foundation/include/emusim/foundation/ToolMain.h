#pragma once
// The shared main() of emusim's command-line tools: a usage error exits 2, any other error 1,
// each reported as one `error: ...` line on stderr (a multi-line message, e.g. from Simbody,
// has its line breaks replaced by "; "). The programs' command line (CommandLine.h) throws its
// usage errors as UsageError, so every program reports them the same way.
#include <exception>
#include <iostream>
#include <string>

#include "emusim/foundation/OneLine.h"
#include "emusim/foundation/UsageError.h"

namespace emusim {

template <class Run>
int runToolMain(Run&& run, int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& u) {
    std::cerr << "error: " << oneLine(u.message) << " (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << oneLine(e.what()) << "\n";
    return 1;
  }
}

}  // namespace emusim
