#pragma once
// The console summary emusim_sweep prints after collecting: DIR/sweep.csv read back (the table
// shows what the file holds), one row per condition in the order the file lists them:
//   runs (runs of the condition), ok (those whose status is ok), min_work_J and max_work_J (a
//   run's work_J summed over its coordinates: its whole-body joint work, int |tau qdot| dt; over
//   the ok runs), max_peak_abs_torque_Nm (the largest |max_torque_Nm| or |min_torque_Nm| of any
//   ok run and coordinate); n/a where no run is ok.
// Rounded by ConsoleTable's rule. Throws emusim::Error naming the file.
#include "emusim/foundation/ConsoleTable.h"

#include <string>

namespace emusim {

ConsoleTable sweepSummaryTable(const std::string& sweepCsv);

}  // namespace emusim
