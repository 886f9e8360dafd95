#include "emusim/replay/GltfDocument.h"

#include "emusim/foundation/Error.h"
#include "emusim/replay/JsonText.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace emusim {

namespace {

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string numbers(const float* v, int n) {
  std::vector<std::string> items;
  for (int i = 0; i < n; ++i) items.push_back(jsonNumber(v[i]));
  return jsonList(items);
}

// "min":[..],"max":[..] of float vectors of n components.
template <std::size_t N>
std::string minMax(const std::vector<std::array<float, N>>& v) {
  std::array<float, N> lo, hi;
  lo.fill(std::numeric_limits<float>::max());
  hi.fill(std::numeric_limits<float>::lowest());
  for (const auto& x : v)
    for (std::size_t k = 0; k < N; ++k) {
      lo[k] = std::min(lo[k], x[k]);
      hi[k] = std::max(hi[k], x[k]);
    }
  return jsonMember("min", numbers(lo.data(), N)) + "," + jsonMember("max", numbers(hi.data(), N));
}

}  // namespace

int GltfDocument::addBufferView(const void* data, std::size_t bytes, int target) {
  while (bin_.size() % 4 != 0) bin_.push_back(0);
  const std::size_t offset = bin_.size();
  bin_.resize(offset + bytes);
  std::memcpy(bin_.data() + offset, data, bytes);
  std::string v = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(bytes);
  if (target) v += ",\"target\":" + std::to_string(target);
  bufferViews_.push_back(v + "}");
  return static_cast<int>(bufferViews_.size() - 1);
}

int GltfDocument::addAccessor(int bufferView, int componentType, std::size_t count, const std::string& type,
                              const std::string& minMaxJson) {
  std::string a = "{\"bufferView\":" + std::to_string(bufferView) + ",\"componentType\":" + std::to_string(componentType) +
                  ",\"count\":" + std::to_string(count) + ",\"type\":" + jsonString(type);
  if (!minMaxJson.empty()) a += "," + minMaxJson;
  accessors_.push_back(a + "}");
  return static_cast<int>(accessors_.size() - 1);
}

int GltfDocument::addMaterial(const GltfMaterial& m) {
  std::vector<std::string> rgba;
  for (double c : m.baseColor_rgba) {
    if (!(c >= 0 && c <= 1)) throw Error("glTF material '" + m.name + "': a colour component outside 0..1");
    rgba.push_back(jsonNumber(c));
  }
  std::string s = "{" + jsonMember("name", jsonString(m.name)) + ",\"pbrMetallicRoughness\":{" +
                  jsonMember("baseColorFactor", jsonList(rgba)) + "," + jsonMember("metallicFactor", jsonNumber(m.metallic)) +
                  "," + jsonMember("roughnessFactor", jsonNumber(m.roughness)) + "}";
  if (m.blend) s += ",\"alphaMode\":\"BLEND\"";
  if (m.doubleSided) s += ",\"doubleSided\":true";
  materials_.push_back(s + "}");
  return static_cast<int>(materials_.size() - 1);
}

int GltfDocument::addMesh(const std::string& name, const TriangleMesh& mesh, int material) {
  mesh.check("glTF mesh '" + name + "'");
  if (material < 0 || material >= static_cast<int>(materials_.size()))
    throw Error("glTF mesh '" + name + "': no material " + std::to_string(material));
  const std::size_t n = mesh.vertexCount();
  const int pos = addAccessor(addBufferView(mesh.position_m.data(), n * 12, kArrayBuffer), kFloat, n, "VEC3",
                              minMax(mesh.position_m));
  const int nor = addAccessor(addBufferView(mesh.normal.data(), n * 12, kArrayBuffer), kFloat, n, "VEC3", "");
  int idx;
  if (n <= 65535) {
    std::vector<std::uint16_t> small(mesh.indices.begin(), mesh.indices.end());
    idx = addAccessor(addBufferView(small.data(), small.size() * 2, kElementArrayBuffer), kUnsignedShort, small.size(),
                      "SCALAR", "");
  } else {
    idx = addAccessor(addBufferView(mesh.indices.data(), mesh.indices.size() * 4, kElementArrayBuffer), kUnsignedInt,
                      mesh.indices.size(), "SCALAR", "");
  }
  meshes_.push_back("{" + jsonMember("name", jsonString(name)) + ",\"primitives\":[{\"attributes\":{\"POSITION\":" +
                    std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor) + "},\"indices\":" + std::to_string(idx) +
                    ",\"material\":" + std::to_string(material) + ",\"mode\":4}]}");
  return static_cast<int>(meshes_.size() - 1);
}

int GltfDocument::addNode(const GltfNode& node) {
  nodes_.push_back(node);
  return static_cast<int>(nodes_.size() - 1);
}

void GltfDocument::setAnimationTimes(const std::vector<double>& time_s) {
  if (time_s.empty()) throw Error("glTF animation: no frames");
  if (timeAccessor_ >= 0) throw Error("glTF animation: the times are set once");
  std::vector<std::array<float, 1>> t;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    t.push_back({static_cast<float>(time_s[i])});
    // glTF requires strictly increasing inputs, as stored (floats).
    if (!std::isfinite(time_s[i]) || time_s[i] < 0 || (i > 0 && !(t[i][0] > t[i - 1][0])))
      throw Error("glTF animation: time " + std::to_string(time_s[i]) + " s (frame " + std::to_string(i) +
                  ") is not finite, negative or not after the one before, in single precision");
  }
  timeAccessor_ = addAccessor(addBufferView(t.data(), t.size() * 4, 0), kFloat, t.size(), "SCALAR", minMax(t));
  frames_ = t.size();
}

