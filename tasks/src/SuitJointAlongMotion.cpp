#include "emusim/tasks/SuitJointAlongMotion.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace emusim {

namespace {

// Extrema of the cubic Hermite interpolant on [0, h] with end values y0, y1 and slopes d0, d1
// (d0 * d1 < 0, so at least one): the values at the roots of its derivative in (0, h), in order.
std::vector<double> hermiteExtrema(double h, double y0, double y1, double d0, double d1) {
  // p(s) = y0 + d0 h s + (3 dy - h(2 d0 + d1)) s^2 + (h(d0 + d1) - 2 dy) s^3,  s in [0, 1]
  const double dy = y1 - y0;
  const double c1 = d0 * h, c2 = 3 * dy - h * (2 * d0 + d1), c3 = h * (d0 + d1) - 2 * dy;
  // p'(s) = c1 + 2 c2 s + 3 c3 s^2
  std::vector<double> roots;
  const double a = 3 * c3, b = 2 * c2, c = c1;
  if (std::abs(a) < 1e-14 * (std::abs(b) + std::abs(c))) {
    if (b != 0) roots.push_back(-c / b);
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      // The numerically stable pair of roots.
      const double qq = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      if (qq != 0) roots.push_back(c / qq);
      roots.push_back(qq / a);
    }
  }
  std::sort(roots.begin(), roots.end());
  std::vector<double> values;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const double s = roots[i];
    if (s > 0 && s < 1 && (i == 0 || s != roots[i - 1])) values.push_back(y0 + s * (c1 + s * (c2 + s * c3)));
  }
  return values;
}

}  // namespace

SuitJointSeries traceSuitJoint(const SuitJoint& joint, const std::vector<double>& time_s,
                               const std::vector<double>& q_rad, const std::vector<double>& qdot_radPerS) {
  const std::string who = "suit joint '" + joint.name + "' on '" + joint.coordinate + "'";
  if (!joint.model) throw Error(who + ": no Preisach model");
  const std::size_t n = time_s.size();
  if (q_rad.size() != n || qdot_radPerS.size() != n) throw Error(who + ": time, angle and speed differ in length");
  if (n == 0) throw Error(who + ": no frames");
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(time_s[k]) || !std::isfinite(q_rad[k]) || !std::isfinite(qdot_radPerS[k]))
      throw Error(who + ": non-finite time, angle or speed at frame " + std::to_string(k));
  const PreisachModel& model = *joint.model;
  SuitJointSeries s;
  for (std::size_t k = 0; k < n; ++k) {
    s.angle_rad.push_back(joint.sign * q_rad[k] + joint.offset_rad);
    s.rate_radPerS.push_back(joint.sign * qdot_radPerS[k]);
  }
  PreisachHistory h = model.makeHistory(joint.initialBranch, s.angle_rad[0]);
  // Moving against the initial branch at the first frame: the start is a reversal (as
  // SuitJointForce::initializeHistory does).
  if ((h.rising() ? s.rate_radPerS[0] : -s.rate_radPerS[0]) < 0) model.recordReversal(h, s.angle_rad[0]);
  int lastSign = s.rate_radPerS[0] > 0 ? 1 : (s.rate_radPerS[0] < 0 ? -1 : 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const double dt = time_s[k] - time_s[k - 1];
      if (!(dt > 0)) throw Error(who + ": times must increase strictly (frame " + std::to_string(k) + ")");
      const double d0 = s.rate_radPerS[k - 1], d1 = s.rate_radPerS[k];
      if (d1 != 0) {
        if (lastSign * d1 < 0) ++s.reversals;
        lastSign = d1 > 0 ? 1 : -1;
      }
      if (d0 * d1 < 0) {
        for (double turn : hermiteExtrema(dt, s.angle_rad[k - 1], s.angle_rad[k], d0, d1)) model.advance(h, turn);
      }
    }
    const double f = joint.torqueScale * model.advance(h, s.angle_rad[k]);
    const double damping = joint.damping_NmsPerRad * s.rate_radPerS[k];
    s.hysteresis_Nm.push_back(f);
    s.damping_Nm.push_back(damping);
    s.moment_Nm.push_back(joint.sign * (f + damping));
    s.power_W.push_back((f + damping) * s.rate_radPerS[k]);
    s.work_J.push_back(k == 0 ? 0.0 : s.work_J[k - 1] + 0.5 * (time_s[k] - time_s[k - 1]) * (s.power_W[k - 1] + s.power_W[k]));
  }
  return s;
}

}  // namespace emusim
