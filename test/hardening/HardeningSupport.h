#pragma once
// Shared by the hardening tests.
#include "emusim/foundation/Error.h"

#include <functional>
#include <string>

namespace emusim::test {

// The message of the emusim::Error that f throws, or a marker if it throws none.
inline std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no emusim::Error)";
}

}  // namespace emusim::test
