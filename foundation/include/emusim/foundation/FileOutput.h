#pragma once
// Writes a whole file or nothing: the text goes to `<path>.partial`, which is renamed
// onto `path` only once complete, so a failed run never leaves a half-written result.
#include <cstddef>
#include <string>

namespace emusim {

// Throws emusim::Error naming the path if the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

// Formats a double with 17 significant digits (round-trips exactly).
std::string formatFullPrecision(double value);

// The one output check of the tools: formats a result value like formatFullPrecision, but a
// non-finite value (inf, nan) is an emusim::Error naming the column and the 1-based data row,
// so no tool writes a non-finite number where a result belongs without saying so.
std::string formatResult(double value, const char* column, std::size_t row);

// Throws emusim::Error if `value` is not finite, naming `what` (e.g. "torque at coordinate 'x',
// time 0.5 s"); used by writers that format their numbers themselves.
void checkResultFinite(double value, const std::string& what);

}  // namespace emusim
