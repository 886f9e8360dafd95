// Inverse dynamics of a recorded motion with the suit (MotionInverseDynamics, traceSuitJoint):
// - one suit joint cycled through its major loop does, per cycle, the loop's enclosed area
//   plus the damping's integral c thetadot^2 dt of work;
// - the tree case (right foot only) equals humanmodel's InverseDynamicsSolver;
// - with both feet in the restraint, a forward simulation of the suited astronaut (its own
//   SuitJointForce elements, loop closure on) driven by the reported torques reproduces the
//   motion, and a symmetric motion loads both legs alike.
#include "emusim/foundation/ModelFiles.h"
#include "emusim/humanmodel/InverseDynamicsSolver.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/MajorLoopFile.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "emusim/tasks/Astronaut.h"
#include "emusim/tasks/MotionInverseDynamics.h"
#include "emusim/tasks/SuitJointAlongMotion.h"
#include "emusim/tasks/TabulatedJointTorques.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace emusim;

namespace {

// A smooth motion of the upper body, legs at rest in the zero pose (where the pelvis weld holds
// exactly): per coordinate q = q0 + A sin(w t + phase), with exact speeds and accelerations.
struct Wave {
  std::string coordinate;
  double q0_deg, amplitude_deg, omega_radPerS, phase_rad;
};

CoordinateTrajectory makeMotion(const HumanModel& model, const std::vector<Wave>& waves, double duration_s, double dt_s) {
  const int frames = static_cast<int>(std::lround(duration_s / dt_s)) + 1, n = model.getNumCoordinates();
  CoordinateTrajectory t;
  t.q.resize(frames, n);
  t.qdot.resize(frames, n);
  t.qddot.resize(frames, n);
  t.q = 0;
  t.qdot = 0;
  t.qddot = 0;
  for (int f = 0; f < frames; ++f) t.time_s.push_back(f * dt_s);
  for (const Wave& w : waves) {
    const int c = model.findCoordinateIndex(w.coordinate);
    REQUIRE(c >= 0);
    const double a = w.amplitude_deg * M_PI / 180;
    for (int f = 0; f < frames; ++f) {
      const double x = w.omega_radPerS * t.time_s[f] + w.phase_rad;
      t.q(f, c) = w.q0_deg * M_PI / 180 + a * std::sin(x);
      t.qdot(f, c) = a * w.omega_radPerS * std::cos(x);
      t.qddot(f, c) = -a * w.omega_radPerS * w.omega_radPerS * std::sin(x);
    }
  }
  return t;
}

// Both arms alike (the model's left axes are mirrored, so equal values are mirror images), the
// trunk bending forward and back: a motion symmetric about the sagittal plane.
std::vector<Wave> symmetricWaves() {
  std::vector<Wave> w;
  for (const char* side : {"r", "l"}) {
    w.push_back({std::string(side) + "_shoulder_flexion", 60, 25, 2.0, 0.3});
    w.push_back({std::string(side) + "_elbow_flexion", 50, 30, 3.0, 0.0});
  }
  w.push_back({"lumbar_flexion", 10, 8, 1.5, 0.0});
  return w;
}

// Largest difference between the two legs' torques, relative to the largest leg torque. Same-named
// coordinates of the two sides are mirror images, so their torques are equal (flexion) or
// opposite (adduction, rotation).
double legAsymmetry(const HumanModel& model, const MotionInverseDynamicsResult& r) {
  double maxAsymmetry = 0, maxLeg = 0;
  for (const char* joint : {"ankle_flexion", "ankle_inversion", "ankle_rotation", "knee_flexion", "hip_flexion",
                            "hip_adduction", "hip_rotation"}) {
    const int cr = model.findCoordinateIndex(std::string("r_") + joint), cl = model.findCoordinateIndex(std::string("l_") + joint);
    for (const auto& row : r.moment) {
      maxAsymmetry = std::max(maxAsymmetry, std::min(std::abs(row[cr] - row[cl]), std::abs(row[cr] + row[cl])));
      maxLeg = std::max(maxLeg, std::abs(row[cr]));
    }
  }
  return maxLeg > 0 ? maxAsymmetry / maxLeg : 0.0;
}

std::vector<SuitJoint> shippedSuitJoints() { return SuitDefinition::readFile(modelFile("emu/suit.csv")).joints(); }

}  // namespace

