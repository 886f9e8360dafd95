#pragma once
// The astronaut of a replay: one node per segment (named after its URDF link, material "body"),
// posed in Ground at every frame by realizing the model's positions for that frame's
// coordinates; on suited conditions one translucent node "suit:<link>" per link that carries
// EMU components (material "suit"), each component drawn as the uniform solid ellipsoid of its
// mass and principal moments (semi-axis a^2 = 5 (Iyy + Izz - Ixx) / (2 m) about x, and so on;
// the link frame's axes, the file's components having no products of inertia), at its centre of
// mass; and the feet, which the model does not carry, with the plate that holds them
// ("foot_restraint", static).
#include "emusim/humanmodel/EmuMassProperties.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/replay/ReplayScene.h"

#include <string>
#include <vector>

namespace emusim {

struct RecordedCoordinates {
  std::vector<std::string> names;         // coordinates of the model, by name
  std::vector<std::vector<double>> q;     // [frame][name] (rad or m)
};

// Throws emusim::Error naming a coordinate the model does not have, or a frame of the wrong size.
// suit: null for an unsuited condition.
std::vector<ReplayNode> astronautNodes(const HumanModel& model, const RecordedCoordinates& motion,
                                       const EmuMassProperties* suit);
// The plate under both ankles (the model's root holds the feet; they are not modelled) and the
// two feet on it, static, from the model's default pose; named "foot_restraint".
ReplayNode footRestraintNode(const HumanModel& model);

}  // namespace emusim
