#pragma once
// The plain description of a URDF model (links, joints, inertials, axes, origins, limits,
// dynamics), parsed with urdfdom and validated for building a Simbody system. It does not
// include Simbody, so it can be tested on its own.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

// A frame pose in its parent frame: translation p (m) and rotation as a unit quaternion
// (w, x, y, z) as urdfdom stores it; rpy (rad, URDF fixed-axis roll-pitch-yaw) for convenience.
struct UrdfPose {
  std::array<double, 3> p_m{{0.0, 0.0, 0.0}};
  std::array<double, 4> quaternion_wxyz{{1.0, 0.0, 0.0, 0.0}};
  std::array<double, 3> rpy_rad{{0.0, 0.0, 0.0}};
};

struct UrdfInertial {
  double mass_kg = 0.0;
  // Frame C of the inertia: origin at the centre of mass, pose in the link frame.
  UrdfPose X_LC;
  // Inertia about the centre of mass, expressed in C (kg m^2).
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
};

struct UrdfLink {
  std::string name;
  bool hasInertial = false;      // false: massless (no <inertial> element)
  UrdfInertial inertial;
  std::string parentJoint;       // empty for the root link
  std::vector<std::string> childJoints;
};

enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

// "revolute", "continuous", ... (the URDF spelling).
const char* toString(UrdfJointType type);

struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::Fixed;
  std::string parentLink;
  std::string childLink;
  UrdfPose X_PJ;                       // joint frame J in the parent link frame P
  std::array<double, 3> axis{{1.0, 0.0, 0.0}};  // unit axis in J (revolute, prismatic, planar)
  bool hasLimits = false;
  double lower = 0, upper = 0;         // rad or m
  double effort = 0, velocity = 0;     // N m or N; rad/s or m/s
  bool hasDynamics = false;
  double damping = 0, friction = 0;    // N m s/rad (N s/m); N m (N)
};

class UrdfDescription {
public:
  // Parses and validates; throws emusim::Error naming the file and the offending element for:
  // unreadable file, XML/urdfdom errors (missing link, unknown joint type, ...), a joint cycle,
  // a terminal massless link, an invalid inertial (negative or non-finite mass, inertia not
  // positive semidefinite or violating the triangle inequality that Simbody enforces).
  static UrdfDescription readFile(const std::string& path);
  static UrdfDescription parse(const std::string& xml, const std::string& sourceName);

  const std::string& sourceName() const { return sourceName_; }
  const std::string& robotName() const { return robotName_; }
  const std::string& rootLinkName() const { return rootLink_; }
  // Links and joints in tree order: depth first from the root, children in the order their
  // joints appear in the file, so a parent always precedes its children.
  const std::vector<UrdfLink>& links() const { return links_; }
  const std::vector<UrdfJoint>& joints() const { return joints_; }
  bool hasLink(const std::string& name) const;
  bool hasJoint(const std::string& name) const;
  // Throw emusim::Error naming the file and the missing element.
  const UrdfLink& link(const std::string& name) const;
  const UrdfJoint& joint(const std::string& name) const;
  // Sum of all link masses (kg).
  double totalMass_kg() const;
  // Number of joint coordinates: 1 per revolute/continuous/prismatic, 3 per planar,
  // 6 per floating (mobilities), 0 per fixed.
  int mobilityCount() const;

private:
  std::string sourceName_;
  std::string robotName_;
  std::string rootLink_;
  std::vector<UrdfLink> links_;
  std::vector<UrdfJoint> joints_;
};

}  // namespace emusim
