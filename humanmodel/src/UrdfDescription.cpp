#include "emusim/humanmodel/UrdfDescription.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/TextFile.h"
#include "UrdfJointTree.h"
#include "XmlBounds.h"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace emusim {

using detail::checkXmlBounds;
using detail::jointFileOrder;

namespace {

// Collects urdfdom's console_bridge messages during one parse, so that the reason for a
// rejection can go into the exception instead of onto stderr.
class CapturingOutputHandler : public console_bridge::OutputHandler {
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> messages;
  // urdfdom reports some errors and goes on: an unparsable <mass> or <inertia> value drops that
  // link's inertial and the model still "parses". Every one of them is fatal here.
  std::vector<std::string> errors;
};

// urdfdom's links hold their children by shared_ptr; a joint cycle makes a ring of them that
// would never be freed. Cutting the child lists when the parse is done frees every link.
struct LinkRingBreaker {
  urdf::ModelInterfaceSharedPtr& model;
  ~LinkRingBreaker() {
    if (!model) return;
    for (auto& kv : model->links_) {
      kv.second->child_links.clear();
      kv.second->child_joints.clear();
    }
  }
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

UrdfPose toPose(const urdf::Pose& pose) {
  UrdfPose out;
  out.p_m = {{pose.position.x, pose.position.y, pose.position.z}};
  out.quaternion_wxyz = {{pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z}};
  double r = 0, p = 0, y = 0;
  pose.rotation.getRPY(r, p, y);
  out.rpy_rad = {{r, p, y}};
  return out;
}

UrdfJointType toType(const urdf::Joint& joint, const std::string& source) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return UrdfJointType::Revolute;
    case urdf::Joint::CONTINUOUS: return UrdfJointType::Continuous;
    case urdf::Joint::PRISMATIC: return UrdfJointType::Prismatic;
    case urdf::Joint::FIXED: return UrdfJointType::Fixed;
    case urdf::Joint::FLOATING: return UrdfJointType::Floating;
    case urdf::Joint::PLANAR: return UrdfJointType::Planar;
    default: break;
  }
  throw Error(source + ": joint '" + joint.name +
              "' has an unknown type; expected revolute, continuous, prismatic, fixed, "
              "floating or planar");
}

bool finite(double x) { return std::isfinite(x); }

// The checks of SimTK::Inertia::isValidInertiaMatrix (MassProperties.h): nonnegative moments,
// triangle inequality, products bounded by the moments; Slop as there.
void checkInertial(const UrdfLink& link, const std::string& source) {
  const UrdfInertial& in = link.inertial;
  const std::string where = source + ": link '" + link.name + "': ";
  if (!finite(in.mass_kg) || in.mass_kg < 0)
    throw Error(where + "mass must be finite and >= 0 kg, got " + std::to_string(in.mass_kg));
  const double v[] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  for (double x : v)
    if (!finite(x)) throw Error(where + "inertia has a non-finite entry");
  std::ostringstream got;
  got.precision(12);
  got << "ixx=" << in.ixx << " iyy=" << in.iyy << " izz=" << in.izz << " ixy=" << in.ixy
      << " ixz=" << in.ixz << " iyz=" << in.iyz;
  if (in.ixx < 0 || in.iyy < 0 || in.izz < 0)
    throw Error(where + "inertia moments must be >= 0 kg m^2; got " + got.str());
  const double slop = std::max(in.ixx + in.iyy + in.izz, 1.0) * 1e-14;
  if (!(in.ixx + in.iyy + slop >= in.izz && in.ixx + in.izz + slop >= in.iyy &&
        in.iyy + in.izz + slop >= in.ixx))
    throw Error(where + "inertia violates the triangle inequality (each moment must not exceed "
                "the sum of the other two, as Simbody requires); got " + got.str());
  if (!(in.ixx + slop >= std::abs(2 * in.iyz) && in.iyy + slop >= std::abs(2 * in.ixz) &&
        in.izz + slop >= std::abs(2 * in.ixy)))
    throw Error(where + "a product of inertia is too large to be physical (|2 ixy| <= izz etc.); "
                "got " + got.str());
  if (in.mass_kg == 0 && (in.ixx != 0 || in.iyy != 0 || in.izz != 0))
    throw Error(where + "zero mass with a nonzero inertia; got " + got.str());
}



// A joint's rank in the file order; joints not found there come last.
std::size_t fileRank(const std::map<std::string, std::size_t>& fileOrder, const std::string& joint) {
  auto it = fileOrder.find(joint);
  return it == fileOrder.end() ? fileOrder.size() : it->second;
}

