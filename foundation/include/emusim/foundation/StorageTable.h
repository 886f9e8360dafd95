#pragma once
// OpenSim storage files (.sto, .mot): a header of free lines and key=value lines up to
// "endheader", a tab-separated label line starting with "time", then one row of numbers per
// frame (models/SOURCES.md [S11]). Reads the legacy (version=1) and OpenSim-4 (version=3)
// headers; writes the legacy format the inverse-dynamics tool writes.
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

class StorageTable {
public:
  // Throws emusim::Error naming the file and line for: no endheader, a label line not starting
  // with "time", a row of the wrong length, a non-numeric or non-finite value, nRows/nColumns
  // that disagree with the data.
  static StorageTable readFile(const std::string& path);
  static StorageTable parse(const std::string& text, const std::string& sourceName);

  // Writes the whole table to `path` or nothing (writeFileAtomically, FileOutput.h), 17
  // significant digits (formatFullPrecision, NumberFormat.h); a non-finite value is an error.
  void writeFile(const std::string& path) const;

  std::string name;                       // first header line, e.g. "Inverse Dynamics"
  bool inDegrees = false;
  bool inDegreesGiven = false;            // header had an inDegrees line
  std::vector<std::string> description;   // other free header lines (written back verbatim)
  std::vector<std::string> labels;        // "time" first
  std::vector<std::vector<double>> rows;  // one per frame, labels.size() values
  std::string sourceName;

  std::size_t columnIndex(const std::string& label) const;  // throws if absent
  bool hasColumn(const std::string& label) const;
  std::size_t lineOfRow(std::size_t row) const { return firstDataLine_ + row; }

private:
  std::size_t firstDataLine_ = 0;
};

}  // namespace emusim
