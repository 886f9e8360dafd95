#pragma once
// Joint work of a task run (JointWork.h, thesis eq. 4.1-4.2) by coordinate, and summed.
#include "emusim/tasks/JointWork.h"
#include "emusim/tasks/TaskResult.h"

#include <string>

namespace emusim {

// The work of the joint torque on coordinate `index` (in result.coordinates) over the run.
JointWork coordinateWork(const TaskResult& result, std::size_t index);
// The same by name; throws emusim::Error naming the coordinate if the result has none.
JointWork coordinateWork(const TaskResult& result, const std::string& coordinate);
// Sum over every coordinate of integral |tau * qdot| dt (J): the thesis's work measure, whole body.
double totalJointWork_J(const TaskResult& result);

}  // namespace emusim
