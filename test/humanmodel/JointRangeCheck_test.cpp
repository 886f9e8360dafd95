// JointRangeCheck: the URDF ranges on a posture and on every frame of a motion, with the likely
// cause of a violation named (issue 18).
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/JointRangeCheck.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using emusim::AstronautOptions;
using emusim::HumanModel;
using emusim::JointRangeCheck;
using emusim::kRadPerDeg;
using Catch::Contains;

namespace {
std::unique_ptr<HumanModel> astronaut() {
  AstronautOptions o;
  o.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
  return HumanModel::makeAstronaut(o);
}
}  // namespace

TEST_CASE("JointRangeCheck: a motion inside the ranges passes, and the worst frame outside is named with its cause") {
  const auto m = astronaut();
  const JointRangeCheck check(*m);
  const std::vector<std::string> names{"r_knee_flexion", "r_elbow_flexion", "not_a_coordinate"};
  const std::vector<double> t{0.0, 0.01, 0.02};
  // The knee's range is [0, 130] deg, the elbow's [0, 150] deg (models/astronaut/astronaut.urdf,
  // radians to 12 digits: 1e-9 deg inside the bounds is inside).
  std::vector<std::vector<double>> q{{47 * kRadPerDeg, 5 * kRadPerDeg, 1e9},
                                     {(130 - 1e-9) * kRadPerDeg, 0.0, -1e9},
                                     {60 * kRadPerDeg, (150 - 1e-9) * kRadPerDeg, 0.0}};
  CHECK_FALSE(check.check(names, t, q, 0.0));  // the bounds themselves are in; unknown columns are not read
  CHECK(check.maxExcess_rad(names, q) == 0.0);

  SECTION("degrees read as radians: the knee at 47 'rad'") {
    q[1][0] = 47.0;
    const auto v = check.check(names, t, q, JointRangeCheck::kStopAllowance_rad);
    REQUIRE(v);
    CHECK(v->coordinate == "r_knee_flexion");
    CHECK(v->frame == 1);
    CHECK(v->message() == "coordinate 'r_knee_flexion' at frame 1 (t = 0.01 s) is 2693 deg, outside its range "
                          "[0, 130] deg + 5 deg stop allowance (likely cause: degrees read as radians; check the "
                          "file's inDegrees header)");
    // 47 rad is 2693 deg: 2563 deg beyond the upper bound.
    CHECK(check.maxExcess_rad(names, q) == Approx(47.0 - 2.26892802759).epsilon(1e-14));  // the URDF bound as written
  }
  SECTION("an elbow wrapped by whole turns (the shipped map's -1343 deg) is named as a wrap") {
    q[2][1] = (100.0 - 4 * 360.0) * kRadPerDeg;  // -1340 deg: 100 deg less four turns
    const auto v = check.check(names, t, q, JointRangeCheck::kStopAllowance_rad);
    REQUIRE(v);
    CHECK_THAT(v->message(), Contains("r_elbow_flexion' at frame 2") && Contains("wrapped by -4 whole turn(s)"));
  }
  SECTION("a hyperextended elbow beyond the stop allowance fails; within it passes") {
    q[0][1] = -4.9 * kRadPerDeg;
    CHECK_FALSE(check.check(names, t, q, JointRangeCheck::kStopAllowance_rad));
    CHECK(check.check(names, t, q, 0.0));
    q[0][1] = -57 * kRadPerDeg;  // the mirror branch seen on the shipped map
    const auto v = check.check(names, t, q, JointRangeCheck::kStopAllowance_rad);
    REQUIRE(v);
    CHECK(v->frame == 0);
    CHECK(v->value_rad == Approx(-57 * kRadPerDeg));
    CHECK(check.maxExcess_rad(names, q) == Approx(57 * kRadPerDeg));
  }
  SECTION("a NaN angle is out of range, never silently in") {
    q[1][1] = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(check.check(names, t, q, 1.0));
    CHECK(std::isnan(check.maxExcess_rad(names, q)));
  }
}

TEST_CASE("JointRangeCheck: the worst coordinate of a State, the astronaut's default State inside every range") {
  const auto m = astronaut();
  const JointRangeCheck check(*m);
  SimTK::State s = m->getDefaultState();
  // Every coordinate at 0 is inside its range except those whose range excludes 0; none does
  // here (e.g. the knee's lower bound is 0 itself).
  CHECK_FALSE(check.check(s, 0.0));
  const HumanModel::Coordinate* elbow = nullptr;
  for (const auto& c : m->getCoordinates())
    if (c.name == "l_elbow_flexion") elbow = &c;
  REQUIRE(elbow);
  s.updQ()[elbow->q] = 3.0;  // 171.9 deg: 21.9 deg past the 150 deg bound
  const auto v = check.check(s, JointRangeCheck::kStopAllowance_rad);
  REQUIRE(v);
  CHECK(v->coordinate == "l_elbow_flexion");
  CHECK(v->upper_rad == Approx(150 * kRadPerDeg).epsilon(1e-12));
  // The shipped map's shoulder at 779.9 deg: two turns off, and 13.6 deg if its 13.6 "rad" were
  // degrees. One angle cannot tell the two apart: both causes are named.
  s.updQ()[elbow->q] = 1.0;
  for (const auto& c : m->getCoordinates())
    if (c.name == "r_shoulder_flexion") s.updQ()[c.q] = 779.9 * kRadPerDeg;
  const auto w = check.check(s, JointRangeCheck::kStopAllowance_rad);
  REQUIRE(w);
  CHECK_THAT(w->message(), Contains("is 779.9 deg") && Contains("degrees read as radians") &&
                               Contains("; or the angle is wrapped by 2 whole turn(s)"));
}
