#include "emusim/replay/TriangleMesh.h"

#include "emusim/foundation/Error.h"

#include <cmath>

namespace emusim {

namespace {

using V = std::array<double, 3>;

V sub(const std::array<float, 3>& a, const std::array<float, 3>& b) { return {double(a[0]) - b[0], double(a[1]) - b[1], double(a[2]) - b[2]}; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::uint32_t TriangleMesh::addVertex(const std::array<double, 3>& p_m, const std::array<double, 3>& n) {
  const double len = std::sqrt(dot(n, n));
  if (!(len > 0)) throw Error("mesh vertex: zero normal");
  position_m.push_back({float(p_m[0]), float(p_m[1]), float(p_m[2])});
  normal.push_back({float(n[0] / len), float(n[1] / len), float(n[2] / len)});
  return static_cast<std::uint32_t>(position_m.size() - 1);
}

void TriangleMesh::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const V area = cross(sub(position_m[b], position_m[a]), sub(position_m[c], position_m[a]));
  // Relative to the edges' size: a sliver at a lathe's pole is no triangle.
  const V ab = sub(position_m[b], position_m[a]), ac = sub(position_m[c], position_m[a]);
  if (std::sqrt(dot(area, area)) <= 1e-9 * std::max(dot(ab, ab), dot(ac, ac))) return;
  V n{0, 0, 0};
  for (std::uint32_t i : {a, b, c})
    for (int k = 0; k < 3; ++k) n[k] += normal[i][k];
  indices.push_back(a);
  if (dot(area, n) >= 0) {
    indices.push_back(b);
    indices.push_back(c);
  } else {
    indices.push_back(c);
    indices.push_back(b);
  }
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto shift = static_cast<std::uint32_t>(position_m.size());
  position_m.insert(position_m.end(), other.position_m.begin(), other.position_m.end());
  normal.insert(normal.end(), other.normal.begin(), other.normal.end());
  for (std::uint32_t i : other.indices) indices.push_back(i + shift);
}

void TriangleMesh::check(const std::string& what) const {
  if (position_m.empty() || indices.empty()) throw Error(what + ": the mesh has no triangles");
  if (normal.size() != position_m.size()) throw Error(what + ": the mesh has " + std::to_string(normal.size()) +
                                                      " normals for " + std::to_string(position_m.size()) + " vertices");
  if (indices.size() % 3 != 0) throw Error(what + ": the mesh's index count is not a multiple of 3");
  for (std::uint32_t i : indices)
    if (i >= position_m.size()) throw Error(what + ": the mesh has an index out of range");
  for (const auto& p : position_m)
    for (float x : p)
      if (!std::isfinite(x)) throw Error(what + ": the mesh has a position that is not finite");
}

}  // namespace emusim
