#pragma once
// A mistake in how a program or a call was asked (an option's value, a shipped name that does not
// exist), as opposed to a failure of the work: the programs exit 2 on it (ToolMain.h), the Python
// module raises it as emusim.Error. Not an Error subclass, so no catch of Error takes it for one.
#include <string>

namespace emusim {

struct UsageError {
  std::string message;
};

}  // namespace emusim
