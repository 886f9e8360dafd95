#include "emusim/sweep/SweepLock.h"

namespace emusim {

std::string sweepLockFile(const std::string& dir) { return dir + "/.emusim-sweep.lock"; }

std::string runLockFile(const std::string& dir, const std::string& id) { return dir + "/runs/" + id + ".lock"; }

std::unique_ptr<FolderLock> lockSweepFolder(const std::string& dir, FolderLock::Mode mode) {
  return std::make_unique<FolderLock>(sweepLockFile(dir), "sweep folder " + dir, mode);
}

}  // namespace emusim
