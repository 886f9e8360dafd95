#pragma once
// A torque-angle time series of one suit joint measured on a dynamometer: CSV
// `time_s,angle_deg,torque_Nm` (other columns ignored; leading '#' lines are its provenance
// note), any number of flexion-extension cycles, noisy. Torque has the suit-model sign:
// positive when the suit pushes the joint toward smaller angles.
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

struct DynamometerRecording {
  std::string source;                 // file name (or a stand-in), used in messages
  std::vector<std::string> provenance;
  std::vector<double> time_s, angle_rad, torque_Nm;
  std::vector<std::size_t> line;      // 1-based source line of each sample (empty if in memory)

  // Fewest samples accepted: a loop needs an ascent and a descent, each over several grid nodes.
  static constexpr std::size_t kMinSamples = 20;

  // Reads and validates; errors name the file and line (missing column, not a finite number,
  // time not increasing, too few samples).
  static DynamometerRecording readFile(const std::string& path);
  // Same validation for in-memory samples (angles in degrees, as in the file).
  static DynamometerRecording fromSamples(const std::string& source, const std::vector<double>& time_s,
                                          const std::vector<double>& angle_deg,
                                          const std::vector<double>& torque_Nm,
                                          const std::vector<std::size_t>& line = {});

  std::size_t size() const { return time_s.size(); }
  // "file:line" of sample i (or "file: sample i+1").
  std::string where(std::size_t i) const;
};

}  // namespace emusim
