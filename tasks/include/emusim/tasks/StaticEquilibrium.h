#pragma once
// Static equilibrium of a constrained multibody system at rest: the posture, near a start
// posture, at which the applied generalized forces (passive joints, suit, gravity) are balanced
// by the holonomic constraints alone, so that with u = 0 nothing accelerates.
//
// Unknowns: the free coordinates q_f (scalar q = u coordinates, e.g. pins and gimbals) and the
// multipliers lambda of the enabled holonomic constraints. Equations (Newton-Raphson, central
// finite-difference Jacobian of the force part, analytic constraint Jacobian P):
//   r_f(q) + P_f(q)^T lambda = 0     r = calcResidualForceIgnoringConstraints at u = 0, udot = 0
//   qErr(q) = 0                      (= -applied generalized force), restricted to q_f
// Mobilities that are locked or prescribed stay where they are; their reactions are not asked
// to vanish.
#include <Simbody.h>

#include <functional>
#include <vector>

namespace emusim {

struct StaticEquilibriumOptions {
  double forceTolerance_Nm = 1e-9;        // max |r_f + P_f^T lambda| (N m, or N on sliders)
  double constraintTolerance = 1e-12;     // max |qErr| (m or rad)
  double differenceStep_rad = 1e-7;       // central-difference step of the Jacobian
  int maxIterations = 50;
};

struct StaticEquilibriumReport {
  int iterations = 0;
  double maxForceResidual_Nm = 0;
  double maxConstraintError = 0;
};

// Moves the free coordinates of `state` (indices into state.getQ(), each with its u index)
// to the equilibrium and sets u = 0. `onPositionsChanged`, if given, is called after every
// change of q, before forces are evaluated (e.g. to put force elements with memory on the
// branch that the move from the start posture implies). Throws emusim::Error if the Newton
// iteration does not converge (the message gives the residuals reached).
StaticEquilibriumReport solveStaticEquilibrium(const SimTK::MultibodySystem& system, SimTK::State& state,
                                               const std::vector<SimTK::QIndex>& freeQ,
                                               const std::vector<SimTK::UIndex>& freeU,
                                               const std::function<void(SimTK::State&)>& onPositionsChanged = {},
                                               const StaticEquilibriumOptions& options = {});

}  // namespace emusim
