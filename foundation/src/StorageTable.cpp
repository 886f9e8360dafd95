#include "emusim/foundation/StorageTable.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/TextFile.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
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

// The text being parsed, line by line, without copying it: a line is the range
// [lineBegin, lineEnd) of the text, without its '\n'. A failed read at the end leaves the range
// on the line last read, as std::getline leaves its string.
struct LineReader {
  const char* p;           // start of the next line
  const char* end;         // end of the text
  const char* lineBegin = nullptr;
  const char* lineEnd = nullptr;
  std::size_t lineNo = 0;  // number of the line last read, from 1
  bool next() {
    if (p == end) return false;
    lineBegin = p;
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    lineEnd = nl ? static_cast<const char*>(nl) : end;
    p = nl ? lineEnd + 1 : end;
    ++lineNo;
    return true;
  }
  std::string line() const { return std::string(lineBegin, lineEnd); }
};

bool isBlank(const char* b, const char* e) {
  for (; b != e; ++b)
    if (*b != ' ' && *b != '\t' && *b != '\r' && *b != '\n') return false;
  return true;
}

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
    const std::string line = r.line();
    const std::string s = trim(line);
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
    t.description.push_back(line);
  }
  if (!endheader)
    throw Error(sourceName + ": no 'endheader' line; not an OpenSim storage (.sto/.mot) file");
  return counts;
}

// The label line after the header (blank lines skipped); it must start with "time".
std::vector<std::string> readLabels(LineReader& r, const std::string& sourceName) {
  std::string line = r.lineBegin ? r.line() : std::string();  // kept if no line follows
  while (r.next()) {
    line = r.line();
    if (!trim(line).empty()) break;
    line.clear();
  }
  std::vector<std::string> labels = splitLabels(line);
  if (labels.empty() || labels.front() != "time")
    throw Error(sourceName + ":" + std::to_string(r.lineNo) +
                ": expected the column labels starting with 'time', got '" + printable(trim(line)) + "'");
  return labels;
}

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

[[noreturn]] void throwNotANumber(const char* p, const char* e, std::size_t column, std::size_t lineNo,
                                  const std::vector<std::string>& labels, const std::string& sourceName) {
  std::string token;
  for (const char* c = p; c != e && *c && *c != ' ' && *c != '\t' && *c != '\r' && token.size() < 20; ++c)
    token += *c;
  throw Error(sourceName + ":" + std::to_string(lineNo) + ": column " + std::to_string(column + 1) + " ('" +
              (column < labels.size() ? labels[column] : std::string("?")) + "') is not a finite number: '" +
              printable(token) + "'");
}

// The numbers of the data line [p, e) (separated by blanks, tabs or commas; a NUL ends the
// line, as it ended the C string the reader used to scan); each must be finite.
std::vector<double> parseRow(const char* p, const char* e, std::size_t lineNo, const std::vector<std::string>& labels,
                             const std::string& sourceName) {
  std::vector<double> row;
  row.reserve(labels.size());
  while (true) {
    while (p != e && isSeparator(*p)) ++p;
    if (p == e || *p == '\0') break;
    const char* stop = nullptr;
    const double v = parseNumber(p, e, &stop);
    if (stop == p || !std::isfinite(v)) throwNotANumber(p, e, row.size(), lineNo, labels, sourceName);
    row.push_back(v);
    p = stop;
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
  return parse(readTextFile(path, "storage file"), path);
}

StorageTable StorageTable::parse(const std::string& text, const std::string& sourceName) {
  StorageTable t;
  t.sourceName = sourceName;
  // A UTF-8 byte-order mark is not part of the first header line.
  const std::size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  LineReader r{text.data() + bom, text.data() + text.size()};
  const HeaderCounts counts = readHeader(r, t, sourceName);
  t.labels = readLabels(r, sourceName);
  t.firstDataLine_ = r.lineNo + 1;
  while (r.next()) {
    if (isBlank(r.lineBegin, r.lineEnd)) continue;
    std::vector<double> row = parseRow(r.lineBegin, r.lineEnd, r.lineNo, t.labels, sourceName);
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

namespace {

// Every row as long as the labels, every value finite, every label and description line one that
// reads back as written; the messages are built only for the value that fails.
void checkWritable(const StorageTable& t, const std::string& path) {
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    if (r.size() != t.labels.size())
      throw Error("storage table for " + path + ": a row has " + std::to_string(r.size()) +
                  " values for " + std::to_string(t.labels.size()) + " labels");
    for (std::size_t i = 0; i < r.size(); ++i)
      if (!std::isfinite(r[i]))
        checkResultFinite(r[i], path + ": column '" + printable(t.labels[i]) + "', data row " + std::to_string(k + 1));
  }
  for (const std::string& l : t.labels)
    if (l.empty() || l.find_first_of(" \t\r\n") != std::string::npos)
      throw Error(path + ": column label '" + printable(l) + "' is empty or has a blank; it could not be read back");
  for (const std::string& d : t.description) {
    const auto eq = d.find('=');
    if ((eq != std::string::npos && headerKey(trim(d.substr(0, eq))) != HeaderKey::None) || trim(d) == "endheader")
      throw Error(path + ": the description line '" + printable(d) +
                  "' would be read back as a header key; the writer sets those itself");
  }
}

// The numbers, formatted straight into the text: one buffer for the whole file.
void appendRows(const std::vector<std::vector<double>>& rows, std::string& out) {
  char cell[kFullPrecisionMaxChars + 1];
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      char* p = cell;
      if (i) *p++ = '\t';
      out.append(cell, formatFullPrecision(r[i], p));
    }
    out += '\n';
  }
}

}  // namespace

void StorageTable::writeFile(const std::string& path) const {
  checkWritable(*this, path);
  std::string out = (name.empty() ? std::string("emusim") : headerText(name)) + "\nversion=1\nnRows=" +
                    std::to_string(rows.size()) + "\nnColumns=" + std::to_string(labels.size()) +
                    "\ninDegrees=" + (inDegrees ? "yes" : "no") + "\n";
  for (const auto& d : description) out += headerText(d) + "\n";
  out += "endheader\n";
  for (std::size_t i = 0; i < labels.size(); ++i) out += (i ? "\t" : "") + labels[i];
  out += "\n";
  // About 24 characters per number and its tab: reserved once, not grown row by row.
  out.reserve(out.size() + rows.size() * (labels.size() * 25 + 1));
  appendRows(rows, out);
  writeFileAtomically(path, out);
}

}  // namespace emusim
