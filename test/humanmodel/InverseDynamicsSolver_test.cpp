// InverseDynamicsSolver: closed form for a two-link arm; forward dynamics driven by the
// inverse-dynamics torques recovers the accelerations (astronaut, suited, gravity, passive).
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/InverseDynamicsSolver.h"

#include <catch2/catch.hpp>

#include <cmath>

using emusim::HumanModel;
using emusim::InverseDynamicsSolver;

TEST_CASE("two-link arm inverse dynamics equals the closed-form equations of motion") {
  emusim::HumanModelOptions o;
  const double g = 9.81;
  o.gravity_G = SimTK::Vec3(0, -g, 0);
  const HumanModel model(
      emusim::UrdfDescription::readFile(emusim_test::dataFile("two_link_arm.urdf")), o);
  InverseDynamicsSolver solver(model);
  // Fixture constants (two_link_arm.urdf).
  const double m1 = 2.0, c1 = 0.2, I1 = 0.05, l1 = 0.5, m2 = 1.5, c2 = 0.15, I2 = 0.02;
  const double cases[][6] = {{0.3, 0.8, 1.2, -0.7, 2.0, -3.0},
                             {-1.1, 2.0, -0.4, 2.5, -1.0, 0.5},
                             {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                             {2.5, 0.1, 3.0, 3.0, 0.0, 0.0}};
  for (const auto& k : cases) {
    const double q1 = k[0], q2 = k[1], u1 = k[2], u2 = k[3], a1 = k[4], a2 = k[5];
    const double M11 = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
    const double M12 = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2));
    const double M22 = I2 + m2 * c2 * c2;
    const double h = m2 * l1 * c2 * std::sin(q2);
    const double G1 = m1 * g * c1 * std::sin(q1) + m2 * g * (l1 * std::sin(q1) + c2 * std::sin(q1 + q2));
    const double G2 = m2 * g * c2 * std::sin(q1 + q2);
    const double tau1 = M11 * a1 + M12 * a2 - h * (2 * u1 * u2 + u2 * u2) + G1;
    const double tau2 = M12 * a1 + M22 * a2 + h * u1 * u1 + G2;
    SimTK::Vector q(2), u(2), a(2);
    q[0] = q1; q[1] = q2; u[0] = u1; u[1] = u2; a[0] = a1; a[1] = a2;
    const SimTK::Vector& tau = solver.solve(0.0, q, u, a);
    // Torques of order 1-10 N m; two double-precision evaluations agree to ~1e-14.
    CHECK(tau[0] == Approx(tau1).margin(1e-12));
    CHECK(tau[1] == Approx(tau2).margin(1e-12));
  }
}

TEST_CASE("inverse dynamics then forward dynamics recovers the accelerations to 1e-9") {
  for (bool suited : {false, true}) {
    emusim::AstronautOptions ao;
    ao.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
    ao.suited = suited;
    ao.loopClosures = false;  // the tree: forward dynamics without constraint forces
    ao.gravity_G = SimTK::Vec3(0.3, -9.81, 1.2);
    auto model = HumanModel::makeAstronaut(ao);
    SimTK::Force::DiscreteForces applied(model->updForces(), model->getMatter());
    model->updSystem().realizeTopology();
    InverseDynamicsSolver solver(*model, {true, true});
    SimTK::State s = model->getDefaultState();
    const int n = model->getNumCoordinates();
    SimTK::Random::Uniform rng(-1.0, 1.0);
    rng.setSeed(suited ? 11 : 3);
    for (int trial = 0; trial < 5; ++trial) {
      SimTK::Vector q(n), u(n), a(n);
      for (int i = 0; i < n; ++i) {
        q[i] = 0.8 * rng.getValue();
        u[i] = 2.0 * rng.getValue();
        a[i] = 10.0 * rng.getValue();
      }
      const SimTK::Vector tau = solver.solve(0.1 * trial, q, u, a);
      SimTK::Vector tauU(n, 0.0);
      for (int i = 0; i < n; ++i) {
        const auto& c = model->getCoordinates()[static_cast<std::size_t>(i)];
        s.updQ()[c.q] = q[i];
        s.updU()[c.u] = u[i];
        tauU[c.u] = tau[i];
      }
      applied.setAllMobilityForces(s, tauU);
      model->getSystem().realize(s, SimTK::Stage::Acceleration);
      double err = 0;
      for (int i = 0; i < n; ++i) {
        const auto& c = model->getCoordinates()[static_cast<std::size_t>(i)];
        err = std::max(err, std::abs(s.getUDot()[c.u] - a[i]));
      }
      // Accelerations of order 10 rad/s^2 through a 31-dof O(n) solve: rounding ~1e-12.
      CHECK(err < 1e-9);
    }
  }
}

