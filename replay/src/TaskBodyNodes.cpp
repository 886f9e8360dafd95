#include "emusim/replay/TaskBodyNodes.h"

#include "emusim/foundation/Error.h"
#include "emusim/replay/MeshShapes.h"

#include <algorithm>
#include <cmath>

namespace emusim {

namespace {

SimTK::Vec3 vectorOf(const TaskFile& f, const std::string& name) {
  const SimTK::Vec3 v(f.number(name + "_x"), f.number(name + "_y"), f.number(name + "_z"));
  if (!(v.norm() > 0)) throw Error(f.where(name + "_x") + ": " + name + " is the zero vector");
  return v / v.norm();
}

std::array<double, 3> sizeOf(const TaskFile& f, const std::string& name) {
  return {f.number(name + "_x"), f.number(name + "_y"), f.number(name + "_z")};
}

ReplayPart part(const std::string& name, TriangleMesh mesh, const std::string& material,
                const SimTK::Transform& X_NP = SimTK::Transform()) {
  ReplayPart p;
  p.name = name;
  p.mesh = std::move(mesh);
  p.material = material;
  p.X_NP = X_NP;
  return p;
}

// A node carried along a recorded point, in Ground's orientation.
ReplayNode following(const std::string& name, const TaskResult& r, const std::string& point) {
  ReplayNode n;
  n.name = name;
  for (std::size_t f = 0; f < r.time_s.size(); ++f) n.X_GN.emplace_back(recordedPoint(r, point, f));
  return n;
}

std::vector<ReplayNode> boxBody(const TaskFile& f, const TaskResult& r, const std::string& kind) {
  const std::array<double, 3> size = sizeOf(f, kind + "_size");
  std::vector<ReplayNode> nodes;
  if (kind == "payload") {
    nodes.push_back(following("payload", r, "payload_cm"));
    nodes.back().parts.push_back(part("payload:box", boxMesh(size), "payload"));
    return nodes;
  }
  const SimTK::Vec3 rail = vectorOf(f, "rail_direction");
  const SimTK::Rotation R_GM(SimTK::UnitVec3(rail), SimTK::XAxis);  // as the task's slider frame
  nodes.push_back(following("module", r, "module_cm"));
  for (SimTK::Transform& X : nodes.back().X_GN) X.updR() = R_GM;
  nodes.back().parts.push_back(part("module:box", boxMesh(size), "module"));
  // The rail: one box length beyond the module's start and end positions, 4 cm square, just
  // under the module: along Ground's -y made normal to the rail (the module's own -y for a
  // vertical rail), as far as the box reaches that way.
  const SimTK::Vec3 c0 = recordedPoint(r, "module_cm", 0), c1 = recordedPoint(r, "module_cm", r.time_s.size() - 1);
  const double reach = *std::max_element(size.begin(), size.end());
  const SimTK::Vec3 a = c0 + reach * rail, b = c1 - reach * rail;
  const double length = std::max(0.05, (b - a).norm());
  const SimTK::Vec3 g(0, -1, 0);
  SimTK::Vec3 down = g - (~g * rail) * rail;
  down = down.norm() > 1e-6 ? down / down.norm() : R_GM * SimTK::Vec3(0, -1, 0);
  double depth = 0;  // the box's half extent along `down`
  for (int k = 0; k < 3; ++k) depth += std::abs(~down * (R_GM * SimTK::Vec3(k == 0, k == 1, k == 2))) * size[k] / 2;
  ReplayNode railNode;
  railNode.name = "rail";
  railNode.parts.push_back(part("rail:bar", boxMesh({length, 0.04, 0.04}), "rail"));
  railNode.X_GN = {SimTK::Transform((a + b) / 2 + (depth + 0.02) * down)};
  railNode.X_GN.front().updR() = R_GM;
  nodes.push_back(std::move(railNode));
  return nodes;
}

std::vector<ReplayNode> wheelBody(const TaskFile& f, const TaskResult& r) {
  const double radius = f.number("wheel_radius");
  const SimTK::Vec3 axis = vectorOf(f, "wheel_axis");
  ReplayNode wheel;
  wheel.name = "wheel";
  // Node frame as the task's wheel frame: z along the axis, x toward the knob.
  const SimTK::Rotation yOntoZ(SimTK::Pi / 2, SimTK::XAxis);  // the lathe meshes' axis is y
  const double tube = std::clamp(0.1 * radius, 0.005, 0.03);
  wheel.parts.push_back(part("wheel:rim", torusMesh(radius, tube), "wheel", SimTK::Transform(yOntoZ)));
  wheel.parts.push_back(part("wheel:hub", cylinderMesh(2 * tube, 3 * tube), "wheel", SimTK::Transform(yOntoZ)));
  wheel.parts.push_back(part("wheel:spoke_x", boxMesh({2 * radius, tube, tube}), "wheel"));
  wheel.parts.push_back(part("wheel:spoke_y", boxMesh({tube, 2 * radius, tube}), "wheel"));
  ReplayNode knob = following("knob", r, "knob");
  knob.parts.push_back(part("knob:sphere", sphereMesh(std::max(0.02, 1.5 * tube)), "knob"));
  for (std::size_t k = 0; k < r.time_s.size(); ++k) {
    const SimTK::Vec3 centre = recordedPoint(r, "wheel_centre", k);
    SimTK::Vec3 toKnob = recordedPoint(r, "knob", k) - centre;
    toKnob -= (~toKnob * axis) * axis;
    if (!(toKnob.norm() > 1e-6)) throw Error(f.path() + ": the recorded knob lies on the wheel's axis at frame " + std::to_string(k));
    wheel.X_GN.emplace_back(SimTK::Rotation(SimTK::UnitVec3(axis), SimTK::ZAxis, toKnob, SimTK::XAxis), centre);
  }
  return {std::move(wheel), std::move(knob)};
}

}  // namespace

SimTK::Vec3 recordedPoint(const TaskResult& r, const std::string& name, std::size_t frame) {
  const auto it = std::find(r.pointNames.begin(), r.pointNames.end(), name);
  if (it == r.pointNames.end()) throw Error("replay of " + r.task + " " + r.condition + ": the run recorded no point '" + name + "'");
  const std::size_t i = static_cast<std::size_t>(it - r.pointNames.begin());
  const std::vector<double>& p = r.points_m.at(frame);
  if (p.size() < 3 * i + 3) throw Error("replay of " + r.task + ": frame " + std::to_string(frame) + " has too few point values");
  return {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
}

std::vector<ReplayNode> taskBodyNodes(const TaskFile& file, const TaskResult& result) {
  const std::string kind = file.has("driven_body") ? file.text("driven_body") : "";
  if (kind == "payload" || kind == "module") return boxBody(file, result, kind);
  if (kind == "wheel") return wheelBody(file, result);
  return {};
}

}  // namespace emusim
