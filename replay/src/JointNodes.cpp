#include "emusim/replay/JointNodes.h"

#include "emusim/foundation/Error.h"
#include "emusim/replay/JsonText.h"
#include "emusim/replay/MeshShapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace emusim {

namespace {

// Six significant digits: the colour's data, not a result (the result files hold full precision).
std::string short6(double v) {
  if (!std::isfinite(v)) throw Error("replay: a joint torque is not finite");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<ReplayNode> jointNodes(const HumanModel& model, const std::vector<ReplayNode>& segments,
                                   const std::vector<JointTorqueSeries>& joints, std::vector<GltfMaterial>& materials) {
  double largest = 0;
  std::vector<double> peak;
  for (const JointTorqueSeries& j : joints) {
    double p = 0;
    for (double t : j.torque_Nm) p = std::max(p, std::abs(t));
    peak.push_back(p);
    largest = std::max(largest, p);
  }
  std::vector<ReplayNode> nodes;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const JointTorqueSeries& j = joints[k];
    const HumanModel::Coordinate& c = model.getCoordinate(j.coordinate);
    // The segment the coordinate moves: the link whose body is the coordinate's mobilized body.
    const ReplayNode* segment = nullptr;
    for (const ReplayNode& s : segments)
      if (model.hasBody(s.name) && model.getBody(s.name).getMobilizedBodyIndex() == c.mobod) segment = &s;
    if (!segment) throw Error("replay: coordinate '" + j.coordinate + "' moves no drawn segment");
    if (j.torque_Nm.size() != segment->X_GN.size())
      throw Error("replay: joint '" + j.coordinate + "' has " + std::to_string(j.torque_Nm.size()) + " torques for " +
                  std::to_string(segment->X_GN.size()) + " frames");
    const double s = largest > 0 ? peak[k] / largest : 0.0;
    GltfMaterial m;
    m.name = "joint:" + j.coordinate;
    m.baseColor_rgba = {{s, 0.15, 1.0 - s, 1.0}};
    m.roughness = 0.5;
    materials.push_back(m);
    ReplayNode n;
    n.name = "joint:" + j.coordinate;
    ReplayPart p;
    p.name = n.name + ":sphere";
    p.mesh = sphereMesh(0.035);
    p.material = m.name;
    n.parts.push_back(std::move(p));
    for (const SimTK::Transform& X : segment->X_GN) n.X_GN.emplace_back(X.p());
    std::vector<std::string> torque;
    for (double t : j.torque_Nm) torque.push_back(short6(t));
    n.extras = jsonObject({jsonMember("coordinate", jsonString(j.coordinate)), jsonMember("torque_Nm", jsonList(torque)),
                           jsonMember("peak_abs_torque_Nm", short6(peak[k])),
                           jsonMember("what", jsonString("the suit joint's torque f + c*thetadot per frame (N m; positive "
                                                         "resists an increasing suit angle)"))});
    nodes.push_back(std::move(n));
  }
  return nodes;
}

}  // namespace emusim
