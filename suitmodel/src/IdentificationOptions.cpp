#include "emusim/suitmodel/IdentificationOptions.h"

#include "emusim/foundation/Error.h"

#include <cmath>
#include <sstream>

namespace emusim {
namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void requirePositive(double v, const char* name, const char* unit) {
  if (!(v > 0) || !std::isfinite(v))
    throw Error(std::string("identification options: ") + name + " = " + num(v) + " " + unit + " must be finite and > 0");
}

}  // namespace

void IdentificationOptions::validate() const {
  requirePositive(reversalThreshold_deg, "reversalThreshold_deg", "deg");
  requirePositive(saturationBand_deg, "saturationBand_deg", "deg");
  requirePositive(gridSpacing_deg, "gridSpacing_deg", "deg");
  requirePositive(fitWindow_spacings, "fitWindow_spacings", "grid spacings");
  requirePositive(minLoopAreaStandardErrors, "minLoopAreaStandardErrors", "standard errors");
  if (reversalThreshold_deg < kMinReversalThreshold_deg)
    throw Error("identification options: reversalThreshold_deg = " + num(reversalThreshold_deg) +
                " deg is below the smallest accepted, " + num(kMinReversalThreshold_deg) +
                " deg (a dynamometer's angle resolution): every jitter of the reading would be a reversal");
  if (minSamplesPerNode < 2)
    throw Error("identification options: minSamplesPerNode = " + std::to_string(minSamplesPerNode) +
                " must be >= 2 (a line needs two)");
}

}  // namespace emusim
