#pragma once
// A one-handed task that is not a payload: a handwheel (a valve wheel, a crank) on a fixed
// bearing in front of the astronaut is turned through a given angle by one hand holding the
// knob on its rim; the other hand is free. The hand holds the knob at a point (a ball grasp: the
// knob turns in the hand). The bearing's friction is a viscous torque on the wheel (a load the
// hand must overcome). Parameters and sources: models/tasks/handwheel.csv.
#include "emusim/tasks/Task.h"

#include <string>

namespace emusim {

struct HandwheelParameters {
  std::string hand = "r_hand";
  double radius_m = 0;                  // knob to axis
  double mass_kg = 0;                   // wheel as a uniform disk
  SimTK::Vec3 axis_G{1, 0, 0};          // wheel axis (unit after construction); turning is positive about it
  SimTK::Vec3 knobDirection_G{0, 1, 0}; // from the axis to the knob at the start (made normal to the axis)
  double angle_rad = 0, duration_s = 0; // turned through, sinusoidal velocity (eq. 3.16 form)
  double bearingDamping_NmsPerRad = 0;
};

class HandwheelTask : public Task {
public:
  // Throws emusim::Error naming a bad parameter.
  HandwheelTask(const HandwheelParameters& parameters, std::string name);
  std::string name() const override { return name_; }
  double duration_s() const override { return p_.duration_s; }
  const HandwheelParameters& parameters() const { return p_; }  // axis and knob direction made unit
  // The wheel's centre is placed so that the hand's centre of mass is on the knob at the start;
  // the knob's path is checked for reach every 5 degrees of the turn (at least 8 points).
  void addToScene(SceneBuilder& scene) const override;

private:
  HandwheelParameters p_;
  std::string name_;
};

}  // namespace emusim
