#pragma once
// Internal helpers shared by the reversal-curve family and the Everett surface.
#include "emusim/suitmodel/Units.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace emusim::detail {

// Nodes of a uniform grid from lo to hi with the given spacing; the last interval may be
// shorter so that hi is always a node.
inline std::vector<double> uniformGridNodes(double lo, double hi, double spacing) {
  std::vector<double> nodes;
  const double n = std::floor((hi - lo) / spacing + 1e-9);
  for (int i = 0; i <= static_cast<int>(n); ++i) nodes.push_back(lo + i * spacing);
  if (hi - nodes.back() > 1e-9 * spacing) nodes.push_back(hi);
  else nodes.back() = hi;
  return nodes;
}

// An angle in degrees for error messages.
inline std::string degreesText(double angle_rad) {
  std::ostringstream s;
  s.precision(8);
  s << angle_rad * kDegPerRad;
  return s.str();
}

}  // namespace emusim::detail
