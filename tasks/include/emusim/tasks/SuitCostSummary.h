#pragma once
// The console summary inverse_dynamics --suit prints when it ends: its *_suit_cost.csv (read back,
// so the table shows what the file holds) as a short table, rounded by ConsoleTable's rule:
// the coordinates whose suited work is at least `shareOfTotal` of the total suited work (the
// joints that matter for this motion), then the total row; columns work_unsuited_J,
// work_suited_J, suit_cost_J and suit_work_J. Throws emusim::Error naming the file.
#include "emusim/foundation/ConsoleTable.h"

#include <string>

namespace emusim {

ConsoleTable suitCostTable(const std::string& suitCostCsv, double shareOfTotal = 0.01);

}  // namespace emusim
