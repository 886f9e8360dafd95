#pragma once
// The suit joints of a suited replay, coloured by their torque: a small sphere "joint:<coordinate>"
// at the joint's centre (the origin of the segment the coordinate moves), moving with it. Its
// material "joint:<coordinate>" is coloured once, blue (no torque) to red (the largest peak
// |torque| of the replay's suit joints), by the joint's peak |torque|, so a plain viewer shows
// which joints the suit loads most; the torque per frame is in the node's extras
// ({"coordinate", "torque_Nm": [...], "peak_abs_torque_Nm"}) for a page that colours it over time
// (glTF 2.0 cannot animate a colour without an extension).
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/replay/ReplayScene.h"

#include <string>
#include <vector>

namespace emusim {

struct JointTorqueSeries {
  std::string coordinate;
  // The suit joint's torque f + c thetadot (N m; positive resists an increasing suit angle), per frame.
  std::vector<double> torque_Nm;
};

// segments: astronautNodes' nodes (posed per frame). Appends the joints' materials to
// `materials`. Throws emusim::Error naming a coordinate the model lacks or a series of the
// wrong length.
std::vector<ReplayNode> jointNodes(const HumanModel& model, const std::vector<ReplayNode>& segments,
                                   const std::vector<JointTorqueSeries>& joints, std::vector<GltfMaterial>& materials);

}  // namespace emusim
