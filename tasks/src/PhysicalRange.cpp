#include "emusim/tasks/PhysicalRange.h"

#include "emusim/foundation/Error.h"

#include <sstream>

namespace emusim {

void PhysicalRange::require(double value, const std::string& who, const std::string& name, const std::string& unit) const {
  if (value >= min && value <= max) return;
  std::ostringstream m;
  m << who << ": " << name << " = " << value << " " << unit << " is outside its physical bounds [" << min << ", " << max
    << "] " << unit;
  throw Error(m.str());
}

}  // namespace emusim