// Runs urdfdom on the text with its console messages captured; throws with urdfdom's reasons
// if it returns no model or reports any error. `model` is set as soon as urdfdom returns one,
// so that the caller's LinkRingBreaker frees it even when this throws.
void parseWithUrdfdom(const std::string& xml, const std::string& sourceName, urdf::ModelInterfaceSharedPtr& model) {
  CapturingOutputHandler capture;
  {
    std::lock_guard<std::mutex> lock(parseMutex());
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.messages.push_back(e.what());
      model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    std::string why;
    for (const std::string& m : capture.messages) {
      if (m.find("is not initialized correctly") != std::string::npos && !why.empty()) continue;
      why += (why.empty() ? "" : "; ") + m;
    }
    if (why.empty()) why = "not a valid URDF document";
    throw Error(sourceName + ": URDF rejected by urdfdom: " + why);
  }
  if (!capture.errors.empty()) {
    std::string why;
    for (const std::string& m : capture.errors) why += (why.empty() ? "" : "; ") + m;
    throw Error(sourceName + ": URDF rejected: urdfdom reports " + printable(why, 400));
  }
}

// The links depth-first from the root, children in file order; a link reached twice is an error.
std::vector<urdf::LinkConstSharedPtr> linksDepthFirst(const urdf::LinkConstSharedPtr& root,
                                                      const std::map<std::string, std::size_t>& fileOrder,
                                                      const std::string& sourceName) {
  std::set<std::string> reached;
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  std::vector<urdf::LinkConstSharedPtr> order;
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (!reached.insert(link->name).second)
      throw Error(sourceName + ": link '" + link->name + "' is reached twice from the root");
    order.push_back(link);
    std::vector<urdf::LinkConstSharedPtr> children(link->child_links.begin(),
                                                   link->child_links.end());
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return fileRank(fileOrder, a->parent_joint->name) < fileRank(fileOrder, b->parent_joint->name);
    });
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return order;
}

// One link as described, its inertial checked, its child joints in file order.
UrdfLink toLink(const urdf::Link& link, const std::map<std::string, std::size_t>& fileOrder,
                const std::string& sourceName) {
  UrdfLink l;
  l.name = link.name;
  if (link.inertial) {
    l.hasInertial = true;
    l.inertial.mass_kg = link.inertial->mass;
    l.inertial.X_LC = toPose(link.inertial->origin);
    l.inertial.ixx = link.inertial->ixx;
    l.inertial.ixy = link.inertial->ixy;
    l.inertial.ixz = link.inertial->ixz;
    l.inertial.iyy = link.inertial->iyy;
    l.inertial.iyz = link.inertial->iyz;
    l.inertial.izz = link.inertial->izz;
    checkInertial(l, sourceName);
  }
  if (link.parent_joint) l.parentJoint = link.parent_joint->name;
  for (const auto& j : link.child_joints) l.childJoints.push_back(j->name);
  std::stable_sort(l.childJoints.begin(), l.childJoints.end(), [&](const std::string& a, const std::string& b) {
    return fileRank(fileOrder, a) < fileRank(fileOrder, b);
  });
  return l;
}

// One joint as described: its axis normalized (where it has one) and its limits checked.
UrdfJoint toJoint(const urdf::Joint& uj, const std::string& sourceName) {
  UrdfJoint j;
  j.name = uj.name;
  j.type = toType(uj, sourceName);
  j.parentLink = uj.parent_link_name;
  j.childLink = uj.child_link_name;
  j.X_PJ = toPose(uj.parent_to_joint_origin_transform);
  j.axis = {{uj.axis.x, uj.axis.y, uj.axis.z}};
  if (j.type == UrdfJointType::Revolute || j.type == UrdfJointType::Continuous ||
      j.type == UrdfJointType::Prismatic || j.type == UrdfJointType::Planar) {
    const double n = std::sqrt(j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] +
                               j.axis[2] * j.axis[2]);
    if (!(n > 1e-12) || !std::isfinite(n))
      throw Error(sourceName + ": joint '" + j.name + "' has a zero or invalid axis");
    for (double& a : j.axis) a /= n;
  }
  if (uj.limits) {
    j.hasLimits = true;
    j.lower = uj.limits->lower;
    j.upper = uj.limits->upper;
    j.effort = uj.limits->effort;
    j.velocity = uj.limits->velocity;
    if (j.type != UrdfJointType::Continuous && j.lower > j.upper)
      throw Error(sourceName + ": joint '" + j.name + "' has limit lower > upper");
  }
  if (uj.dynamics) {
    j.hasDynamics = true;
    j.damping = uj.dynamics->damping;
    j.friction = uj.dynamics->friction;
  }
  return j;
}

