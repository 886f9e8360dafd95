#pragma once
// One first-order reversal curve (FORC) of a suit joint: the joint came up from the
// minimum angle along the increasing branch to `reversal_rad`, reversed, and the curve
// is the torque met while the angle then decreases back to the minimum angle.
#include <vector>

namespace emusim {

struct ReversalCurve {
  double reversal_rad = 0.0;       // angle at which the input reversed (curve's top end)
  std::vector<double> angle_rad;   // strictly increasing, from the minimum angle to reversal_rad
  std::vector<double> torque_Nm;   // suit torque at each angle along the curve
};

}  // namespace emusim
