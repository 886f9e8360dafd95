#include "emusim/tasks/ModuleExtractionTask.h"

#include "emusim/foundation/Error.h"
#include "emusim/tasks/AxisMotion.h"
#include "emusim/tasks/UnitDirection.h"

#include <cmath>

namespace emusim {

ModuleExtractionTask::ModuleExtractionTask(const ModuleParameters& parameters, std::string name)
    : p_(parameters), name_(std::move(name)) {
  const auto positive = [this](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw Error("task " + name_ + ": the " + what + " must be > 0");
  };
  positive(p_.mass_kg, "module mass (kg)");
  for (int i = 0; i < 3; ++i) positive(p_.size_m[i], "module size (m)");
  positive(p_.distance_m, "travel on the rails (m)");
  positive(p_.duration_s, "duration (s)");
  if (!(p_.railDamping_NsPerM >= 0) || !std::isfinite(p_.railDamping_NsPerM))
    throw Error("task " + name_ + ": the rail damping must be >= 0 N s/m");
  p_.railDirection_G = unitDirection(p_.railDirection_G, "task " + name_ + ": the rail direction");
  PayloadPath::sinusoidalVelocity(p_.railDirection_G, p_.distance_m, p_.duration_s).requireHandSpeed("task " + name_);
}

void ModuleExtractionTask::addToScene(SceneBuilder& scene) const {
  const char* hands[2] = {"r_hand", "l_hand"};
  const SimTK::Vec3 travel = p_.distance_m * p_.railDirection_G;
  for (const char* hand : hands)
    scene.requireReach(hand, scene.massCenter_G(hand) + travel, std::string("at the end of the pull the ") + hand + " handle");
  // The module's centre half its depth beyond the hands, against the pull; its rail frame's x
  // axis along the pull, so the slider's q is the travel (m).
  const SimTK::Vec3 hands_G = (scene.massCenter_G("r_hand") + scene.massCenter_G("l_hand")) / 2;
  const SimTK::Vec3 centre_G = hands_G - p_.size_m[0] / 2 * p_.railDirection_G;
  const SimTK::Rotation R_GR(SimTK::UnitVec3(p_.railDirection_G), SimTK::XAxis);
  const SimTK::Transform X_GM(R_GR, centre_G);
  SimTK::Body::Rigid body(SimTK::MassProperties(p_.mass_kg, SimTK::Vec3(0), p_.mass_kg * SimTK::UnitInertia::brick(p_.size_m / 2)));
  SimTK::MobilizedBody::Slider module(scene.updMatter().updGround(), X_GM, body, SimTK::Transform());
  SimTK::Motion::Custom(module, new AxisMotion(PayloadPath::sinusoidalVelocity(SimTK::Vec3(1, 0, 0), p_.distance_m, p_.duration_s),
                                               SimTK::Vec3(1, 0, 0)));
  for (const char* hand : hands) scene.grasp(hand, module, X_GM, SceneBuilder::GraspKind::Weld);
  if (p_.railDamping_NsPerM > 0) {
    SimTK::Force::MobilityLinearDamper friction(scene.updForces(), module, SimTK::MobilizerUIndex(0), p_.railDamping_NsPerM);
    scene.addLoad(friction.getForceIndex());
  }
  if (scene.condition().lowerBody == LowerBody::Rigid)
    for (const char* c : {"r_shoulder_rotation", "l_shoulder_rotation"}) scene.holdCoordinate(c);
  Drive drive;
  drive.name = "module travel";
  drive.body = module.getMobilizedBodyIndex();
  drive.direction_G = p_.railDirection_G;
  drive.target = p_.distance_m;
  scene.setDrive(drive);
  scene.reportPoint("module_cm", module, SimTK::Vec3(0));
}

}  // namespace emusim