TEST_CASE("A suit joint cycled through its major loop absorbs the loop's area per cycle plus the damping work") {
  SuitJoint joint;
  joint.name = "elbow";
  joint.coordinate = "q";
  joint.model = std::make_shared<PreisachModel>(PreisachModel::fromMajorLoopFile(modelFile("emu/elbow.csv")));
  joint.damping_NmsPerRad = 10;
  const double lo = joint.model->surface().minAngle_rad(), hi = joint.model->surface().maxAngle_rad();
  const double mid = 0.5 * (lo + hi), amp = 0.5 * (hi - lo), omega = 2 * M_PI / 4.0;  // 4 s per cycle
  const int cycles = 3;
  // 0.0137 s frames: the turning points fall between frames, so the Hermite location is used.
  const double dt = 0.0137, duration = cycles * 4.0;
  std::vector<double> t, q, qdot;
  for (double time = 0; time <= duration + 1e-12; time += dt) t.push_back(time);
  if (t.back() < duration) t.push_back(duration);
  for (double time : t) {
    q.push_back(mid - amp * std::cos(omega * time));  // starts at the minimum, on the ascending branch
    qdot.push_back(amp * omega * std::sin(omega * time));
  }
  const SuitJointSeries s = traceSuitJoint(joint, t, q, qdot);
  CHECK(s.reversals == 2 * cycles - 1);
  // The loop's area from the model itself: the ascending and descending major branches of the
  // model integrated over the angle (Simpson, 2000 intervals), independent of the time stepping.
  PreisachHistory up = joint.model->makeHistory(InitialBranch::Ascending, lo);
  PreisachHistory down = joint.model->makeHistory(InitialBranch::Descending, hi);
  const int m = 2000;
  double area = 0;
  for (int i = 0; i <= m; ++i) {
    const double a = lo + (hi - lo) * i / m, w = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
    area += w * (joint.model->torque_Nm(up, a) - joint.model->torque_Nm(down, a));
  }
  area *= (hi - lo) / m / 3;
  const double damping = joint.damping_NmsPerRad * amp * amp * omega * omega * duration / 2;
  // The trapezoid over 0.0137 s frames of a power that is smooth between reversals: relative
  // error of order (omega dt)^2 / 12 ~ 5e-5 at most, less where errors cancel (observed 4e-7).
  CHECK(s.work_J.back() == Approx(cycles * area + damping).epsilon(1e-5));
  // And the model's loop is the tabulated loop, up to the Everett grid's interpolation (1 %).
  CHECK(area == Approx(MajorLoop::fromCsvFile(majorLoopFileForJoint("elbow")).loopArea_J()).epsilon(1e-2));
  // Over the whole record the hysteresis part alone is the enclosed area times the cycles,
  // less the half cycle it ends in (it ends at the minimum again: closed loops only).
  double hysteresisWork = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    hysteresisWork += 0.5 * (t[k] - t[k - 1]) * (s.hysteresis_Nm[k] * s.rate_radPerS[k] + s.hysteresis_Nm[k - 1] * s.rate_radPerS[k - 1]);
  CHECK(hysteresisWork == Approx(cycles * area).epsilon(1e-5));
}

TEST_CASE("Recorded reversals between frames: the Hermite turning point matches a fine sampling") {
  SuitJoint joint;
  joint.name = "elbow";
  joint.coordinate = "q";
  joint.model = std::make_shared<PreisachModel>(PreisachModel::fromMajorLoopFile(modelFile("emu/elbow.csv")));
  auto trace = [&](double dt) {
    std::vector<double> t, q, qdot;
    for (int k = 0; k * dt <= 6.0 + 1e-12; ++k) {
      const double time = k * dt;
      t.push_back(time);
      q.push_back(0.8 + 0.5 * std::sin(1.3 * time) + 0.1 * std::sin(3.1 * time));
      qdot.push_back(0.5 * 1.3 * std::cos(1.3 * time) + 0.1 * 3.1 * std::cos(3.1 * time));
    }
    return std::make_pair(t, traceSuitJoint(joint, t, q, qdot));
  };
  const auto [tc, coarse] = trace(0.05);
  const auto [tf, fine] = trace(0.0005);  // every 100th frame is a coarse frame
  REQUIRE(coarse.reversals > 0);
  double maxDiff = 0;
  for (std::size_t k = 0; k < tc.size(); ++k) maxDiff = std::max(maxDiff, std::abs(coarse.hysteresis_Nm[k] - fine.hysteresis_Nm[100 * k]));
  // Both turn within O(dt^4) of the true extremum: with 0.05 s frames ~1e-7 rad, times the
  // reversal curve's slope (< 20 N m/rad): 2e-6 N m (observed 8e-7).
  CHECK(maxDiff < 1e-5);
}

