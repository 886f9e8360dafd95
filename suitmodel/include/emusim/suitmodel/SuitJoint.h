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
};

}  // namespace emusim
