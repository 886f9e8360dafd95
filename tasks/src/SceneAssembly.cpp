// SceneBuilder::assemble: the initial posture with every constraint met (the hands at their
// grasps, the feet's loop closed), inside every joint's range.
#include "emusim/tasks/SceneBuilder.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/JointRangeCheck.h"
#include "emusim/tasks/ModelScaling.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace emusim {

namespace {

SimTK::MobilizerQIndex qInMobilizer(const SimTK::MobilizedBody& b, const SimTK::State& s, SimTK::QIndex q) {
  return SimTK::MobilizerQIndex(q - b.getFirstQIndex(s));
}

// The coordinates at (or within 1e-4 rad of) a bound of their range: what stops an assembly
// that has no in-range solution.
std::string coordinatesAtLimits(const HumanModel& m, const SimTK::State& s) {
  std::ostringstream t;
  t.precision(4);
  for (const HumanModel::Coordinate& c : m.getCoordinates()) {
    if (!c.hasLimits || !c.hasScalarQ) continue;
    const double q = s.getQ()[c.q];
    if (std::abs(q - c.lower) < 1e-4 || std::abs(q - c.upper) < 1e-4)
      t << (t.tellp() > 0 ? ", " : "") << c.name << " at " << q * kDegPerRad << " deg (range ["
        << c.lower * kDegPerRad << ", " << c.upper * kDegPerRad << "])";
  }
  return t.tellp() > 0 ? t.str() : "none at a limit";
}

std::string flattened(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// One assembly of `s` with the mobilizers `locked` held where they are. Simbody's Assembler
// alone returns any q that meets the constraints: revolute joints wrapped by whole turns and
// mirror branches (a hyperextended elbow) among them (models/SOURCES.md [B11]). So each free
// human coordinate is bounded by its range (Assembler::restrictQ) and the goal is the file's
// posture (a QValue goal per coordinate, weight 1: the sum of squared angle changes, rad^2). Of
// the postures that place the hands, the one nearest the file's posture inside every range is
// taken, deterministically. Where the constraints already hold and the posture is the start (the
// thesis's grasp), the Assembler returns the State untouched. Throws what the Assembler throws.
void assembleInRange(const HumanModel& m, const SimTK::Vector& postureQ,
                     const std::vector<SimTK::MobilizedBodyIndex>& locked, SimTK::State& s, SimTK::State& bestAttempt) {
  const auto isLocked = [&locked](SimTK::MobilizedBodyIndex b) {
    return std::find(locked.begin(), locked.end(), b) != locked.end();
  };
  SimTK::Assembler assembler(m.getSystem());
  for (SimTK::MobilizedBodyIndex b : locked) assembler.lockMobilizer(b);
  for (const HumanModel::Coordinate& c : m.getCoordinates()) {
    if (!c.hasScalarQ || isLocked(c.mobod)) continue;
    const SimTK::MobilizerQIndex qx = qInMobilizer(m.getMatter().getMobilizedBody(c.mobod), s, c.q);
    if (c.hasLimits) assembler.restrictQ(c.mobod, qx, c.lower, c.upper);
    assembler.adoptAssemblyGoal(new SimTK::QValue(c.mobod, qx, postureQ[c.q]));
  }
  // With the goal the interior point method stops near, not at, the constraints (9e-9 seen where
  // 1e-10 is asked): it is asked for 1e-8, and the constraints alone are then polished to 1e-10
  // from there (a step of order 1e-8 rad, inside the ranges' slack).
  assembler.setErrorTolerance(1e-8);
  assembler.setAccuracy(1e-10);
  try {
    assembler.assemble(s);
  } catch (...) {
    bestAttempt = assembler.getInternalState();
    throw;
  }
  bestAttempt = s;  // in range, within 1e-8: what a failed polish leaves
  SimTK::Assembler polish(m.getSystem());
  for (SimTK::MobilizedBodyIndex b : locked) polish.lockMobilizer(b);
  polish.setErrorTolerance(1e-10);
  polish.setAccuracy(1e-10);
  polish.assemble(s);
}

}  // namespace

// With a compliant lower body the arms are placed first, the lower body held at the posture
// (the rigid condition's assembly), then the whole body from there: from the posture itself the
// optimizer can stop at an elbow's bound (a local minimum of the hands' error, seen at grasps
// above and toward the body) where an in-range posture exists.
void SceneBuilder::assemble() {
  const HumanModel& m = scene_->human();
  SimTK::State& s = scene_->initial_;
  s = m.getDefaultState();
  for (const HumanModel::Coordinate& c : m.getCoordinates())
    if (c.hasScalarQ) s.updQ()[c.q] = postureQ_[c.q];
  lockForCondition(s);
  m.getSystem().realize(s, SimTK::Stage::Position);
  // The Assembler does not keep a State-locked mobilizer where it is (it returns the rigid
  // condition's locked joints at 0 whenever it has work to do, e.g. a grasp away from the
  // posture's hands, PayloadParameters::graspOffset): they are unlocked for the assembly, kept at
  // the posture by the Assembler's own lock, and locked again there.
  for (SimTK::MobilizedBodyIndex b : scene_->locked_) m.getMatter().getMobilizedBody(b).unlock(s);
  SimTK::State best = s;
  if (scene_->locked_.empty()) {
    std::vector<SimTK::MobilizedBodyIndex> lowerBody;
    for (const HumanModel::Coordinate& c : m.getCoordinates())
      if (isLowerBodyCoordinate(c.name) && std::find(lowerBody.begin(), lowerBody.end(), c.mobod) == lowerBody.end())
        lowerBody.push_back(c.mobod);
    SimTK::State armsFirst = s;
    try {
      assembleInRange(m, postureQ_, lowerBody, armsFirst, best);
      s = armsFirst;
    } catch (const std::exception&) {
      // No arm posture with the lower body at the posture: the whole body may still find one.
    }
  }
  try {
    assembleInRange(m, postureQ_, scene_->locked_, s, best);
  } catch (const std::exception& e) {
    throw Error(what() + ": no posture inside the joint ranges places the hands at the task's start (coordinates at " +
                "a limit in the best attempt: " + coordinatesAtLimits(m, best) + "; Simbody: " + flattened(e.what()) + ")");
  }
  for (SimTK::MobilizedBodyIndex b : scene_->locked_) m.getMatter().getMobilizedBody(b).lock(s, SimTK::Motion::Position);
  m.getSystem().realize(s, SimTK::Stage::Position);
  // A weld's errors are 3 rotations (rad) then 3 translations (m); a ball's, 3 translations.
  double position_m = 0, rotation_rad = 0;
  for (SimTK::ConstraintIndex cx : scene_->grasps_) {
    const SimTK::Vector err = m.getMatter().getConstraint(cx).getPositionErrorsAsVector(s);
    const int n = err.size();
    position_m = std::max(position_m, SimTK::Vec3(err[n - 3], err[n - 2], err[n - 1]).norm());
    if (n == 6) rotation_rad = std::max(rotation_rad, SimTK::Vec3(err[0], err[1], err[2]).norm());
  }
  if (position_m > 1e-8 || rotation_rad > 1e-8) {
    std::ostringstream t;
    t.precision(4);
    t << position_m * 1e3 << " mm and " << rotation_rad << " rad";
    throw Error(what() + ": assembly left a hand " + t.str() + " from its grasp (unreachable start?)");
  }
  if (const auto v = JointRangeCheck(m).check(s, JointRangeCheck::kAssemblySlack_rad))
    throw Error(what() + ": the assembled initial posture is out of range: " + v->message());
}

}  // namespace emusim
