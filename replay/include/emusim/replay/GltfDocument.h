#pragma once
// A glTF 2.0 asset being built: one binary buffer (the GLB's BIN chunk) holding every mesh and
// animation array, and the JSON that describes it (accessors, buffer views, meshes, PBR
// metallic-roughness materials, nodes, one scene, one animation). Written with GlbContainer.
//
// What glTF requires and this class does: every buffer view starts on a 4-byte boundary; POSITION
// accessors and animation inputs carry min and max; indices are unsigned short when the mesh
// has at most 65535 vertices, else unsigned int; rotations are unit quaternions x, y, z, w.
#include "emusim/replay/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace emusim {

struct GltfMaterial {
  std::string name;
  std::array<double, 4> baseColor_rgba{{0.8, 0.8, 0.8, 1.0}};  // linear RGB and alpha, 0..1
  double metallic = 0.0, roughness = 0.8;
  bool blend = false;  // alphaMode BLEND (translucent), else OPAQUE
  bool doubleSided = false;
};

struct GltfNode {
  std::string name;
  int mesh = -1;  // -1: none
  std::vector<int> children;
  std::array<double, 3> translation_m{{0, 0, 0}};
  std::array<double, 4> rotation_xyzw{{0, 0, 0, 1}};
  std::string extras;  // a JSON object, or empty
};

class GltfDocument {
public:
  int addMaterial(const GltfMaterial& material);
  // One primitive (TRIANGLES) with POSITION, NORMAL and indices. Throws for a malformed mesh.
  int addMesh(const std::string& name, const TriangleMesh& mesh, int material);
  // Nodes that are no other node's child are the scene's roots.
  int addNode(const GltfNode& node);
  GltfNode& node(int index) { return nodes_.at(static_cast<std::size_t>(index)); }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }

  // The animation (one, named by setAnimationName): time_s strictly increasing from 0, shared
  // by every channel (LINEAR samplers); each channel's values one per time.
  void setAnimationTimes(const std::vector<double>& time_s);
  void addTranslationChannel(int node, const std::vector<std::array<double, 3>>& translation_m);
  void addRotationChannel(int node, const std::vector<std::array<double, 4>>& rotation_xyzw);
  void setAnimationName(const std::string& name) { animationName_ = name; }
  // asset.extras, already JSON (an object).
  void setAssetExtras(const std::string& json) { assetExtras_ = json; }
  void setGenerator(const std::string& text) { generator_ = text; }

  std::string json() const;
  const std::vector<std::uint8_t>& binary() const { return bin_; }

private:
  // Appends bytes on a 4-byte boundary as a new buffer view; its index.
  int addBufferView(const void* data, std::size_t bytes, int target);
  int addAccessor(int bufferView, int componentType, std::size_t count, const std::string& type,
                  const std::string& minMax);
  std::vector<std::uint8_t> bin_;
  std::vector<std::string> bufferViews_, accessors_, meshes_, materials_;
  std::vector<GltfNode> nodes_;
  int timeAccessor_ = -1;
  std::size_t frames_ = 0;
  std::vector<std::string> samplers_, channels_;
  std::string animationName_ = "motion";
  std::string assetExtras_;
  std::string generator_ = "emusim replay";
};

}  // namespace emusim
