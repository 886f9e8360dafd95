#include "emusim/suitmodel/FileOutput.h"

#include "emusim/Error.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace emusim {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) {
      std::remove(partial.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw Error(path + ": cannot rename the completed file into place");
  }
}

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
