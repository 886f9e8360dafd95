#pragma once
// The memory of one suit joint: its dominant input extrema (the interface I(t) of the
// thesis's Figure 4.2) and the torque reached at each, so that evaluating the torque costs
// the same whatever the history's length. A plain copyable value: copy it and both
// copies continue identically (it is what Simbody's State stores for a suit joint).
#include <cstddef>
#include <vector>

namespace emusim {

// Where the joint is assumed to have come from when the history starts.
enum class InitialBranch {
  Ascending,   // came up from the minimum angle: on the increasing branch (the thesis's choice)
  Descending,  // came down from the maximum angle: on the decreasing branch
};

class PreisachHistory {
public:
  // Turning points, oldest first: index 0 is the minimum angle (negative saturation),
  // then alternately maxima (odd indices) and minima (even); maxima decrease and minima
  // increase inward. An odd count means the input is rising from the last minimum.
  const std::vector<double>& turningPoints_rad() const { return turningPoint_rad_; }
  // Torque at each turning point (N m), same indexing.
  const std::vector<double>& turningTorques_Nm() const { return turningTorque_Nm_; }
  std::size_t size() const { return turningPoint_rad_.size(); }
  bool rising() const { return turningPoint_rad_.size() % 2 == 1; }
  // The input the history was last advanced to (rad).
  double input_rad() const { return input_rad_; }
  // Most turning points kept (>= 3); see PreisachModel for the policy when full.
  std::size_t capacity() const { return capacity_; }

  bool operator==(const PreisachHistory& other) const {
    return turningPoint_rad_ == other.turningPoint_rad_ &&
           turningTorque_Nm_ == other.turningTorque_Nm_ && input_rad_ == other.input_rad_ &&
           capacity_ == other.capacity_;
  }

private:
  friend class PreisachModel;
  std::vector<double> turningPoint_rad_;
  std::vector<double> turningTorque_Nm_;
  double input_rad_ = 0.0;
  std::size_t capacity_ = 0;
};

}  // namespace emusim
