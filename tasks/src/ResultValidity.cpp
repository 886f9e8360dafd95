#include "emusim/tasks/ResultValidity.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Units.h"
#include "emusim/tasks/EnergyBalance.h"
#include "emusim/tasks/TaskWork.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

namespace emusim {

namespace {
// The largest |x|; NaN if any x is NaN (a NaN must fail, not vanish in a max).
double worst(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) {
    if (std::isnan(x)) return x;
    m = std::max(m, std::abs(x));
  }
  return m;
}
// The checks in the order assessValidity() makes them.
const char* const kCheckNames[] = {"max_range_excess_deg", "max_grasp_error_m", "max_constraint_error",
                                   "max_unactuated_residual", "abs_energy_residual_J"};

}  // namespace

bool ResultValidity::valid() const {
  return std::all_of(checks.begin(), checks.end(), [](const ValidityCheck& c) { return c.pass(); });
}

std::string ResultValidity::failure(const std::string& task, const std::string& condition) const {
  if (valid()) return "";
  std::ostringstream m;
  m.precision(4);
  m << "invalid result of task " << task << " " << condition << ":";
  const char* sep = " ";
  for (const ValidityCheck& c : checks)
    if (!c.pass()) {
      m << sep << c.name << " = " << c.value << " exceeds its tolerance " << c.tolerance;
      sep = "; ";
    }
  if (!rangeViolation.empty()) m << "; first out of range: " << rangeViolation;
  return m.str();
}

std::string validityCsvHeader() {
  std::string h = "max_range_excess_deg";
  for (const char* n : kCheckNames) h += std::string(",tolerance_") + n;
  return h + ",final_kinetic_energy_J,verdict";
}

std::string validityCsvCells(const TaskResult& r) {
  if (r.validity.size() != std::size(kCheckNames)) throw Error("checks of " + r.condition + ": the run has no validity checks");
  std::string s = formatFullPrecision(r.validity.front().value);
  bool valid = true;
  for (const ValidityCheck& c : r.validity) {
    s += "," + formatFullPrecision(c.tolerance);
    valid = valid && c.pass();
  }
  return s + "," + formatFullPrecision(r.kineticEnergy_J.empty() ? 0.0 : r.kineticEnergy_J.back()) + "," +
         (valid ? "valid" : "invalid");
}

ResultValidity assessValidity(const TaskResult& r, const JointRangeCheck& ranges) {
  using T = ValidityTolerances;
  ResultValidity v;
  const double excess_deg = ranges.maxExcess_rad(r.coordinates, r.q_rad) * kDegPerRad;
  if (const auto first = ranges.check(r.coordinates, r.time_s, r.q_rad, JointRangeCheck::kStopAllowance_rad))
    v.rangeViolation = first->message();
  v.checks.push_back({kCheckNames[0], excess_deg, T::rangeExcess_deg});
  v.checks.push_back({kCheckNames[1], worst(r.graspError_m), T::graspError_m});
  v.checks.push_back({kCheckNames[2], worst(r.constraintError), T::constraintError});
  v.checks.push_back({kCheckNames[3], worst(r.unactuatedResidual), T::unactuatedResidual});
  // A non-finite torque or speed makes the work integrals throw: the balance is then NaN, a
  // failed check, not an exception (a run kept for diagnosis must still come back).
  double work_J = 0, residual_J = std::numeric_limits<double>::quiet_NaN();
  try {
    for (std::size_t i = 0; i < r.coordinates.size(); ++i) work_J += coordinateWork(r, i).work_J;
    residual_J = calcEnergyBalance(r).residual_J;
  } catch (const std::exception&) {
    work_J = 0;
  }
  v.checks.push_back({kCheckNames[4], std::abs(residual_J),
                      std::max(T::energyResidualFloor_J, T::energyResidualFraction * work_J)});
  return v;
}

}  // namespace emusim
