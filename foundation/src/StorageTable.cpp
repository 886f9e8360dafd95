#include "emusim/foundation/StorageTable.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace emusim {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitLabels(const std::string& line) {
  std::vector<std::string> out;
  if (line.find('\t') != std::string::npos) {
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '\t')) {
      field = trim(field);
      if (!field.empty()) out.push_back(field);
    }
  } else {
    std::istringstream ss(line);
    std::string field;
    while (ss >> field) out.push_back(field);
  }
  return out;
}

// A header key as compared: lower case, without '_', '-' and blanks, so that "inDegrees",
// "indegrees" and "in_degrees" are one key (OpenSim's own reader is not consistent either).
std::string normalizedKey(const std::string& key) {
  std::string out;
  for (unsigned char c : key)
    if (c != '_' && c != '-' && c != ' ' && c != '\t') out += static_cast<char>(std::tolower(c));
  return out;
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The keys the reader interprets, normalized; each may appear once.
enum class HeaderKey { None, Rows, Columns, InDegrees, Version, DataType, OpenSimVersion };

HeaderKey headerKey(const std::string& key) {
  const std::string k = normalizedKey(key);
  if (k == "nrows" || k == "nr" || k == "datarows") return HeaderKey::Rows;
  if (k == "ncolumns" || k == "nc" || k == "datacolumns") return HeaderKey::Columns;
  if (k == "indegrees") return HeaderKey::InDegrees;
  if (k == "version") return HeaderKey::Version;
  if (k == "datatype") return HeaderKey::DataType;
  if (k == "opensimversion") return HeaderKey::OpenSimVersion;
  return HeaderKey::None;
}

// A header line as written: line breaks inside a text (a path with a newline) would end the
// line and corrupt the header, so they are written as the two characters \n (and \r).
std::string headerText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out;
}

// The text being parsed, line by line. A failed read at the end leaves `line` as it was, as
// std::getline does.
struct LineReader {
  std::istringstream in;
  std::string line;        // the line last read
  std::size_t lineNo = 0;  // its number, from 1
  bool next() {
    if (!std::getline(in, line)) return false;
    ++lineNo;
    return true;
  }
};

struct HeaderCounts {
  long nRows = -1, nColumns = -1;  // -1: not given
};

// A header count (nRows, nColumns): a non-negative integer.
long headerCount(const std::string& key, const std::string& value, const std::string& at) {
  char* end = nullptr;
  errno = 0;
  const long out = std::strtol(value.c_str(), &end, 10);
  if (end == value.c_str() || *end != '\0' || errno == ERANGE || out < 0)
    throw Error(at + "'" + printable(key) + "' must be a non-negative integer, got '" + printable(value) + "'");
  return out;
}

// One key=value header line (`s` trimmed, '=' at `eq`). Returns false if the key is not one the
// reader interprets: such a line is free description text.
bool readHeaderKey(const std::string& s, std::size_t eq, std::size_t lineNo, const std::string& sourceName,
                   std::vector<std::pair<HeaderKey, std::size_t>>& seen, HeaderCounts& counts, StorageTable& t) {
  const std::string key = trim(s.substr(0, eq)), value = trim(s.substr(eq + 1));
  const std::string at = sourceName + ":" + std::to_string(lineNo) + ": ";
  const HeaderKey known = headerKey(key);
  if (known == HeaderKey::None) return false;
  // Keys are matched whatever their case ("indegrees=yes" is inDegrees), and a repeated
  // one is an error instead of the last (or first) silently winning.
  for (const auto& [k, l] : seen)
    if (k == known)
      throw Error(at + "header key '" + printable(key) + "' repeats the key given on line " + std::to_string(l));
  seen.emplace_back(known, lineNo);
  if (known == HeaderKey::Rows) counts.nRows = headerCount(key, value, at);
  else if (known == HeaderKey::Columns) counts.nColumns = headerCount(key, value, at);
  else if (known == HeaderKey::InDegrees) {
    const std::string v = lowerCase(value);
    if (v == "yes" || v == "y" || v == "true") t.inDegrees = true;
    else if (v == "no" || v == "n" || v == "false") t.inDegrees = false;
    else throw Error(at + "inDegrees must be yes or no, got '" + printable(value) + "'");
    t.inDegreesGiven = true;
  }
  return true;  // version, DataType, OpenSimVersion are accepted and not used
}

// The header up to "endheader": the table's name, inDegrees and description lines, and the
// counts it states.
HeaderCounts readHeader(LineReader& r, StorageTable& t, const std::string& sourceName) {
  bool endheader = false;
  bool first = true;
  HeaderCounts counts;
  std::vector<std::pair<HeaderKey, std::size_t>> seen;  // key, line
  while (r.next()) {
    const std::string s = trim(r.line);
    if (s == "endheader") {
      endheader = true;
      break;
    }
    const auto eq = s.find('=');
    if (first && eq == std::string::npos) {
      t.name = s;
      first = false;
      continue;
    }
    first = false;
    if (eq != std::string::npos && readHeaderKey(s, eq, r.lineNo, sourceName, seen, counts, t)) continue;
    // Any other line, key=value or not, is free description text (OpenSim's and emusim's
    // writers add such lines), kept verbatim.
    t.description.push_back(r.line);
  }
  if (!endheader)
    throw Error(sourceName + ": no 'endheader' line; not an OpenSim storage (.sto/.mot) file");
  return counts;
}

