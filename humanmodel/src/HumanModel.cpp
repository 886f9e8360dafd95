#include "emusim/humanmodel/HumanModel.h"

#include "emusim/Error.h"
#include "emusim/humanmodel/PassiveJointForce.h"

#include <cstdlib>
#include <fstream>

namespace emusim {

namespace {

SimTK::Transform toTransform(const UrdfPose& pose) {
  const auto& q = pose.quaternion_wxyz;
  return SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(q[0], q[1], q[2], q[3])),
                          SimTK::Vec3(pose.p_m[0], pose.p_m[1], pose.p_m[2]));
}

SimTK::MassProperties toMassProperties(const UrdfLink& link) {
  if (!link.hasInertial || link.inertial.mass_kg == 0)
    return SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0));
  const UrdfInertial& in = link.inertial;
  const SimTK::Transform X_LC = toTransform(in.X_LC);
  const SimTK::Inertia I_C_C(SimTK::Vec3(in.ixx, in.iyy, in.izz),
                             SimTK::Vec3(in.ixy, in.ixz, in.iyz));
  // Re-express in the link axes (still about the centre of mass), then shift to the link origin.
  const SimTK::Inertia I_C_L = I_C_C.reexpress(~X_LC.R());
  const SimTK::Vec3 com_L = X_LC.p();
  return SimTK::MassProperties(in.mass_kg, com_L, I_C_L.shiftFromMassCenter(-com_L, in.mass_kg));
}

bool fileExists(const std::string& path) {
  std::ifstream f(path);
  return static_cast<bool>(f);
}

}  // namespace

