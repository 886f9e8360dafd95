#include "emusim/tasks/TaskRunner.h"

#include "emusim/foundation/StopRequest.h"

#include "FrameStepper.h"
#include "TaskSnapshot.h"
#include "emusim/foundation/Error.h"
#include "emusim/tasks/ResultValidity.h"

#include <chrono>
#include <cmath>

namespace emusim {

TaskRunner::TaskRunner(const Task& task, const TaskOptions& options)
    : options_(options), duration_s_(task.duration_s()), taskName_(task.name()) {
  options_.validate(duration_s_, taskName_);
  SceneBuilder builder(taskName_, options_);
  task.addToScene(builder);
  scene_ = builder.finalize();
}

SimTK::State TaskRunner::stateAtStart() const {
  const SimTK::MultibodySystem& system = scene_->system();
  SimTK::State s = scene_->initialState();
  s.setTime(-options_.hold_s);
  if (options_.hold_s > 0) {
    SimTK::RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(options_.integratorAccuracy);
    integrator.setConstraintTolerance(1e-10);
    SimTK::TimeStepper stepper(system, integrator);
    stepper.initialize(s);
    try {
      stepper.stepTo(0.0);
    } catch (const std::exception& e) {
      throw Error("task " + taskName_ + " " + scene_->condition().name() + ": holding the scene still failed (" +
                  e.what() + ")");
    }
    s = stepper.getState();
  }
  s.setTime(0.0);
  return s;
}

TaskResult TaskRunner::emptyResult() const {
  const HumanModel& m = scene_->human();
  TaskResult r;
  r.task = taskName_;
  r.condition = scene_->condition().name();
  for (const HumanModel::Coordinate& c : m.getCoordinates()) r.coordinates.push_back(c.name);
  for (const SuitJointForce* sj : scene_->astronaut().suitJoints()) {
    r.suitJoints.push_back(sj->joint().name);
    r.suitJointCoordinates.push_back(sj->joint().coordinate);
  }
  for (const ReportedPoint& p : scene_->points()) r.pointNames.push_back(p.name);
  r.driveName = scene_->drive().name;
  r.driveUnit = scene_->drive().unit();
  r.driveTarget = scene_->drive().target;
  r.startShift_rad = scene_->startShift_rad();
  r.equilibriumIterations = scene_->equilibriumReport().iterations;
  r.sceneWall_s = scene_->sceneWall_s();
  return r;
}

TaskResult TaskRunner::run(const std::function<void(double)>& progress) const {
  TaskResult r = emptyResult();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::vector<Snapshot> snaps = kinematicPhase(r, progress);
  const auto wall1 = std::chrono::steady_clock::now();
  inverseDynamics(snaps, r, progress);
  const auto wall2 = std::chrono::steady_clock::now();
  r.simulationWall_s = std::chrono::duration<double>(wall1 - wall0).count();
  r.inverseDynamicsWall_s = std::chrono::duration<double>(wall2 - wall1).count();
  const ResultValidity v = assessValidity(r, JointRangeCheck(scene_->human()));
  r.validity = v.checks;
  if (options_.refuseInvalid && !v.valid()) throw Error(v.failure(taskName_, r.condition));
  return r;
}

// The kinematic phase's step budget: 20000 steps and 2000 per simulated second. The shipped
// tasks take at most about 200 steps per second (the handwheel's suit reversals); a step costs
// about 0.3 ms here, so a runaway motion stops within a few seconds of wall time per simulated
// second instead of running for minutes.
long TaskRunner::stepBudget(double duration_s) { return 20000 + static_cast<long>(2000 * duration_s); }

// Frames at k * interval, as Simbody's periodic reporters time them; each is the integrator's
// interpolated State at that time (FrameStepper.h).
std::vector<TaskRunner::Snapshot> TaskRunner::kinematicPhase(TaskResult& r,
                                                             const std::function<void(double)>& progress) const {
  const SimTK::MultibodySystem& system = scene_->system();
  const int frames = options_.frameCount(duration_s_);
  std::vector<Snapshot> snaps;
  snaps.reserve(frames + 1);
  const SimTK::State start = stateAtStart();
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(options_.integratorAccuracy);
  integrator.setConstraintTolerance(1e-10);
  std::vector<double> times;
  for (int k = 0; k <= frames; ++k) times.push_back(k * options_.recordInterval_s);
  const int chunks = 20;  // progress granularity
  try {
    integrateFrames(system, integrator, start, times, chunks,
                    [&](std::size_t, const SimTK::State& s) { recordFrame(s, r, snaps); },
                    [&](int c) { if (progress) progress(0.8 * c / chunks); }, options_.maxIntegratorSteps > 0 ? options_.maxIntegratorSteps : stepBudget(duration_s_));
  } catch (const Stopped&) {
    throw;  // a stop the caller asked for (through progress), not a failure of the phase
  } catch (const std::exception& e) {
    throw Error("task " + taskName_ + " " + r.condition + ": the kinematic phase failed near t = " +
                std::to_string(integrator.getTime()) + " s (" + e.what() + ")");
  }
  if (static_cast<int>(snaps.size()) != frames + 1)
    throw Error("task " + taskName_ + " " + r.condition + ": recorded " + std::to_string(snaps.size()) +
                " frames, expected " + std::to_string(frames + 1));
  r.integratorSteps = integrator.getNumStepsTaken();
  return snaps;
}

void TaskRunner::recordFrame(const SimTK::State& rec, TaskResult& r, std::vector<Snapshot>& snaps) const {
  const SimTK::MultibodySystem& system = scene_->system();
  const SimTK::SimbodyMatterSubsystem& matter = scene_->matter();
  const HumanModel& m = scene_->human();
  system.realize(rec, SimTK::Stage::Acceleration);
  Snapshot snap{rec.getTime(), rec.getQ(), rec.getU(), rec.getUDot(), SimTK::Vector(rec.getNU(), 0.0),
                SimTK::Vector_<SimTK::SpatialVec>(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)))};
  double suitWork = 0;
  std::vector<double> angle, rate, hysteresis, damping, work;
  for (const SuitJointForce* sj : scene_->astronaut().suitJoints()) {
    sj->mobilizedBody().applyOneMobilityForce(rec, sj->qIndex(), sj->getGeneralizedForce_Nm(rec), snap.loadMobility);
    suitWork += sj->getAbsorbedWork_J(rec);
    angle.push_back(sj->getAngle_rad(rec));
    rate.push_back(sj->getAngleRate_radPerS(rec));
    hysteresis.push_back(sj->getSuitTorque_Nm(rec));
    damping.push_back(sj->joint().damping_NmsPerRad * rate.back());
    work.push_back(sj->getAbsorbedWork_J(rec));
  }
  std::vector<double> suitTorque;
  for (const HumanModel::Coordinate& c : m.getCoordinates()) suitTorque.push_back(snap.loadMobility[c.u]);
  r.suitTorque_Nm.push_back(std::move(suitTorque));
  // Then the other loads: gravity and the task's environment forces.
  // (calcForceContribution zeroes its outputs: each force into its own, then summed.)
  SimTK::Vector_<SimTK::Vec3> particles;
  SimTK::Vector_<SimTK::SpatialVec> body;
  SimTK::Vector mobility;
  double power = 0;
  const auto add = [&](const SimTK::Force& force) {
    force.calcForceContribution(rec, body, particles, mobility);
    snap.loadBody += body;
    snap.loadMobility += mobility;
    power += ~mobility * rec.getU();
    for (SimTK::MobilizedBodyIndex b(0); b < matter.getNumBodies(); ++b) {
      const SimTK::SpatialVec& V = matter.getMobilizedBody(b).getBodyVelocity(rec);
      power += ~body[b][0] * V[0] + ~body[b][1] * V[1];  // moment . angular velocity + force . velocity
    }
  };
  add(m.getGravity());
  for (SimTK::ForceIndex f : scene_->loads()) add(m.getForces().getForce(f));
  r.environmentPower_W.push_back(power);
  snaps.push_back(std::move(snap));
  r.kineticEnergy_J.push_back(system.calcKineticEnergy(rec));
  r.suitWork_J.push_back(suitWork);
  if (!scene_->astronaut().suitJoints().empty()) {
    r.suitAngle_rad.push_back(std::move(angle));
    r.suitAngleRate_radPerS.push_back(std::move(rate));
    r.suitHysteresisTorque_Nm.push_back(std::move(hysteresis));
    r.suitDampingTorque_Nm.push_back(std::move(damping));
    r.suitJointWork_J.push_back(std::move(work));
  }
  r.driveProgress.push_back(scene_->driveProgress(rec));
  double graspErr = 0, consErr = 0;
  for (SimTK::ConstraintIndex cx : scene_->grasps()) {
    const SimTK::Vector err = matter.getConstraint(cx).getPositionErrorsAsVector(rec);
    // The translational part: the last three equations of a weld, all three of a ball.
    const int n = err.size();
    graspErr = std::max(graspErr, SimTK::Vec3(err[n - 3], err[n - 2], err[n - 1]).norm());
  }
  for (int i = 0; i < rec.getQErr().size(); ++i) consErr = std::max(consErr, std::abs(rec.getQErr()[i]));
  r.graspError_m.push_back(graspErr);
  r.constraintError.push_back(consErr);
  std::vector<double> pts;
  pts.reserve(3 * scene_->points().size());
  for (const ReportedPoint& p : scene_->points()) {
    const SimTK::Vec3 x = matter.getMobilizedBody(p.body).findStationLocationInGround(rec, p.station_B);
    pts.insert(pts.end(), {x[0], x[1], x[2]});
  }
  r.points_m.push_back(std::move(pts));
}

}  // namespace emusim
