#pragma once
// Number formatting of emusim's result files: every number a writer puts into a CSV, .sto or
// .mot file goes through here, so all of them round-trip exactly and none is non-finite.
#include <cstddef>
#include <string>

namespace emusim {

// Formats a double with 17 significant digits (round-trips exactly).
std::string formatFullPrecision(double value);

// The one output check of the writers: formats a result value like formatFullPrecision, but a
// non-finite value (inf, nan) is an emusim::Error naming the column and the 1-based data row,
// so no tool writes a non-finite number where a result belongs without saying so.
std::string formatResult(double value, const char* column, std::size_t row);

// Throws emusim::Error if `value` is not finite, naming `what` (e.g. "torque at coordinate 'x',
// time 0.5 s"); used by writers that check a whole table before formatting it.
void checkResultFinite(double value, const std::string& what);

}  // namespace emusim
