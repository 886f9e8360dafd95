#include "emusim/tasks/UnitDirection.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cmath>

namespace emusim {

SimTK::Vec3 unitDirection(const SimTK::Vec3& v, const std::string& what) {
  const double largest = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(largest > 0) || !std::isfinite(largest)) throw Error(what + " must be a finite non-zero vector");
  const SimTK::Vec3 scaled = v / largest;  // largest component +-1: the norm is in [1, sqrt 3]
  return scaled / scaled.norm();
}

}  // namespace emusim
