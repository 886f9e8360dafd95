#pragma once
// A task, declaratively: what it adds to the astronaut's scene (its environment: a payload, a
// rail, a wheel, a target; the hands' grasps; the drive that prescribes the motion; extra locks,
// holds, loads and reported points) and how long its motion lasts. Everything else - the
// kinematic phase, the recorder, constrained inverse dynamics, the ID -> FD replay, joint power
// and work - is generic (TaskRunner.h). A task is immutable once made, so one task object can
// serve several conditions and threads at once.
#include "emusim/tasks/SceneBuilder.h"

#include <string>

namespace emusim {

class Task {
public:
  virtual ~Task() = default;
  // A short identifier, e.g. "spartan_payload" (file and folder names).
  virtual std::string name() const = 0;
  // Length of the prescribed motion (s); frames are recorded over [0, duration_s()].
  virtual double duration_s() const = 0;
  // Adds the task to the scene. `scene` holds the astronaut in its initial posture (suited or
  // not, lower body rigid or compliant); the task adds bodies, grasps, exactly one drive, and
  // whatever it locks, holds, loads or reports. Throws emusim::Error for an unreachable target
  // or a bad parameter, naming it.
  virtual void addToScene(SceneBuilder& scene) const = 0;
};

}  // namespace emusim
