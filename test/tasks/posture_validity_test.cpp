// Physically valid results or a clear failure (issue 18): the assembled start inside every
// joint's range and on the physiological branch at the workspace map's offset grasps, a run that
// leaves a range refused with the numbers, and the validity checks themselves.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/JointRangeCheck.h"
#include "emusim/tasks/HandwheelTask.h"
#include "emusim/tasks/PayloadTaskOptions.h"
#include "emusim/tasks/ResultValidity.h"
#include "emusim/tasks/TaskRunner.h"

#include "OneSecondWheel.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {

PayloadTaskOptions spartanAt(double x_m, double y_m, const char* condition) {
  PayloadTaskOptions o;
  o.payload.graspOffsetX_m = x_m;
  o.payload.graspOffsetY_m = y_m;
  return o.withCondition(condition);
}

// Every coordinate of the start inside its range (the assembler's slack only), and the elbows
// flexed, not wrapped nor hyperextended.
void requireStartInRange(const TaskRunner& runner) {
  const HumanModel& m = runner.scene().human();
  const SimTK::State s = runner.stateAtStart();
  const auto v = JointRangeCheck(m).check(s, JointRangeCheck::kAssemblySlack_rad);
  INFO((v ? v->message() : std::string("in range")));
  CHECK_FALSE(v);
  for (const HumanModel::Coordinate& c : m.getCoordinates())
    if (c.hasScalarQ) CHECK(std::abs(s.getQ()[c.q]) < 2 * kPi);
  for (const char* elbow : {"r_elbow_flexion", "l_elbow_flexion"}) CHECK(m.getQ(s, elbow) > 0);
}

}  // namespace

TEST_CASE("Map cell (-0.20, -0.05) m, rigid suited: a hyperextended-elbow cell of the shipped map is now "
          "assembled flexed and gives a valid result") {
  // Landed main: the Assembler returned the right elbow at -816.5 deg (-96.5 deg after two turns).
  const PayloadTaskOptions o = spartanAt(-0.20, -0.05, "rigid_suited");
  const auto task = o.makeTask();
  const TaskRunner runner(*task, o);
  requireStartInRange(runner);
  const TaskResult r = runner.run();
  for (const ValidityCheck& c : r.validity) {
    INFO(c.name << " = " << c.value << ", tolerance " << c.tolerance);
    CHECK(c.pass());
  }
  // The start is the nearest in-range posture to the thesis's (elbow 5 deg): a flexed elbow
  // that brings the hands 0.2 m nearer the body.
  const double elbow_deg = runner.scene().human().getQ(runner.stateAtStart(), "r_elbow_flexion") * kDegPerRad;
  CHECK(elbow_deg > 30);
  CHECK(elbow_deg < 150);
}

TEST_CASE("Map cell (-0.20, +0.10) m, rigid suited: the start is in range (landed main: shoulder 779.9 deg, "
          "elbow -1343.4 deg); the pull then bends a wrist past its range and the run is refused") {
  const PayloadTaskOptions o = spartanAt(-0.20, 0.10, "rigid_suited");
  const auto task = o.makeTask();
  const TaskRunner runner(*task, o);
  requireStartInRange(runner);
  CHECK_THROWS_WITH(runner.run(), Contains("invalid result of task spartan_payload rigid_suited") &&
                                      Contains("max_range_excess_deg") && Contains("wrist_flexion") &&
                                      Contains("outside its range [-70, 80] deg + 5 deg stop allowance"));
  // For diagnosis, the same run without refusal carries its failed verdict.
  PayloadTaskOptions diagnose = o;
  diagnose.refuseInvalid = false;
  const TaskRunner second(*task, diagnose);
  const TaskResult r = second.run();
  REQUIRE(r.validity.size() == 5);
  CHECK(r.validity[0].name == "max_range_excess_deg");
  CHECK_FALSE(r.validity[0].pass());
  CHECK(r.validity[0].value > 5.0);
  for (std::size_t i = 1; i < r.validity.size(); ++i) CHECK(r.validity[i].pass());
}

TEST_CASE("Map cell (-0.30, +0.10) m, rigid suited: reachable, but no posture inside the ranges places the "
          "hands; the scene is refused naming the joints at their limits") {
  // Landed main: 62.7 J of total work from a wrapped posture.
  const PayloadTaskOptions o = spartanAt(-0.30, 0.10, "rigid_suited");
  const auto task = o.makeTask();
  CHECK_THROWS_WITH(TaskRunner(*task, o), Contains("task spartan_payload rigid_suited: no posture inside the joint "
                                                   "ranges places the hands at the task's start") &&
                                              Contains("wrist_flexion at -70 deg (range [-70, 80])"));
}

