#pragma once
// The payload translation task (thesis sections 3.3.2, 4.2): the astronaut, feet in the foot
// restraint, holds a payload welded to both hand centres of mass while the payload's motion is
// prescribed along a path; then inverse dynamics gives the joint torques the astronaut must
// supply to produce that motion with the drive removed.
//
// Phases:
// 1. Scene: astronaut (suited or not) in the thesis's initial posture; payload box on a Free
//    mobilizer, its translation prescribed and its orientation held; Constraint::Weld from each
//    hand CM to a point of the payload's near face; rigid lower body = locked ankles, knees,
//    hips, lumbar (see LowerBody). Assembled with SimTK::Assembler. With a compliant lower body
//    and options.equilibriumStart (default), the scene is then moved to its static equilibrium
//    with the payload held (StaticEquilibrium.h), each suit joint on the leg that the move from
//    the thesis's posture implies: the pull starts at rest, with no start-up transient.
// 2. Kinematic phase: forward simulation (Runge-Kutta-Merson) recording a State every
//    recordInterval_s. Free joints move under passive impedance and, suited, the suit torques.
// 3. Inverse dynamics per frame. With r = M udot + c - f_suit - f_gravity (the suit and gravity
//    are loads, the passive impedance belongs to the astronaut), the joint torques are
//    tau = r + G^T lambda on the human coordinates, where the constraint multipliers lambda
//    (hand welds, pelvis weld) must leave no generalized force on the payload (drive removed).
//    Two hands and two feet make lambda indeterminate; the rule: the lambda that minimises the
//    sum of squared joint torques (N m, equal weights), a unique minimum-norm solution that is
//    symmetric for a symmetric task.
#include "emusim/tasks/Astronaut.h"
#include "emusim/tasks/PayloadTaskOptions.h"
#include "emusim/tasks/PayloadTaskResult.h"
#include "emusim/tasks/StaticEquilibrium.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace emusim {

class PayloadTranslationTask {
public:
  // Builds and assembles the scene; throws emusim::Error on bad options, an unreachable path
  // (a hand target beyond the arm's reach at the start or the end) or a failed assembly.
  explicit PayloadTranslationTask(const PayloadTaskOptions& options);

  // Runs phases 2 and 3. `progress(fraction)` is called now and then (may be empty).
  // run() and replayWithJointTorques() are const but not reentrant: they attach their recorder
  // and torque table to the task's system for their duration (one call at a time per task).
  PayloadTaskResult run(const std::function<void(double)>& progress = {}) const;

  const Astronaut& astronaut() const { return *astronaut_; }
  const PayloadTaskOptions& options() const { return options_; }
  std::string conditionName() const;
  // The assembled initial State, before the hold.
  const SimTK::State& initialState() const { return initial_; }
  // The State at t = 0, when the pull starts: initialState() after holding the payload still for
  // options().hold_s (deterministic; the kinematic phase and the replay both start from it).
  SimTK::State stateAtStart() const;
  const SimTK::MobilizedBody& payload() const { return payload_; }
  // Equilibrium start minus the thesis's assembled posture, per coordinate (rad; all zero unless
  // options().equilibriumStart and a compliant lower body), and how the solve went.
  const std::vector<double>& startShift_rad() const { return startShift_rad_; }
  const StaticEquilibriumReport& equilibriumReport() const { return equilibrium_; }

  // Forward dynamics driven by the given joint torques, with the prescribed drive, the locks and
  // the axial holds removed: the passive element acts on the actual state and the tabulated
  // remainder (tau - tau_passive, linear in time between frames) is applied on top. Returns the
  // coordinates at the result's frame times: the round-trip check.
  std::vector<std::vector<double>> replayWithJointTorques(const PayloadTaskResult& result) const;

private:
  void buildScene();
  void lockForCondition(SimTK::State& state) const;
  void settleToEquilibrium();

  class ReplayTorques;   // Force element applying tabulated joint torques (replay only)
  class StateRecorder;   // periodic reporter: interpolated States every recordInterval_s

  PayloadTaskOptions options_;
  const ReplayTorques* replay_ = nullptr;
  const StateRecorder* recorder_ = nullptr;
  SimTK::ForceIndex replayForce_;
  std::unique_ptr<Astronaut> astronaut_;
  SimTK::MobilizedBody payload_;
  std::vector<SimTK::ConstraintIndex> handWelds_, axialHolds_;
  std::vector<int> lockedCoordinates_;          // indices in the model's coordinates
  SimTK::State initial_;
  std::vector<double> startShift_rad_;
  StaticEquilibriumReport equilibrium_;
  double sceneWall_s_ = 0;
};

}  // namespace emusim
