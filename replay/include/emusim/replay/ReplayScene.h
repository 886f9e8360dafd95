#pragma once
// What a replay draws, before it is written as glTF (ReplayGlb.h): named nodes posed in Ground
// (m; y up, x anterior, z to the astronaut's right) at every recorded frame or once (static),
// each carrying its meshes at fixed poses in the node's frame. Kept apart from glTF so the
// tests can check poses as numbers.
#include "emusim/replay/GltfDocument.h"
#include "emusim/replay/TriangleMesh.h"

#include <Simbody.h>

#include <string>
#include <vector>

namespace emusim {

struct ReplayPart {
  std::string name;      // the mesh's name, e.g. "r_forearm:capsule"
  TriangleMesh mesh;     // in the part's frame
  std::string material;  // a ReplayScene material's name
  SimTK::Transform X_NP; // the part's frame in its node's frame
};

struct ReplayNode {
  std::string name;                    // e.g. "r_forearm", "suit:trunk", "payload"
  std::vector<ReplayPart> parts;
  std::vector<SimTK::Transform> X_GN;  // one pose: static; else one per frame of the scene
  std::string extras;                  // the glTF node's extras (a JSON object), or empty
  bool animated() const { return X_GN.size() > 1; }
};

struct ReplayScene {
  std::string task, condition;
  // asset.generator; a tool that replaces only files it wrote puts its signature here (the
  // first bytes of a .glb are its JSON).
  std::string generator = "emusim replay";
  std::vector<double> time_s;  // the recorded frames (the animation starts at the first)
  std::vector<GltfMaterial> materials;
  std::vector<ReplayNode> nodes;

  // Throws emusim::Error naming the node if there is none.
  const ReplayNode& node(const std::string& name) const;
  bool hasNode(const std::string& name) const;
  // Throws emusim::Error for a node whose pose count is neither 1 nor the frame count, a part
  // with an unknown material, or a name given twice.
  void check() const;
};

// The materials every replay uses: "body", "suit" (translucent), "payload", "module", "rail",
// "wheel", "knob", "foot_restraint".
std::vector<GltfMaterial> replayMaterials();

}  // namespace emusim
