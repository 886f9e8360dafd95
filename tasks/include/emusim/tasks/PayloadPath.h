#pragma once
// The prescribed displacement of the payload (and so of the hands welded to it) from its start,
// in Ground, as a function of time: the thesis's sinusoidal-velocity profile (eq. 3.16) along any
// direction, distance and duration, or timed waypoints read from a file. Before t = 0 and after
// the last time the payload is at rest at the ends.
#include <Simbody.h>

#include <string>
#include <vector>

namespace emusim {

class PayloadPath {
public:
  // Thesis eq. 3.16 generalised: speed v(t) = (d/T) (1 - cos(2 pi t / T)) along `direction_G`
  // (normalised here), displacement d (m) over duration T (s). Thesis: A = d/T = 0.025 m/s,
  // T = 10 s, d = 0.25 m. Zero speed and acceleration at both ends.
  static PayloadPath sinusoidalVelocity(const SimTK::Vec3& direction_G, double distance_m, double duration_s);

  // CSV `time_s,x_m,y_m,z_m` (displacement from the first waypoint, Ground axes), at least 2
  // rows with strictly increasing times starting at 0; interpolated by a quintic spline through
  // the waypoints (C4, zero end speed is not imposed). Errors name file and line.
  static PayloadPath fromWaypointFile(const std::string& path);

  double duration_s() const { return duration_s_; }
  SimTK::Vec3 displacement_G(double t) const;     // m
  SimTK::Vec3 velocity_G(double t) const;         // m/s
  SimTK::Vec3 acceleration_G(double t) const;     // m/s^2
  // The largest speed along the path (m/s): twice the mean for the sinusoidal profile; for
  // waypoints the spline's, sampled 16 times per interval when the file is read.
  double peakSpeed() const;
  // Throws emusim::Error "<what>: ... faster than a hand can follow" when the path, taken as the
  // hands' (m), is faster than kMaxHandSpeed_mPerS (HandSpeed.h).
  void requireHandSpeed(const std::string& what) const;
  std::string description() const { return description_; }

private:
  enum class Kind { Sinusoidal, Waypoints };
  Kind kind_ = Kind::Sinusoidal;
  SimTK::Vec3 direction_G_{1, 0, 0};
  double distance_m_ = 0, duration_s_ = 1;
  double peakSpeed_mPerS_ = 0;  // waypoints only
  SimTK::Spline_<SimTK::Vec3> spline_;
  std::string description_;
};

}  // namespace emusim
