#include "emusim/tasks/SuitCostSummary.h"

#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"

#include <cmath>

namespace emusim {

ConsoleTable suitCostTable(const std::string& suitCostCsv, double shareOfTotal) {
  const CsvTable csv = CsvTable::readFile(suitCostCsv);
  const std::vector<std::string> columns{"work_unsuited_J", "work_suited_J", "suit_cost_J", "suit_work_J"};
  const std::size_t name = csv.columnIndex("coordinate"), suited = csv.columnIndex("work_suited_J");
  std::size_t total = csv.rowCount();
  for (std::size_t r = 0; r < csv.rowCount(); ++r)
    if (csv.text(r, name) == "total") total = r;
  if (total == csv.rowCount()) throw Error(suitCostCsv + ": no 'total' row");
  ConsoleTable t;
  t.textColumn("coordinate");
  for (const std::string& c : columns) t.numberColumn(c);
  auto add = [&](std::size_t r) {
    std::vector<ConsoleTable::Cell> cells{csv.text(r, name)};
    for (const std::string& c : columns) cells.emplace_back(csv.value(r, csv.columnIndex(c)));
    t.addRow(std::move(cells));
  };
  const double all = std::abs(csv.value(total, suited));
  for (std::size_t r = 0; r < csv.rowCount(); ++r)
    if (r != total && std::abs(csv.value(r, suited)) >= shareOfTotal * all && all > 0) add(r);
  add(total);
  return t;
}

}  // namespace emusim
