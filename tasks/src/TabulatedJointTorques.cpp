#include "emusim/tasks/TabulatedJointTorques.h"

#include <algorithm>

namespace emusim {

using Table = std::shared_ptr<const TaskResult>;

const TabulatedJointTorques& TabulatedJointTorques::addTo(HumanModel& model, SimTK::ForceIndex& index) {
  auto* element = new TabulatedJointTorques(model);
  SimTK::Force::Custom force(model.updForces(), element);
  force.setDisabledByDefault(true);
  index = force.getForceIndex();
  return *element;
}

void TabulatedJointTorques::realizeTopology(SimTK::State& state) const {
  tableIndex_ = model_.getForces().allocateDiscreteVariable(state, SimTK::Stage::Dynamics, new SimTK::Value<Table>());
}

void TabulatedJointTorques::setTable(SimTK::State& state, std::shared_ptr<const TaskResult> table) const {
  SimTK::Value<Table>::updDowncast(model_.getForces().updDiscreteVariable(state, tableIndex_)) = std::move(table);
}

void TabulatedJointTorques::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                      SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
  const Table& table = SimTK::Value<Table>::downcast(model_.getForces().getDiscreteVariable(s, tableIndex_));
  if (!table || table->time_s.size() < 2) return;
  const auto& t = table->time_s;
  const double time = std::clamp(s.getTime(), t.front(), t.back());
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()), t.size() - 1) - 1;
  const double w = (time - t[k]) / (t[k + 1] - t[k]);
  const std::size_t k0 = k > 0 ? k - 1 : k, k3 = k + 2 < t.size() ? k + 2 : k + 1;
  const double w2 = w * w, w3 = w2 * w;
  const double c0 = -0.5 * w3 + w2 - 0.5 * w, c1 = 1.5 * w3 - 2.5 * w2 + 1, c2 = -1.5 * w3 + 2 * w2 + 0.5 * w,
               c3 = 0.5 * w3 - 0.5 * w2;
  const bool cubic = k0 != k && k3 != k + 1;
  const auto& coords = model_.getCoordinates();
  const auto& tau = table->jointTorque_Nm;
  const auto& passive = table->passiveTorque_Nm;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    auto active = [&](std::size_t f) { return tau[f][i] - passive[f][i]; };
    mobilityForces[coords[i].u] += cubic ? c0 * active(k0) + c1 * active(k) + c2 * active(k + 1) + c3 * active(k3)
                                         : (1 - w) * active(k) + w * active(k + 1);
  }
}

}  // namespace emusim
