#include "emusim/foundation/FolderLock.h"

#include "emusim/foundation/Error.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace emusim {
namespace {

std::string holderOf(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() || s.find_first_not_of("0123456789") != std::string::npos ? "unknown" : s;
}

}  // namespace

bool FolderLock::tryLock(const std::string& lockFile, Mode mode, int& fd) {
  for (;;) {
    fd = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) throw Error(lockFile + ": cannot open the lock file (" + std::strerror(errno) + ")");
    if (::flock(fd, (mode == Mode::Exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) return false;
    // An exclusive holder removes the file when it is done: a lock on a file that is no longer
    // at the path is worth nothing, so then take the new file's.
    struct stat held {}, atPath {};
    if (::fstat(fd, &held) == 0 && ::stat(lockFile.c_str(), &atPath) == 0 && held.st_ino == atPath.st_ino &&
        held.st_dev == atPath.st_dev)
      return true;
    ::close(fd);
  }
}

FolderLock::FolderLock(const std::string& lockFile, const std::string& what, Mode mode)
    : path_(lockFile), exclusive_(mode == Mode::Exclusive) {
  int fd = -1;
  if (!tryLock(lockFile, mode, fd)) {
    const std::string pid = holderOf(fd);
    ::close(fd);
    throw Error(what + " is in use by another process (pid " + pid + ", lock file " + lockFile +
                "); wait for it to finish or choose another folder");
  }
  fd_ = fd;
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (mode == Mode::Exclusive && ::ftruncate(fd_, 0) == 0) {
    const ssize_t n = ::pwrite(fd_, pid.data(), pid.size(), 0);
    (void)n;  // the pid is for messages only
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  if (exclusive_) ::unlink(path_.c_str());  // while still held: see tryLock
  ::close(fd_);  // closing releases the flock
}

}  // namespace emusim
