#include "emusim/foundation/ConsoleTable.h"

#include "emusim/foundation/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace emusim {

ConsoleTable& ConsoleTable::textColumn(const std::string& header) {
  columns_.push_back({header, false, 0, 0});
  return *this;
}

ConsoleTable& ConsoleTable::numberColumn(const std::string& header, int digits, double zeroBelow) {
  if (digits < 1 || digits > 17) throw Error("console table column '" + header + "': digits must be in [1, 17]");
  columns_.push_back({header, true, digits, zeroBelow});
  return *this;
}

ConsoleTable& ConsoleTable::quantityColumn(const std::string& header, int digits) {
  numberColumn(header, digits, 0);
  columns_.back().quantities = true;
  return *this;
}

void ConsoleTable::addRow(std::vector<Cell> cells) {
  if (cells.size() != columns_.size())
    throw Error("console table: a row of " + std::to_string(cells.size()) + " cells for " + std::to_string(columns_.size()) +
                " columns");
  rows_.push_back(std::move(cells));
}

std::string ConsoleTable::formatNumber(double value, int digits, double zeroBelow) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0 || std::abs(value) < zeroBelow) return "0";
  // The exponent of the value once rounded (999.6 at 3 digits is 1.00e+03, so 3, not 2).
  char b[64];
  std::snprintf(b, sizeof b, "%.*e", digits - 1, value);
  const int exponent = std::atoi(std::strchr(b, 'e') + 1);
  if (exponent < -4 || exponent >= 6) return b;  // "2.40e-10": the zeros are digits too, as in "24.0"
  // Fixed, from the rounded value: 1246 at 3 digits is "1250", not "1246".
  std::snprintf(b, sizeof b, "%.*f", std::max(0, digits - 1 - exponent), std::strtod(b, nullptr));
  return b;
}

std::string ConsoleTable::text(const std::string& indent) const {
  // Per number column, the scale below whose 1e-9 a value prints as 0.
  std::vector<double> zero(columns_.size(), 0);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    double scale = 0;
    for (const auto& row : rows_)
      if (row[c].isNumber && std::isfinite(row[c].value)) scale = std::max(scale, std::abs(row[c].value));
    zero[c] = columns_[c].quantities ? 0.0 : std::max(columns_[c].zeroBelow, kZeroFractionOfScale * scale);
  }
  std::vector<std::vector<std::string>> cells;
  std::vector<std::size_t> width(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) width[c] = columns_[c].header.size();
  for (const auto& row : rows_) {
    std::vector<std::string> line;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const double v = row[c].value;
      if (!row[c].isNumber) line.push_back(row[c].text);
      else if (columns_[c].quantities && v == std::floor(v) && std::abs(v) < 1e15) line.push_back(std::to_string(static_cast<long long>(v)));
      else line.push_back(formatNumber(v, columns_[c].digits, zero[c]));
      width[c] = std::max(width[c], line.back().size());
    }
    cells.push_back(std::move(line));
  }
  auto render = [&](const std::vector<std::string>& line) {
    std::string s = indent;
    for (std::size_t c = 0; c < line.size(); ++c) {
      const std::string pad(width[c] - line[c].size(), ' ');
      if (c) s += "  ";
      s += columns_[c].number ? pad + line[c] : (c + 1 < line.size() ? line[c] + pad : line[c]);
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + "\n";
  };
  std::vector<std::string> header;
  for (const Column& c : columns_) header.push_back(c.header);
  std::string out = render(header);
  for (const auto& line : cells) out += render(line);
  return out;
}

}  // namespace emusim
