#pragma once
// The energy balance of a task run, over [0, t_end]: with holonomic, workless constraints (the
// drive removed) the work of all joint torques equals the change of kinetic energy plus the
// work done on the suit minus the work of the other loads (gravity, environment forces):
//   int sum_i tau_i u_i dt = dKE + W_suit - int P_environment dt.
// Every term by the trapezoidal rule over the recorded frames; the residual is their mismatch
// (discretization only: it falls with the recording interval).
#include "emusim/tasks/TaskResult.h"

namespace emusim {

struct EnergyBalance {
  double jointWork_J = 0;        // int sum_i tau_i u_i dt (signed)
  double kineticEnergyChange_J = 0;
  double suitWork_J = 0;         // work done on the suit (absorbed: hysteresis and damping)
  double environmentWork_J = 0;  // int P_environment dt (negative: absorbed, e.g. friction)
  double residual_J = 0;         // jointWork - (dKE + suitWork - environmentWork)
};

EnergyBalance calcEnergyBalance(const TaskResult& result);

}  // namespace emusim