// A terminal link without mass: Simbody would silently give NaN accelerations on the
// mobilizer above it (models/SOURCES.md [B7]). The root is welded to ground and exempt.
// A massless link whose whole subtree is massless is caught here at its terminal links; a
// massless link with massive descendants is fine (e.g. the intermediate links of a 3-dof joint).
void rejectMasslessTerminalLinks(const std::vector<UrdfLink>& links, const std::string& rootLink,
                                 const std::string& sourceName) {
  for (const UrdfLink& l : links) {
    if (l.name == rootLink || !l.childJoints.empty()) continue;
    if (!l.hasInertial || l.inertial.mass_kg <= 0)
      throw Error(sourceName + ": link '" + l.name + "' is terminal (no child joints) and " +
                  "massless; Simbody cannot give it an acceleration (joint '" + l.parentJoint +
                  "' would carry no mass). Give it an <inertial> with mass > 0 or remove it");
  }
}

}  // namespace

const char* toString(UrdfJointType type) {
  switch (type) {
    case UrdfJointType::Revolute: return "revolute";
    case UrdfJointType::Continuous: return "continuous";
    case UrdfJointType::Prismatic: return "prismatic";
    case UrdfJointType::Fixed: return "fixed";
    case UrdfJointType::Floating: return "floating";
    case UrdfJointType::Planar: return "planar";
  }
  return "unknown";
}

UrdfDescription UrdfDescription::readFile(const std::string& path) {
  return parse(readTextFile(path, "URDF file"), path);
}

UrdfDescription UrdfDescription::parse(const std::string& xml, const std::string& sourceName) {
  checkXmlBounds(xml, sourceName);  // before TinyXML's recursive parser (in urdfdom) sees it
  const std::map<std::string, std::size_t> fileOrder = jointFileOrder(xml, sourceName);
  urdf::ModelInterfaceSharedPtr model;
  const LinkRingBreaker ringBreaker{model};
  parseWithUrdfdom(xml, sourceName, model);

  UrdfDescription d;
  d.sourceName_ = sourceName;
  d.robotName_ = model->getName();
  if (!model->getRoot()) throw Error(sourceName + ": URDF has no root link");
  d.rootLink_ = model->getRoot()->name;

  const std::vector<urdf::LinkConstSharedPtr> order = linksDepthFirst(model->getRoot(), fileOrder, sourceName);
  // Every link has at most one parent (urdfdom checks) and rejectJointCycles found no cycle, so
  // every link is reachable from the root; anything else is a urdfdom tree we do not understand.
  if (order.size() != model->links_.size())
    throw Error(sourceName + ": " + std::to_string(model->links_.size() - order.size()) +
                " link(s) are not reachable from the root link '" + d.rootLink_ + "'; URDF must be a tree");

  for (const auto& link : order) {
    d.links_.push_back(toLink(*link, fileOrder, sourceName));
    if (link->parent_joint) d.joints_.push_back(toJoint(*link->parent_joint, sourceName));
  }
  rejectMasslessTerminalLinks(d.links_, d.rootLink_, sourceName);
  return d;
}

bool UrdfDescription::hasLink(const std::string& name) const {
  return std::any_of(links_.begin(), links_.end(),
                     [&](const UrdfLink& l) { return l.name == name; });
}

bool UrdfDescription::hasJoint(const std::string& name) const {
  return std::any_of(joints_.begin(), joints_.end(),
                     [&](const UrdfJoint& j) { return j.name == name; });
}

const UrdfLink& UrdfDescription::link(const std::string& name) const {
  for (const UrdfLink& l : links_)
    if (l.name == name) return l;
  throw Error(sourceName_ + ": no link named '" + name + "'");
}

const UrdfJoint& UrdfDescription::joint(const std::string& name) const {
  for (const UrdfJoint& j : joints_)
    if (j.name == name) return j;
  throw Error(sourceName_ + ": no joint named '" + name + "'");
}

double UrdfDescription::totalMass_kg() const {
  double m = 0;
  for (const UrdfLink& l : links_)
    if (l.hasInertial) m += l.inertial.mass_kg;
  return m;
}

int UrdfDescription::mobilityCount() const {
  int n = 0;
  for (const UrdfJoint& j : joints_) {
    switch (j.type) {
      case UrdfJointType::Revolute:
      case UrdfJointType::Continuous:
      case UrdfJointType::Prismatic: n += 1; break;
      case UrdfJointType::Planar: n += 3; break;
      case UrdfJointType::Floating: n += 6; break;
      case UrdfJointType::Fixed: break;
    }
  }
  return n;
}

}  // namespace emusim
