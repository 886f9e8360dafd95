#include "emusim/replay/MeshShapes.h"

#include "emusim/foundation/Error.h"

#include <cmath>
#include <vector>

namespace emusim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// One point of a lathe's profile: radius from the y axis, height, and the normal's radial and
// axial parts.
struct ProfilePoint {
  double r, y, nr, ny;
};

// Revolves the profile about y. A point repeated with another normal makes a hard edge (the
// band between the two has no area and is skipped); a closed profile (torus) repeats its first
// point at its end.
TriangleMesh lathe(const std::vector<ProfilePoint>& profile, int slices) {
  TriangleMesh m;
  const auto ring = static_cast<std::uint32_t>(slices + 1);  // the seam's vertices twice, for a clean index pattern
  for (const ProfilePoint& p : profile)
    for (int s = 0; s <= slices; ++s) {
      const double phi = 2 * kPi * s / slices, c = std::cos(phi), sn = std::sin(phi);
      m.addVertex({p.r * c, p.y, p.r * sn}, {p.nr * c, p.ny, p.nr * sn});
    }
  for (std::uint32_t i = 0; i + 1 < profile.size(); ++i)
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(slices); ++s) {
      const std::uint32_t a = i * ring + s, b = a + 1, c = a + ring, d = c + 1;
      m.addTriangle(a, b, d);
      m.addTriangle(a, d, c);
    }
  return m;
}

void requirePositive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) throw Error(std::string("mesh: ") + what + " must be positive and finite");
}

}  // namespace

TriangleMesh capsuleMesh(double radius_m, double length_m, int slices, int stacks) {
  requirePositive(radius_m, "capsule radius");
  if (!(length_m >= 0)) throw Error("mesh: capsule length must not be negative");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= stacks; ++k) {  // bottom hemisphere, pole to equator
    const double a = -kPi / 2 + (kPi / 2) * k / stacks;
    profile.push_back({radius_m * std::cos(a), -length_m / 2 + radius_m * std::sin(a), std::cos(a), std::sin(a)});
  }
  for (int k = 0; k <= stacks; ++k) {  // top hemisphere, equator to pole
    const double a = (kPi / 2) * k / stacks;
    profile.push_back({radius_m * std::cos(a), length_m / 2 + radius_m * std::sin(a), std::cos(a), std::sin(a)});
  }
  return lathe(profile, slices);
}

TriangleMesh ellipsoidMesh(const std::array<double, 3>& semiAxes_m, int slices, int stacks) {
  for (double a : semiAxes_m) requirePositive(a, "ellipsoid semi-axis");
  TriangleMesh m;
  const auto ring = static_cast<std::uint32_t>(slices + 1);
  for (int k = 0; k <= stacks; ++k) {
    const double theta = -kPi / 2 + kPi * k / stacks;
    for (int s = 0; s <= slices; ++s) {
      const double phi = 2 * kPi * s / slices;
      const double ux = std::cos(theta) * std::cos(phi), uy = std::sin(theta), uz = std::cos(theta) * std::sin(phi);
      const double x = semiAxes_m[0] * ux, y = semiAxes_m[1] * uy, z = semiAxes_m[2] * uz;
      // The surface's normal: the gradient of (x/a)^2 + (y/b)^2 + (z/c)^2.
      m.addVertex({x, y, z}, {ux / semiAxes_m[0], uy / semiAxes_m[1], uz / semiAxes_m[2]});
    }
  }
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(stacks); ++k)
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(slices); ++s) {
      const std::uint32_t a = k * ring + s, b = a + 1, c = a + ring, d = c + 1;
      m.addTriangle(a, b, d);
      m.addTriangle(a, d, c);
    }
  return m;
}

TriangleMesh sphereMesh(double radius_m, int slices, int stacks) {
  return ellipsoidMesh({radius_m, radius_m, radius_m}, slices, stacks);
}

TriangleMesh boxMesh(const std::array<double, 3>& size_m) {
  for (double a : size_m) requirePositive(a, "box size");
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::array<double, 3> n{0, 0, 0};
      n[axis] = sign;
      std::uint32_t corner[4];
      int k = 0;
      for (int su : {-1, 1})
        for (int sv : {-1, 1}) {
          std::array<double, 3> p{0, 0, 0};
          p[axis] = sign * size_m[axis] / 2;
          p[u] = su * size_m[u] / 2;
          p[v] = sv * size_m[v] / 2;
          corner[k++] = m.addVertex(p, n);
        }
      m.addTriangle(corner[0], corner[1], corner[3]);
      m.addTriangle(corner[0], corner[3], corner[2]);
    }
  return m;
}

TriangleMesh cylinderMesh(double radius_m, double length_m, int slices) {
  requirePositive(radius_m, "cylinder radius");
  requirePositive(length_m, "cylinder length");
  const double h = length_m / 2;
  return lathe({{0, -h, 0, -1}, {radius_m, -h, 0, -1}, {radius_m, -h, 1, 0}, {radius_m, h, 1, 0},
                {radius_m, h, 0, 1}, {0, h, 0, 1}},
               slices);
}

TriangleMesh torusMesh(double ringRadius_m, double tubeRadius_m, int slices, int tubeSlices) {
  requirePositive(tubeRadius_m, "torus tube radius");
  if (!(ringRadius_m > tubeRadius_m)) throw Error("mesh: a torus's ring radius must exceed its tube radius");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= tubeSlices; ++k) {
    const double a = 2 * kPi * k / tubeSlices;
    profile.push_back({ringRadius_m + tubeRadius_m * std::cos(a), tubeRadius_m * std::sin(a), std::cos(a), std::sin(a)});
  }
  return lathe(profile, slices);
}

}  // namespace emusim
