#include "emusim/tasks/EnergyBalance.h"

#include "emusim/foundation/Error.h"

namespace emusim {

EnergyBalance calcEnergyBalance(const TaskResult& r) {
  const std::size_t n = r.time_s.size();
  if (n < 2 || r.jointTorque_Nm.size() != n || r.kineticEnergy_J.size() != n || r.environmentPower_W.size() != n)
    throw Error("energy balance: the result has fewer than 2 frames or incomplete series");
  EnergyBalance e;
  auto jointPower = [&](std::size_t f) {
    double p = 0;
    for (std::size_t i = 0; i < r.coordinates.size(); ++i) p += r.jointTorque_Nm[f][i] * r.u_radPerS[f][i];
    return p;
  };
  for (std::size_t f = 1; f < n; ++f) {
    const double dt = r.time_s[f] - r.time_s[f - 1];
    e.jointEnergyNet_J += 0.5 * dt * (jointPower(f) + jointPower(f - 1));
    e.environmentWork_J += 0.5 * dt * (r.environmentPower_W[f] + r.environmentPower_W[f - 1]);
  }
  e.kineticEnergyChange_J = r.kineticEnergy_J.back() - r.kineticEnergy_J.front();
  e.suitWork_J = r.suitWork_J.empty() ? 0.0 : r.suitWork_J.back() - r.suitWork_J.front();
  e.residual_J = e.jointEnergyNet_J - (e.kineticEnergyChange_J + e.suitWork_J - e.environmentWork_J);
  return e;
}

}  // namespace emusim
