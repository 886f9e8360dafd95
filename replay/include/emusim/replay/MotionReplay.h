#pragma once
// The replay scene of a recorded motion costed by inverse_dynamics (MotionSuitCost.h): the
// model's segments posed at every frame of the motion, the EMU when the motion was costed
// suited, and the plate of the foot restraint under the segments joined to the model's root.
#include "emusim/replay/ReplayScene.h"
#include "emusim/tasks/MotionSuitCost.h"

#include <string>

namespace emusim {

// name: what the motion is (asset.extras' "task", e.g. the motion file's name). Throws
// emusim::Error for a suit mass file that cannot be read.
ReplayScene motionReplayScene(const MotionSuitCost& cost, const MotionModelOptions& options, const std::string& name);

}  // namespace emusim
