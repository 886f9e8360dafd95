#include "emusim/tasks/TaskCondition.h"

#include "emusim/foundation/Error.h"

#include <algorithm>

namespace emusim {

std::string TaskCondition::lowerBodyName() const { return lowerBody == LowerBody::Rigid ? "rigid" : "compliant"; }
std::string TaskCondition::suitName() const { return suited ? "suited" : "unsuited"; }
std::string TaskCondition::name() const { return lowerBodyName() + "_" + suitName(); }

const std::vector<std::string>& studyConditions() {
  static const std::vector<std::string> c{"rigid_unsuited", "rigid_suited", "compliant_unsuited", "compliant_suited"};
  return c;
}

TaskCondition TaskCondition::fromName(const std::string& name) {
  const auto& known = studyConditions();
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw Error("unknown condition '" + printable(name) +
                "' (known: rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited)");
  TaskCondition c;
  c.lowerBody = name.rfind("rigid", 0) == 0 ? LowerBody::Rigid : LowerBody::Compliant;
  c.suited = name.find("_suited") != std::string::npos;
  return c;
}

}  // namespace emusim
