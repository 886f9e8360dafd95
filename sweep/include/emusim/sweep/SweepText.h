#pragma once
// Text helpers of the sweep's files (internal).
#include <string>
#include <vector>

namespace emusim {

// The shortest text that reads back as exactly `value` (std::to_chars): 200 is "200", 1240 "1240".
std::string shortNumberText(double value);
// A CSV field, quoted if it holds a comma, a quote or a line break.
std::string csvField(const std::string& text);
// A CSV row of fields, with the line break.
std::string csvRow(const std::vector<std::string>& fields);
// The whole file as text; throws emusim::Error naming the path if it cannot be read.
std::string readWholeFile(const std::string& path);
// Parses a number written by shortNumberText (or a sweep file); throws emusim::Error naming `what`.
double parseExactNumber(const std::string& text, const std::string& what);

}  // namespace emusim
