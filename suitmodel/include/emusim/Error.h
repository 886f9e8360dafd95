#pragma once
// The one exception type of emusim. Messages say what was expected, what was found and
// where (file and line, joint, link or coordinate name), so a user can fix the input.
#include <stdexcept>
#include <string>

namespace emusim {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace emusim
