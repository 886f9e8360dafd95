#include "emusim/tasks/HandwheelTask.h"

#include "emusim/foundation/Error.h"
#include "emusim/tasks/AxisMotion.h"
#include "emusim/tasks/HandSpeed.h"
#include "emusim/tasks/PhysicalRange.h"
#include "emusim/tasks/UnitDirection.h"

#include <algorithm>
#include <cmath>

namespace emusim {

namespace {
// The task file's turn_angle bound (PhysicalRange.h), in radians.
constexpr PhysicalRange kTurnRange_rad{kTurnRange_deg.min * M_PI / 180, kTurnRange_deg.max * M_PI / 180};
}  // namespace

HandwheelTask::HandwheelTask(const HandwheelParameters& parameters, std::string name)
    : p_(parameters), name_(std::move(name)) {
  const auto positive = [this](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw Error("task " + name_ + ": the " + what + " must be > 0");
  };
  if (p_.hand != "r_hand" && p_.hand != "l_hand") throw Error("task " + name_ + ": unknown hand '" + printable(p_.hand) + "' (r_hand, l_hand)");
  positive(p_.radius_m, "wheel radius (m)");
  positive(p_.mass_kg, "wheel mass (kg)");
  positive(p_.duration_s, "duration (s)");
  // The range first: a huge angle is out of range, not "zero" (as an overflow to inf once said).
  const std::string who = "task " + name_;
  kSizeRange_m.require(p_.radius_m, who, "wheel radius (wheel_radius)", "m");
  kMassRange_kg.require(p_.mass_kg, who, "wheel mass (wheel_mass)", "kg");
  kTurnRange_rad.require(p_.angle_rad, who, "turn angle (angle_rad, at most 10 turns either way)", "rad");
  if (p_.angle_rad == 0) throw Error(who + ": the turn angle must not be zero");
  if (!(p_.bearingDamping_NmsPerRad >= 0) || !std::isfinite(p_.bearingDamping_NmsPerRad))
    throw Error("task " + name_ + ": the bearing damping must be >= 0 N m s/rad");
  // The knob's peak speed, the radius times the turn's peak rate, must be one a hand can follow.
  const double peakKnobSpeed_mPerS =
      p_.radius_m * PayloadPath::sinusoidalVelocity(SimTK::Vec3(1, 0, 0), p_.angle_rad, p_.duration_s).peakSpeed();
  if (!(peakKnobSpeed_mPerS <= kMaxHandSpeed_mPerS))
    throw Error("task " + name_ + ": the knob would move at up to " + std::to_string(peakKnobSpeed_mPerS) +
                " m/s, faster than a hand can follow (at most " + std::to_string(kMaxHandSpeed_mPerS) +
                " m/s): turn less or for longer");
  p_.axis_G = unitDirection(p_.axis_G, "task " + name_ + ": the wheel axis");
  const SimTK::Vec3 knob = unitDirection(p_.knobDirection_G, "task " + name_ + ": the knob direction");
  const SimTK::Vec3 radial = knob - (~knob * p_.axis_G) * p_.axis_G;
  if (!(radial.norm() > 1e-6)) throw Error("task " + name_ + ": the knob direction must not be along the wheel axis");
  p_.knobDirection_G = radial.normalize();
}

void HandwheelTask::addToScene(SceneBuilder& scene) const {
  const SimTK::Vec3 knob_G = scene.massCenter_G(p_.hand);
  const SimTK::Vec3 centre_G = knob_G - p_.radius_m * p_.knobDirection_G;
  // Wheel frame: z along the axis (a Pin turns about z), x toward the knob at the start.
  const SimTK::Rotation R_GW(SimTK::UnitVec3(p_.axis_G), SimTK::ZAxis, SimTK::Vec3(p_.knobDirection_G), SimTK::XAxis);
  const SimTK::Transform X_GW(R_GW, centre_G);
  // The knob's circle, every 5 degrees of the turn at most.
  const int n = std::max(8, static_cast<int>(std::ceil(std::abs(p_.angle_rad) / (5 * M_PI / 180))));
  for (int k = 1; k <= n; ++k) {
    const double a = p_.angle_rad * k / n;
    const SimTK::Vec3 at = centre_G + X_GW.R() * SimTK::Vec3(p_.radius_m * std::cos(a), p_.radius_m * std::sin(a), 0);
    scene.requireReach(p_.hand, at, "the knob, " + std::to_string(k) + "/" + std::to_string(n) + " of the way through the turn,");
  }
  const SimTK::MassProperties disk(p_.mass_kg, SimTK::Vec3(0),
                                   p_.mass_kg * SimTK::UnitInertia::cylinderAlongZ(p_.radius_m, 0.01));
  SimTK::MobilizedBody::Pin wheel(scene.updMatter().updGround(), X_GW, SimTK::Body::Rigid(disk), SimTK::Transform());
  SimTK::Motion::Custom(wheel, new AxisMotion(PayloadPath::sinusoidalVelocity(SimTK::Vec3(1, 0, 0), p_.angle_rad, p_.duration_s),
                                              SimTK::Vec3(1, 0, 0)));
  scene.grasp(p_.hand, wheel, X_GW, SceneBuilder::GraspKind::Ball);
  if (p_.bearingDamping_NmsPerRad > 0) {
    SimTK::Force::MobilityLinearDamper friction(scene.updForces(), wheel, SimTK::MobilizerUIndex(0), p_.bearingDamping_NmsPerRad);
    scene.addLoad(friction.getForceIndex());
  }
  Drive drive;
  drive.kind = Drive::Kind::Angle;
  drive.name = "wheel angle";
  drive.body = wheel.getMobilizedBodyIndex();
  drive.target = p_.angle_rad;
  scene.setDrive(drive);
  scene.reportPoint("knob", wheel, SimTK::Vec3(p_.radius_m, 0, 0));
  scene.reportPoint("wheel_centre", wheel, SimTK::Vec3(0));
}

}  // namespace emusim
