#pragma once
// The primitive shapes of the replay, as triangle meshes with normals, each centred on its own
// frame's origin. Lathe shapes (capsule, ellipsoid, cylinder, torus) have their axis along y.
#include "emusim/replay/TriangleMesh.h"

#include <array>

namespace emusim {

// Hemispheres of `radius_m` on a cylinder of `length_m` between their centres (total length
// length_m + 2 radius_m), axis y.
TriangleMesh capsuleMesh(double radius_m, double length_m, int slices = 24, int stacks = 8);
// Semi-axes along x, y, z (m).
TriangleMesh ellipsoidMesh(const std::array<double, 3>& semiAxes_m, int slices = 24, int stacks = 16);
TriangleMesh sphereMesh(double radius_m, int slices = 16, int stacks = 10);
// Edge lengths along x, y, z (m); flat faces (each face its own four vertices).
TriangleMesh boxMesh(const std::array<double, 3>& size_m);
// A closed cylinder of `length_m` along y with flat caps.
TriangleMesh cylinderMesh(double radius_m, double length_m, int slices = 32);
// A ring of `ringRadius_m` about y (the tube's centre line) with a tube of `tubeRadius_m`.
TriangleMesh torusMesh(double ringRadius_m, double tubeRadius_m, int slices = 48, int tubeSlices = 12);

}  // namespace emusim
