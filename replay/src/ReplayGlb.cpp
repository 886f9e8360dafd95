#include "emusim/replay/ReplayGlb.h"

#include "emusim/replay/GlbContainer.h"
#include "emusim/replay/JsonText.h"

#include <map>
#include <set>

namespace emusim {

namespace {

std::array<double, 3> translation(const SimTK::Transform& X) { return {X.p()[0], X.p()[1], X.p()[2]}; }

// glTF's quaternion order is x, y, z, w; Simbody's is w, x, y, z.
std::array<double, 4> rotation(const SimTK::Transform& X) {
  const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
  return {q[1], q[2], q[3], q[0]};
}

}  // namespace

std::string replayAssetExtras(const ReplayScene& s) {
  const double duration = s.time_s.empty() ? 0.0 : s.time_s.back() - s.time_s.front();
  return "{\"emusim\":{" + jsonMember("task", jsonString(s.task)) + "," + jsonMember("condition", jsonString(s.condition)) +
         "," + jsonMember("frames", std::to_string(s.time_s.size())) + "," + jsonMember("duration_s", jsonNumber(duration)) +
         ",\"up\":\"+y\",\"units\":\"m\"," +
         jsonMember("frame", jsonString("the simulation's Ground: x anterior, y superior, z to the astronaut's right; "
                                        "origin at the foot restraint")) +
         "}}";
}

std::vector<std::uint8_t> replayGlb(const ReplayScene& scene) {
  scene.check();
  GltfDocument doc;
  std::map<std::string, int> material;
  std::set<std::string> used;  // only these are written (an unused material is a validator notice)
  for (const ReplayNode& n : scene.nodes)
    for (const ReplayPart& p : n.parts) used.insert(p.material);
  for (const GltfMaterial& m : scene.materials)
    if (used.count(m.name)) material[m.name] = doc.addMaterial(m);
  std::vector<double> t;
  for (double x : scene.time_s) t.push_back(x - scene.time_s.front());
  bool animated = false;
  for (const ReplayNode& n : scene.nodes) animated = animated || n.animated();
  if (animated) doc.setAnimationTimes(t);
  for (const ReplayNode& n : scene.nodes) {
    GltfNode node;
    node.name = n.name;
    node.extras = n.extras;
    node.translation_m = translation(n.X_GN.front());
    node.rotation_xyzw = rotation(n.X_GN.front());
    for (const ReplayPart& p : n.parts) {
      GltfNode child;
      child.name = p.name;
      child.mesh = doc.addMesh(p.name, p.mesh, material.at(p.material));
      child.translation_m = translation(p.X_NP);
      child.rotation_xyzw = rotation(p.X_NP);
      node.children.push_back(doc.addNode(child));
    }
    const int index = doc.addNode(node);
    if (n.animated()) {
      std::vector<std::array<double, 3>> p;
      std::vector<std::array<double, 4>> q;
      for (const SimTK::Transform& X : n.X_GN) {
        p.push_back(translation(X));
        q.push_back(rotation(X));
      }
      doc.addTranslationChannel(index, p);
      doc.addRotationChannel(index, q);
    }
  }
  doc.setAssetExtras(replayAssetExtras(scene));
  doc.setGenerator(scene.generator);
  return GlbContainer::pack(doc.json(), doc.binary());
}

}  // namespace emusim
