// SceneBuilder::finalize: the rigid condition's locks, the suit's initial histories and the
// equilibrium start (the assembly itself: SceneAssembly.cpp).
#include "emusim/tasks/SceneBuilder.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/JointRangeCheck.h"
#include "emusim/tasks/TabulatedJointTorques.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

namespace emusim {

std::unique_ptr<const Scene> SceneBuilder::finalize() {
  if (finalized_) throw Error(what() + ": the scene is already finalized");
  if (!scene_->hasDrive_) throw Error(what() + ": the task set no drive");
  finalized_ = true;
  const auto wall0 = std::chrono::steady_clock::now();
  HumanModel& m = scene_->astronaut_->model();
  // A force the task adds acts in the kinematic phase; inverse dynamics must count it too.
  for (SimTK::ForceIndex f(forcesBefore_); f < m.getForces().getNumForces(); ++f)
    if (std::find(scene_->loads_.begin(), scene_->loads_.end(), f) == scene_->loads_.end())
      throw Error(what() + ": force element " + std::to_string(f) +
                  " was added to the scene but not declared with addLoad (inverse dynamics would leave it out)");
  scene_->replayTorques_ = &TabulatedJointTorques::addTo(m, scene_->replayForce_);
  m.updSystem().realizeTopology();
  assemble();
  scene_->astronaut_->initializeSuit(scene_->initial_);
  scene_->startShift_rad_.assign(m.getCoordinates().size(), 0.0);
  // Rigid: the coordinates not locked settle too, unless the task holds some: a held arm is
  // posed by the task's hand path and holds, as the thesis's rigid inverse kinematics did.
  const bool settle = condition().lowerBody == LowerBody::Compliant || scene_->holds_.empty();
  if (options_.equilibriumStart && settle) settleToEquilibrium();
  // The equilibrium may press a joint into its (compliant) passive stop, within the allowance.
  if (const auto v = JointRangeCheck(m).check(scene_->initial_, JointRangeCheck::kStopAllowance_rad))
    throw Error(what() + ": the equilibrium start is out of range: " + v->message());
  m.getSystem().realize(scene_->initial_, SimTK::Stage::Position);
  const SimTK::MobilizedBody& driven = m.getMatter().getMobilizedBody(scene_->drive_.body);
  scene_->driveStart_G = driven.getBodyOriginLocation(scene_->initial_);
  if (scene_->drive_.kind == Drive::Kind::Angle && driven.getNumQ(scene_->initial_) != 1)
    throw Error(what() + ": an angle drive needs a one-coordinate mobilizer (a pin)");
  scene_->driveStartAngle_ = driven.getNumQ(scene_->initial_) == 1 ? driven.getOneQ(scene_->initial_, 0) : 0.0;
  scene_->sceneWall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return std::unique_ptr<const Scene>(scene_.release());
}

// Rigid lower body: ankles, knees, hips and lumbar locked (their mobilizers). The
// pelvis loop is then made of locked mobilizers only, whose multipliers Simbody leaves
// undefined (NaN; models/SOURCES.md [B5]): the loop carries no information while locked.
void SceneBuilder::lockForCondition(SimTK::State& state) const {
  const HumanModel& m = scene_->human();
  std::set<SimTK::MobilizedBodyIndex> locked;
  const bool rigid = condition().lowerBody == LowerBody::Rigid;
  for (const HumanModel::Coordinate& c : m.getCoordinates())
    if (rigid && isLowerBodyCoordinate(c.name) && locked.insert(c.mobod).second)
      m.getMatter().getMobilizedBody(c.mobod).lock(state, SimTK::Motion::Position);
  scene_->locked_.assign(locked.begin(), locked.end());
  if (rigid)
    for (SimTK::ConstraintIndex cx : m.getLoopClosureConstraints()) m.getMatter().getConstraint(cx).disable(state);
}

// The compliant body's rest posture with the environment held at its start: the file's posture
// is the initial guess. Every suit joint's history is the one the move from that posture
// implies: its initial branch up to the posture's angle, then a monotone leg to the candidate
// angle (a first-order reversal curve if the leg runs against the initial branch).
void SceneBuilder::settleToEquilibrium() {
  const HumanModel& m = scene_->human();
  SimTK::State& initial = scene_->initial_;
  std::vector<SimTK::QIndex> freeQ;
  std::vector<SimTK::UIndex> freeU;
  for (const HumanModel::Coordinate& c : m.getCoordinates()) {
    if (std::find(scene_->locked_.begin(), scene_->locked_.end(), c.mobod) != scene_->locked_.end()) continue;
    if (!c.hasScalarQ) throw Error(what() + ": coordinate '" + c.name + "' is not a scalar angle (equilibrium start)");
    freeQ.push_back(c.q);
    freeU.push_back(c.u);
  }
  struct Leg {
    const SuitJointForce* joint;
    double start_rad;
    PreisachHistory start;
  };
  std::vector<Leg> legs;
  for (const SuitJointForce* j : scene_->astronaut().suitJoints())
    legs.push_back({j, j->getAngle_rad(initial), j->getHistory(initial)});
  const auto onLegs = [&legs](SimTK::State& s) {
    for (const Leg& leg : legs) {
      PreisachHistory h = leg.start;
      const double move = leg.joint->getAngle_rad(s) - leg.start_rad;
      if ((h.rising() ? move : -move) < 0) leg.joint->joint().model->recordReversal(h, leg.start_rad);
      leg.joint->setHistory(s, h);
    }
  };
  const SimTK::Vector startQ = initial.getQ();
  // Holds are speed constraints, satisfied at rest: off for the static solve, on again after.
  for (SimTK::ConstraintIndex cx : scene_->holds_) m.getMatter().getConstraint(cx).disable(initial);
  try {
    scene_->equilibrium_ = solveStaticEquilibrium(m.getSystem(), initial, freeQ, freeU, onLegs);
  } catch (const Error& e) {
    throw Error(what() + ": no equilibrium start found from the initial posture (" + e.what() + ")");
  }
  for (SimTK::ConstraintIndex cx : scene_->holds_) m.getMatter().getConstraint(cx).enable(initial);
  const auto& coords = m.getCoordinates();
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (coords[i].hasScalarQ) scene_->startShift_rad_[i] = initial.getQ()[coords[i].q] - startQ[coords[i].q];
}

double Scene::driveProgress(const SimTK::State& s) const {
  const SimTK::MobilizedBody& b = matter().getMobilizedBody(drive_.body);
  if (drive_.kind == Drive::Kind::Angle) return b.getOneQ(s, 0) - driveStartAngle_;
  return ~(b.getBodyOriginLocation(s) - driveStart_G) * drive_.direction_G;
}

}  // namespace emusim
