#pragma once
// The one exception type of emusim. Messages say what was expected, what was found and
// where (file and line, joint, link or coordinate name), so a user can fix the input.
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace emusim {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Input text as it may appear in an error message: control bytes and a UTF-8 byte-order mark
// are written as \xHH (so an invisible character is seen), and text longer than maxBytes is cut
// with its length stated (so a 10 MB field is not echoed whole). Other UTF-8 is kept.
inline std::string printable(const std::string& text, std::size_t maxBytes = 80) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < maxBytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool bom = c == 0xEF && text.compare(i, 3, "\xEF\xBB\xBF") == 0;
    if (c < 0x20 || c == 0x7F || bom) {
      const std::size_t n = bom ? 3 : 1;
      for (std::size_t k = 0; k < n; ++k) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(text[i + k]));
        out += hex;
      }
      i += n - 1;
    } else {
      // A UTF-8 sequence is kept whole, so a cut never splits a character.
      const std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
      if (n > 1 && out.size() + n > maxBytes) break;
      out.append(text, i, n);
      i += n - 1;
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace emusim
