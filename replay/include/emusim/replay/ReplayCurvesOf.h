#pragma once
// The curves a replay page draws beside its 3D view (ReplayPage.h), from a result: every
// coordinate's net joint torque and cumulative work |P| (the numbers of the result's own files),
// of which the page keeps the joints with the most work.
#include "emusim/replay/ReplayPage.h"
#include "emusim/tasks/MotionSuitCost.h"
#include "emusim/tasks/TaskResult.h"

namespace emusim {

// A task run: jointTorque_Nm and the cumulative work of TaskWork.h (cumulative_work.csv).
replay::ReplayCurves taskReplayCurves(const TaskResult& result);
// A recorded motion's inverse dynamics: the net moments (suited when the run was) and their
// cumulative work int |tau qdot| dt.
replay::ReplayCurves motionReplayCurves(const MotionSuitCost& cost);

}  // namespace emusim
