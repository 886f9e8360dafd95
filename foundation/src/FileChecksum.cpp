#include "emusim/foundation/FileChecksum.h"

#include "emusim/foundation/Error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace emusim {

std::string FileFingerprint::text() const {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(checksum));
  return std::to_string(size_bytes) + " " + hex;
}

std::uint64_t fnv1a64(const char* bytes, std::size_t n, std::uint64_t hash) {
  for (std::size_t i = 0; i < n; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t hash) { return fnv1a64(bytes.data(), bytes.size(), hash); }

FileFingerprint fileFingerprint(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    throw Error(path + ": cannot open to check it (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw Error(path + ": is not a regular file");
  }
  FileFingerprint f;
  f.checksum = 0xcbf29ce484222325ull;
  std::string chunk(1 << 16, '\0');
  for (;;) {
    const ssize_t n = ::read(fd, &chunk[0], chunk.size());
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw Error(path + ": read failed (" + std::strerror(e) + ")");
    }
    if (n == 0) break;
    f.size_bytes += static_cast<std::uint64_t>(n);
    f.checksum = fnv1a64(chunk.data(), static_cast<std::size_t>(n), f.checksum);
  }
  ::close(fd);
  return f;
}

FileFingerprint parseFingerprint(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string size, hex, extra;
  in >> size >> hex;
  const bool digits = !size.empty() && size.find_first_not_of("0123456789") == std::string::npos && size.size() <= 19;
  const bool hexDigits = hex.size() == 16 && hex.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (!digits || !hexDigits || (in >> extra))
    throw Error(where + ": expected '<size in bytes> <16 hex digits>', got '" + printable(text) + "'");
  FileFingerprint f;
  f.size_bytes = std::stoull(size);
  f.checksum = std::stoull(hex, nullptr, 16);
  return f;
}

}  // namespace emusim
