#include "emusim/replay/SegmentShape.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cmath>

namespace emusim {

namespace {

SimTK::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The inertia about the centre of mass in the link frame (urdf gives it in the frame C).
SimTK::Mat33 inertia_L(const UrdfInertial& in) {
  const auto& q = in.X_LC.quaternion_wxyz;
  const SimTK::Rotation R_LC(SimTK::Quaternion(q[0], q[1], q[2], q[3]));
  SimTK::Mat33 I_C;
  I_C = SimTK::Mat33(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
  return R_LC.asMat33() * I_C * R_LC.asMat33().transpose();
}

// Where the segment ends: its children's joint origins, through massless intermediate links
// (their joints sit at one point, so the first joint's origin is the next segment's start).
std::vector<SimTK::Vec3> childJointOrigins(const UrdfDescription& urdf, const UrdfLink& link) {
  std::vector<SimTK::Vec3> out;
  for (const std::string& j : link.childJoints) out.push_back(vec(urdf.joint(j).X_PJ.p_m));
  return out;
}

}  // namespace

std::vector<SegmentShape> segmentShapes(const UrdfDescription& urdf) {
  std::vector<SegmentShape> shapes;
  for (const UrdfLink& link : urdf.links()) {
    if (!link.hasInertial || !(link.inertial.mass_kg > 0)) continue;
    SegmentShape s;
    s.link = link.name;
    s.start_L = SimTK::Vec3(0);
    const SimTK::Vec3 com = vec(link.inertial.X_LC.p_m);
    const std::vector<SimTK::Vec3> children = childJointOrigins(urdf, link);
    if (children.empty()) {
      s.end_L = 2 * com;
    } else {
      s.end_L = SimTK::Vec3(0);
      for (const SimTK::Vec3& c : children) s.end_L += c;
      s.end_L /= double(children.size());
    }
    const double length = s.length_m();
    if (!(length > 1e-3))
      throw Error(urdf.sourceName() + ": link '" + link.name + "' has no length to draw (its centre of mass and child "
                  "joints are at its origin)");
    const SimTK::Vec3 axis = (s.end_L - s.start_L) / length;
    const SimTK::Mat33 I = inertia_L(link.inertial);
    const double m = link.inertial.mass_kg;
    const double axial = ~axis * (I * axis);
    // Bounds: a finger's width to a torso's; a bad inertia gives a visible, not an absurd, shape.
    s.radius_m = std::clamp(std::sqrt(std::max(0.0, 2 * axial / m)), 0.015, 0.25);
    // The transverse moment about the centre of mass: the mean over the two axes normal to the segment.
    const double transverse = 0.5 * (I.trace() - axial);
    const double span = std::sqrt(std::max(0.0, 12 * transverse / m - 3 * s.radius_m * s.radius_m));
    const double reach = ~(com - s.start_L) * axis + span / 2;  // along the axis, from the origin
    if (reach > length + s.radius_m) {
      s.extensionRadius_m = 0.65 * s.radius_m;
      s.extensionEnd_L = s.start_L + (reach - s.extensionRadius_m) * axis;
    }
    shapes.push_back(s);
  }
  return shapes;
}

}  // namespace emusim
