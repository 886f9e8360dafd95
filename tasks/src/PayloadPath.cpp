#include "emusim/tasks/PayloadPath.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/tasks/HandSpeed.h"
#include "emusim/tasks/UnitDirection.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace emusim {

PayloadPath PayloadPath::sinusoidalVelocity(const SimTK::Vec3& direction_G, double distance_m, double duration_s) {
  if (!(duration_s > 0) || !std::isfinite(duration_s)) throw Error("payload path: duration must be > 0 s");
  if (!std::isfinite(distance_m)) throw Error("payload path: distance must be finite");
  PayloadPath p;
  p.kind_ = Kind::Sinusoidal;
  p.direction_G_ = unitDirection(direction_G, "payload path: direction");
  p.distance_m_ = distance_m;
  p.duration_s_ = duration_s;
  std::ostringstream d;
  d << distance_m << " m in " << duration_s << " s along (" << p.direction_G_[0] << ", " << p.direction_G_[1] << ", "
    << p.direction_G_[2] << "), sinusoidal velocity (thesis eq. 3.16)";
  p.description_ = d.str();
  return p;
}

PayloadPath PayloadPath::fromWaypointFile(const std::string& path) {
  const CsvTable t = CsvTable::readFile(path);
  const auto time = t.column("time_s"), x = t.column("x_m"), y = t.column("y_m"), z = t.column("z_m");
  if (time.size() < 2) throw Error(path + ": a waypoint path needs at least 2 rows");
  if (time[0] != 0.0) throw Error(path + ":" + std::to_string(t.lineOfRow(0)) + ": the first waypoint must be at time_s = 0");
  for (std::size_t k = 1; k < time.size(); ++k)
    if (!(time[k] > time[k - 1]))
      throw Error(path + ":" + std::to_string(t.lineOfRow(k)) + ": time_s must increase strictly");
  SimTK::Vector times(static_cast<int>(time.size()));
  SimTK::Vector_<SimTK::Vec3> points(static_cast<int>(time.size()));
  for (std::size_t k = 0; k < time.size(); ++k) {
    times[static_cast<int>(k)] = time[k];
    points[static_cast<int>(k)] = SimTK::Vec3(x[k] - x[0], y[k] - y[0], z[k] - z[0]);
  }
  PayloadPath p;
  p.kind_ = Kind::Waypoints;
  p.duration_s_ = time.back();
  // Degree 5 needs 6 points; fewer points get the highest odd degree they support.
  const int degree = time.size() >= 6 ? 5 : (time.size() >= 4 ? 3 : 1);
  p.spline_ = SimTK::SplineFitter<SimTK::Vec3>::fitForSmoothingParameter(degree, times, points, 0.0).getSpline();
  p.description_ = "waypoints from " + path + " (degree-" + std::to_string(degree) + " interpolating spline)";
  // The spline's peak speed, sampled 16 times per interval (peakSpeed()); a jump between
  // waypoints a hand cannot follow is refused here, at its line, not found by the integrator.
  for (std::size_t k = 1; k < time.size(); ++k)
    for (int j = 0; j <= 16; ++j) {
      const double t_s = time[k - 1] + (time[k] - time[k - 1]) * j / 16;
      const double speed = p.velocity_G(t_s).norm();
      p.peakSpeed_mPerS_ = std::max(p.peakSpeed_mPerS_, std::isnan(speed) ? HUGE_VAL : speed);
      if (!(speed <= kMaxHandSpeed_mPerS)) {
        std::ostringstream m;
        m << path << ":" << t.lineOfRow(k) << ": the path through the waypoints moves the hands at " << speed
          << " m/s near t = " << t_s << " s, faster than a hand can follow (at most " << kMaxHandSpeed_mPerS
          << " m/s): space the waypoints further apart in time";
        throw Error(m.str());
      }
    }
  return p;
}

namespace {
SimTK::Vector timeVector(double t) { return SimTK::Vector(1, t); }
}  // namespace

double PayloadPath::peakSpeed() const {
  if (kind_ == Kind::Sinusoidal) return 2 * std::abs(distance_m_) / duration_s_;  // twice the mean
  return peakSpeed_mPerS_;  // sampled when the waypoints were read
}

void PayloadPath::requireHandSpeed(const std::string& what) const {
  const double v = peakSpeed();
  if (!(v <= kMaxHandSpeed_mPerS))
    throw Error(what + ": " + description_ + " would move the hands at up to " + std::to_string(v) +
                " m/s, faster than a hand can follow (at most " + std::to_string(kMaxHandSpeed_mPerS) +
                " m/s): a shorter path or a longer duration");
}

SimTK::Vec3 PayloadPath::displacement_G(double t) const {
  const double c = std::clamp(t, 0.0, duration_s_);
  if (kind_ == Kind::Waypoints) return spline_.calcValue(timeVector(c));
  const double w = 2 * SimTK::Pi / duration_s_;
  return direction_G_ * (distance_m_ / duration_s_) * (c - std::sin(w * c) / w);
}

SimTK::Vec3 PayloadPath::velocity_G(double t) const {
  if (t < 0 || t > duration_s_) return SimTK::Vec3(0);  // at rest before and after the path
  if (kind_ == Kind::Waypoints) return spline_.calcDerivative(std::vector<int>{0}, timeVector(t));
  const double w = 2 * SimTK::Pi / duration_s_;
  return direction_G_ * (distance_m_ / duration_s_) * (1 - std::cos(w * t));
}

SimTK::Vec3 PayloadPath::acceleration_G(double t) const {
  if (t < 0 || t > duration_s_) return SimTK::Vec3(0);  // at rest before and after the path
  if (kind_ == Kind::Waypoints) return spline_.calcDerivative(std::vector<int>{0, 0}, timeVector(t));
  const double w = 2 * SimTK::Pi / duration_s_;
  return direction_G_ * (distance_m_ / duration_s_) * w * std::sin(w * t);
}

}  // namespace emusim
