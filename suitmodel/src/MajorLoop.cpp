#include "emusim/suitmodel/MajorLoop.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Units.h"

#include <cmath>
#include <sstream>

namespace emusim {
namespace {

std::string where(const std::string& name, const std::vector<std::size_t>& lines, std::size_t row) {
  if (row < lines.size()) return name + ":" + std::to_string(lines[row]);
  return name + ": row " + std::to_string(row + 1);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

MajorLoop MajorLoop::fromCsvFile(const std::string& path) {
  const CsvTable table = CsvTable::readFile(path);
  std::vector<std::size_t> lines(table.rowCount());
  for (std::size_t r = 0; r < lines.size(); ++r) lines[r] = table.lineOfRow(r);
  MajorLoop loop = fromTable(path, table.column("angle_deg"), table.column("torque_increasing_Nm"),
                             table.column("torque_decreasing_Nm"), lines);
  loop.provenance_ = table.comments();
  return loop;
}

MajorLoop MajorLoop::fromTable(const std::string& name, const std::vector<double>& angle_deg,
                               const std::vector<double>& increasing_Nm,
                               const std::vector<double>& decreasing_Nm,
                               const std::vector<std::size_t>& lines) {
  const std::size_t n = angle_deg.size();
  if (increasing_Nm.size() != n || decreasing_Nm.size() != n)
    throw Error(name + ": angle and torque columns have different lengths");
  if (n < 3)
    throw Error(name + ": a major loop needs at least 3 angles (both ends and one inside), found " +
                std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(angle_deg[i]) || !std::isfinite(increasing_Nm[i]) ||
        !std::isfinite(decreasing_Nm[i]))
      throw Error(where(name, lines, i) + ": non-finite value");
    if (i > 0 && !(angle_deg[i] > angle_deg[i - 1]))
      throw Error(where(name, lines, i) + ": angle_deg must increase strictly, found " +
                  num(angle_deg[i]) + " after " + num(angle_deg[i - 1]));
    if (increasing_Nm[i] < decreasing_Nm[i])
      throw Error(where(name, lines, i) + ": increasing branch " + num(increasing_Nm[i]) +
                  " N m is below the decreasing branch " + num(decreasing_Nm[i]) +
                  " N m (the loop must be clockwise: increasing above decreasing)");
  }
  // Branches of a major loop meet at both ends (saturation); 1e-9 N m absorbs decimal noise.
  for (std::size_t i : {std::size_t{0}, n - 1}) {
    if (std::abs(increasing_Nm[i] - decreasing_Nm[i]) > 1e-9)
      throw Error(where(name, lines, i) + ": the branches must meet at the loop end " +
                  num(angle_deg[i]) + " deg, found increasing " + num(increasing_Nm[i]) +
                  " N m and decreasing " + num(decreasing_Nm[i]) + " N m");
  }
  MajorLoop loop;
  loop.name_ = name;
  loop.angle_rad_.resize(n);
  for (std::size_t i = 0; i < n; ++i) loop.angle_rad_[i] = angle_deg[i] * kRadPerDeg;
  loop.increasing_Nm_ = increasing_Nm;
  loop.decreasing_Nm_ = decreasing_Nm;
  loop.decreasing_Nm_.front() = increasing_Nm.front();  // exactly equal ends
  loop.decreasing_Nm_.back() = increasing_Nm.back();
  loop.increasing_ = MonotoneCubic(loop.angle_rad_, loop.increasing_Nm_);
  loop.decreasing_ = MonotoneCubic(loop.angle_rad_, loop.decreasing_Nm_);
  return loop;
}

}  // namespace emusim
