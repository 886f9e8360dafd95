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
  std::istringstream in(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text);
  std::string line;
  std::size_t lineNo = 0;
  bool endheader = false;
  long nRows = -1, nColumns = -1;
  bool first = true;
  std::vector<std::pair<HeaderKey, std::size_t>> seen;  // key, line
  while (std::getline(in, line)) {
    ++lineNo;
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
    if (eq != std::string::npos) {
      const std::string key = trim(s.substr(0, eq)), value = trim(s.substr(eq + 1));
      const std::string at = sourceName + ":" + std::to_string(lineNo) + ": ";
      const HeaderKey known = headerKey(key);
      if (known != HeaderKey::None) {
        // Keys are matched whatever their case ("indegrees=yes" is inDegrees), and a repeated
        // one is an error instead of the last (or first) silently winning.
        for (const auto& [k, l] : seen)
          if (k == known)
            throw Error(at + "header key '" + printable(key) + "' repeats the key given on line " + std::to_string(l));
        seen.emplace_back(known, lineNo);
      }
      auto asLong = [&](long& out) {
        char* end = nullptr;
        errno = 0;
        out = std::strtol(value.c_str(), &end, 10);
        if (end == value.c_str() || *end != '\0' || errno == ERANGE || out < 0)
          throw Error(at + "'" + printable(key) + "' must be a non-negative integer, got '" + printable(value) + "'");
      };
      if (known == HeaderKey::Rows) { asLong(nRows); continue; }
      if (known == HeaderKey::Columns) { asLong(nColumns); continue; }
      if (known == HeaderKey::InDegrees) {
        const std::string v = lowerCase(value);
        if (v == "yes" || v == "y" || v == "true") t.inDegrees = true;
        else if (v == "no" || v == "n" || v == "false") t.inDegrees = false;
        else throw Error(at + "inDegrees must be yes or no, got '" + printable(value) + "'");
        t.inDegreesGiven = true;
        continue;
      }
      if (known != HeaderKey::None) continue;  // version, DataType, OpenSimVersion
      // Any other key=value line is free description text (OpenSim's and emusim's writers
      // add such lines), kept verbatim.
    }
    t.description.push_back(line);
  }
  if (!endheader)
    throw Error(sourceName + ": no 'endheader' line; not an OpenSim storage (.sto/.mot) file");
  // Label line (skip blank lines).
  while (std::getline(in, line)) {
    ++lineNo;
    if (!trim(line).empty()) break;
    line.clear();
  }
  t.labels = splitLabels(line);
  if (t.labels.empty() || t.labels.front() != "time")
    throw Error(sourceName + ":" + std::to_string(lineNo) +
                ": expected the column labels starting with 'time', got '" + printable(trim(line)) + "'");
  t.firstDataLine_ = lineNo + 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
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
                    (row.size() < t.labels.size() ? t.labels[row.size()] : std::string("?")) +
                    "') is not a finite number: '" + printable(token) + "'");
      }
      row.push_back(v);
      p = end;
    }
    if (row.size() != t.labels.size())
      throw Error(sourceName + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size()) +
                  " values, but there are " + std::to_string(t.labels.size()) + " column labels");
    if (t.rows.empty()) t.firstDataLine_ = lineNo;
    t.rows.push_back(std::move(row));
  }
  if (nColumns >= 0 && static_cast<std::size_t>(nColumns) != t.labels.size())
    throw Error(sourceName + ": header says nColumns=" + std::to_string(nColumns) + " but there are " +
                std::to_string(t.labels.size()) + " column labels");
  if (nRows >= 0 && static_cast<std::size_t>(nRows) != t.rows.size())
    throw Error(sourceName + ": header says nRows=" + std::to_string(nRows) + " but there are " +
                std::to_string(t.rows.size()) + " data rows");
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
