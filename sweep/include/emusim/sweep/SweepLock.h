#pragma once
// Who may work on a sweep folder at once (FolderLock.h: flock, released when the process ends):
//   DIR/.emusim-sweep.lock  exclusive for the local engine, --prepare and --collect (they write
//                           or read every run folder); shared for --runs A-B (a Slurm array's
//                           tasks run side by side on one folder) and for a Slurm submission
//                           waiting on its own array tasks
//   DIR/runs/<id>.lock      exclusive while a process does run <id> (runSweepRuns): a run
//                           another process is doing is skipped and reported, never done twice
#include "emusim/foundation/FolderLock.h"

#include <memory>
#include <string>

namespace emusim {

std::string sweepLockFile(const std::string& dir);
std::string runLockFile(const std::string& dir, const std::string& id);

// Takes DIR's lock or throws emusim::Error ("sweep folder DIR is in use by another process ...").
std::unique_ptr<FolderLock> lockSweepFolder(const std::string& dir, FolderLock::Mode mode);

}  // namespace emusim
