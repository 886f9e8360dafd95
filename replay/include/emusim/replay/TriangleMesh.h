#pragma once
// A triangle mesh as glTF draws it: positions (m) and unit normals per vertex, in the mesh's own
// frame, and counter-clockwise triangles (glTF's front face) as vertex indices.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace emusim {

struct TriangleMesh {
  std::vector<std::array<float, 3>> position_m;
  std::vector<std::array<float, 3>> normal;
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t vertexCount() const { return position_m.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
  // Appends a vertex; the normal is normalized here (glTF requires unit normals).
  std::uint32_t addVertex(const std::array<double, 3>& p_m, const std::array<double, 3>& n);
  // Appends the triangle a, b, c, turned counter-clockwise about its vertices' mean normal
  // (so callers need not track winding), unless it has no area (a pole of a lathe): skipped.
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  // Appends another mesh (its indices shifted).
  void append(const TriangleMesh& other);
  // Throws emusim::Error naming `what` if empty, an index is out of range or a number not finite.
  void check(const std::string& what) const;
};

}  // namespace emusim
