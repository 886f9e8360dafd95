#include "emusim/replay/ReplayCurvesOf.h"

#include "emusim/tasks/JointWork.h"
#include "emusim/tasks/TaskWork.h"

namespace emusim {

replay::ReplayCurves taskReplayCurves(const TaskResult& result) {
  std::vector<replay::ReplayJointCurve> all;
  for (std::size_t i = 0; i < result.coordinates.size(); ++i) {
    replay::ReplayJointCurve c{result.coordinates[i], {}, coordinateWorkSplit(result, i).net.cumulativeWork_J};
    for (const auto& frame : result.jointTorque_Nm) c.torque_Nm.push_back(frame[i]);
    all.push_back(std::move(c));
  }
  return replay::ReplayPage::curvesWithMostWork(result.time_s, all);
}

replay::ReplayCurves motionReplayCurves(const MotionSuitCost& cost) {
  const CoordinateTrajectory& t = cost.trajectory;
  std::vector<replay::ReplayJointCurve> all;
  const auto& coordinates = cost.model->getCoordinates();
  for (std::size_t c = 0; c < coordinates.size(); ++c) {
    replay::ReplayJointCurve curve{coordinates[c].name, {}, {}};
    std::vector<double> speed;
    for (std::size_t f = 0; f < t.time_s.size(); ++f) {
      curve.torque_Nm.push_back(cost.result.moment[f][c]);
      speed.push_back(t.qdot(static_cast<int>(f), static_cast<int>(c)));
    }
    curve.work_J = calcJointWork(t.time_s, curve.torque_Nm, speed).cumulativeWork_J;
    all.push_back(std::move(curve));
  }
  return replay::ReplayPage::curvesWithMostWork(t.time_s, all);
}

}  // namespace emusim
