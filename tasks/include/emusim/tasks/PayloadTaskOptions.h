#pragma once
// The payload study's options (thesis section 3.3.2: the Spartan payload): how each condition is
// run (TaskOptions) and the payload task's parameters.
#include "emusim/tasks/PayloadTranslationTask.h"
#include "emusim/tasks/TaskOptions.h"

#include <memory>

namespace emusim {

struct PayloadTaskOptions : TaskOptions {
  PayloadParameters payload;

  // The task these options describe.
  std::shared_ptr<const Task> makeTask() const { return std::make_shared<PayloadTranslationTask>(payload); }
  // The same options under another condition ("rigid_suited", ...); throws for an unknown name.
  PayloadTaskOptions withCondition(const std::string& name) const;
};

}  // namespace emusim
