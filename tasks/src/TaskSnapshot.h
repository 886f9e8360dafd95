#pragma once
// What inverse dynamics needs from each recorded State (copying whole States costs more than the
// integration itself): the motion and the loads, which depend on State data (the suit's history)
// that q and u alone do not give.
#include "emusim/tasks/TaskRunner.h"

namespace emusim {

struct TaskRunner::Snapshot {
  double t = 0;
  SimTK::Vector q, u, udot;
  SimTK::Vector loadMobility;                   // suit and environment generalized forces
  SimTK::Vector_<SimTK::SpatialVec> loadBody;   // gravity and environment body forces
};

}  // namespace emusim
