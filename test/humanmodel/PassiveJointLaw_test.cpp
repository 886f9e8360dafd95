// PassiveJointLaw: eq. 3.16 inside the range, stiff stops outside (both stop laws), energy.
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/PassiveJointLaw.h"

#include <catch2/catch.hpp>

#include <cmath>

using emusim::PassiveJointLaw;
using emusim::PassiveJointParameters;
using emusim::StopLaw;

namespace {
PassiveJointParameters params() {
  PassiveJointParameters p;
  p.coordinate = "test";
  p.k_Nm_per_rad = 2.0;
  p.b_Nms_per_rad = 0.5;
  p.qBias_rad = 0.4;
  p.qMin_rad = -0.2;
  p.qMax_rad = 1.0;
  p.kStop_Nm_per_rad = 200.0;
  return p;
}
}  // namespace

// Hand-computed values; all operations are a few roundings of exact decimals -> 1e-12 N m.
TEST_CASE("passive law inside the range: -k (q - q_bias) - b qdot") {
  const PassiveJointLaw law(params());
  CHECK(law.torque_Nm(0.4, 0.0) == Approx(0.0).margin(1e-12));
  CHECK(law.torque_Nm(0.9, 0.0) == Approx(-1.0).margin(1e-12));
  CHECK(law.torque_Nm(0.0, 2.0) == Approx(0.8 - 1.0).margin(1e-12));
  CHECK(law.torque_Nm(1.0, 0.0) == Approx(-1.2).margin(1e-12));   // at the stop: still inside
  CHECK(law.torque_Nm(-0.2, 0.0) == Approx(1.2).margin(1e-12));
}

TEST_CASE("passive law beyond the stops, continuous law: stop added to the inside law") {
  const PassiveJointLaw law(params(), StopLaw::Continuous);
  // q = 1.1: inside part -2 * 0.7 - 0.5 * 1 = -1.9; stop -200 * 0.1 = -20.
  CHECK(law.torque_Nm(1.1, 1.0) == Approx(-21.9).margin(1e-12));
  // q = -0.3: inside +1.4 - 0 ; stop -200 * (-0.1) = +20.
  CHECK(law.torque_Nm(-0.3, 0.0) == Approx(21.4).margin(1e-12));
  // Continuous at the limit (difference -> 0 with the distance beyond the stop).
  CHECK(law.torque_Nm(1.0 + 1e-12, 0.0) - law.torque_Nm(1.0 - 1e-12, 0.0) ==
        Approx(0).margin(1e-9));
}

TEST_CASE("passive law beyond the stops, thesis law (Appendix E): stop spring alone") {
  const PassiveJointLaw law(params(), StopLaw::Thesis);
  CHECK(law.torque_Nm(1.1, 1.0) == Approx(-20.0).margin(1e-12));   // no damping outside
  CHECK(law.torque_Nm(-0.3, 5.0) == Approx(20.0).margin(1e-12));
  CHECK(law.torque_Nm(0.5, 0.0) == Approx(-0.2).margin(1e-12));    // inside unchanged
  // The jump the thesis's law has at the upper limit: k (q_max - q_bias) = 1.2 N m.
  CHECK(law.torque_Nm(1.0 + 1e-12, 0.0) - law.torque_Nm(1.0 - 1e-12, 0.0) ==
        Approx(1.2).margin(1e-9));
}

TEST_CASE("passive law potential energy: zero at the bias, -dV/dq equals the undamped torque") {
  for (StopLaw stop : {StopLaw::Continuous, StopLaw::Thesis}) {
    const PassiveJointLaw law(params(), stop);
    CHECK(law.potentialEnergy_J(0.4) == 0.0);
    for (double q : {-0.5, -0.25, 0.1, 0.7, 1.05, 1.3}) {
      const double h = 1e-6;
      const double dV = (law.potentialEnergy_J(q + h) - law.potentialEnergy_J(q - h)) / (2 * h);
      // Central difference of a piecewise quadratic: exact up to rounding (~1e-8 here).
      CHECK(-dV == Approx(law.torque_Nm(q, 0.0)).margin(1e-7));
    }
  }
}

TEST_CASE("passive law rejects negative gains and an inverted range") {
  auto p = params();
  p.k_Nm_per_rad = -1;
  CHECK_THROWS_WITH(PassiveJointLaw(p), Catch::Contains("'test'") && Catch::Contains(">= 0"));
  p = params();
  p.qMin_rad = 2.0;
  CHECK_THROWS_WITH(PassiveJointLaw(p), Catch::Contains("q_min"));
}

TEST_CASE("passive joint file: one entry per astronaut coordinate, degrees converted") {
  const auto all = PassiveJointLaw::readFile(emusim_test::astronautFile("passive_joints.xml"));
  CHECK(all.size() == 31);
  bool found = false;
  for (const auto& p : all)
    if (p.coordinate == "r_elbow_flexion") {
      found = true;
      CHECK(p.k_Nm_per_rad == 2.0);
      CHECK(p.b_Nms_per_rad == 0.5);
      CHECK(p.qBias_rad == Approx(M_PI / 2).margin(1e-15));
      CHECK(p.qMax_rad == Approx(150 * M_PI / 180).margin(1e-15));
      CHECK(p.kStop_Nm_per_rad == 200.0);
      CHECK_THAT(p.source, Catch::Contains("[E]"));
    }
  CHECK(found);
}
