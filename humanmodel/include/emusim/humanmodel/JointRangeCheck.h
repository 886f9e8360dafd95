#pragma once
// The human coordinates' ranges of motion (the URDF limits), checked on a posture or on every
// frame of a motion. A result whose joint leaves its range is not a result: the passive law's
// stops and the suit's loops read the raw angle, so a joint wrapped by a whole turn or bent the
// wrong way gives torques no body could produce (issue 18).
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/HumanModel.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace emusim {

struct RangeViolation {
  std::string coordinate;
  std::size_t frame = 0;  // index of the frame (0 for a single posture)
  double time_s = 0;
  double value_rad = 0, lower_rad = 0, upper_rad = 0, allowance_rad = 0;
  // "coordinate 'r_elbow_flexion' at frame 12 (t = 0.12 s) is -57.3 deg, outside its range
  // [0, 150] deg + 5 deg stop allowance (likely cause: ...)"; the allowance is named when it is
  // the stop allowance or more, the cause when degrees read as radians or a whole-turn wrap fits.
  std::string message() const;
};

class JointRangeCheck {
public:
  // How far a coordinate may enter its passive stop in a simulated motion: the stops are
  // compliant (k_stop 200 N m/rad, an estimate, models/astronaut/passive_joints.xml), so a
  // motion pressed against a limit goes a little past it; 5 deg is 17 N m of stop torque, and the
  // order of a goniometric range-of-motion measurement's spread. Beyond it the result rests on
  // the stop law, not on the joint.
  static constexpr double kStopAllowance_rad = 5.0 * kRadPerDeg;
  // An assembled posture must be inside the range; this is the assembler's bound slack only.
  static constexpr double kAssemblySlack_rad = 1e-6;

  // The coordinates of `model` that have limits.
  explicit JointRangeCheck(const HumanModel& model);

  // The worst violation among the model's coordinates in `state`'s q (nullopt: all in range).
  std::optional<RangeViolation> check(const SimTK::State& state, double allowance_rad) const;
  // The first frame's worst violation in a motion given as names and q[frame][column] (rad);
  // columns not named after a limited coordinate are not checked.
  std::optional<RangeViolation> check(const std::vector<std::string>& names, const std::vector<double>& time_s,
                                      const std::vector<std::vector<double>>& q_rad, double allowance_rad) const;

  // The largest distance (rad) by which any frame's coordinate lies outside its range (0: all
  // inside; NaN if a checked value is NaN).
  double maxExcess_rad(const std::vector<std::string>& names, const std::vector<std::vector<double>>& q_rad) const;

private:
  struct Range {
    std::string name;
    SimTK::QIndex q;
    double lower_rad, upper_rad;
  };
  std::vector<Range> ranges_;
  // Distance outside [lower - allowance, upper + allowance] (0 inside; NaN counts as outside).
  static double excess(double value, const Range& r, double allowance_rad);
};

}  // namespace emusim
