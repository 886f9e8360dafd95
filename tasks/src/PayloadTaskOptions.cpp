#include "emusim/tasks/PayloadTaskOptions.h"

namespace emusim {

PayloadTaskOptions PayloadTaskOptions::withCondition(const std::string& name) const {
  PayloadTaskOptions o = *this;
  o.condition = TaskCondition::fromName(name);
  return o;
}

}  // namespace emusim
