#pragma once
// One self-check of a run: a measured value, the tolerance it must not exceed (ResultValidity.h
// gives each tolerance's reason) and the verdict.
#include <string>

namespace emusim {

struct ValidityCheck {
  std::string name;  // e.g. "max_grasp_error_m"
  double value = 0;  // measured on the run (the larger, the worse)
  double tolerance = 0;
  bool pass() const { return value <= tolerance; }  // NaN fails
};

}  // namespace emusim
