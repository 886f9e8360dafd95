#pragma once
// Builds the sweep's tidy tables from its run folders alone (a deterministic function of them:
// every engine's collected files are equal bit for bit), each written atomically:
//   DIR/sweep.csv     one row per run x condition x coordinate: run_id[,group,change], every
//                     varied value, then the run folder's summary.csv columns (condition,
//                     status, error, coordinate, work_J, positive_work_J, negative_work_J,
//                     max_torque_Nm, min_torque_Nm, torque_range_Nm, suit_work_J); a run with
//                     no complete folder gives one row per condition with status "missing"
//   DIR/headline.csv  run prefix, figure, value (payload study headline figures)
//   DIR/findings.csv  run prefix, finding, holds
// One-at-a-time sweeps also: sensitivity.csv and sensitivity_findings.csv (SensitivityStudy.h's
// formats) and findings_robustness.csv (finding,thesis,robustness,flips: findingRobustness over
// the successful runs), and sensitivity.md (sensitivityMarkdown).
#include <cstddef>
#include <string>

namespace emusim {

struct SweepCollectStats {
  std::size_t runs = 0, ok = 0, failed = 0, missing = 0;
};

SweepCollectStats collectSweep(const std::string& dir);

}  // namespace emusim
