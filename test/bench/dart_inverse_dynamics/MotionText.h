#pragma once
// The kinematics file of the DART comparator: CSV (radians; '#' comment lines before the header)
// or OpenSim .mot/.sto (inDegrees honoured; a .mot without the line is in degrees, as emusim's
// reader takes it). Deliberately plain code (whole file in one buffer, strtod per field): it is
// the yardstick that emusim's inverse_dynamics is timed against, not a second emusim reader.
#include <string>
#include <vector>

namespace emusim_bench {

struct MotionText {
  std::vector<std::string> labels;  // "time" first
  std::vector<double> values;       // row-major, labels.size() per frame
  bool inDegrees = false;
  std::size_t frames() const { return labels.empty() ? 0 : values.size() / labels.size(); }
  std::size_t column(const std::string& label) const;  // throws std::runtime_error if absent

  static MotionText readFile(const std::string& path);
};

// Writes a legacy OpenSim storage file (the shape emusim's inverse_dynamics writes): header,
// labels, one row per frame, 17 significant digits.
void writeStorage(const std::string& path, const std::string& name, const std::vector<std::string>& labels,
                  const std::vector<double>& values);

}  // namespace emusim_bench
