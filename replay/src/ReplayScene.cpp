#include "emusim/replay/ReplayScene.h"

#include "emusim/foundation/Error.h"

#include <set>

namespace emusim {

const ReplayNode& ReplayScene::node(const std::string& name) const {
  for (const ReplayNode& n : nodes)
    if (n.name == name) return n;
  throw Error("replay scene of " + task + " " + condition + ": no node '" + name + "'");
}

bool ReplayScene::hasNode(const std::string& name) const {
  for (const ReplayNode& n : nodes)
    if (n.name == name) return true;
  return false;
}

void ReplayScene::check() const {
  const std::string who = "replay scene of " + task + " " + condition;
  if (time_s.empty()) throw Error(who + ": no frames");
  std::set<std::string> names, materialNames;
  for (const GltfMaterial& m : materials) materialNames.insert(m.name);
  for (const ReplayNode& n : nodes) {
    if (!names.insert(n.name).second) throw Error(who + ": node '" + n.name + "' given twice");
    if (n.X_GN.size() != 1 && n.X_GN.size() != time_s.size())
      throw Error(who + ": node '" + n.name + "' has " + std::to_string(n.X_GN.size()) + " poses for " +
                  std::to_string(time_s.size()) + " frames");
    for (const ReplayPart& p : n.parts)
      if (!materialNames.count(p.material))
        throw Error(who + ": part '" + p.name + "' has the unknown material '" + p.material + "'");
  }
}

std::vector<GltfMaterial> replayMaterials() {
  // Colours (linear RGB): skin-like body, a white translucent EMU, gold-foil payload, grey
  // module and rail, a red wheel with a dark knob, a grey foot restraint.
  return {
      {"body", {{0.80, 0.52, 0.40, 1.0}}, 0.0, 0.7, false, false},
      {"suit", {{0.92, 0.92, 0.88, 0.35}}, 0.0, 0.5, true, false},
      {"payload", {{0.85, 0.65, 0.20, 1.0}}, 0.6, 0.4, false, false},
      {"module", {{0.55, 0.57, 0.60, 1.0}}, 0.5, 0.5, false, false},
      {"rail", {{0.25, 0.25, 0.27, 1.0}}, 0.7, 0.4, false, false},
      {"wheel", {{0.70, 0.12, 0.10, 1.0}}, 0.3, 0.5, false, false},
      {"knob", {{0.10, 0.10, 0.10, 1.0}}, 0.2, 0.6, false, false},
      {"foot_restraint", {{0.35, 0.36, 0.38, 1.0}}, 0.6, 0.5, false, false},
  };
}

}  // namespace emusim
