#include "emusim/humanmodel/InverseDynamicsSolver.h"

#include "emusim/foundation/Error.h"

namespace emusim {

InverseDynamicsSolver::InverseDynamicsSolver(const HumanModel& model,
                                             const InverseDynamicsOptions& options)
    : model_(model), options_(options), state_(model.getDefaultState()) {
  const auto& coords = model.getCoordinates();
  const int nu = state_.getNU();
  if (static_cast<int>(coords.size()) != nu)
    throw Error("inverse dynamics: the model has " + std::to_string(nu) +
                " mobilities but " + std::to_string(coords.size()) + " coordinates");
  for (const auto& c : coords) {
    if (!c.hasScalarQ)
      throw Error("inverse dynamics from coordinate values needs one q per coordinate; joint '" +
                  c.joint + "' is floating (quaternion)");
    qIndex_.push_back(c.q);
    uIndex_.push_back(c.u);
  }
  if (options_.includePassive && !model.hasPassiveJoints())
    throw Error("inverse dynamics: passive joint torques requested but the model has none");
  gravityOn_ = options_.includeGravity && model.getGravity_G().normSqr() > 0;
  mobilityForces_.resize(nu);
  mobilityForces_.setToZero();
  udot_.resize(nu);
  udot_.setToZero();
  residual_.resize(nu);
  tau_.resize(nu);
  model.getSystem().realize(state_, SimTK::Stage::Velocity);
}

const SimTK::Vector& InverseDynamicsSolver::solve(double time_s, const SimTK::Vector& q,
                                                  const SimTK::Vector& qdot,
                                                  const SimTK::Vector& qddot) {
  const int n = static_cast<int>(qIndex_.size());
  if (q.size() != n || qdot.size() != n || qddot.size() != n)
    throw Error("inverse dynamics: expected " + std::to_string(n) + " values per vector");
  state_.setTime(time_s);
  SimTK::Vector& Q = state_.updQ();
  for (int i = 0; i < n; ++i) Q[qIndex_[i]] = q[i];
  SimTK::Vector& U = state_.updU();
  for (int i = 0; i < n; ++i) U[uIndex_[i]] = qdot[i];
  for (int i = 0; i < n; ++i) udot_[uIndex_[i]] = qddot[i];
  const SimTK::MultibodySystem& system = model_.getSystem();
  system.realize(state_, SimTK::Stage::Velocity);

  const SimTK::Vector* fMob = &mobilityForces_;
  if (options_.includePassive) {
    const auto& laws = model_.getPassiveJointLaws();
    const auto& idx = model_.getPassiveCoordinateIndices();
    mobilityForces_.setToZero();
    for (std::size_t k = 0; k < laws.size(); ++k) {
      const auto i = static_cast<std::size_t>(idx[k]);
      mobilityForces_[uIndex_[i]] += laws[k].torque_Nm(Q[qIndex_[i]], U[uIndex_[i]]);
    }
  }
  const SimTK::Vector_<SimTK::SpatialVec>& fBody =
      gravityOn_ ? model_.getGravity().getBodyForces(state_) : noBodyForces_;
  model_.getMatter().calcResidualForceIgnoringConstraints(state_, *fMob, fBody, udot_, residual_);
  for (int i = 0; i < n; ++i) tau_[i] = residual_[uIndex_[i]];
  return tau_;
}

}  // namespace emusim
