#pragma once
// The four conditions of the thesis's study (sections 3.3.2.1-2): the lower body rigid or
// compliant, the astronaut suited or unsuited. Every task runs under one of them.
#include <string>
#include <vector>

namespace emusim {

enum class LowerBody {
  // Ankles, knees, hips and lumbar locked during the kinematic phase (thesis 3.3.2.1).
  Rigid,
  // Every joint free, moving under passive impedance (and the suit) (thesis 3.3.2.2).
  Compliant,
};

struct TaskCondition {
  LowerBody lowerBody = LowerBody::Rigid;
  bool suited = false;

  // "rigid_unsuited", "rigid_suited", "compliant_unsuited", "compliant_suited".
  std::string name() const;
  std::string lowerBodyName() const;  // "rigid" / "compliant"
  std::string suitName() const;       // "unsuited" / "suited"
  // Throws emusim::Error naming the known conditions.
  static TaskCondition fromName(const std::string& name);
};

// The four conditions in the thesis's order.
const std::vector<std::string>& studyConditions();

}  // namespace emusim
