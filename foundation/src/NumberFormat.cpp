#include "emusim/foundation/NumberFormat.h"

#include "emusim/foundation/Error.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace emusim {

char* formatFullPrecision(double value, char* out) {
  // std::to_chars with a precision is specified to give printf's text in the C locale, and it
  // does not go through the locale and the multi-precision code of glibc's printf: several
  // times faster on result files of millions of numbers.
  const std::to_chars_result r =
      std::to_chars(out, out + kFullPrecisionMaxChars, value, std::chars_format::general, 17);
  if (r.ec != std::errc()) return out + std::snprintf(out, kFullPrecisionMaxChars, "%.17g", value);
  return r.ptr;
}

std::string formatFullPrecision(double value) {
  char buffer[kFullPrecisionMaxChars];
  return std::string(buffer, formatFullPrecision(value, buffer));
}

void appendFullPrecision(std::string& out, double value) {
  char buffer[kFullPrecisionMaxChars];
  out.append(buffer, formatFullPrecision(value, buffer));
}

namespace {

// Characters after which strtod cannot have read further than from_chars did.
bool endsNumber(const char* p, const char* last) {
  return p == last || *p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == ',';
}

}  // namespace

double parseNumber(const char* first, const char* last, const char** end) {
  if (first != last && (*first == '-' || *first == '.' || (*first >= '0' && *first <= '9'))) {
    double value = 0;
    const std::from_chars_result r = std::from_chars(first, last, value);
    if (r.ec == std::errc() && r.ptr != first && endsNumber(r.ptr, last)) {
      *end = r.ptr;
      return value;
    }
  }
  // strtod needs a terminated text: a copy, so that it cannot read past `last`.
  const std::string text(first, last);
  char* stop = nullptr;
  const double value = std::strtod(text.c_str(), &stop);
  *end = first + (stop - text.c_str());
  return value;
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
