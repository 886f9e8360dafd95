#pragma once
// A force element that applies tabulated joint torques to the human coordinates: the replay's
// input, as a controller's would be. The table lives in the State (a discrete variable), not in
// the element, so one system serves several replays at once. Disabled by default.
//
// Applied per coordinate: tau - tau_passive, interpolated in time between frames. The passive
// element stays on in the replay (it is the astronaut's own stiffness and damping, and its
// feedback keeps the open-loop replay stable), so only the rest of the joint torque is tabulated.
// Cubic (Catmull-Rom) through the neighbouring frames, linear at the ends: O(dt^3) between frames
// for a smooth torque, where linear interpolation is O(dt^2); it can overshoot where the torque
// has a kink (a suit reversal).
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/tasks/TaskResult.h"

#include <Simbody.h>

#include <memory>

namespace emusim {

class TabulatedJointTorques : public SimTK::Force::Custom::Implementation {
public:
  // Adds the (disabled) element to the model's force subsystem, which owns it; returns it (valid
  // as long as the system) and its index.
  static const TabulatedJointTorques& addTo(HumanModel& model, SimTK::ForceIndex& index);

  // Sets the table this State's replay applies (the result must keep q and torques per frame).
  void setTable(SimTK::State& state, std::shared_ptr<const TaskResult> table) const;

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;

private:
  TabulatedJointTorques(const HumanModel& model) : model_(model) {}
  const HumanModel& model_;
  // Set once, when the system's topology is realized (Simbody's pattern for a force element's
  // own state; see SuitJointForce).
  mutable SimTK::DiscreteVariableIndex tableIndex_;
};

}  // namespace emusim
