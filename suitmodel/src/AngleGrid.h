#pragma once
// Internal helpers shared by the reversal-curve family and the Everett surface.
#include "emusim/Error.h"
#include "emusim/suitmodel/Units.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace emusim::detail {

// Largest number of nodes a grid may have. Surfaces hold a value and coefficients per cell, so
// memory grows as the square of it: 2001 nodes (0.1 deg over a 200 deg range) is about 300 MB.
constexpr std::size_t kMaxGridNodes = 2001;

// Nodes of a uniform grid from lo to hi with the given spacing; the last interval may be
// shorter so that hi is always a node. `what` names the spacing in the error for too many nodes.
inline std::vector<double> uniformGridNodes(double lo, double hi, double spacing, const std::string& what) {
  const double intervals = std::floor((hi - lo) / spacing + 1e-9);
  if (!(intervals + 1 <= static_cast<double>(kMaxGridNodes))) {
    std::ostringstream m;
    m << what << " " << spacing * kDegPerRad << " deg is too fine for the " << (hi - lo) * kDegPerRad
      << " deg range: it gives " << intervals + 1 << " nodes, at most " << kMaxGridNodes << " are allowed";
    throw Error(m.str());
  }
  std::vector<double> nodes;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(intervals); ++i) nodes.push_back(lo + static_cast<double>(i) * spacing);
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
