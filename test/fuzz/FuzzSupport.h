#pragma once
// Shared by emusim's fuzz targets (libFuzzer entry point LLVMFuzzerTestOneInput). A target
// feeds one input to one loader; an emusim::Error is the expected answer to bad input, and
// anything else (a signal, another exception, a sanitizer report, a leak, a timeout) is a
// finding. The same sources also build with replay_main.cpp, which runs saved inputs under
// CTest (test/fuzz/regressions).
#include "emusim/Error.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

namespace emusim::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Writes the input to a per-process scratch file (the loaders under test read files) and
// returns its path; `name` ends it (e.g. "loop.csv").
inline std::string scratchFile(const std::uint8_t* data, std::size_t size, const std::string& name,
                               const std::string& folder = "/tmp") {
  const std::string path = folder + "/emusim_fuzz_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

// Runs f; an emusim::Error is a clean rejection.
template <class F>
void expectCleanRejection(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace emusim::fuzz
