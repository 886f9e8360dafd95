#pragma once
// The task's bodies in a replay, sized from the task file and placed by the points the run
// recorded (as tasks/tools/plot_task.py draws them): the payload (a box of payload_size_* at
// payload_cm, axes along Ground's, as its free mobilizer holds it), the module (a box of
// module_size_* at module_cm, its x along rail_direction as the task's slider frame) and its
// rail (static, below the module, along the travel), the wheel (a rim, hub and spokes of
// wheel_radius about wheel_axis at wheel_centre, turned so its first spoke points at the
// recorded knob) and the knob (a sphere at the knob point). A task type whose driven body is
// none of these draws nothing here (its points are in stick_points.csv).
#include "emusim/replay/ReplayScene.h"
#include "emusim/tasks/TaskFile.h"
#include "emusim/tasks/TaskResult.h"

#include <vector>

namespace emusim {

// Throws emusim::Error naming the task file and parameter, or the missing recorded point.
std::vector<ReplayNode> taskBodyNodes(const TaskFile& file, const TaskResult& result);

// A recorded point at a frame (Ground, m); throws emusim::Error naming it if the run did not record it.
SimTK::Vec3 recordedPoint(const TaskResult& result, const std::string& name, std::size_t frame);

}  // namespace emusim
