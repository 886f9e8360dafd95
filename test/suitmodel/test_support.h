#pragma once
// Shared helpers for the suitmodel tests: shipped model paths, temporary files, builders.
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/foundation/Units.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

namespace emusim::test {

inline std::string shippedLoop(const std::string& joint) {
  return std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/emu/" + joint + ".csv";
}

// A file in a per-process scratch directory, removed when the object goes away.
class TempFile {
public:
  TempFile(const std::string& name, const std::string& content)
      : path_("/tmp/emusim_test_" + std::to_string(::getpid()) + "_" + name) {
    std::ofstream(path_) << content;
  }
  explicit TempFile(const std::string& name) : path_("/tmp/emusim_test_" + std::to_string(::getpid()) + "_" + name) {}
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

inline PreisachModel modelFor(const std::string& joint, SurfaceInterpolation interp = SurfaceInterpolation::Bilinear,
                              double spacing_deg = 2.0, const HistoryOptions& history = {}) {
  SurfaceOptions s;
  s.interpolation = interp;
  s.nodeSpacing_deg = spacing_deg;
  FamilyOptions f;
  f.curveSpacing_deg = spacing_deg;  // one generated reversal curve per surface node
  return PreisachModel::fromMajorLoopFile(shippedLoop(joint), f, s, history);
}

inline double rad(double deg) { return deg * kRadPerDeg; }

}  // namespace emusim::test
