#pragma once
// A request to stop long work early (a Python caller's Ctrl-C, say). The caller sets it from any
// thread; the work checks it where it reports progress and stops by throwing Stopped. What the
// work was writing is left as if never begun (a sweep's unfinished runs stay missing, so a second
// call resumes them); what it had finished stays.
#include "emusim/foundation/Error.h"

#include <atomic>

namespace emusim {

// Thrown by StopRequest::throwIfRequested: the work was stopped on request, nothing failed.
class Stopped : public Error {
public:
  Stopped() : Error("stopped on request") {}
};

class StopRequest {
public:
  void request() { requested_.store(true); }
  bool requested() const { return requested_.load(); }
  void throwIfRequested() const {
    if (requested()) throw Stopped();
  }

private:
  std::atomic<bool> requested_{false};
};

}  // namespace emusim
