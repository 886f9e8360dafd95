#pragma once
// Runs any Task under one condition: builds and finalizes its scene once, then
// 1. kinematic phase: forward simulation (Runge-Kutta-Merson) of the scene with the drive
//    prescribed, a State recorded every recordInterval_s (interpolated inside the integrator's
//    own steps, so the interval does not limit the step size); the free joints move under
//    passive impedance and, suited, the suit torques;
// 2. inverse dynamics per frame (ConstrainedInverseDynamicsSolver.h): the joint torques that
//    produce the recorded motion with the drive removed; the suit, gravity and the task's
//    environment forces are loads, the passive impedance belongs to the astronaut;
// 3. on request, the ID -> FD replay: forward dynamics driven by those torques, drive, locks and
//    holds removed, which must reproduce the recorded motion (the round-trip check).
// run() and replay() are const and keep every per-run datum in the run's own State copies (the
// replay's torque table is a discrete State variable): no member changes, a scene can be run
// again and again with the same result. Threads: give each its own TaskRunner (runTasks does).
// Two threads must not run ONE scene at once: Simbody 3.7's force subsystem keeps a single
// force-calculation task per System, pointed at the calling State's arrays on every
// realization, so concurrent realizations of one System race (models/SOURCES.md [B10];
// measured: 1e-7 to 1e-6 rad after 1 s of the handwheel). emusim's own code keeps no per-run
// data outside the States.
#include "emusim/tasks/Scene.h"
#include "emusim/tasks/Task.h"
#include "emusim/tasks/TaskOptions.h"
#include "emusim/tasks/TaskResult.h"

#include <functional>
#include <memory>
#include <vector>

namespace emusim {

class TaskRunner {
public:
  // Validates the options for the task's duration, then builds the scene (SceneBuilder, the
  // task's additions, finalize). Throws emusim::Error.
  TaskRunner(const Task& task, const TaskOptions& options);

  const Scene& scene() const { return *scene_; }
  const TaskOptions& options() const { return options_; }
  double duration_s() const { return duration_s_; }

  // The State at t = 0, when the motion starts: the scene's initial State after holding it
  // still for options().hold_s (deterministic).
  SimTK::State stateAtStart() const;

  // Phases 1 and 2. `progress(fraction)` is called now and then (may be empty).
  TaskResult run(const std::function<void(double)>& progress = {}) const;

  // Phase 3: the coordinates at the result's frame times, [frame][coordinate] (rad), and, if
  // asked, the drive's progress per frame in the replay (no longer prescribed: the torques move it).
  std::vector<std::vector<double>> replay(const TaskResult& result, std::vector<double>* driveProgress = nullptr) const;
  struct ReplayCheck {
    double maxAngleError_deg = 0;  // largest |replayed - recorded| over frames and coordinates
    double maxDriveError = 0;      // largest |replayed - prescribed| drive progress (m or rad)
  };
  ReplayCheck replayCheck(const TaskResult& result) const;

private:
  struct Snapshot;
  std::vector<Snapshot> kinematicPhase(TaskResult& r, const std::function<void(double)>& progress) const;
  void recordFrame(const SimTK::State& s, TaskResult& r, std::vector<Snapshot>& snaps) const;
  void inverseDynamics(const std::vector<Snapshot>& snaps, TaskResult& r, const std::function<void(double)>& progress) const;
  TaskResult emptyResult() const;
  // The integrator's step budget of the kinematic phase and of the replay (TaskOptions).
  static long stepBudget(double duration_s);

  TaskOptions options_;
  double duration_s_ = 0;
  std::string taskName_;
  std::unique_ptr<const Scene> scene_;
};

}  // namespace emusim
