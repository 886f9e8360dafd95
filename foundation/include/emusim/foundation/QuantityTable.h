#pragma once
// A console table of chosen rows of a quantity,value,unit report CSV (identify_suit_joint's
// report.csv), read back from the file so the table shows what it holds: quantity, value (3
// significant digits, a count exactly: ConsoleTable::quantityColumn), unit. Throws
// emusim::Error naming the file and a quantity it lacks.
#include "emusim/foundation/ConsoleTable.h"

#include <string>
#include <vector>

namespace emusim {

ConsoleTable quantityTable(const std::string& reportCsv, const std::vector<std::string>& quantities);

}  // namespace emusim
