#include "emusim/replay/AstronautNodes.h"

#include "emusim/foundation/Error.h"
#include "emusim/replay/MeshShapes.h"
#include "emusim/replay/SegmentShape.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace emusim {

namespace {

// A capsule part from a to b (node frame): the mesh's y axis turned onto b - a, centred between.
ReplayPart capsuleBetween(const std::string& name, const SimTK::Vec3& a, const SimTK::Vec3& b, double radius,
                          const std::string& material) {
  const SimTK::Vec3 d = b - a;
  ReplayPart p;
  p.name = name;
  p.mesh = capsuleMesh(radius, d.norm());
  p.material = material;
  p.X_NP = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(d), SimTK::YAxis), (a + b) / 2);
  return p;
}

// The semi-axes of the uniform solid ellipsoid with these principal moments (kg m^2) and mass.
std::array<double, 3> ellipsoidOfInertia(const EmuComponent& c) {
  const double ixx = c.inertia_kgm2[0], iyy = c.inertia_kgm2[1], izz = c.inertia_kgm2[2];
  const double d[3] = {iyy + izz - ixx, ixx + izz - iyy, ixx + iyy - izz};
  std::array<double, 3> a;
  // A shell's inertia can make one sum ~0 (a thin disc); a few millimetres keep the mesh valid.
  for (int k = 0; k < 3; ++k) a[k] = std::max(0.005, std::sqrt(std::max(0.0, 5 * d[k] / (2 * c.mass_kg))));
  return a;
}

}  // namespace

constexpr std::size_t kGround = static_cast<std::size_t>(-1);  // a suit node on the root link

std::vector<ReplayNode> astronautNodes(const HumanModel& model, const RecordedCoordinates& motion,
                                       const EmuMassProperties* suit) {
  std::vector<int> index;  // motion column -> model coordinate
  for (const std::string& n : motion.names) {
    const int i = model.findCoordinateIndex(n);
    if (i < 0) throw Error("replay: the model " + model.getDescription().sourceName() + " has no coordinate '" + n + "'");
    if (!model.getCoordinates()[i].hasScalarQ)
      throw Error("replay: coordinate '" + n + "' has no scalar angle (a floating joint's rotation)");
    index.push_back(i);
  }
  const std::vector<SegmentShape> shapes = segmentShapes(model.getDescription());
  std::vector<ReplayNode> nodes;
  std::map<std::string, std::size_t> nodeOfLink;
  for (const SegmentShape& s : shapes) {
    if (!model.hasBody(s.link)) continue;  // every link with mass has a body; kept for other URDFs
    ReplayNode n;
    n.name = s.link;
    n.parts.push_back(capsuleBetween(s.link + ":capsule", s.start_L, s.end_L, s.radius_m, "body"));
    if (s.extensionRadius_m > 0)
      n.parts.push_back(capsuleBetween(s.link + ":extension", s.end_L, s.extensionEnd_L, s.extensionRadius_m, "body"));
    nodeOfLink[s.link] = nodes.size();
    nodes.push_back(std::move(n));
  }
  std::vector<std::size_t> suitNodes;  // suit node -> its segment node
  if (suit) {
    std::map<std::string, std::size_t> suitOfLink;
    const std::string& root = model.getDescription().rootLinkName();
    for (const EmuComponent& c : suit->components()) {
      // The root (the foot restraint, welded to Ground at its origin) carries the boots: static.
      if (!nodeOfLink.count(c.link) && c.link != root)
        throw Error("replay: " + suit->sourceName() + ": component '" + c.name + "' rides on link '" + c.link +
                    "', which the model does not draw");
      if (!suitOfLink.count(c.link)) {
        suitOfLink[c.link] = nodes.size();
        suitNodes.push_back(c.link == root ? kGround : nodeOfLink[c.link]);
        ReplayNode n;
        n.name = "suit:" + c.link;
        nodes.push_back(std::move(n));
      }
      ReplayPart p;
      p.name = "suit:" + c.name;
      p.mesh = ellipsoidMesh(ellipsoidOfInertia(c));
      p.material = "suit";
      p.X_NP = SimTK::Transform(SimTK::Vec3(c.com_L_m[0], c.com_L_m[1], c.com_L_m[2]));
      nodes[suitOfLink[c.link]].parts.push_back(std::move(p));
    }
  }
  SimTK::State state = model.getDefaultState();
  for (std::size_t f = 0; f < motion.q.size(); ++f) {
    if (motion.q[f].size() != index.size())
      throw Error("replay: frame " + std::to_string(f) + " has " + std::to_string(motion.q[f].size()) + " coordinates, not " +
                  std::to_string(index.size()));
    for (std::size_t k = 0; k < index.size(); ++k) state.updQ()[model.getCoordinates()[index[k]].q] = motion.q[f][k];
    model.getSystem().realize(state, SimTK::Stage::Position);
    for (auto& [link, i] : nodeOfLink) nodes[i].X_GN.push_back(model.getBody(link).getBodyTransform(state));
  }
  for (std::size_t k = 0; k < suitNodes.size(); ++k)
    nodes[nodeOfLink.size() + k].X_GN =
        suitNodes[k] == kGround ? std::vector<SimTK::Transform>{SimTK::Transform()} : nodes[suitNodes[k]].X_GN;
  return nodes;
}

