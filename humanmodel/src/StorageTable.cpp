#include "emusim/humanmodel/StorageTable.h"

#include "emusim/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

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
  std::istringstream in(text);
  std::string line;
  std::size_t lineNo = 0;
  bool endheader = false;
  long nRows = -1, nColumns = -1;
  bool first = true;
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
      auto asLong = [&](long& out) {
        char* end = nullptr;
        out = std::strtol(value.c_str(), &end, 10);
        if (end == value.c_str() || *end != '\0')
          throw Error(sourceName + ":" + std::to_string(lineNo) + ": '" + key +
                      "' must be an integer, got '" + value + "'");
      };
      if (key == "nRows" || key == "nr" || key == "datarows") { asLong(nRows); continue; }
      if (key == "nColumns" || key == "nc" || key == "datacolumns") { asLong(nColumns); continue; }
      if (key == "inDegrees") {
        if (value == "yes" || value == "y" || value == "Yes" || value == "YES") t.inDegrees = true;
        else if (value == "no" || value == "n" || value == "No" || value == "NO") t.inDegrees = false;
        else
          throw Error(sourceName + ":" + std::to_string(lineNo) +
                      ": inDegrees must be yes or no, got '" + value + "'");
        t.inDegreesGiven = true;
        continue;
      }
      if (key == "version" || key == "DataType" || key == "OpenSimVersion") continue;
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
                ": expected the column labels starting with 'time', got '" + trim(line) + "'");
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
                    "') is not a finite number: '" + token + "'");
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
  for (const auto& r : rows)
    if (r.size() != labels.size())
      throw Error("storage table for " + path + ": a row has " + std::to_string(r.size()) +
                  " values for " + std::to_string(labels.size()) + " labels");
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open a temporary file for writing (" + tmp + ")");
    out << (name.empty() ? std::string("emusim") : name) << "\n"
        << "version=1\n"
        << "nRows=" << rows.size() << "\n"
        << "nColumns=" << labels.size() << "\n"
        << "inDegrees=" << (inDegrees ? "yes" : "no") << "\n";
    for (const auto& d : description) out << d << "\n";
    out << "endheader\n";
    for (std::size_t i = 0; i < labels.size(); ++i) out << (i ? "\t" : "") << labels[i];
    out << "\n";
    char buf[40];
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g", r[i]);
        out << (i ? "\t" : "") << buf;
      }
      out << "\n";
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw Error(path + ": write failed (disk full or I/O error)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot move the finished file into place");
  }
}

}  // namespace emusim
