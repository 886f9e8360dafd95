#include "emusim/sweep/SweepText.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/TextFile.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace emusim {

std::string shortNumberText(double value) {
  // std::to_chars without a format is the shortest text that reads back as exactly `value`,
  // fixed or scientific, whichever is shorter: 200 -> "200", 1240 -> "1240", 0.002 -> "0.002",
  // 1e-07 -> "1e-07" (%.Ng would write 200 as "2e+02").
  char b[40];
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, value);
  if (r.ec != std::errc()) return formatFullPrecision(value);
  return std::string(b, r.ptr);
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string csvRow(const std::vector<std::string>& fields) {
  std::string row;
  for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + csvField(fields[i]);
  return row + "\n";
}

std::string readWholeFile(const std::string& path) { return readTextFile(path, "file"); }

double parseExactNumber(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(v)) throw Error(what + ": '" + printable(text) + "' is not a finite number");
  return v;
}

}  // namespace emusim
