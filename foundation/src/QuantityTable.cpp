#include "emusim/foundation/QuantityTable.h"

#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"

namespace emusim {

ConsoleTable quantityTable(const std::string& reportCsv, const std::vector<std::string>& quantities) {
  const CsvTable t = CsvTable::readFile(reportCsv);
  const std::size_t q = t.columnIndex("quantity"), v = t.columnIndex("value"), u = t.columnIndex("unit");
  ConsoleTable table;
  table.textColumn("quantity").quantityColumn("value").textColumn("unit");
  for (const std::string& name : quantities) {
    std::size_t r = 0;
    while (r < t.rowCount() && t.text(r, q) != name) ++r;
    if (r == t.rowCount()) throw Error(reportCsv + ": no quantity '" + name + "'");
    table.addRow({name, t.value(r, v), t.text(r, u)});
  }
  return table;
}

}  // namespace emusim