// The label line after the header (blank lines skipped); it must start with "time".
std::vector<std::string> readLabels(LineReader& r, const std::string& sourceName) {
  while (r.next()) {
    if (!trim(r.line).empty()) break;
    r.line.clear();
  }
  std::vector<std::string> labels = splitLabels(r.line);
  if (labels.empty() || labels.front() != "time")
    throw Error(sourceName + ":" + std::to_string(r.lineNo) +
                ": expected the column labels starting with 'time', got '" + printable(trim(r.line)) + "'");
  return labels;
}

// The numbers of one data line (separated by blanks, tabs or commas); each must be finite.
std::vector<double> parseRow(const std::string& line, std::size_t lineNo, const std::vector<std::string>& labels,
                             const std::string& sourceName) {
  std::vector<double> row;
  const char* p = line.c_str();
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v)) {
      std::string token;
      for (const char* c = p; *c && *c != ' ' && *c != '\t' && *c != '\r' && token.size() < 20;
           ++c)
        token += *c;
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": column " +
                  std::to_string(row.size() + 1) + " ('" +
                  (row.size() < labels.size() ? labels[row.size()] : std::string("?")) +
                  "') is not a finite number: '" + printable(token) + "'");
    }
    row.push_back(v);
    p = end;
  }
  return row;
}

// nRows and nColumns, where the header gives them, must match the data.
void checkHeaderCounts(const HeaderCounts& counts, const StorageTable& t, const std::string& sourceName) {
  if (counts.nColumns >= 0 && static_cast<std::size_t>(counts.nColumns) != t.labels.size())
    throw Error(sourceName + ": header says nColumns=" + std::to_string(counts.nColumns) + " but there are " +
                std::to_string(t.labels.size()) + " column labels");
  if (counts.nRows >= 0 && static_cast<std::size_t>(counts.nRows) != t.rows.size())
    throw Error(sourceName + ": header says nRows=" + std::to_string(counts.nRows) + " but there are " +
                std::to_string(t.rows.size()) + " data rows");
}

}  // namespace

StorageTable StorageTable::readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the storage file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

StorageTable StorageTable::parse(const std::string& text, const std::string& sourceName) {
  StorageTable t;
  t.sourceName = sourceName;
  // A UTF-8 byte-order mark is not part of the first header line.
  LineReader r{std::istringstream(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text), {}, 0};
  const HeaderCounts counts = readHeader(r, t, sourceName);
  t.labels = readLabels(r, sourceName);
  t.firstDataLine_ = r.lineNo + 1;
  while (r.next()) {
    if (trim(r.line).empty()) continue;
    std::vector<double> row = parseRow(r.line, r.lineNo, t.labels, sourceName);
    if (row.size() != t.labels.size())
      throw Error(sourceName + ":" + std::to_string(r.lineNo) + ": " + std::to_string(row.size()) +
                  " values, but there are " + std::to_string(t.labels.size()) + " column labels");
    if (t.rows.empty()) t.firstDataLine_ = r.lineNo;
    t.rows.push_back(std::move(row));
  }
  checkHeaderCounts(counts, t, sourceName);
  return t;
}

bool StorageTable::hasColumn(const std::string& label) const {
  for (const auto& l : labels)
    if (l == label) return true;
  return false;
}

std::size_t StorageTable::columnIndex(const std::string& label) const {
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return i;
  throw Error(sourceName + ": no column '" + label + "'");
}

void StorageTable::writeFile(const std::string& path) const {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    if (r.size() != labels.size())
      throw Error("storage table for " + path + ": a row has " + std::to_string(r.size()) +
                  " values for " + std::to_string(labels.size()) + " labels");
    for (std::size_t i = 0; i < r.size(); ++i)
      checkResultFinite(r[i], path + ": column '" + printable(labels[i]) + "', data row " + std::to_string(k + 1));
  }
  for (const std::string& l : labels)
    if (l.empty() || l.find_first_of(" \t\r\n") != std::string::npos)
      throw Error(path + ": column label '" + printable(l) + "' is empty or has a blank; it could not be read back");
  for (const std::string& d : description) {
    const auto eq = d.find('=');
    if ((eq != std::string::npos && headerKey(trim(d.substr(0, eq))) != HeaderKey::None) || trim(d) == "endheader")
      throw Error(path + ": the description line '" + printable(d) +
                  "' would be read back as a header key; the writer sets those itself");
  }
  std::ostringstream out;
  out << (name.empty() ? std::string("emusim") : headerText(name)) << "\n"
      << "version=1\n"
      << "nRows=" << rows.size() << "\n"
      << "nColumns=" << labels.size() << "\n"
      << "inDegrees=" << (inDegrees ? "yes" : "no") << "\n";
  for (const auto& d : description) out << headerText(d) << "\n";
  out << "endheader\n";
  for (std::size_t i = 0; i < labels.size(); ++i) out << (i ? "\t" : "") << labels[i];
  out << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "\t" : "") << formatFullPrecision(r[i]);
    out << "\n";
  }
  writeFileAtomically(path, out.str());
}

}  // namespace emusim
