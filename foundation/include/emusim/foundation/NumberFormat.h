#pragma once
// Number formatting of emusim's result files: every number a writer puts into a CSV, .sto or
// .mot file goes through here, so all of them round-trip exactly and none is non-finite; the
// readers of those files parse numbers through parseNumber.
#include <cstddef>
#include <string>

namespace emusim {

// Formats a double with 17 significant digits (round-trips exactly); the text is the one of
// printf's "%.17g" in the C locale, byte for byte.
std::string formatFullPrecision(double value);

// The longest text formatFullPrecision makes ("-2.2250738585072014e-308" is 24 characters).
constexpr std::size_t kFullPrecisionMaxChars = 32;

// The same text written to `out` (room for kFullPrecisionMaxChars); returns one past its end.
// Writers of large tables use this to format into one buffer without a string per number.
char* formatFullPrecision(double value, char* out);

// Appends formatFullPrecision(value) to `out`.
void appendFullPrecision(std::string& out, double value);

// Reads the number at the start of [first, last) as std::strtod reads that text alone: the same
// double, and *end is set one past the characters strtod consumes (to `first` when none form a
// number). Plain decimal numbers take std::from_chars (no locale, no multi-precision code);
// whatever from_chars would read differently (a leading '+' or blank, hex, a value out of
// range, a number not followed by a blank, comma or the end) goes to strtod itself.
double parseNumber(const char* first, const char* last, const char** end);

// The one output check of the writers: formats a result value like formatFullPrecision, but a
// non-finite value (inf, nan) is an emusim::Error naming the column and the 1-based data row,
// so no tool writes a non-finite number where a result belongs without saying so.
std::string formatResult(double value, const char* column, std::size_t row);

// Throws emusim::Error if `value` is not finite, naming `what` (e.g. "torque at coordinate 'x',
// time 0.5 s"); used by writers that check a whole table before formatting it.
void checkResultFinite(double value, const std::string& what);

}  // namespace emusim
