#pragma once
// An advisory lock (flock) on a lock file, held while the object lives. The kernel releases it
// when the process ends in any way (a SIGKILL included), so a crashed run never leaves a folder
// locked. Exclusive: one holder; shared: any number of shared holders and no exclusive one
// (e.g. the array tasks of one Slurm sweep share the sweep folder, a local run takes it whole).
// An exclusive holder removes the lock file as it lets go (a process that locked the removed
// file sees that it is no longer at the path and tries the new one); a shared lock's file stays.
// The file holds the exclusive holder's process id, for the message of a process turned away.
#include <string>

namespace emusim {

class FolderLock {
public:
  enum class Mode { Exclusive, Shared };
  // Takes the lock at once or throws emusim::Error: "<what> is in use by another process (pid N,
  // lock file F)". `what` names the folder for the message.
  FolderLock(const std::string& lockFile, const std::string& what, Mode mode = Mode::Exclusive);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  // Tries once; false (and no lock) if another process holds it.
  static bool tryLock(const std::string& lockFile, Mode mode, int& fd);

private:
  std::string path_;
  bool exclusive_ = true;
  int fd_ = -1;
};

}  // namespace emusim