HumanModel::HumanModel(const UrdfDescription& description, const HumanModelOptions& options)
    : description_(description), matter_(system_), forces_(system_),
      gravity_G_(options.gravity_G) {
  using namespace SimTK;
  const std::string& src = description_.sourceName();

  // Root welded to Ground.
  const UrdfLink& root = description_.link(description_.rootLinkName());
  MobilizedBody::Weld rootBody(matter_.Ground(), Transform(), Body::Rigid(toMassProperties(root)),
                               Transform());
  bodies_[root.name] = rootBody.getMobilizedBodyIndex();

  for (const UrdfJoint& j : description_.joints()) {
    const UrdfLink& child = description_.link(j.childLink);
    MobilizedBody& parent = matter_.updMobilizedBody(bodies_.at(j.parentLink));
    const Body::Rigid body(toMassProperties(child));
    const Transform X_PJ = toTransform(j.X_PJ);
    const UnitVec3 axis(Vec3(j.axis[0], j.axis[1], j.axis[2]));
    MobilizedBodyIndex index;
    std::vector<std::pair<std::string, bool>> mobilities;  // (name, rotational)
    switch (j.type) {
      case UrdfJointType::Revolute:
      case UrdfJointType::Continuous: {
        const Rotation R_JF(axis, ZAxis);  // pin axis z of F and M = URDF axis
        MobilizedBody::Pin pin(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
        index = pin.getMobilizedBodyIndex();
        mobilities.emplace_back(j.name, true);
        break;
      }
      case UrdfJointType::Prismatic: {
        const Rotation R_JF(axis, XAxis);  // slider translates along x of F
        MobilizedBody::Slider slider(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
        index = slider.getMobilizedBodyIndex();
        mobilities.emplace_back(j.name, false);
        break;
      }
      case UrdfJointType::Planar: {
        const Rotation R_JF(axis, ZAxis);  // plane normal = z of F
        MobilizedBody::Planar planar(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
        index = planar.getMobilizedBodyIndex();
        mobilities = {{j.name + "_rz", true}, {j.name + "_x", false}, {j.name + "_y", false}};
        break;
      }
      case UrdfJointType::Floating: {
        MobilizedBody::Free free(parent, X_PJ, body, Transform());
        index = free.getMobilizedBodyIndex();
        mobilities = {{j.name + "_wx", true}, {j.name + "_wy", true}, {j.name + "_wz", true},
                      {j.name + "_x", false},  {j.name + "_y", false},  {j.name + "_z", false}};
        break;
      }
      case UrdfJointType::Fixed: {
        MobilizedBody::Weld weld(parent, X_PJ, body, Transform());
        index = weld.getMobilizedBodyIndex();
        break;
      }
    }
    bodies_[child.name] = index;
    for (std::size_t i = 0; i < mobilities.size(); ++i) {
      Coordinate c;
      c.name = mobilities[i].first;
      c.joint = j.name;
      c.mobod = index;
      c.indexInMobilizer = static_cast<int>(i);
      c.rotational = mobilities[i].second;
      c.hasScalarQ = !(j.type == UrdfJointType::Floating);
      if (mobilities.size() == 1 && j.hasLimits && j.type != UrdfJointType::Continuous) {
        c.hasLimits = true;
        c.lower = j.lower;
        c.upper = j.upper;
      }
      if (coordinateIndex_.count(c.name))
        throw Error(src + ": coordinate name '" + c.name + "' is used twice");
      coordinateIndex_[c.name] = static_cast<int>(coordinates_.size());
      coordinates_.push_back(c);
    }
  }

  // EMU components: one body per component, frame at its centre of mass, welded to its link.
  if (options.suit) {
    for (const EmuComponent& c : options.suit->components()) {
      auto it = bodies_.find(c.link);
      if (it == bodies_.end())
        throw Error(options.suit->sourceName() + ": component '" + c.name + "' rides on link '" +
                    c.link + "', which " + src + " does not have");
      const auto& I = c.inertia_kgm2;
      const MassProperties mp(c.mass_kg, Vec3(0),
                              Inertia(Vec3(I[0], I[1], I[2]), Vec3(I[3], I[4], I[5])));
      MobilizedBody::Weld weld(matter_.updMobilizedBody(it->second),
                               Transform(Vec3(c.com_L_m[0], c.com_L_m[1], c.com_L_m[2])),
                               Body::Rigid(mp), Transform());
      suitBodies_.push_back(weld.getMobilizedBodyIndex());
    }
  }

  for (const LoopClosure& lc : options.loopClosures) {
    for (const std::string* l : {&lc.link1, &lc.link2})
      if (!bodies_.count(*l))
        throw Error("loop closure '" + lc.name + "' names link '" + *l + "', which " + src +
                    " does not have");
    Constraint::Weld weld(matter_.updMobilizedBody(bodies_.at(lc.link1)), toTransform(lc.X_L1F),
                          matter_.updMobilizedBody(bodies_.at(lc.link2)), toTransform(lc.X_L2M));
    loopConstraints_.push_back(weld.getConstraintIndex());
  }

  // Gravity (possibly zero) as a force element, so forward simulations see it too.
  Force::Gravity gravity(forces_, matter_, options.gravity_G);
  gravityForce_ = gravity.getForceIndex();

  if (!options.passiveJoints.empty()) {
    std::vector<PassiveJointForce::Entry> entries;
    for (const PassiveJointParameters& p : options.passiveJoints) {
      const int ci = findCoordinateIndex(p.coordinate);
      if (ci < 0)
        throw Error("passive joint parameters name coordinate '" + p.coordinate + "', which " +
                    src + " does not have");
      const Coordinate& c = coordinates_[static_cast<std::size_t>(ci)];
      if (!c.hasScalarQ)
        throw Error("passive joint '" + p.coordinate + "': coordinate has no scalar angle");
      passiveLaws_.emplace_back(p, options.stopLaw);
      passiveCoords_.push_back(ci);
      entries.push_back({c.mobod, c.indexInMobilizer, passiveLaws_.back()});
    }
    Force::Custom force(forces_, new PassiveJointForce(matter_, std::move(entries)));
    if (!options.passiveJointsEnabledByDefault) force.setDisabledByDefault(true);
    passiveForce_ = force.getForceIndex();
  }

  system_.realizeTopology();
  const State& s = system_.getDefaultState();
  for (Coordinate& c : coordinates_) {
    const MobilizedBody& mb = matter_.getMobilizedBody(c.mobod);
    c.u = UIndex(mb.getFirstUIndex(s) + c.indexInMobilizer);
    if (c.hasScalarQ) c.q = QIndex(mb.getFirstQIndex(s) + c.indexInMobilizer);
  }
}

std::string HumanModel::findModelsDir() {
  if (const char* env = std::getenv("EMUSIM_MODELS_DIR")) return env;
#ifdef EMUSIM_SOURCE_MODELS_DIR
  if (fileExists(std::string(EMUSIM_SOURCE_MODELS_DIR) + "/astronaut/astronaut.urdf"))
    return EMUSIM_SOURCE_MODELS_DIR;
#endif
#ifdef EMUSIM_INSTALL_MODELS_DIR
  if (fileExists(std::string(EMUSIM_INSTALL_MODELS_DIR) + "/astronaut/astronaut.urdf"))
    return EMUSIM_INSTALL_MODELS_DIR;
#endif
  throw Error("cannot find the emusim models folder (astronaut/astronaut.urdf); set "
              "EMUSIM_MODELS_DIR");
}

std::unique_ptr<HumanModel> HumanModel::makeAstronaut(const AstronautOptions& options) {
  const std::string dir =
      (options.modelsDir.empty() ? findModelsDir() : options.modelsDir) + "/astronaut/";
  HumanModelOptions o;
  if (options.loopClosures) o.loopClosures = LoopClosure::readFile(dir + "loop_closures.xml");
  if (options.suited) o.suit = EmuMassProperties::readFile(dir + "emu_mass_properties.xml");
  if (options.passiveJoints) o.passiveJoints = PassiveJointLaw::readFile(dir + "passive_joints.xml");
  o.stopLaw = options.stopLaw;
  o.gravity_G = options.gravity_G;
  return std::make_unique<HumanModel>(UrdfDescription::readFile(dir + "astronaut.urdf"), o);
}

const SimTK::Force::Gravity& HumanModel::getGravity() const {
  return SimTK::Force::Gravity::downcast(forces_.getForce(gravityForce_));
}

const SimTK::MobilizedBody& HumanModel::getBody(const std::string& link) const {
  auto it = bodies_.find(link);
  if (it == bodies_.end())
    throw Error(description_.sourceName() + ": no link named '" + link + "'");
  return matter_.getMobilizedBody(it->second);
}

int HumanModel::findCoordinateIndex(const std::string& name) const {
  auto it = coordinateIndex_.find(name);
  return it == coordinateIndex_.end() ? -1 : it->second;
}

const HumanModel::Coordinate& HumanModel::getCoordinate(const std::string& name) const {
  const int i = findCoordinateIndex(name);
  if (i < 0) throw Error(description_.sourceName() + ": no coordinate named '" + name + "'");
  return coordinates_[static_cast<std::size_t>(i)];
}

double HumanModel::getQ(const SimTK::State& s, const std::string& coordinate) const {
  const Coordinate& c = getCoordinate(coordinate);
  if (!c.hasScalarQ) throw Error("coordinate '" + coordinate + "' has no scalar q");
  return s.getQ()[c.q];
}

void HumanModel::setQ(SimTK::State& s, const std::string& coordinate, double value) const {
  const Coordinate& c = getCoordinate(coordinate);
  if (!c.hasScalarQ) throw Error("coordinate '" + coordinate + "' has no scalar q");
  s.updQ()[c.q] = value;
}

void HumanModel::applyPosture(SimTK::State& s, const Posture& posture) const {
  for (const auto& kv : posture.values_rad()) setQ(s, kv.first, kv.second);
}

bool HumanModel::isPassiveJointsEnabled(const SimTK::State& s) const {
  return passiveForce_.isValid() && !forces_.isForceDisabled(s, passiveForce_);
}

void HumanModel::setPassiveJointsEnabled(SimTK::State& s, bool enabled) const {
  if (!passiveForce_.isValid()) {
    if (enabled) throw Error("this model was built without passive joint parameters");
    return;
  }
  forces_.setForceIsDisabled(s, passiveForce_, !enabled);
}

}  // namespace emusim
