#pragma once
// Joint power and work (thesis eq. 4.1-4.2, Appendix F): P = tau * qdot per coordinate,
// W = integral |P| dt, and its positive (P > 0: the joint does work on the body) and negative
// parts, by the trapezoidal rule over the recorded frames (P linear between frames, split at its
// zero crossings).
#include <vector>

namespace emusim {

struct JointWork {
  double work_J = 0;           // integral |P| dt
  double positiveWork_J = 0;   // integral max(P, 0) dt
  double negativeWork_J = 0;   // integral min(P, 0) dt (<= 0)
  double signedWork_J = 0;     // integral P dt = positive + negative
  std::vector<double> cumulativeWork_J;  // integral |P| dt over [0, t_k], one per frame
};

// time_s strictly increasing; torque_Nm and speed_radPerS one value per frame.
JointWork calcJointWork(const std::vector<double>& time_s, const std::vector<double>& torque_Nm,
                        const std::vector<double>& speed_radPerS);

}  // namespace emusim
