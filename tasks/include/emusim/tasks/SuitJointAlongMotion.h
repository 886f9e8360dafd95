#pragma once
// One suit joint's torque along a recorded motion of its coordinate: the Preisach history
// follows the recorded angle from the suit file's initial branch at the first frame, and the
// damping acts on the recorded speed. This is what SuitJointForce applies during a simulation,
// evaluated on frames instead of inside an integrator.
//
// Reversals between frames: a simulation records a reversal where the suit angle's speed
// crosses zero (an event, located in time). On frames, where the recorded speed changes sign
// between frames k and k+1, the turning angle is the extremum of the cubic Hermite interpolant
// of (angle, speed) at the two frames, and the history passes through it before reaching frame
// k+1. Its error is O(dt^4) for a smooth motion, against O(dt^2) for turning at a frame.
#include "emusim/suitmodel/SuitJoint.h"

#include <vector>

namespace emusim {

struct SuitJointSeries {
  std::vector<double> angle_rad;          // theta = sign * q + offset
  std::vector<double> rate_radPerS;       // thetadot = sign * qdot
  std::vector<double> hysteresis_Nm;      // f(theta, history), scaled by torqueScale
  std::vector<double> damping_Nm;         // c * thetadot
  // What the suit costs the coordinate: sign * (f + c thetadot), the moment (N m) the joint
  // must add to move as recorded; the suit's generalized force on the coordinate is its negative.
  std::vector<double> moment_Nm;
  std::vector<double> power_W;            // (f + c thetadot) * thetadot: power into the suit
  std::vector<double> work_J;             // integral of power_W since the first frame (trapezoid)
  int reversals = 0;                      // sign changes of the recorded speed
};

// time_s strictly increasing; q_rad and qdot_radPerS the coordinate (not suit) angle and speed,
// one per frame. Throws emusim::Error naming the joint on a non-finite value or length mismatch.
SuitJointSeries traceSuitJoint(const SuitJoint& joint, const std::vector<double>& time_s,
                               const std::vector<double>& q_rad, const std::vector<double>& qdot_radPerS);

}  // namespace emusim
