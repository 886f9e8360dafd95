#include "emusim/humanmodel/LoopClosure.h"

#include "XmlAttributes.h"

#include <cmath>
#include <set>

namespace emusim {

UrdfPose makeUrdfPose(const std::array<double, 3>& xyz_m, const std::array<double, 3>& rpy_rad) {
  UrdfPose pose;
  pose.p_m = xyz_m;
  pose.rpy_rad = rpy_rad;
  // Same formula as urdf::Rotation::setFromRPY.
  const double phi = rpy_rad[0] / 2, the = rpy_rad[1] / 2, psi = rpy_rad[2] / 2;
  const double x = std::sin(phi) * std::cos(the) * std::cos(psi) -
                   std::cos(phi) * std::sin(the) * std::sin(psi);
  const double y = std::cos(phi) * std::sin(the) * std::cos(psi) +
                   std::sin(phi) * std::cos(the) * std::sin(psi);
  const double z = std::cos(phi) * std::cos(the) * std::sin(psi) -
                   std::sin(phi) * std::sin(the) * std::cos(psi);
  const double w = std::cos(phi) * std::cos(the) * std::cos(psi) +
                   std::sin(phi) * std::sin(the) * std::sin(psi);
  pose.quaternion_wxyz = {{w, x, y, z}};
  return pose;
}

std::vector<LoopClosure> LoopClosure::readFile(const std::string& path) {
  const detail::XmlFile file(path, "loop_closures");
  std::vector<LoopClosure> out;
  std::set<std::string> names;
  for (const TiXmlElement* e = file.root().FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Value()) != "weld")
      throw Error(file.where(*e) + " is not a supported loop closure; expected <weld>");
    LoopClosure c;
    c.name = file.text(*e, "name");
    c.link1 = file.text(*e, "link1");
    c.link2 = file.text(*e, "link2");
    if (!names.insert(c.name).second)
      throw Error(file.where(*e) + " repeats the loop closure name '" + c.name + "'");
    if (c.link1 == c.link2)
      throw Error(file.where(*e) + " welds link '" + c.link1 + "' to itself");
    auto pose = [&](const char* child) {
      const TiXmlElement* o = e->FirstChildElement(child);
      if (!o) return makeUrdfPose({{0, 0, 0}}, {{0, 0, 0}});
      const auto xyz = file.has(*o, "xyz") ? file.numbers<3>(*o, "xyz")
                                           : std::array<double, 3>{{0, 0, 0}};
      const auto rpy = file.has(*o, "rpy") ? file.numbers<3>(*o, "rpy")
                                           : std::array<double, 3>{{0, 0, 0}};
      return makeUrdfPose(xyz, rpy);
    };
    c.X_L1F = pose("origin1");
    c.X_L2M = pose("origin2");
    out.push_back(c);
  }
  return out;
}

}  // namespace emusim