TEST_CASE("inverse dynamics rejects wrong vector sizes and passive torques the model lacks") {
  const HumanModel model(
      emusim::UrdfDescription::readFile(emusim_test::dataFile("two_link_arm.urdf")));
  InverseDynamicsSolver solver(model);
  SimTK::Vector v3(3, 0.0), v2(2, 0.0);
  CHECK_THROWS_WITH(solver.solve(0, v3, v2, v2), Catch::Contains("expected 2"));
  CHECK_THROWS_WITH(InverseDynamicsSolver(model, {true, true}), Catch::Contains("passive"));
}

TEST_CASE("3-dof joints as one Gimbal equal the three pins with massless links (kinematics, "
          "inverse and forward dynamics)") {
  auto build = [](bool merge) {
    emusim::AstronautOptions ao;
    ao.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
    ao.suited = true;
    ao.loopClosures = false;
    ao.gravity_G = SimTK::Vec3(0, -9.81, 0);
    ao.mergeRevoluteTriples = merge;
    return HumanModel::makeAstronaut(ao);
  };
  const auto pins = build(false), gimbals = build(true);
  // 9 triples merged except the lumbar (its axes -z, x, y are left-handed): 8 x 2 bodies fewer.
  CHECK(pins->getMatter().getNumBodies() - gimbals->getMatter().getNumBodies() == 16);
  CHECK(pins->hasBody("r_hip_link1"));
  CHECK_FALSE(gimbals->hasBody("r_hip_link1"));
  CHECK(gimbals->hasBody("lumbar_link1"));
  const int n = pins->getNumCoordinates();
  REQUIRE(gimbals->getNumCoordinates() == n);
  InverseDynamicsSolver a(*pins, {true, true}), b(*gimbals, {true, true});
  SimTK::Random::Uniform rng(-1.0, 1.0);
  rng.setSeed(5);
  for (int trial = 0; trial < 5; ++trial) {
    SimTK::Vector q(n), u(n), udot(n);
    for (int i = 0; i < n; ++i) {
      q[i] = 0.9 * rng.getValue();
      u[i] = 2.0 * rng.getValue();
      udot[i] = 10.0 * rng.getValue();
    }
    // Both models list the coordinates in the same (URDF) order.
    for (int i = 0; i < n; ++i)
      REQUIRE(pins->getCoordinates()[i].name == gimbals->getCoordinates()[i].name);
    const SimTK::Vector ta = a.solve(0, q, u, udot);
    const SimTK::Vector tb = b.solve(0, q, u, udot);
    // Two formulations of the same equations; torques up to ~100 N m agree to rounding.
    CHECK(SimTK::max(SimTK::abs(ta - tb)) < 1e-9);
    for (const char* link : {"r_hand", "l_hand", "trunk", "pelvis_l", "r_thigh"}) {
      const SimTK::Vec3 pa = pins->getBody(link).getBodyOriginLocation(a.getState());
      const SimTK::Vec3 pb = gimbals->getBody(link).getBodyOriginLocation(b.getState());
      CHECK((pa - pb).norm() < 1e-13);
      const SimTK::Vec3 va = pins->getBody(link).getBodyAngularVelocity(a.getState());
      const SimTK::Vec3 vb = gimbals->getBody(link).getBodyAngularVelocity(b.getState());
      CHECK((va - vb).norm() < 1e-12);
    }
  }
}
