#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/EverettSurface.h"
#include "emusim/suitmodel/TransitionFamily.h"
#include "test_support.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace emusim;
using emusim::test::TempFile;
using Catch::Matchers::Contains;

TEST_CASE("Power-law reversal curves start on the increasing branch, end at saturation, stay in the loop") {
  for (const char* joint : {"elbow", "shoulder", "knee"}) {
    const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop(joint));
    const TransitionFamily family = TransitionFamily::generate(loop);
    const double span_deg = (loop.maxAngle_rad() - loop.minAngle_rad()) * kDegPerRad;
    CHECK(family.curves().size() == static_cast<std::size_t>(std::ceil(span_deg / 2.0 - 1e-9)));
    for (const ReversalCurve& c : family.curves()) {
      CHECK(c.torque_Nm.back() == Approx(loop.increasingTorque_Nm(c.reversal_rad)).margin(1e-12));
      CHECK(c.torque_Nm.front() == loop.negativeSaturation_Nm());
      for (std::size_t j = 0; j < c.angle_rad.size(); ++j) {
        CHECK(c.torque_Nm[j] >= loop.decreasingTorque_Nm(c.angle_rad[j]) - 1e-12);
        CHECK(c.torque_Nm[j] <= loop.increasingTorque_Nm(c.angle_rad[j]) + 1e-12);
      }
    }
    // The curve reversing at the maximum angle is the major decreasing branch.
    const ReversalCurve& major = family.curves().back();
    CHECK(major.reversal_rad == loop.maxAngle_rad());
    for (std::size_t j = 0; j < major.angle_rad.size(); ++j)
      CHECK(major.torque_Nm[j] == Approx(loop.decreasingTorque_Nm(major.angle_rad[j])).margin(1e-12));
  }
}

TEST_CASE("The thesis's Appendix A construction: valid on the elbow loop, rejected on shoulder and knee") {
  FamilyOptions thesis;
  thesis.construction = FamilyConstruction::ThesisAppendixA;
  const MajorLoop elbow = MajorLoop::fromCsvFile(test::shippedLoop("elbow"));
  const TransitionFamily family = TransitionFamily::generate(elbow, thesis);
  REQUIRE(family.curves().size() == 9);  // 8 generated curves + the decreasing branch
  // Highest curve breaks off first, near (max - min) / (curves + 1) = 12.8 deg.
  CHECK(family.curves().front().reversal_rad * kDegPerRad == Approx(18.79).margin(0.01));
  CHECK_NOTHROW(EverettSurface::fromFamily(family));
  // Its constant slope increment ignores that the loop narrows toward the maximum angle:
  // near the top, curves reversing higher are steeper, violating eq. 3.11.
  for (const char* joint : {"shoulder", "knee"}) {
    const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop(joint));
    CHECK_THROWS_WITH(EverettSurface::fromFamily(TransitionFamily::generate(loop, thesis)),
                      Contains("negative Preisach density") && Contains("cell alpha"));
  }
}

TEST_CASE("A family breaking the validity rule is rejected, naming the cell") {
  // Zero width up to 10 deg, then a wide loop: width(a)/(a - min)^p grows, so mu < 0.
  const MajorLoop loop = MajorLoop::fromTable("late_loop", {0, 10, 20, 30}, {0, 0, 6, 10}, {0, 0, 1, 10});
  CHECK_THROWS_WITH(EverettSurface::fromFamily(TransitionFamily::generate(loop)),
                    Contains("late_loop") && Contains("negative Preisach density"));
}

TEST_CASE("A loop whose increasing branch falls is rejected (rising legs would lose torque)") {
  const MajorLoop loop = MajorLoop::fromTable("dip", {0, 10, 20, 30}, {0, 6, 4, 10}, {0, 1, 2, 10});
  CHECK_THROWS_WITH(EverettSurface::fromFamily(TransitionFamily::generate(loop)),
                    Contains("dip") && Contains("increasing branch falls"));
}

TEST_CASE("Family options out of range are rejected") {
  const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop("elbow"));
  FamilyOptions o;
  o.powerLawExponent = 0.5;
  CHECK_THROWS_WITH(TransitionFamily::generate(loop, o), Contains("powerLawExponent"));
  o = FamilyOptions{};
  o.curveSpacing_deg = 0;
  CHECK_THROWS_WITH(TransitionFamily::generate(loop, o), Contains("curveSpacing_deg"));
  o = FamilyOptions{};
  o.construction = FamilyConstruction::ThesisAppendixA;
  o.risetime = 1.0;
  CHECK_THROWS_WITH(TransitionFamily::generate(loop, o), Contains("risetime"));
}

TEST_CASE("Reversal curves written to CSV read back identically") {
  const TransitionFamily family = TransitionFamily::generate(MajorLoop::fromCsvFile(test::shippedLoop("knee")));
  TempFile f("family.csv");
  family.writeCsvFile(f.path());
  const TransitionFamily back = TransitionFamily::fromCsvFile(f.path());
  REQUIRE(back.curves().size() == family.curves().size());
  for (std::size_t k = 0; k < family.curves().size(); ++k) {
    CHECK(back.curves()[k].reversal_rad == Approx(family.curves()[k].reversal_rad).margin(1e-15));
    REQUIRE(back.curves()[k].torque_Nm.size() == family.curves()[k].torque_Nm.size());
    for (std::size_t j = 0; j < family.curves()[k].torque_Nm.size(); ++j)
      CHECK(back.curves()[k].torque_Nm[j] == family.curves()[k].torque_Nm[j]);  // 17 digits round-trip
  }
}

TEST_CASE("Bad reversal-curve files are rejected with file, line and curve") {
  const std::string header = "reversal_angle_deg,angle_deg,torque_Nm\n";
  {
    TempFile f("short_curve.csv", header + "10,0,-1\n10,10,1\n20,5,0\n20,20,3\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()),
                      Contains("curve reversing at 20 deg") && Contains("reach down to the family's minimum angle"));
  }
  {
    TempFile f("no_start.csv", header + "10,0,-1\n10,8,1\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()), Contains("must start at its reversal angle"));
  }
  {
    TempFile f("above.csv", header + "10,0,-1\n10,12,1\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()), Contains(f.path() + ":3") && Contains("lies above"));
  }
  {
    TempFile f("saturation.csv", header + "10,0,-1\n10,10,1\n20,0,-0.5\n20,20,3\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()), Contains("negative saturation"));
  }
  {
    TempFile f("repeat.csv", header + "10,0,-1\n10,5,0\n10,5,0.1\n10,10,1\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()), Contains(f.path() + ":4") && Contains("repeats angle"));
  }
  {
    TempFile f("columns.csv", "reversal_deg,angle_deg,torque_Nm\n10,0,-1\n");
    CHECK_THROWS_WITH(TransitionFamily::fromCsvFile(f.path()), Contains("missing column 'reversal_angle_deg'"));
  }
}
