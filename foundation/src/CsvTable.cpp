#include "emusim/foundation/CsvTable.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/TextFile.h"

#include <cmath>
#include <cstring>
#include <set>

namespace emusim {
namespace {

bool isTrimmed(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Fields separated by commas, appended to `cells` with each one's start in `starts`; a field in
// double quotes may contain commas, and "" inside it is a literal quote (RFC 4180); an unquoted
// field is trimmed. Returns the number of fields, or -1 for an unterminated quote. Linear in
// the line's length: whether the field so far is blank is tracked, never recomputed.
long splitFields(const char* line, const char* end, std::string& cells, std::vector<std::size_t>& starts) {
  long count = 1;
  bool quoted = false, wasQuoted = false, blank = true;
  starts.push_back(cells.size());
  auto endField = [&] {
    if (!wasQuoted)  // leading blanks were never appended
      while (cells.size() > starts.back() && isTrimmed(cells.back())) cells.pop_back();
  };
  // Ordinary characters are appended a run at a time (to the next quote inside quotes, to the
  // next comma outside them, where a quote after the first character is literal).
  auto run = [end](const char* p, char stop) {
    const void* hit = std::memchr(p, stop, static_cast<std::size_t>(end - p));
    return hit ? static_cast<const char*>(hit) : end;
  };
  for (const char* p = line; p != end; ++p) {
    const char ch = *p;
    if (quoted) {
      if (ch == '"' && p + 1 != end && p[1] == '"') {
        cells += '"';
        ++p;
      } else if (ch == '"') {
        quoted = false;
      } else {
        const char* q = run(p, '"');
        cells.append(p, q);
        p = q - 1;
      }
    } else if (ch == '"' && blank) {
      quoted = wasQuoted = true;
      blank = false;
    } else if (ch == ',') {
      endField();
      starts.push_back(cells.size());
      ++count;
      wasQuoted = false;
      blank = true;
    } else if (!(blank && isTrimmed(ch))) {
      const char* q = run(p, ',');
      cells.append(p, q);
      p = q - 1;
      blank = false;
    }
  }
  if (quoted) return -1;
  endField();
  return count;
}

// The header's names: every one given, none twice (found in n log n, not n^2).
std::vector<std::string> headerNames(const char* line, const char* end, std::size_t lineNo,
                                     const std::string& sourceName) {
  std::string cells;
  std::vector<std::size_t> starts;
  if (splitFields(line, end, cells, starts) < 0)
    throw Error(sourceName + ":" + std::to_string(lineNo) + ": unterminated quoted field");
  starts.push_back(cells.size());
  std::vector<std::string> fields;
  std::set<std::string> names;
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
    fields.push_back(cells.substr(starts[i], starts[i + 1] - starts[i]));
    if (fields.back().empty())
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": header column " + std::to_string(i + 1) +
                  " has no name");
    if (!names.insert(fields.back()).second)
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": duplicate column '" + printable(fields.back()) + "'");
  }
  return fields;
}

}  // namespace

CsvTable CsvTable::readFile(const std::string& path) {
  return parse(readTextFile(path, "CSV file"), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& sourceName) {
  CsvTable table;
  table.sourceName_ = sourceName;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  const char* p = text.data() + (text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0);
  const char* const textEnd = text.data() + text.size();
  table.cells_.reserve(text.size());
  for (std::size_t lineNo = 1; p != textEnd; ++lineNo) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(textEnd - p));
    const char* b = p;
    const char* e = nl ? static_cast<const char*>(nl) : textEnd;
    p = nl ? e + 1 : textEnd;
    while (b != e && isTrimmed(*b)) ++b;
    while (e != b && isTrimmed(e[-1])) --e;
    if (b == e) continue;
    // '#' lines are provenance comments only before the header: after it, a line starting
    // with '#' is a data row (and is rejected if it does not fit), never silently dropped.
    if (*b == '#' && table.header_.empty()) {
      table.comments_.push_back(trim(std::string(b + 1, e)));
      continue;
    }
    if (table.header_.empty()) {
      table.header_ = headerNames(b, e, lineNo, sourceName);
      continue;
    }
    const long fields = splitFields(b, e, table.cells_, table.cellStart_);
    if (fields < 0) throw Error(sourceName + ":" + std::to_string(lineNo) + ": unterminated quoted field");
    if (static_cast<std::size_t>(fields) != table.header_.size())
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": expected " + std::to_string(table.header_.size()) +
                  " fields (as in the header), found " + std::to_string(fields));
    table.lines_.push_back(lineNo);
  }
  table.cellStart_.push_back(table.cells_.size());
  if (table.header_.empty()) throw Error(sourceName + ": no header line (file is empty?)");
  if (table.lines_.empty()) throw Error(sourceName + ": header but no data rows");
  return table;
}

const char* CsvTable::cell(std::size_t row, std::size_t col, std::size_t& length) const {
  const std::size_t k = row * header_.size() + col;
  length = cellStart_[k + 1] - cellStart_[k];
  return cells_.data() + cellStart_[k];
}

std::string CsvTable::text(std::size_t row, std::size_t col) const {
  std::size_t length = 0;
  const char* f = cell(row, col, length);
  return std::string(f, length);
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
  std::size_t length = 0;
  const char* f = cell(row, col, length);
  const char* stop = f;
  // An underflow (e.g. 1e-320) is the nearest double, kept; an overflow is infinite.
  const double v = length ? parseNumber(f, f + length, &stop) : 0.0;
  if (length && stop == f + length && std::isfinite(v)) return v;
  // The message is built only for the field that fails.
  const std::string where =
      sourceName_ + ":" + std::to_string(lines_[row]) + ": column '" + printable(header_[col]) + "': ";
  if (!length || stop != f + length) throw Error(where + "'" + printable(text(row, col)) + "' is not a number");
  throw Error(where + "value '" + printable(text(row, col)) + "' is not finite");
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<double> out(rowCount());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = value(r, c);
  return out;
}

std::vector<std::string> CsvTable::textColumn(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<std::string> out(rowCount());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = text(r, c);
  return out;
}

}  // namespace emusim
