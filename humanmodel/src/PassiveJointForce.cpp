#include "emusim/humanmodel/PassiveJointForce.h"

namespace emusim {

PassiveJointForce::PassiveJointForce(const SimTK::SimbodyMatterSubsystem& matter,
                                     std::vector<Entry> entries)
    : matter_(matter), entries_(std::move(entries)) {}

void PassiveJointForce::calcForce(const SimTK::State& state,
                                  SimTK::Vector_<SimTK::SpatialVec>&,
                                  SimTK::Vector_<SimTK::Vec3>&,
                                  SimTK::Vector& mobilityForces) const {
  for (const Entry& e : entries_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(e.mobod);
    const double q = mb.getOneQ(state, e.indexInMobilizer);
    const double u = mb.getOneU(state, e.indexInMobilizer);
    mb.applyOneMobilityForce(state, e.indexInMobilizer, e.law.torque_Nm(q, u), mobilityForces);
  }
}

SimTK::Real PassiveJointForce::calcPotentialEnergy(const SimTK::State& state) const {
  SimTK::Real pe = 0;
  for (const Entry& e : entries_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(e.mobod);
    pe += e.law.potentialEnergy_J(mb.getOneQ(state, e.indexInMobilizer));
  }
  return pe;
}

}  // namespace emusim
