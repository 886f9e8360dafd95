#pragma once
// Passive joint impedance of one coordinate (thesis eq. 3.16 and Appendix E): a linear spring
// toward a bias angle plus viscous damping inside the range of motion, stiff stops outside.
// Value type, no Simbody; PassiveJointForce applies it in a Simbody system.
//
//   inside [q_min, q_max]:  tau = -k (q - q_bias) - b qdot                       (both laws)
//   beyond q_max, StopLaw::Continuous (default):
//                           tau = -k (q - q_bias) - b qdot - k_stop (q - q_max)
//   beyond q_max, StopLaw::Thesis (Appendix E as printed):
//                           tau = -k_stop (q - q_max)
//   (and the same with q_min below the range). The thesis's law jumps at the limits by
//   k (q_lim - q_bias) + b qdot; the continuous law superposes the stop on the inside law so the
//   torque is continuous, which integrators need. Both are conservative in q when b = 0, with the
//   potential energies given by potentialEnergy_J().
//
// File (models/astronaut/passive_joints.xml), units in the attribute names, one line per
// coordinate:
//   <passive_joints>
//     <coordinate name="r_elbow_flexion" k_Nm_per_rad="2" b_Nms_per_rad="0.5" q_bias_deg="90"
//                 q_min_deg="0" q_max_deg="150" k_stop_Nm_per_rad="200" source="..."/>
//   </passive_joints>
#include <string>
#include <vector>

namespace emusim {

enum class StopLaw { Continuous, Thesis };

struct PassiveJointParameters {
  std::string coordinate;
  double k_Nm_per_rad = 0;
  double b_Nms_per_rad = 0;
  double qBias_rad = 0;
  double qMin_rad = 0;
  double qMax_rad = 0;
  double kStop_Nm_per_rad = 0;
  std::string source;
};

class PassiveJointLaw {
public:
  // Throws emusim::Error if k, b or k_stop is negative or q_min > q_max.
  explicit PassiveJointLaw(const PassiveJointParameters& p, StopLaw law = StopLaw::Continuous);

  const PassiveJointParameters& parameters() const { return p_; }
  StopLaw stopLaw() const { return law_; }
  // Generalized force on the coordinate (N m for a rotational coordinate).
  double torque_Nm(double q_rad, double qdot_rad_per_s) const;
  // Elastic energy stored (J), zero at q = q_bias; -d/dq of it is the torque when b = 0.
  double potentialEnergy_J(double q_rad) const;

  // Reads every <coordinate> of a passive-joint file (angles in degrees there).
  static std::vector<PassiveJointParameters> readFile(const std::string& path);

private:
  PassiveJointParameters p_;
  StopLaw law_;
};

}  // namespace emusim