TEST_CASE("The thesis's grasp (offset 0): the assembly leaves the file's posture exactly as it is") {
  for (const char* condition : {"rigid_suited", "compliant_unsuited"}) {
    const PayloadTaskOptions o = spartanAt(0, 0, condition);
    PayloadTaskOptions asIs = o;
    asIs.equilibriumStart = false;  // the assembled posture itself, not the settled one
    const auto task = asIs.makeTask();
    const TaskRunner runner(*task, asIs);
    const HumanModel& m = runner.scene().human();
    const SimTK::State s = runner.stateAtStart();
    // initial_posture.xml: shoulder 90, elbow 5, knee 47 deg, to the last bit.
    CHECK(m.getQ(s, "r_shoulder_flexion") == 90 * kRadPerDeg);
    CHECK(m.getQ(s, "r_elbow_flexion") == 5 * kRadPerDeg);
    CHECK(m.getQ(s, "r_knee_flexion") == 47 * kRadPerDeg);
  }
}

TEST_CASE("assessValidity: each check against its tolerance, NaN and a large energy residual failing") {
  TaskResult r;
  r.task = "t";
  r.condition = "rigid_unsuited";
  r.coordinates = {"r_elbow_flexion"};
  r.time_s = {0.0, 0.1};
  r.q_rad = {{0.5}, {0.6}};
  r.u_radPerS = {{1.0}, {1.0}};
  r.jointTorque_Nm = {{2.0}, {2.0}};  // 0.2 J of joint work over 0.1 s
  r.graspError_m = {0, 1e-7};
  r.constraintError = {0, 0};
  r.unactuatedResidual = {0, 0};
  r.kineticEnergy_J = {0, 0.2};  // the joint work went into kinetic energy: the balance closes
  r.suitWork_J = {0, 0};
  r.environmentPower_W = {0, 0};
  AstronautOptions ao;
  ao.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
  const auto model = HumanModel::makeAstronaut(ao);
  const JointRangeCheck ranges(*model);
  ResultValidity v = assessValidity(r, ranges);
  CHECK(v.valid());
  CHECK(v.failure("t", "rigid_unsuited").empty());
  // The floor: 1 mJ, as 1 % of 0.2 J is 2 mJ: the tolerance is the larger, 2 mJ.
  CHECK(v.checks[4].tolerance == Approx(0.002));
  SECTION("a kinetic energy the joints did not supply: the energy residual fails") {
    r.kineticEnergy_J = {0, 0.1};  // residual 0.1 J of 0.2 J
    v = assessValidity(r, ranges);
    CHECK_FALSE(v.valid());
    CHECK_THAT(v.failure("t", "c"), Contains("abs_energy_residual_J = 0.1 exceeds its tolerance 0.002"));
  }
  SECTION("a grasp 2 um off and a NaN residual fail") {
    r.graspError_m[1] = 2e-6;
    r.unactuatedResidual[0] = std::nan("");
    v = assessValidity(r, ranges);
    CHECK_FALSE(v.checks[1].pass());
    CHECK_FALSE(v.checks[3].pass());
    CHECK_THAT(v.failure("t", "c"), Contains("max_grasp_error_m = 2e-06 exceeds its tolerance 1e-06") &&
                                        Contains("max_unactuated_residual = nan"));
  }
  SECTION("a NaN torque: the energy balance cannot be formed, the check fails and nothing throws") {
    r.jointTorque_Nm[1][0] = std::nan("");
    REQUIRE_NOTHROW(v = assessValidity(r, ranges));
    CHECK_FALSE(v.checks[4].pass());
    CHECK_THAT(v.failure("t", "c"), Contains("abs_energy_residual_J = nan"));
  }
  SECTION("an elbow at -10 deg: 10 deg beyond the range, 5 deg beyond the allowance") {
    r.q_rad[1][0] = -10 * kRadPerDeg;
    v = assessValidity(r, ranges);
    CHECK(v.checks[0].value == Approx(10.0));
    CHECK_THAT(v.failure("t", "c"), Contains("max_range_excess_deg = 10 exceeds its tolerance 5") &&
                                        Contains("coordinate 'r_elbow_flexion' at frame 1"));
  }
}

TEST_CASE("A step budget stops a motion the integrator cannot follow, naming how far it got") {
  const HandwheelParameters p = emusim_test::oneSecondWheel();  // about 400 steps, rigid
  const HandwheelTask task(p, "wheel");
  TaskOptions o;
  o.maxIntegratorSteps = 30;
  const TaskRunner runner(task, o);
  CHECK_THROWS_WITH(runner.run(), Contains("task wheel rigid_unsuited: the kinematic phase failed near t = ") &&
                                      Contains("the integrator took more than its budget of 30 steps and reached only t = ") &&
                                      Contains("s of 1.000000 s"));
  o.maxIntegratorSteps = 0;  // the default budget: 20000 + 2000 per second
  CHECK_NOTHROW(TaskRunner(task, o).run());
}
