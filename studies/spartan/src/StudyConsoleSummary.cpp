#include "emusim/spartan/StudyConsoleSummary.h"

#include "emusim/foundation/CsvTable.h"

#include <cmath>
#include <vector>

namespace emusim {

ConsoleTable studyConsoleSummary(const std::string& summaryCsv) {
  const CsvTable t = CsvTable::readFile(summaryCsv);
  const std::size_t start = t.columnIndex("start"), lower = t.columnIndex("lower_body"), suit = t.columnIndex("suit"),
                    joint = t.columnIndex("joint"), work = t.columnIndex("work_J"), active = t.columnIndex("active_work_J"),
                    suitWork = t.columnIndex("suit_work_J"), hi = t.columnIndex("max_torque_Nm"), lo = t.columnIndex("min_torque_Nm");
  struct Row {
    std::string start, lower, suit, peakJoint = "n/a";
    double work = 0, active = 0, suitWork = 0, peak = 0;
  };
  std::vector<Row> rows;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    if (rows.empty() || rows.back().start != t.text(r, start) || rows.back().lower != t.text(r, lower) ||
        rows.back().suit != t.text(r, suit))
      rows.push_back({t.text(r, start), t.text(r, lower), t.text(r, suit)});
    Row& x = rows.back();
    x.work += t.value(r, work);  // in file order: the sum of the column as a reader adds it
    x.active += t.value(r, active);
    x.suitWork += t.value(r, suitWork);
    for (double v : {t.value(r, hi), t.value(r, lo)})
      if (std::abs(v) > x.peak) {
        x.peak = std::abs(v);
        x.peakJoint = t.text(r, joint);
      }
  }
  ConsoleTable table;
  table.textColumn("start").textColumn("lower_body").textColumn("suit");
  table.numberColumn("work_J").numberColumn("active_work_J").numberColumn("suit_work_J").numberColumn("premium_J");
  table.numberColumn("peak_abs_torque_Nm").textColumn("peak_joint");
  for (const Row& x : rows) {
    ConsoleTable::Cell premium("n/a");
    if (x.suit == "suited")
      for (const Row& u : rows)
        if (u.start == x.start && u.lower == x.lower && u.suit == "unsuited") premium = ConsoleTable::Cell(x.work - u.work);
    table.addRow({x.start, x.lower, x.suit, x.work, x.active, x.suitWork, premium, x.peak, x.peakJoint});
  }
  return table;
}

}  // namespace emusim
