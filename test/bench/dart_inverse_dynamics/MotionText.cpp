#include "MotionText.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace emusim_bench {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Splits `line` at any of `separators`, dropping empty fields and blanks around them.
std::vector<std::string> splitLabels(const std::string& line, const char* separators) {
  std::vector<std::string> out;
  std::string field;
  auto flush = [&] {
    const auto b = field.find_first_not_of(" \t\r"), e = field.find_last_not_of(" \t\r");
    if (b != std::string::npos) out.push_back(field.substr(b, e - b + 1));
    field.clear();
  };
  for (char c : line) {
    if (std::strchr(separators, c)) flush();
    else field += c;
  }
  flush();
  return out;
}

// Parses the numbers from `p` to the end of the text into `values` (any of " \t\r\n,"
// separate them); every row must have `columns` numbers.
void parseNumbers(const char* p, std::size_t columns, const std::string& path, std::vector<double>& values) {
  std::size_t inRow = 0;
  while (*p) {
    if (*p == '\n') {
      if (inRow != 0 && inRow != columns) throw std::runtime_error(path + ": ragged row");
      inRow = 0;
      ++p;
      continue;
    }
    if (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',') { ++p; continue; }
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v)) throw std::runtime_error(path + ": not a finite number");
    values.push_back(v);
    ++inRow;
    p = end;
  }
  if (inRow != 0 && inRow != columns) throw std::runtime_error(path + ": ragged last row");
}

// Moves `pos` past the next line break; returns the line.
std::string nextLine(const std::string& text, std::size_t& pos) {
  const std::size_t nl = text.find('\n', pos);
  const std::size_t end = nl == std::string::npos ? text.size() : nl;
  std::string line = text.substr(pos, end - pos);
  pos = nl == std::string::npos ? text.size() : nl + 1;
  return line;
}

}  // namespace

std::size_t MotionText::column(const std::string& label) const {
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return i;
  throw std::runtime_error("no column '" + label + "'");
}

MotionText MotionText::readFile(const std::string& path) {
  const std::string text = slurp(path);
  MotionText m;
  std::size_t pos = 0;
  if (endsWith(path, ".csv")) {
    std::string line;
    do line = nextLine(text, pos);
    while (pos < text.size() && (line.empty() || line[0] == '#'));
    m.labels = splitLabels(line, ",");
  } else {
    m.inDegrees = endsWith(path, ".mot");
    for (std::string line; pos < text.size();) {
      line = nextLine(text, pos);
      if (line.rfind("endheader", 0) == 0) break;
      if (line.rfind("inDegrees=", 0) == 0) m.inDegrees = line.compare(10, 3, "yes") == 0;
    }
    m.labels = splitLabels(nextLine(text, pos), " \t");
  }
  if (m.labels.empty() || m.labels[0] != "time") throw std::runtime_error(path + ": first column must be time");
  m.values.reserve(text.size() / 20);
  parseNumbers(text.c_str() + pos, m.labels.size(), path, m.values);
  return m;
}

void writeStorage(const std::string& path, const std::string& name, const std::vector<std::string>& labels,
                  const std::vector<double>& values) {
  const std::size_t columns = labels.size(), frames = values.size() / columns;
  std::string out = name + "\nversion=1\nnRows=" + std::to_string(frames) +
                    "\nnColumns=" + std::to_string(columns) + "\ninDegrees=no\nendheader\n";
  for (std::size_t i = 0; i < columns; ++i) out += (i ? "\t" : "") + labels[i];
  out += '\n';
  out.reserve(out.size() + values.size() * 25);
  char cell[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    const int n = std::snprintf(cell, sizeof cell, "%.17g", values[k]);
    out.append(cell, static_cast<std::size_t>(n));
    out += (k + 1) % columns ? '\t' : '\n';
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  const bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ": write failed");
}

}  // namespace emusim_bench
