#pragma once
// Shared by emusim's fuzz targets (libFuzzer entry point LLVMFuzzerTestOneInput). A target
// feeds one input to one loader; an emusim::Error is the expected answer to bad input, and
// anything else (a signal, another exception, a sanitizer report, a leak, a timeout) is a
// finding. The same sources also build with replay_main.cpp, which runs saved inputs under
// CTest (test/fuzz/regressions).
#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/foundation/Units.h"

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

// The thesis's 2-degree node spacing, or a coarser one that keeps the grid at about 400 nodes.
// A surface costs O(nodes^2) by design and may have up to 2001 nodes (about 1 s and 300 MB in
// Release); under the sanitizers that takes longer than the per-input timeout, which would
// report the designed cost as a hang. The node-count limit itself is tested in test/hardening.
inline double cappedSpacing_deg(double lo_rad, double hi_rad) {
  const double range_deg = (hi_rad - lo_rad) * kDegPerRad;
  return range_deg / 2.0 > 400.0 ? range_deg / 400.0 : 2.0;
}

// A few reversals across the whole range, from both initial branches.
inline void trace(const PreisachModel& m) {
  const double lo = m.surface().minAngle_rad(), hi = m.surface().maxAngle_rad();
  for (auto branch : {InitialBranch::Ascending, InitialBranch::Descending}) {
    PreisachHistory h = m.makeHistory(branch, branch == InitialBranch::Ascending ? lo : hi);
    for (double s : {0.5, 0.2, 0.9, 0.4, 1.0, 0.0, 0.7}) (void)m.advance(h, lo + s * (hi - lo));
  }
}

}  // namespace emusim::fuzz
