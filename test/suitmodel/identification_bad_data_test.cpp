// Dynamometer recordings the identification must refuse, each with a message saying what is wrong.
#include "SyntheticDynamometer.h"
#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/SuitJointIdentification.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {

test::SyntheticRecording elbowRun(const std::vector<double>& turning_deg, double sampleRate_Hz = 50.0) {
  test::AngleProgramme p;
  p.turning_deg = turning_deg;
  p.sampleRate_Hz = sampleRate_Hz;
  return test::synthesize(PreisachModel::fromMajorLoopFile(test::shippedLoop("elbow")), p, test::shippedSampleNoise());
}

void identify(const test::SyntheticRecording& r) {
  SuitJointIdentification::fromRecording(DynamometerRecording::fromSamples("bad.csv", r.time_s, r.angle_deg, r.torque_Nm));
}

}  // namespace

TEST_CASE("A recording without a reversal is refused") {
  CHECK_THROWS_WITH(identify(elbowRun({0, 115})), Contains("bad.csv: no reversal") && Contains("2 deg"));
  // Motion inside the reversal threshold is noise on one leg, not a reversal.
  CHECK_THROWS_WITH(identify(elbowRun({0, 115, 114, 115})), Contains("no reversal"));
}

TEST_CASE("A counter-clockwise loop (an active element, or a torque sign error) is refused") {
  // The same loop run backwards in time: the torque rising with the angle is the lower branch.
  test::SyntheticRecording r = elbowRun({0, 115, 0, 50, 0});
  std::reverse(r.angle_deg.begin(), r.angle_deg.end());
  std::reverse(r.torque_Nm.begin(), r.torque_Nm.end());
  CHECK_THROWS_WITH(identify(r), Contains("bad.csv: the torque-angle loop is traversed counter-clockwise"));
}

TEST_CASE("A torque without hysteresis is refused") {
  // A spring (0.1 N m/deg) with the same noise: the loop's area is noise only.
  test::SyntheticRecording r = elbowRun({0, 115, 0, 115, 0});
  test::GaussianNoise noise(7);
  for (std::size_t i = 0; i < r.torque_Nm.size(); ++i) r.torque_Nm[i] = 0.1 * r.trueAngle_deg[i] + 0.15 * noise.next();
  CHECK_THROWS_WITH(identify(r), Contains("bad.csv: the torque is not hysteretic") && Contains("standard errors"));
  // A constant torque without noise: zero area, zero standard error.
  std::fill(r.torque_Nm.begin(), r.torque_Nm.end(), 1.0);
  CHECK_THROWS_WITH(identify(r), Contains("bad.csv: the torque is not hysteretic: the enclosed area 0 J"));
  // Clockwise, but the torque falls with the angle (a spring pulling the wrong way).
  test::SyntheticRecording falling = elbowRun({0, 115, 0, 115, 0});
  for (std::size_t i = 0; i < falling.torque_Nm.size(); ++i) falling.torque_Nm[i] -= 0.3 * falling.trueAngle_deg[i];
  CHECK_THROWS_WITH(identify(falling), Contains("bad.csv: the torque at the highest angle") && Contains("is not above"));
}

TEST_CASE("Too few curves or points for a surface are refused, saying what is missing") {
  // Never comes down from the highest angle: no major decreasing branch.
  CHECK_THROWS_WITH(identify(elbowRun({0, 60, 0, 115})),
                    Contains("bad.csv: too few curves: no descent starts at the highest angle"));
  // Starts at the top; its only ascent starts from 30 deg, not from the bottom.
  CHECK_THROWS_WITH(identify(elbowRun({115, 30, 60, 0})), Contains("too few curves: no ascent starts at the lowest angle"));
  // A major cycle sampled at 0.5 Hz: about one sample per 40 deg.
  CHECK_THROWS_WITH(identify(elbowRun({0, 115, 0, 115, 0, 115, 0, 115, 0, 115, 0}, 0.5)),
                    Contains("too few points: the increasing branch has") && Contains("at least 3 are needed"));
}

TEST_CASE("Recordings with bad samples are refused with the file and line") {
  const std::string header = "# test\ntime_s,angle_deg,torque_Nm\n";
  std::string rows;
  for (int i = 0; i < 30; ++i) rows += std::to_string(i) + "," + std::to_string(i % 10) + ",0\n";
  {
    test::TempFile f("time.csv", header + "0.5,0,0\n" + rows);  // 0.5 then 0
    CHECK_THROWS_WITH(DynamometerRecording::readFile(f.path()), Contains("time.csv:4: time_s 0 does not follow 0.5"));
  }
  {
    test::TempFile f("nan.csv", header + rows + "31,nan,0\n");
    CHECK_THROWS_WITH(DynamometerRecording::readFile(f.path()), Contains("nan.csv:33") && Contains("not finite"));
  }
  {
    test::TempFile f("nocolumn.csv", "time_s,angle_deg\n0,1\n");
    CHECK_THROWS_WITH(DynamometerRecording::readFile(f.path()), Contains("missing column 'torque_Nm'"));
  }
  {
    test::TempFile f("short.csv", header + "0,0,0\n1,10,1\n");
    CHECK_THROWS_WITH(DynamometerRecording::readFile(f.path()), Contains("short.csv: too few samples: 2, at least 20"));
  }
}
