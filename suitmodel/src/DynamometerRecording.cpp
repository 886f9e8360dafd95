#include "emusim/suitmodel/DynamometerRecording.h"

#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"

#include <cmath>
#include <sstream>

namespace emusim {

std::string DynamometerRecording::where(std::size_t i) const {
  if (i < line.size()) return source + ":" + std::to_string(line[i]);
  return source + ": sample " + std::to_string(i + 1);
}

DynamometerRecording DynamometerRecording::readFile(const std::string& path) {
  const CsvTable table = CsvTable::readFile(path);
  std::vector<std::size_t> lines(table.rowCount());
  for (std::size_t r = 0; r < lines.size(); ++r) lines[r] = table.lineOfRow(r);
  // column() names the file, the line and the field that is not a finite number.
  DynamometerRecording rec = fromSamples(path, table.column("time_s"), table.column("angle_deg"),
                                         table.column("torque_Nm"), lines);
  rec.provenance = table.comments();
  return rec;
}

DynamometerRecording DynamometerRecording::fromSamples(const std::string& source, const std::vector<double>& time_s,
                                                       const std::vector<double>& angle_deg,
                                                       const std::vector<double>& torque_Nm,
                                                       const std::vector<std::size_t>& line) {
  DynamometerRecording rec;
  rec.source = source;
  rec.line = line;
  const std::size_t n = time_s.size();
  if (angle_deg.size() != n || torque_Nm.size() != n)
    throw Error(source + ": time, angle and torque columns have different lengths");
  if (n < kMinSamples)
    throw Error(source + ": too few samples: " + std::to_string(n) + ", at least " + std::to_string(kMinSamples) +
                " are needed for an ascent and a descent");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(angle_deg[i]) || !std::isfinite(torque_Nm[i]))
      throw Error(rec.where(i) + ": non-finite value");
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      std::ostringstream m;
      m.precision(10);
      m << rec.where(i) << ": time_s " << time_s[i] << " does not follow " << time_s[i - 1]
        << " (time must increase strictly)";
      throw Error(m.str());
    }
  }
  rec.time_s = time_s;
  rec.torque_Nm = torque_Nm;
  rec.angle_rad.resize(n);
  for (std::size_t i = 0; i < n; ++i) rec.angle_rad[i] = angle_deg[i] * kRadPerDeg;
  return rec;
}

}  // namespace emusim
