#pragma once
// A loop closure that URDF (a tree) cannot express, declared in a side file beside the URDF
// (models/astronaut/loop_closures.xml). HumanModel turns each into a SimTK::Constraint::Weld
// that makes frame F (pose X_L1F in link1) coincide with frame M (pose X_L2M in link2).
//
// File format:
//   <loop_closures>
//     <weld name="pelvis_closure" link1="pelvis_r" link2="pelvis_l">
//       <origin1 xyz="0 0 -0.175" rpy="0 0 0"/>   <!-- m, rad; optional, default identity -->
//       <origin2 xyz="0 0 0" rpy="0 0 0"/>
//     </weld>
//   </loop_closures>
#include "emusim/humanmodel/UrdfDescription.h"

#include <string>
#include <vector>

namespace emusim {

struct LoopClosure {
  std::string name;
  std::string link1;
  std::string link2;
  UrdfPose X_L1F;  // rotation from rpy (URDF convention), quaternion filled in too
  UrdfPose X_L2M;

  // Reads every <weld> of the file; throws emusim::Error naming file, line and element.
  static std::vector<LoopClosure> readFile(const std::string& path);
};

// A pose from URDF-style xyz (m) and rpy (rad, fixed axes: R = Rz(yaw) Ry(pitch) Rx(roll)).
UrdfPose makeUrdfPose(const std::array<double, 3>& xyz_m, const std::array<double, 3>& rpy_rad);

}  // namespace emusim
