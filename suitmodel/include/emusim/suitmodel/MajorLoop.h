#pragma once
// The measured (or estimated) major hysteresis loop of one pressurized suit joint:
// the torque with which the suit resists the joint while the angle increases (the
// increasing branch, the upper one: clockwise loop) and while it decreases.
// Torque is positive when the suit pushes the joint toward smaller angles.
#include "emusim/suitmodel/MonotoneCubic.h"

#include <string>
#include <vector>

namespace emusim {

class MajorLoop {
public:
  // Reads `angle_deg,torque_increasing_Nm,torque_decreasing_Nm` (leading '#' lines are the
  // provenance note) and validates it; errors name the file, line and value.
  static MajorLoop fromCsvFile(const std::string& path);
  // Same validation for in-memory data; `name` stands in for the file name in errors.
  static MajorLoop fromTable(const std::string& name, const std::vector<double>& angle_deg,
                             const std::vector<double>& increasing_Nm,
                             const std::vector<double>& decreasing_Nm,
                             const std::vector<std::size_t>& lines = {});

  const std::string& name() const { return name_; }
  const std::vector<std::string>& provenance() const { return provenance_; }
  const std::vector<double>& angles_rad() const { return angle_rad_; }
  const std::vector<double>& increasingTorques_Nm() const { return increasing_Nm_; }
  const std::vector<double>& decreasingTorques_Nm() const { return decreasing_Nm_; }

  double minAngle_rad() const { return angle_rad_.front(); }
  double maxAngle_rad() const { return angle_rad_.back(); }
  // Torque at the ends of the data range, where both branches meet (saturation values).
  double negativeSaturation_Nm() const { return increasing_Nm_.front(); }
  double positiveSaturation_Nm() const { return increasing_Nm_.back(); }

  // Branch torques between the data angles: shape-preserving C1 cubic (MonotoneCubic);
  // clamped outside the data range.
  double increasingTorque_Nm(double angle_rad) const { return increasing_.value(angle_rad); }
  double decreasingTorque_Nm(double angle_rad) const { return decreasing_.value(angle_rad); }
  double increasingSlope_NmPerRad(double angle_rad) const { return increasing_.derivative(angle_rad); }
  double decreasingSlope_NmPerRad(double angle_rad) const { return decreasing_.derivative(angle_rad); }

  // Area enclosed by the loop, integral of (increasing - decreasing) d(angle), in J
  // (N m rad): the work the astronaut does on the suit over one full major cycle.
  double loopArea_J() const { return increasing_.integral() - decreasing_.integral(); }

private:
  std::string name_;
  std::vector<std::string> provenance_;
  std::vector<double> angle_rad_, increasing_Nm_, decreasing_Nm_;
  MonotoneCubic increasing_, decreasing_;
};

}  // namespace emusim
