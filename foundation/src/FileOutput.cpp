#include "emusim/foundation/FileOutput.h"

#include "emusim/foundation/Error.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace emusim {
namespace {

namespace fs = std::filesystem;

std::string temporaryBeside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".emusim-partial-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++)))
      .string();
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = temporaryBeside(path);
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ENAMETOOLONG)
    throw Error(path + ": cannot open for writing: the name is too long for the temporary file beside it (" +
                std::to_string(fs::path(partial).filename().string().size()) + " characters, at most 255): choose a shorter name");
  if (fd < 0) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      std::remove(partial.c_str());
      throw Error(path + ": write failed (" + std::strerror(e) + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    std::remove(partial.c_str());
    throw Error(path + ": write failed (" + std::strerror(errno) + ")");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(partial.c_str());
    throw Error(path + ": cannot move the completed file into place (" + std::strerror(e) + ")");
  }
}

void requireReplaceableFile(const std::string& option, const std::string& path, const std::string& signature,
                            const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  for (const auto& [inputOption, input] : inputs)
    if (!input.empty() && fs::exists(st) && fs::equivalent(path, input, ec))
      throw Error(option + " " + path + " is the input of " + inputOption + ": it would be overwritten; choose another " + option);
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st)) throw Error(option + " " + path + " is a symbolic link; it is left as it is: choose another " + option);
  if (!fs::is_regular_file(st)) throw Error(option + " " + path + " exists and is not a regular file; choose another " + option);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::string head(4096, '\0');
  head.resize(f ? std::fread(&head[0], 1, head.size(), f) : 0);
  if (f) std::fclose(f);
  if (head.find(signature) == std::string::npos)
    throw Error(option + " " + path + " exists and was not written by this tool (it lacks '" + signature +
                "'); it is left as it is: choose another " + option + " or remove it");
}

}  // namespace emusim
