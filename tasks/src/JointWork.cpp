#include "emusim/tasks/JointWork.h"

#include "emusim/Error.h"

#include <algorithm>

namespace emusim {

JointWork calcJointWork(const std::vector<double>& time_s, const std::vector<double>& torque_Nm,
                        const std::vector<double>& speed_radPerS) {
  if (torque_Nm.size() != time_s.size() || speed_radPerS.size() != time_s.size())
    throw Error("joint work: time, torque and speed series differ in length");
  JointWork w;
  w.cumulativeWork_J.assign(time_s.size(), 0.0);
  for (std::size_t k = 1; k < time_s.size(); ++k) {
    const double dt = time_s[k] - time_s[k - 1];
    if (!(dt > 0)) throw Error("joint work: times must increase strictly");
    const double p0 = torque_Nm[k - 1] * speed_radPerS[k - 1], p1 = torque_Nm[k] * speed_radPerS[k];
    const double absPart = 0.5 * dt * (std::abs(p0) + std::abs(p1));
    w.work_J += absPart;
    w.positiveWork_J += 0.5 * dt * (std::max(p0, 0.0) + std::max(p1, 0.0));
    w.negativeWork_J += 0.5 * dt * (std::min(p0, 0.0) + std::min(p1, 0.0));
    w.signedWork_J += 0.5 * dt * (p0 + p1);
    w.cumulativeWork_J[k] = w.work_J;
  }
  return w;
}

}  // namespace emusim
