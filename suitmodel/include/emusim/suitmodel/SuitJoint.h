#pragma once
// What defines one suit joint on one joint coordinate: its Preisach model, how the suit
// angle relates to the coordinate, its damping and its initial history.
#include "emusim/suitmodel/PreisachModel.h"

#include <memory>
#include <string>

namespace emusim {

struct SuitJoint {
  std::string name;                           // e.g. "r_elbow" (used in messages and reports)
  std::string coordinate;                     // joint coordinate it acts on, e.g. "r_elbow_flexion"
  std::shared_ptr<const PreisachModel> model; // shared, immutable
  // Suit angle theta = sign * q + offset_rad, q the coordinate (rad); sign is +1 or -1.
  double sign = 1.0;
  double offset_rad = 0.0;
  double damping_NmsPerRad = 10.0;            // c, thesis Appendix E: 10 N m s/rad
  InitialBranch initialBranch = InitialBranch::Ascending;  // the thesis's choice
  // Multiplies the hysteresis torque f (not the damping): a loop of scaled amplitude, exactly
  // (the Everett function is linear in the loop's torques). For sensitivity studies; 1 = the
  // loop as tabulated. A negative value reverses the torque and makes the joint an active,
  // non-passive element (used only to test the sign of the thesis's ankle fit).
  double torqueScale = 1.0;
};

}  // namespace emusim
