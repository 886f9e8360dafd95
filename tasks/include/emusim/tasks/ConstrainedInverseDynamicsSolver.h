#pragma once
// Inverse dynamics of a closed-loop system: the generalized forces on the actuated mobilities
// (the joint torques) that produce a given motion, when constraints (grasps, a foot restraint,
// loop closures) also carry load and some mobilities (a payload, a wheel) are not actuated.
//
// With r = M udot + c - f_applied (calcResidualForceIgnoringConstraints: the applied forces are
// the loads: suit, gravity, environment forces) and G^T the constraint-force map, the
// generalized forces that remain are tau = r + G^T lambda. On the unactuated mobilities they
// must vanish: r_U + G_U^T lambda = 0. Two hands and two feet make lambda indeterminate; the
// split rule: the lambda that minimises the sum of squared joint torques sum tau_i^2 (N m, equal
// weights) subject to that, the minimum-norm solution of its KKT system where lambda is still
// not unique. The minimum is unique in tau and symmetric for a symmetric task.
#include <Simbody.h>

#include <vector>

namespace emusim {

class ConstrainedInverseDynamicsSolver {
public:
  struct Solution {
    std::vector<double> tau;     // per actuated mobility, in the order given (N m or N)
    std::vector<double> lambda;  // multipliers of the enabled constraint equations
    double unactuatedResidual = 0;  // |r_U + G_U^T lambda|: the motion's generalized force left unbalanced
  };

  // `actuated`: the mobilities whose generalized forces are the unknowns; every other mobility
  // of the system is unactuated.
  ConstrainedInverseDynamicsSolver(const SimTK::SimbodyMatterSubsystem& matter, std::vector<SimTK::UIndex> actuated);

  // `state` realized to Stage::Dynamics (Velocity suffices for the constraint map) with the
  // constraints that carry load enabled; the applied loads as mobility and body forces; udot the
  // motion's accelerations (one per mobility).
  Solution solve(const SimTK::State& state, const SimTK::Vector& appliedMobilityForces,
                 const SimTK::Vector_<SimTK::SpatialVec>& appliedBodyForces, const SimTK::Vector& udot) const;

private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<int> actuated_, unactuated_;
};

}  // namespace emusim
