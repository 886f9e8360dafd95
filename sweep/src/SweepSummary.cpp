#include "emusim/sweep/SweepSummary.h"

#include "emusim/foundation/CsvTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace emusim {

ConsoleTable sweepSummaryTable(const std::string& sweepCsv) {
  const CsvTable t = CsvTable::readFile(sweepCsv);
  const std::size_t run = t.columnIndex("run_id"), cond = t.columnIndex("condition"), status = t.columnIndex("status"),
                    work = t.columnIndex("work_J"), hi = t.columnIndex("max_torque_Nm"), lo = t.columnIndex("min_torque_Nm");
  struct Condition {
    std::vector<std::string> runs;          // in file order, once each
    std::map<std::string, double> okWork;   // ok run -> its summed work_J (in file order)
    double peak = 0;
  };
  std::vector<std::string> order;
  std::map<std::string, Condition> byName;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    const std::string c = t.text(r, cond), id = t.text(r, run);
    if (!byName.count(c)) order.push_back(c);
    Condition& x = byName[c];
    if (std::find(x.runs.begin(), x.runs.end(), id) == x.runs.end()) x.runs.push_back(id);
    if (t.text(r, status) != "ok") continue;
    x.okWork[id] += t.value(r, work);
    x.peak = std::max({x.peak, std::abs(t.value(r, hi)), std::abs(t.value(r, lo))});
  }
  ConsoleTable table;
  table.textColumn("condition").textColumn("runs").textColumn("ok");
  table.numberColumn("min_work_J").numberColumn("max_work_J").numberColumn("max_peak_abs_torque_Nm");
  for (const std::string& c : order) {
    const Condition& x = byName[c];
    if (x.okWork.empty()) {
      table.addRow({c, std::to_string(x.runs.size()), "0", "n/a", "n/a", "n/a"});
      continue;
    }
    double lowest = x.okWork.begin()->second, highest = lowest;
    for (const auto& [id, w] : x.okWork) {
      lowest = std::min(lowest, w);
      highest = std::max(highest, w);
    }
    table.addRow({c, std::to_string(x.runs.size()), std::to_string(x.okWork.size()), lowest, highest, x.peak});
  }
  return table;
}

}  // namespace emusim
