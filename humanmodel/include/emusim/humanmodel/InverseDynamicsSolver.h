#pragma once
// Inverse dynamics of a HumanModel's tree, frame by frame: the net generalized force at every
// coordinate that produces given accelerations at given positions and speeds,
//     tau = M(q) qddot + c(q, qdot) - f_gravity(q) - f_passive(q, qdot)   [tree, loops ignored]
// computed with SimbodyMatterSubsystem::calcResidualForceIgnoringConstraints (the operator
// OpenSim's inverse-dynamics tool uses). Loop-closure constraints and any other force elements
// of the system are not included: the split of loads across a closed loop is a modelling choice
// left to the caller (models/SOURCES.md [B6]).
//
// One State is kept and reused; solve() does not allocate (buffers sized at construction).
#include "emusim/humanmodel/HumanModel.h"

#include <Simbody.h>

#include <vector>

namespace emusim {

struct InverseDynamicsOptions {
  bool includeGravity = true;   // the model's Force::Gravity (zero unless built with gravity)
  bool includePassive = false;  // subtract the model's passive joint torques
};

class InverseDynamicsSolver {
public:
  // Throws emusim::Error if a coordinate has no scalar q (floating joints) or includePassive is
  // set for a model without passive joints.
  explicit InverseDynamicsSolver(const HumanModel& model,
                                 const InverseDynamicsOptions& options = {});

  // q (rad or m), qdot, qddot in the order of model.getCoordinates(); returns the generalized
  // forces (N m or N) in the same order. The reference stays valid until the next call.
  const SimTK::Vector& solve(double time_s, const SimTK::Vector& q, const SimTK::Vector& qdot,
                             const SimTK::Vector& qddot);

  // The working State after the last solve (realized to Velocity).
  const SimTK::State& getState() const { return state_; }
  const HumanModel& getModel() const { return model_; }

private:
  const HumanModel& model_;
  InverseDynamicsOptions options_;
  SimTK::State state_;
  std::vector<SimTK::QIndex> qIndex_;
  std::vector<SimTK::UIndex> uIndex_;
  SimTK::Vector mobilityForces_;
  SimTK::Vector_<SimTK::SpatialVec> noBodyForces_;
  SimTK::Vector udot_;
  SimTK::Vector residual_;
  SimTK::Vector tau_;
  bool gravityOn_ = false;
};

}  // namespace emusim
