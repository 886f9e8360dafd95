#include "emusim/foundation/TextFile.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace emusim {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode)) return "is not a regular file (character device)";
  if (S_ISBLK(mode)) return "is not a regular file (block device)";
  if (S_ISFIFO(mode)) return "is not a regular file (named pipe)";
  if (S_ISSOCK(mode)) return "is not a regular file (socket)";
  return "is not a regular file";
}

// Closes the descriptor on every path out of readTextFile.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string sizeText(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The checks on the text itself: NUL bytes and CR-only line endings.
void checkText(const std::string& text, const std::string& path, const std::string& what) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw Error(path + ":" + std::to_string(line) + ": the " + what +
                " contains a NUL byte; text files have none (save it as UTF-8 text)");
  }
  // CR-only files are one line to every line-based parser: their rows would run together.
  if (text.find('\n') == std::string::npos && text.find('\r') != std::string::npos)
    throw Error(path + ": the " + what + " uses CR-only line endings: save it with LF or CRLF");
}

// Reads up to `want` bytes into `out` at `at`; returns how many (fewer only at the end).
std::size_t readSome(int fd, char* out, std::size_t want, const std::string& path, const std::string& what) {
  std::size_t got = 0;
  while (got < want) {
    const ssize_t n = ::read(fd, out + got, want - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(path + ": error while reading the " + what + " (" + std::strerror(errno) + ")");
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  return got;
}

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what) {
  const std::string at = path + ": the " + what;
  // O_NONBLOCK: opening a named pipe must not wait for a writer before it is refused below.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw Error(path + ": cannot open the " + what + " for reading (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw Error(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(info.st_mode)) throw Error(at + " " + kindOf(info.st_mode));
  const auto size = static_cast<unsigned long long>(info.st_size);
  if (size > kMaxTextFileBytes)
    throw Error(at + " has " + std::to_string(size) + " bytes, more than the " + sizeText(kMaxTextFileBytes) +
                " an input file may have");
  if (size == 0) throw Error(at + " is empty");
  std::string text(static_cast<std::size_t>(size), '\0');
  text.resize(readSome(file.fd, &text[0], text.size(), path, what));
  // A file that grew since fstat: what it has beyond, up to the limit and one byte more.
  char chunk[1 << 16];
  while (std::size_t n = readSome(file.fd, chunk, sizeof chunk, path, what)) {
    text.append(chunk, n);
    if (text.size() > kMaxTextFileBytes)
      throw Error(at + " grew past the " + sizeText(kMaxTextFileBytes) + " an input file may have while it was read");
  }
  if (text.empty()) throw Error(at + " is empty");
  checkText(text, path, what);
  return text;
}

}  // namespace emusim
