#pragma once
// The runs a sweep file expands to, in a fixed order: grid sweeps row-major over the product
// (list points outermost, then the grid rows in file order, the last varying fastest);
// one-at-a-time sweeps the baseline, then per perturb row its -X % and +X % runs.
#include "emusim/sweep/SweepFile.h"

#include <string>
#include <vector>

namespace emusim {

struct SweepRun {
  std::string id;      // "r0000", ...: the run's folder under DIR/runs
  std::string group;   // one-at-a-time: the perturbed parameter or "baseline"; grid: ""
  std::string change;  // one-at-a-time: "-30 %", "+30 %", "baseline"; grid: ""
  std::vector<double> values;  // one per SweepPlan::parameters
};

struct SweepPlan {
  std::vector<std::string> parameters;  // the varied parameters, one column each
  bool oneAtATime = false;
  std::vector<SweepRun> runs;
};

// Expands a checked sweep; a perturbed value outside its parameter's physical range, or a
// perturbation of a parameter whose base value is 0, throws emusim::Error naming file and line.
SweepPlan expandSweep(const SweepDefinition& sweep);

}  // namespace emusim
