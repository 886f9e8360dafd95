#pragma once
// Simbody force element applying a PassiveJointLaw to each of a set of 1-dof coordinates
// (generalized mobility forces). HumanModel adds one when passive joints are requested; it is
// switched on and off per State with Force::enable/disable (HumanModel::setPassiveJointsEnabled).
// It depends on velocities (damping), so dependsOnlyOnPositions() keeps the default false.
#include "emusim/humanmodel/PassiveJointLaw.h"

#include <Simbody.h>

#include <vector>

namespace emusim {

class PassiveJointForce : public SimTK::Force::Custom::Implementation {
public:
  struct Entry {
    SimTK::MobilizedBodyIndex mobod;
    int indexInMobilizer = 0;  // the mobility (q and u index within the mobilizer)
    PassiveJointLaw law;
  };

  PassiveJointForce(const SimTK::SimbodyMatterSubsystem& matter, std::vector<Entry> entries);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

  const std::vector<Entry>& entries() const { return entries_; }

private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<Entry> entries_;
};

}  // namespace emusim
