#pragma once
// How robust each finding of the payload study is to the estimated parameters: every estimated
// parameter group is scaled by 1 -/+ a fraction (default 30 %), the four conditions are rerun for
// each variant, and every headline figure and every finding is recomputed. A finding is robust
// if it holds in the baseline and in every variant, fragile if it holds in the baseline but flips
// in some variant, not reproduced if it fails in the baseline.
//
// Groups: lower-body passive k and b [E]; arm passive k and b [E]; the amplitude of each suit
// loop (shoulder, elbow, knee [E]; ankle, the thesis's fit); suit damping c (the thesis's 10
// N m s/rad, in case it did not act in full); the arms' passive biases [E]; the payload's
// rotational inertia (box size [E]; the payload's orientation is held, so it should not matter)
// and its mass (the thesis's 1200 kg; other Spartan carriers are 1360 kg). Two more variants
// test a reading of the
// thesis's code: the ankle suit torque's sign as printed, and the other possible shoulder angle
// mapping (models/emu/suit.csv). Not varied: the passive stops, the reversal-curve family's
// exponent, the segment inertias.
#include "emusim/foundation/Progress.h"
#include "emusim/tasks/PayloadTaskOptions.h"
#include "emusim/spartan/StudyReport.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace emusim {

struct SensitivityVariant {
  std::string group;   // e.g. "lower-body passive k, b"; "baseline" for the unchanged model
  std::string change;  // e.g. "-30 %", "+30 %", "baseline", "sign flipped"
  std::function<void(PayloadTaskOptions&)> apply;
  // false: the variant changes only the suit, so the unsuited conditions are the baseline's
  // (reused, not rerun).
  bool affectsUnsuited = true;
  // A diagnostic variant (e.g. a suit loop switched off) explains a finding; it is not a
  // +/- change of an estimate and takes no part in the robustness marks.
  bool diagnostic = false;
};
// Baseline first, then for each group its -fraction and +fraction variants, then the ankle sign;
// then the diagnostic variants: the thesis's posture as the start (no equilibrium), the knee suit
// loop off, every suit loop off (suit mass and damping only).
std::vector<SensitivityVariant> standardSensitivityVariants(double fraction = 0.3);

// Named headline figures of a study: per condition and reported joint the work (J), per
// condition the Table 4.1 / 4.3 total, and the compliant final-angle differences suited minus
// unsuited (deg) of ankle, knee, hip, shoulder and elbow. Only for conditions present.
std::vector<std::pair<std::string, double>> headlineFigures(const std::vector<ConditionOutcome>& outcomes);

struct SensitivityRun {
  SensitivityVariant variant;
  std::shared_ptr<const std::vector<TaskResult>> results;  // the outcomes point into these
  std::vector<ConditionOutcome> outcomes;
  std::vector<Finding> findings;
  std::vector<std::pair<std::string, double>> headline;
};

struct SensitivitySummary {
  double fraction = 0.3;
  std::vector<SensitivityRun> runs;  // runs[0] is the baseline
  std::size_t runCount = 0;          // simulations actually run
  double wall_s = 0;
};

// Runs every variant's four conditions on `jobs` threads (one pool for all).
// progress (none by default): a Progress.h reporter with these options over the task runs.
SensitivitySummary runSensitivityStudy(const PayloadTaskOptions& base, int jobs, double fraction = 0.3,
                                       const Progress::Options* progress = nullptr);

enum class Robustness { Robust, Fragile, NotReproduced };
// `flips` (may be null) receives the variants under which the finding's verdict differs from the
// baseline's.
Robustness findingRobustness(const SensitivitySummary& summary, int finding, std::string* flips = nullptr);
const char* robustnessName(Robustness r);

// sensitivity.csv: group,change,figure,value,baseline_value,change_percent (one row per variant
// and headline figure); sensitivity_findings.csv: group,change,finding,holds.
std::string sensitivityCsv(const SensitivitySummary& summary);
std::string sensitivityFindingsCsv(const SensitivitySummary& summary);
// The report's sensitivity section (markdown).
std::string sensitivityMarkdown(const SensitivitySummary& summary);

}  // namespace emusim
