// calcEnergyBalance (EnergyBalance.h) on small TaskResults built by hand (issue 25): every term
// against trapezoids computed by hand, the suit's term included, so that a balance that drops or
// mis-signs a term fails here and not only in a task run's validity check.
// Tolerance 1e-12 J: each term is a sum of a handful of products of doubles of order 1-10 (a few
// ulps, ~1e-15 J, of rounding); the inputs are multiples of 1/4, so the sums are in fact exact.
#include "emusim/foundation/Error.h"
#include "emusim/tasks/EnergyBalance.h"
#include "emusim/tasks/TaskResult.h"

#include <catch2/catch.hpp>

using emusim::calcEnergyBalance;
using emusim::EnergyBalance;
using emusim::TaskResult;

namespace {

constexpr double kTol_J = 1e-12;

// Within kTol_J of `want`, absolutely (Approx's default relative epsilon, ~1e-5, is turned off).
Approx joules(double want) { return Approx(want).epsilon(0.0).margin(kTol_J); }

// Three frames at t = 0, 0.5, 1.5 s (unequal steps: dt = 0.5 s, then 1 s), two coordinates.
TaskResult threeFrames() {
  TaskResult r;
  r.task = "synthetic";
  r.condition = "by_hand";
  r.coordinates = {"a", "b"};
  r.time_s = {0.0, 0.5, 1.5};
  r.jointTorque_Nm = {{2.0, -1.0}, {4.0, 3.0}, {1.0, 0.5}};
  r.u_radPerS = {{1.0, 2.0}, {0.5, -2.0}, {-1.0, 4.0}};
  r.q_rad = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};  // not used by the balance
  r.kineticEnergy_J = {1.0, 7.0, 0.25};
  r.suitWork_J = {0.5, 2.0, 3.0};
  r.environmentPower_W = {-2.0, 1.0, 3.0};
  return r;
}

}  // namespace

TEST_CASE("Energy balance: every term is the hand-computed trapezoid") {
  const EnergyBalance e = calcEnergyBalance(threeFrames());
  // Joint power sum_i tau_i u_i per frame: 2*1 - 1*2 = 0; 4*0.5 + 3*(-2) = -4; 1*(-1) + 0.5*4 = 1.
  // Joint work: 0.5 * 0.5 * (0 - 4) + 0.5 * 1 * (-4 + 1) = -1 - 1.5 = -2.5 J.
  CHECK(e.jointEnergyNet_J == joules(-2.5));
  // Environment: 0.5 * 0.5 * (-2 + 1) + 0.5 * 1 * (1 + 3) = -0.25 + 2 = 1.75 J.
  CHECK(e.environmentWork_J == joules(1.75));
  // Kinetic energy and suit work: last minus first frame (the middle frames do not count).
  CHECK(e.kineticEnergyChange_J == joules(0.25 - 1.0));
  CHECK(e.suitWork_J == joules(3.0 - 0.5));
  // Residual: jointWork - (dKE + suitWork - environmentWork) = -2.5 - (-0.75 + 2.5 - 1.75) = -2.5 J.
  CHECK(e.residual_J == joules(-2.5));
}

TEST_CASE("Energy balance: a suit that absorbs all the joint work balances it exactly") {
  TaskResult r = threeFrames();
  // Joint power 4, 2, 6 W: work 0.5 * 0.5 * (4 + 2) + 0.5 * 1 * (2 + 6) = 1.5 + 4 = 5.5 J.
  r.jointTorque_Nm = {{2.0, 1.0}, {1.0, 1.0}, {2.0, 1.0}};
  r.u_radPerS = {{1.0, 2.0}, {0.5, 1.5}, {2.0, 2.0}};
  r.kineticEnergy_J = {3.0, 4.5, 3.0};        // moves, but ends where it started: dKE = 0
  r.environmentPower_W = {0.0, 0.0, 0.0};     // no gravity or environment work
  r.suitWork_J = {10.0, 11.5, 15.5};          // the suit takes all 5.5 J
  const EnergyBalance e = calcEnergyBalance(r);
  CHECK(e.jointEnergyNet_J == joules(5.5));
  CHECK(e.kineticEnergyChange_J == joules(0.0));
  CHECK(e.environmentWork_J == joules(0.0));
  CHECK(e.suitWork_J == joules(5.5));
  CHECK(e.residual_J == joules(0.0));  // without the suit's term it would be 5.5 J

  // An unsuited result (no suit work series) has no suit term: the same joint work is then the
  // residual.
  r.suitWork_J.clear();
  const EnergyBalance unsuited = calcEnergyBalance(r);
  CHECK(unsuited.suitWork_J == 0.0);
  CHECK(unsuited.residual_J == joules(5.5));
}

TEST_CASE("Energy balance: environment work enters with its sign") {
  TaskResult r = threeFrames();
  // No joint power, no kinetic-energy change, no suit: the residual is +environment work.
  r.jointTorque_Nm = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  r.kineticEnergy_J = {2.0, 2.0, 2.0};
  r.suitWork_J = {0.0, 0.0, 0.0};
  r.environmentPower_W = {-4.0, -4.0, -2.0};  // absorbed (friction): 0.25 * -8 + 0.5 * -6 = -5 J
  const EnergyBalance e = calcEnergyBalance(r);
  CHECK(e.environmentWork_J == joules(-5.0));
  CHECK(e.residual_J == joules(-5.0));  // 0 - (0 + 0 - (-5)) = -5 J
}

TEST_CASE("Energy balance: fewer than 2 frames or a short series is refused") {
  TaskResult one = threeFrames();
  one.time_s.resize(1);
  one.jointTorque_Nm.resize(1);
  one.kineticEnergy_J.resize(1);
  one.environmentPower_W.resize(1);
  CHECK_THROWS_AS(calcEnergyBalance(one), emusim::Error);
  TaskResult shortKe = threeFrames();
  shortKe.kineticEnergy_J.pop_back();
  CHECK_THROWS_WITH(calcEnergyBalance(shortKe), Catch::Contains("incomplete series"));
}