ReplayNode footRestraintNode(const HumanModel& model) {
  SimTK::State state = model.getDefaultState();
  model.getSystem().realize(state, SimTK::Stage::Position);
  // The ankles: where the shanks' frames are (their parent joints, at the root's feet).
  std::vector<SimTK::Vec3> ankles;
  const UrdfDescription& urdf = model.getDescription();
  for (const UrdfLink& l : urdf.links())
    if (l.hasInertial && model.hasBody(l.name)) {
      // A segment whose parent chain reaches the root through massless links only stands on the restraint.
      std::string parent = urdf.joint(l.parentJoint).parentLink;
      while (parent != urdf.rootLinkName() && !urdf.link(parent).hasInertial) parent = urdf.joint(urdf.link(parent).parentJoint).parentLink;
      if (parent == urdf.rootLinkName()) ankles.push_back(model.getBody(l.name).getBodyOriginLocation(state));
    }
  if (ankles.empty()) throw Error("replay: " + urdf.sourceName() + ": no segment is joined to the root link");
  SimTK::Vec3 mid(0);
  double zMin = ankles[0][2], zMax = ankles[0][2];
  for (const SimTK::Vec3& a : ankles) {
    mid += a;
    zMin = std::min(zMin, a[2]);
    zMax = std::max(zMax, a[2]);
  }
  mid /= double(ankles.size());
  // Sizes of an adult's foot [E]: 0.26 m long, 0.10 m wide, the ankle 0.08 m above the sole, 0.05 m
  // behind the foot's centre; the plate 3 cm thick.
  const double footLength = 0.26, footWidth = 0.10, ankleHeight = 0.08, plate = 0.03;
  ReplayNode n;
  n.name = "foot_restraint";
  ReplayPart base;
  base.name = "foot_restraint:plate";
  base.mesh = boxMesh({footLength + 0.14, plate, (zMax - zMin) + footWidth + 0.14});
  base.material = "foot_restraint";
  base.X_NP = SimTK::Transform(SimTK::Vec3(mid[0] + 0.05, mid[1] - ankleHeight - plate / 2, mid[2]));
  n.parts.push_back(std::move(base));
  for (std::size_t k = 0; k < ankles.size(); ++k) {
    ReplayPart foot;
    foot.name = "foot_restraint:foot" + std::to_string(k + 1);
    foot.mesh = boxMesh({footLength, ankleHeight, footWidth});
    foot.material = "body";
    foot.X_NP = SimTK::Transform(ankles[k] + SimTK::Vec3(0.05, -ankleHeight / 2, 0));
    n.parts.push_back(std::move(foot));
  }
  n.X_GN = {SimTK::Transform()};
  return n;
}

}  // namespace emusim
