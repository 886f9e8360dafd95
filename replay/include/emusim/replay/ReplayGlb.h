#pragma once
// A replay scene as a glTF 2.0 binary (.glb): one node per scene node (posed in Ground) with a
// child node per part (its mesh at its fixed pose), one scene, and one animation "motion" with a
// LINEAR translation and rotation channel per animated node over every recorded frame (times
// from 0 s). Ground and glTF are both y up, metres, so no axis change is made.
#include "emusim/replay/ReplayScene.h"

#include <cstdint>
#include <vector>

namespace emusim {

// The asset.extras object: {"emusim": {"task", "condition", "frames", "duration_s", "up": "+y",
// "units": "m", "frame": ...}}.
std::string replayAssetExtras(const ReplayScene& scene);
// Throws emusim::Error (ReplayScene::check, GltfDocument) for a malformed scene.
std::vector<std::uint8_t> replayGlb(const ReplayScene& scene);

}  // namespace emusim
