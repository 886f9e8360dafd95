#pragma once
// The console summary spartan_payload prints when it ends: the study's summary.csv read back
// (the table shows what the file holds), one row per start and condition in the file's order:
//   start, lower_body, suit; work_J, active_work_J and suit_work_J (the columns of summary.csv
//   summed over its joints); peak_abs_torque_Nm and peak_joint (the largest |max_torque_Nm| or
//   |min_torque_Nm| of its joints); premium_J (a suited row's work_J minus that of the unsuited
//   row of the same start and lower body; n/a on an unsuited row).
// Rounded by ConsoleTable's rule. Throws emusim::Error naming the file.
#include "emusim/foundation/ConsoleTable.h"

#include <string>

namespace emusim {

ConsoleTable studyConsoleSummary(const std::string& summaryCsv);

}  // namespace emusim