void GltfDocument::addTranslationChannel(int node, const std::vector<std::array<double, 3>>& translation_m) {
  if (timeAccessor_ < 0 || translation_m.size() != frames_)
    throw Error("glTF animation: node " + std::to_string(node) + ": a translation per frame is needed (set the times first)");
  std::vector<std::array<float, 3>> v;
  for (const auto& p : translation_m) {
    for (double x : p)
      if (!std::isfinite(x)) throw Error("glTF animation: node '" + nodes_.at(node).name + "': a translation is not finite");
    v.push_back({float(p[0]), float(p[1]), float(p[2])});
  }
  const int out = addAccessor(addBufferView(v.data(), v.size() * 12, 0), kFloat, v.size(), "VEC3", "");
  samplers_.push_back("{\"input\":" + std::to_string(timeAccessor_) + ",\"interpolation\":\"LINEAR\",\"output\":" +
                      std::to_string(out) + "}");
  channels_.push_back("{\"sampler\":" + std::to_string(samplers_.size() - 1) + ",\"target\":{\"node\":" +
                      std::to_string(node) + ",\"path\":\"translation\"}}");
}

void GltfDocument::addRotationChannel(int node, const std::vector<std::array<double, 4>>& rotation_xyzw) {
  if (timeAccessor_ < 0 || rotation_xyzw.size() != frames_)
    throw Error("glTF animation: node " + std::to_string(node) + ": a rotation per frame is needed (set the times first)");
  std::vector<std::array<float, 4>> v;
  for (const auto& q : rotation_xyzw) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 0) || !std::isfinite(n)) throw Error("glTF animation: node '" + nodes_.at(node).name + "': a rotation is not a quaternion");
    // Unit in single precision; the sign kept continuous, so LINEAR interpolation between two
    // frames takes the short way.
    std::array<float, 4> f{float(q[0] / n), float(q[1] / n), float(q[2] / n), float(q[3] / n)};
    if (!v.empty() && f[0] * v.back()[0] + f[1] * v.back()[1] + f[2] * v.back()[2] + f[3] * v.back()[3] < 0)
      for (float& c : f) c = -c;
    v.push_back(f);
  }
  const int out = addAccessor(addBufferView(v.data(), v.size() * 16, 0), kFloat, v.size(), "VEC4", "");
  samplers_.push_back("{\"input\":" + std::to_string(timeAccessor_) + ",\"interpolation\":\"LINEAR\",\"output\":" +
                      std::to_string(out) + "}");
  channels_.push_back("{\"sampler\":" + std::to_string(samplers_.size() - 1) + ",\"target\":{\"node\":" +
                      std::to_string(node) + ",\"path\":\"rotation\"}}");
}

std::string GltfDocument::json() const {
  std::vector<bool> isChild(nodes_.size(), false);
  std::vector<std::string> nodes, roots;
  for (const GltfNode& n : nodes_)
    for (int c : n.children) {
      if (c < 0 || c >= static_cast<int>(nodes_.size()) || isChild[c])
        throw Error("glTF node '" + n.name + "': child " + std::to_string(c) + " is out of range or has two parents");
      isChild[c] = true;
    }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const GltfNode& n = nodes_[i];
    std::vector<std::string> m{jsonMember("name", jsonString(n.name))};
    if (n.mesh >= 0) m.push_back(jsonMember("mesh", std::to_string(n.mesh)));
    if (!n.children.empty()) {
      std::vector<std::string> c;
      for (int k : n.children) c.push_back(std::to_string(k));
      m.push_back(jsonMember("children", jsonList(c)));
    }
    const float t[3] = {float(n.translation_m[0]), float(n.translation_m[1]), float(n.translation_m[2])};
    m.push_back(jsonMember("translation", numbers(t, 3)));
    const auto& q = n.rotation_xyzw;
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(qn > 0)) throw Error("glTF node '" + n.name + "': the rotation is not a quaternion");
    const float r[4] = {float(q[0] / qn), float(q[1] / qn), float(q[2] / qn), float(q[3] / qn)};
    m.push_back(jsonMember("rotation", numbers(r, 4)));
    if (!n.extras.empty()) m.push_back(jsonMember("extras", n.extras));
    nodes.push_back(jsonObject(m));
    if (!isChild[i]) roots.push_back(std::to_string(i));
  }
  std::string asset = "{\"version\":\"2.0\"," + jsonMember("generator", jsonString(generator_));
  if (!assetExtras_.empty()) asset += ",\"extras\":" + assetExtras_;
  asset += "}";
  std::vector<std::string> top{jsonMember("asset", asset), "\"scene\":0",
                               jsonMember("scenes", "[{\"name\":\"replay\",\"nodes\":" + jsonList(roots) + "}]"),
                               jsonMember("nodes", jsonList(nodes))};
  if (!meshes_.empty()) top.push_back(jsonMember("meshes", jsonList(meshes_)));
  if (!materials_.empty()) top.push_back(jsonMember("materials", jsonList(materials_)));
  if (!accessors_.empty()) top.push_back(jsonMember("accessors", jsonList(accessors_)));
  if (!bufferViews_.empty()) top.push_back(jsonMember("bufferViews", jsonList(bufferViews_)));
  // The buffer's length is the BIN chunk's content (GlbContainer pads the chunk itself).
  if (!bin_.empty()) top.push_back(jsonMember("buffers", "[{\"byteLength\":" + std::to_string(bin_.size()) + "}]"));
  if (!channels_.empty())
    top.push_back(jsonMember("animations", "[{" + jsonMember("name", jsonString(animationName_)) + "," +
                                               jsonMember("samplers", jsonList(samplers_)) + "," +
                                               jsonMember("channels", jsonList(channels_)) + "}]"));
  return jsonObject(top);
}

}  // namespace emusim
