#pragma once
// Internal helpers shared by the reversal-curve family and the Everett surface.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace emusim::detail {

// Largest number of nodes a grid may have. Surfaces hold a value and coefficients per cell, so
// memory grows as the square of it: 2001 nodes (0.1 deg over a 200 deg range) is about 300 MB.
constexpr std::size_t kMaxGridNodes = 2001;

// Shortest angle range a grid may span (rad). Every tolerance of the family and the surface is
// far below it, so a loop spanning "almost no angle" is rejected here instead of giving a
// degenerate grid.
constexpr double kMinAngleRange_rad = 1e-6;

// Shortest last cell, as a fraction of the spacing: a remainder below it is absorbed by the
// cell before (which the O(1) cell lookup allows, as it clamps to the last cell), so no two
// nodes are ever closer than this fraction of the spacing.
constexpr double kMinLastCellFraction = 1e-6;

// Nodes of a uniform grid from lo to hi with the given spacing; the last interval may be
// shorter (or, by less than kMinLastCellFraction of the spacing, longer) so that hi is always
// a node. A spacing larger than the range gives the two nodes lo and hi. At least two nodes,
// at most kMaxGridNodes; `what` names the spacing in the error for too many nodes.
inline std::vector<double> uniformGridNodes(double lo, double hi, double spacing, const std::string& what) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi - lo >= kMinAngleRange_rad)) {
    std::ostringstream m;
    m << "the angle range " << lo * kDegPerRad << " .. " << hi * kDegPerRad << " deg is too short for a grid "
      << "(at least " << kMinAngleRange_rad * kDegPerRad << " deg)";
    throw Error(m.str());
  }
  if (!(spacing > 0.0) || !std::isfinite(spacing)) throw Error(what + " must be finite and > 0");
  const double intervals = std::floor((hi - lo) / spacing + 1e-9);
  if (!(intervals + 1 <= static_cast<double>(kMaxGridNodes))) {
    std::ostringstream m;
    m << what << " " << spacing * kDegPerRad << " deg is too fine for the " << (hi - lo) * kDegPerRad
      << " deg range: it gives " << intervals + 1 << " nodes, at most " << kMaxGridNodes << " are allowed";
    throw Error(m.str());
  }
  std::vector<double> nodes;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(intervals); ++i) nodes.push_back(lo + static_cast<double>(i) * spacing);
  if (nodes.size() == 1 || hi - nodes.back() > kMinLastCellFraction * spacing) nodes.push_back(hi);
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
