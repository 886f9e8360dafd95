#pragma once
// The energy balance of a task run, over [0, t_end]: with holonomic, workless constraints (the
// drive removed) the work of all joint torques equals the change of kinetic energy plus the
// work done on the suit minus the work of the other loads (gravity, environment forces):
//   int sum_i tau_i u_i dt = dKE + W_suit - int P_environment dt.
// The left side is the net (signed) joint energy, jointEnergyNet_J; the joint work reported
// elsewhere is int |tau u| dt per coordinate, a different quantity.
// Every term by the trapezoidal rule over the recorded frames; the residual is their mismatch
// (discretization only: it falls with the recording interval).
#include "emusim/tasks/TaskResult.h"

namespace emusim {

struct EnergyBalance {
  // int sum_i tau_i u_i dt, signed: the energy-balance term, not the joint work int |P| dt of
  // summary.csv (work_J); checks.csv calls it joint_energy_net_J.
  double jointEnergyNet_J = 0;
  double kineticEnergyChange_J = 0;
  double suitWork_J = 0;         // work done on the suit (absorbed: hysteresis and damping)
  double environmentWork_J = 0;  // int P_environment dt (negative: absorbed, e.g. friction)
  double residual_J = 0;         // jointEnergyNet - (dKE + suitWork - environmentWork)
};

EnergyBalance calcEnergyBalance(const TaskResult& result);

}  // namespace emusim
