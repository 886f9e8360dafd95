#pragma once
// The handwheel of models/tasks/handwheel.csv, shortened to 1 s and a 22.5 deg turn: a quick
// task for the runner's tests.
#include "emusim/tasks/HandwheelTask.h"

#include <cmath>

namespace emusim_test {

inline emusim::HandwheelParameters oneSecondWheel() {
  emusim::HandwheelParameters p;
  p.radius_m = 0.12;
  p.mass_kg = 2.0;
  p.axis_G = SimTK::Vec3(0, 0, 1);
  p.knobDirection_G = SimTK::Vec3(1, 0, 0);
  p.angle_rad = M_PI / 8;
  p.duration_s = 1.0;
  p.bearingDamping_NmsPerRad = 0.5;
  return p;
}

}  // namespace emusim_test