TEST_CASE("Right foot only: the constrained solver on the tree equals humanmodel's tree inverse dynamics") {
  AstronautOptions o;
  o.suited = true;
  o.loopClosures = false;
  o.passiveJoints = true;
  o.gravity_G = SimTK::Vec3(0, -1.62, 0);  // lunar, to exercise the gravity load
  const auto model = HumanModel::makeAstronaut(o);
  const CoordinateTrajectory t = makeMotion(*model, symmetricWaves(), 1.0, 0.05);
  const MotionInverseDynamicsResult r = MotionInverseDynamics(*model, {}, true).solve(t);
  InverseDynamicsOptions io;
  io.includePassive = true;
  InverseDynamicsSolver tree(*model, io);
  const int n = model->getNumCoordinates();
  double maxDiff = 0, maxTau = 0;
  for (int f = 0; f < static_cast<int>(t.time_s.size()); ++f) {
    SimTK::Vector q(n), u(n), a(n);
    for (int c = 0; c < n; ++c) {
      q[c] = t.q(f, c);
      u[c] = t.qdot(f, c);
      a[c] = t.qddot(f, c);
    }
    const SimTK::Vector& tau = tree.solve(t.time_s[f], q, u, a);
    for (int c = 0; c < n; ++c) {
      maxDiff = std::max(maxDiff, std::abs(tau[c] - r.moment[f][c]));
      maxTau = std::max(maxTau, std::abs(tau[c]));
    }
  }
  CHECK(maxTau > 1);
  CHECK(maxDiff < 1e-9 * maxTau);  // the same operator, evaluated twice: rounding only
  CHECK(r.maxLoopClosureError == 0);
}

TEST_CASE("Both feet in the restraint: the reported torques drive the suited astronaut through the recorded motion") {
  AstronautOptions o;
  o.suited = true;
  std::unique_ptr<Astronaut> astronaut = Astronaut::build(o);
  HumanModel& model = astronaut->model();
  SimTK::ForceIndex replayIndex;
  const TabulatedJointTorques& table = TabulatedJointTorques::addTo(model, replayIndex);
  model.updSystem().realizeTopology();

  const double duration = 1.0, dt = 0.002;
  const CoordinateTrajectory t = makeMotion(model, symmetricWaves(), duration, dt);
  const MotionInverseDynamicsResult r = MotionInverseDynamics(model, shippedSuitJoints(), true).solve(t);
  CHECK(r.maxLoopClosureError < 1e-12);
  CHECK(r.maxUnbalanced == 0);  // every coordinate actuated

  // Symmetric motion: the legs carry the same load.
  double maxLeg = 0;
  for (const auto& row : r.moment) maxLeg = std::max(maxLeg, std::abs(row[model.findCoordinateIndex("r_knee_flexion")]));
  const double maxAsymmetry = legAsymmetry(model, r) * maxLeg;
  CHECK(maxLeg > 1);
  CHECK(maxAsymmetry < 1e-8 * maxLeg);
  // The check can fail: with the right arm alone moving, the legs' loads differ (observed 1.4 %).
  std::vector<Wave> rightOnly = symmetricWaves();
  rightOnly.erase(rightOnly.begin() + 2, rightOnly.begin() + 4);  // drop the left arm
  CHECK(legAsymmetry(model, MotionInverseDynamics(model, {}, false).solve(makeMotion(model, rightOnly, duration, dt))) > 1e-3);

  // Forward dynamics: the passive element and the suit's own force elements act on the actual
  // state, the tabulated muscle torques on top.
  auto result = std::make_shared<TaskResult>();
  result->time_s = t.time_s;
  result->jointTorque_Nm = r.moment;
  result->passiveTorque_Nm.assign(t.time_s.size(), std::vector<double>(model.getNumCoordinates(), 0.0));
  SimTK::State s = model.getSystem().getDefaultState();
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    s.updQ()[model.getCoordinates()[c].q] = t.q(0, c);
    s.updU()[model.getCoordinates()[c].u] = t.qdot(0, c);
  }
  model.getSystem().realize(s, SimTK::Stage::Velocity);
  astronaut->initializeSuit(s);
  model.getForces().getForce(replayIndex).enable(s);
  table.setTable(s, result);
  SimTK::RungeKuttaMersonIntegrator integrator(model.getSystem());
  integrator.setAccuracy(1e-9);
  integrator.setConstraintTolerance(1e-10);
  SimTK::TimeStepper stepper(model.getSystem(), integrator);
  stepper.initialize(s);
  double maxError_rad = 0;
  for (std::size_t f = 1; f < t.time_s.size(); ++f) {
    stepper.stepTo(t.time_s[f]);
    const SimTK::State& now = integrator.getState();
    for (int c = 0; c < model.getNumCoordinates(); ++c)
      maxError_rad = std::max(maxError_rad, std::abs(now.getQ()[model.getCoordinates()[c].q] - t.q(static_cast<int>(f), c)));
  }
  // Open loop over 1 s: the torque table's interpolation (Catmull-Rom, 2 ms frames, kinks at
  // the suit's reversals) and the integrator's 1e-9 accuracy (observed 4e-8 rad).
  CHECK(maxError_rad < 1e-6);
}
