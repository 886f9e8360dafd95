#pragma once
// Whether a task run is a result at all: every coordinate inside its range of motion in every
// frame (plus the passive stop's allowance), the hands on their grasps, the constraints met, no
// unexplained force left on the environment by inverse dynamics, and the energy balance closed.
// Each check has a tolerance and the reason for it, written here once; checks.csv prints them
// with a verdict. TaskRunner::run() refuses a result that fails one (issue 18).
#include "emusim/humanmodel/JointRangeCheck.h"
#include "emusim/tasks/TaskResult.h"
#include "emusim/tasks/ValidityCheck.h"

#include <string>
#include <vector>

namespace emusim {

struct ResultValidity {
  std::vector<ValidityCheck> checks;
  std::string rangeViolation;  // the first out-of-range frame, described (empty: none)
  bool valid() const;
  // "invalid result of task T C: <every failed check with value and tolerance>" (empty if valid).
  std::string failure(const std::string& task, const std::string& condition) const;
};

// Tolerances, with their reasons.
struct ValidityTolerances {
  // Beyond a joint's range: the passive stop's allowance, 5 deg (JointRangeCheck.h gives why).
  static constexpr double rangeExcess_deg = JointRangeCheck::kStopAllowance_rad * kDegPerRad;
  // The hands on their grasps and every constraint: the integrator holds positions to 1e-10
  // (constraint tolerance) and assembly to 1e-8 m; 1 um is 100 times that and still a
  // thousandth of a millimetre, far below anything a hand position means.
  static constexpr double graspError_m = 1e-6;
  static constexpr double constraintError = 1e-6;
  // The generalized force inverse dynamics leaves on the environment (N, N m): zero when the
  // motion is consistent with its constraints. Round-off leaves 1e-14 on the shipped tasks; a
  // degenerate scene (a zero-radius wheel) left 0.39 N m. 1e-6 keeps eight orders of margin
  // above round-off and is a millionth of a newton metre, nothing a joint torque would notice.
  static constexpr double unactuatedResidual = 1e-6;
  // The energy balance's mismatch: the trapezoidal integrals' discretization (it falls with the
  // recording interval) and the integrator's noise on the suit's integrated work (observed at
  // most 1.7e-4 J of 23.7 J). At most 1 % of the joint work int sum_i |tau_i u_i| dt, and never
  // required below 1 mJ (a run that does almost no work).
  static constexpr double energyResidualFraction = 0.01;
  static constexpr double energyResidualFloor_J = 1e-3;
};

// checks.csv's validity columns, appended after a tool's own columns: the worst range excess
// (deg), the tolerance of every check, the kinetic energy left in the last frame (J) and the
// verdict ("valid", or "invalid" for a run made with TaskOptions::refuseInvalid false).
std::string validityCsvHeader();            // "max_range_excess_deg,tolerance_...,verdict"
std::string validityCsvCells(const TaskResult& result);  // the same columns, full precision

// The checks of `result` against `ranges` (the run's model). Never throws.
ResultValidity assessValidity(const TaskResult& result, const JointRangeCheck& ranges);

}  // namespace emusim
