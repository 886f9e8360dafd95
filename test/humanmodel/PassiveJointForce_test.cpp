// PassiveJointForce: applied torques equal the law, and an undamped passive swing conserves
// energy (kinetic + gravity + passive elastic), including excursions into the stops.
#include "TestPaths.h"

#include "emusim/humanmodel/HumanModel.h"
#include "emusim/humanmodel/PassiveJointForce.h"
#include "emusim/humanmodel/Posture.h"

#include <catch2/catch.hpp>

#include <cmath>

using emusim::HumanModel;

namespace {
emusim::PassiveJointParameters undamped(const std::string& name, double bias, double lo,
                                        double hi) {
  emusim::PassiveJointParameters p;
  p.coordinate = name;
  p.k_Nm_per_rad = 3.0;
  p.b_Nms_per_rad = 0.0;
  p.qBias_rad = bias;
  p.qMin_rad = lo;
  p.qMax_rad = hi;
  p.kStop_Nm_per_rad = 150.0;
  return p;
}

double swingEnergyDrift(emusim::StopLaw law, double* maxElbow) {
  emusim::HumanModelOptions o;
  o.gravity_G = SimTK::Vec3(0, -9.81, 0);
  o.stopLaw = law;
  o.passiveJoints = {undamped("shoulder", 0.2, -0.5, 0.5), undamped("elbow", 0.3, 0.0, 0.6)};
  HumanModel model(emusim::UrdfDescription::readFile(emusim_test::dataFile("two_link_arm.urdf")),
                   o);
  SimTK::State s = model.getDefaultState();
  model.setQ(s, "shoulder", 0.4);
  model.setQ(s, "elbow", 0.1);
  s.updU()[model.getCoordinate("elbow").u] = 8.0;  // fast enough to hit the elbow's upper stop
  const SimTK::MultibodySystem& sys = model.getSystem();
  sys.realize(s, SimTK::Stage::Dynamics);
  const double e0 = sys.calcEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(sys);
  integ.setAccuracy(1e-10);
  integ.setMaximumStepSize(1e-3);
  SimTK::TimeStepper ts(sys, integ);
  ts.initialize(s);
  double drift = 0;
  *maxElbow = -1e9;
  for (int i = 1; i <= 300; ++i) {
    ts.stepTo(i * 0.01);
    const SimTK::State& si = integ.getState();
    sys.realize(si, SimTK::Stage::Dynamics);
    drift = std::max(drift, std::abs(sys.calcEnergy(si) - e0));
    *maxElbow = std::max(*maxElbow, model.getQ(si, "elbow"));
  }
  return drift;
}
}  // namespace

TEST_CASE("passive force element applies the law's torque at every coordinate") {
  auto model = HumanModel::makeAstronaut([] {
    emusim::AstronautOptions o;
    o.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
    return o;
  }());
  SimTK::State s = model->getDefaultState();
  SimTK::Random::Uniform rng(-1.0, 1.0);
  rng.setSeed(7);
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = 1.5 * rng.getValue();  // some beyond stops
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = rng.getValue();
  model->getSystem().realize(s, SimTK::Stage::Dynamics);
  const SimTK::Vector& f = model->getSystem().getMobilityForces(s, SimTK::Stage::Dynamics);
  const auto& laws = model->getPassiveJointLaws();
  const auto& idx = model->getPassiveCoordinateIndices();
  REQUIRE(laws.size() == 31);
  for (std::size_t k = 0; k < laws.size(); ++k) {
    const auto& c = model->getCoordinates()[static_cast<std::size_t>(idx[k])];
    // Same arithmetic on the same numbers: identical up to rounding.
    CHECK(f[c.u] == Approx(laws[k].torque_Nm(s.getQ()[c.q], s.getU()[c.u])).margin(1e-12));
  }
}

TEST_CASE("undamped passive swing conserves energy (continuous stops)") {
  double maxElbow = 0;
  const double drift = swingEnergyDrift(emusim::StopLaw::Continuous, &maxElbow);
  CHECK(maxElbow > 0.6);  // the swing entered the elbow's upper stop
  // Total energy of order 10 J; RK-Merson at accuracy 1e-10 with 1 ms steps: measured drift
  // 4e-10 J; the bound leaves a factor 25.
  CHECK(drift < 1e-8);
}

TEST_CASE("undamped passive swing conserves energy (thesis stops, force jumps at the limit)") {
  double maxElbow = 0;
  const double drift = swingEnergyDrift(emusim::StopLaw::Thesis, &maxElbow);
  CHECK(maxElbow > 0.6);
  // The torque is discontinuous at the stops; error control still holds energy (measured
  // drift 3e-9 J; bound a factor 30 above).
  CHECK(drift < 1e-7);
}

TEST_CASE("closed-loop astronaut (pelvis weld) swinging under undamped passive joints conserves "
          "energy and keeps the weld closed") {
  const std::string dir = std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/astronaut/";
  emusim::HumanModelOptions o;
  o.loopClosures = emusim::LoopClosure::readFile(dir + "loop_closures.xml");
  o.suit = emusim::EmuMassProperties::readFile(dir + "emu_mass_properties.xml");
  for (auto p : emusim::PassiveJointLaw::readFile(dir + "passive_joints.xml")) {
    p.b_Nms_per_rad = 0;  // undamped
    o.passiveJoints.push_back(p);
  }
  HumanModel model(emusim::UrdfDescription::readFile(dir + "astronaut.urdf"), o);
  SimTK::State s = model.getDefaultState();
  model.applyPosture(s, emusim::Posture::readFile(dir + "initial_posture.xml"));
  // Symmetric sagittal leg speeds keep both pelvis halves together; arms move freely.
  for (const char* side : {"r_", "l_"}) {
    const std::string sd = side;
    s.updU()[model.getCoordinate(sd + "knee_flexion").u] = 0.4;
    s.updU()[model.getCoordinate(sd + "hip_flexion").u] = -0.3;
    s.updU()[model.getCoordinate(sd + "ankle_flexion").u] = 0.2;
  }
  s.updU()[model.getCoordinate("r_elbow_flexion").u] = 1.0;
  s.updU()[model.getCoordinate("l_shoulder_adduction").u] = -0.8;
  const SimTK::MultibodySystem& sys = model.getSystem();
  sys.realize(s, SimTK::Stage::Velocity);
  REQUIRE(SimTK::max(SimTK::abs(s.getQErr())) < 1e-12);
  REQUIRE(SimTK::max(SimTK::abs(s.getUErr())) < 1e-12);
  sys.realize(s, SimTK::Stage::Dynamics);
  const double e0 = sys.calcEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(sys);
  integ.setAccuracy(1e-9);
  integ.setConstraintTolerance(1e-10);
  SimTK::TimeStepper ts(sys, integ);
  ts.initialize(s);
  double drift = 0, qerr = 0;
  for (int i = 1; i <= 100; ++i) {
    ts.stepTo(i * 0.01);
    const SimTK::State& si = integ.getState();
    sys.realize(si, SimTK::Stage::Dynamics);
    drift = std::max(drift, std::abs(sys.calcEnergy(si) - e0));
    qerr = std::max(qerr, SimTK::max(SimTK::abs(si.getQErr())));
  }
  INFO("energy " << e0 << " J, drift " << drift << " J, weld error " << qerr);
  // 16 J in all (the thesis posture is far from the bias posture); RK-Merson at 1e-9 with
  // constraint projection: measured drift 5e-9 J and weld error 5e-14 (bounds 20x and 2000x).
  CHECK(drift < 1e-7);
  CHECK(qerr < 1e-10);
}
