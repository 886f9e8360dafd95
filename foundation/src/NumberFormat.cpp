#include "emusim/foundation/NumberFormat.h"

#include "emusim/foundation/Error.h"

#include <cmath>
#include <cstdio>

namespace emusim {

std::string formatFullPrecision(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string formatResult(double value, const char* column, std::size_t row) {
  if (!std::isfinite(value))
    checkResultFinite(value, std::string("column '") + column + "', data row " + std::to_string(row));
  return formatFullPrecision(value);
}

void checkResultFinite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw Error("refusing to write a non-finite result (" + formatFullPrecision(value) + ") at " + what);
}

}  // namespace emusim
