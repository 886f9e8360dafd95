#include "emusim/foundation/CsvTable.h"

#include "emusim/foundation/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace emusim {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Fields separated by commas; a field in double quotes may contain commas, and "" inside it is
// a literal quote (RFC 4180). Returns false for an unterminated quote. Linear in the line's
// length: whether the field so far is blank is tracked, never recomputed.
bool splitFields(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string field;
  bool quoted = false, wasQuoted = false, blank = true;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"' && blank) {
      quoted = wasQuoted = true;
      blank = false;
      field.clear();
    } else if (ch == ',') {
      fields.push_back(wasQuoted ? field : trim(field));
      field.clear();
      wasQuoted = false;
      blank = true;
    } else {
      field += ch;
      if (ch != ' ' && ch != '\t' && ch != '\r') blank = false;
    }
  }
  if (quoted) return false;
  fields.push_back(wasQuoted ? field : trim(field));
  return true;
}

}  // namespace

CsvTable CsvTable::readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return parse(text.str(), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& sourceName) {
  CsvTable table;
  table.sourceName_ = sourceName;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  std::istringstream in(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text);
  std::string raw;
  std::size_t lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    // '#' lines are provenance comments only before the header: after it, a line starting
    // with '#' is a data row (and is rejected if it does not fit), never silently dropped.
    if (line[0] == '#' && table.header_.empty()) {
      table.comments_.push_back(trim(line.substr(1)));
      continue;
    }
    std::vector<std::string> fields;
    if (!splitFields(line, fields))
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": unterminated quoted field");
    if (table.header_.empty()) {
      std::set<std::string> names;  // duplicates found in n log n, not n^2
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty())
          throw Error(sourceName + ":" + std::to_string(lineNo) + ": header column " +
                      std::to_string(i + 1) + " has no name");
        if (!names.insert(fields[i]).second)
          throw Error(sourceName + ":" + std::to_string(lineNo) + ": duplicate column '" +
                      printable(fields[i]) + "'");
      }
      table.header_ = fields;
      continue;
    }
    if (fields.size() != table.header_.size())
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": expected " +
                  std::to_string(table.header_.size()) + " fields (as in the header), found " +
                  std::to_string(fields.size()));
    table.rows_.push_back(std::move(fields));
    table.lines_.push_back(lineNo);
  }
  if (table.header_.empty()) throw Error(sourceName + ": no header line (file is empty?)");
  if (table.rows_.empty()) throw Error(sourceName + ": header but no data rows");
  return table;
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

std::size_t CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  std::string have;
  for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
  throw Error(sourceName_ + ": missing column '" + name + "' (columns are: " + printable(have, 200) + ")");
}

double CsvTable::value(std::size_t row, std::size_t col) const {
  const std::string& f = rows_[row][col];
  const std::string where = sourceName_ + ":" + std::to_string(lines_[row]) + ": column '" + printable(header_[col]) + "': ";
  char* end = nullptr;
  errno = 0;
  const double v = f.empty() ? 0.0 : std::strtod(f.c_str(), &end);
  if (f.empty() || end != f.c_str() + f.size()) throw Error(where + "'" + printable(f) + "' is not a number");
  // ERANGE with a finite result is an underflow (e.g. 1e-320): the nearest double, kept.
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) == HUGE_VAL))
    throw Error(where + "value '" + printable(f) + "' is not finite");
  return v;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<double> out(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) out[r] = value(r, c);
  return out;
}

std::vector<std::string> CsvTable::textColumn(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<std::string> out(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) out[r] = rows_[r][c];
  return out;
}

}  // namespace emusim
