#include "emusim/tasks/JointWork.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace emusim {

JointWork calcJointWork(const std::vector<double>& time_s, const std::vector<double>& torque_Nm,
                        const std::vector<double>& speed_radPerS) {
  if (torque_Nm.size() != time_s.size() || speed_radPerS.size() != time_s.size())
    throw Error("joint work: time, torque and speed series differ in length");
  JointWork w;
  w.cumulativeWork_J.assign(time_s.size(), 0.0);
  for (std::size_t k = 0; k < time_s.size(); ++k)
    if (!std::isfinite(time_s[k]) || !std::isfinite(torque_Nm[k]) || !std::isfinite(speed_radPerS[k]))
      throw Error("joint work: frame " + std::to_string(k) + " (t = " + std::to_string(time_s[k]) +
                  " s) has a non-finite time, torque or speed");
  for (std::size_t k = 1; k < time_s.size(); ++k) {
    const double dt = time_s[k] - time_s[k - 1];
    if (!(dt > 0)) throw Error("joint work: times must increase strictly");
    // P is taken linear between frames (the trapezoidal rule). Where it changes sign, each part
    // is the triangle on its side of the zero crossing: the plain trapezoid of |P| would
    // overestimate there.
    const double p0 = torque_Nm[k - 1] * speed_radPerS[k - 1], p1 = torque_Nm[k] * speed_radPerS[k];
    double positive = 0.5 * dt * (std::max(p0, 0.0) + std::max(p1, 0.0));
    double negative = 0.5 * dt * (std::min(p0, 0.0) + std::min(p1, 0.0));
    if (p0 * p1 < 0) {
      const double span = std::abs(p0) + std::abs(p1);
      positive = 0.5 * dt * (p0 > 0 ? p0 * p0 : p1 * p1) / span;
      negative = -0.5 * dt * (p0 < 0 ? p0 * p0 : p1 * p1) / span;
    }
    w.work_J += positive - negative;
    w.positiveWork_J += positive;
    w.negativeWork_J += negative;
    w.signedWork_J += 0.5 * dt * (p0 + p1);
    w.cumulativeWork_J[k] = w.work_J;
  }
  return w;
}

}  // namespace emusim
