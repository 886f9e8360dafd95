#include "emusim/tasks/PayloadTaskOptions.h"

namespace emusim {

PayloadTaskOptions PayloadTaskOptions::withCondition(const std::string& condition) const {
  PayloadTaskOptions o = *this;
  o.condition = TaskCondition::fromName(condition);
  return o;
}

}  // namespace emusim
