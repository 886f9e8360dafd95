#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "test_support.h"

#include <catch2/catch.hpp>

using namespace emusim;
using emusim::test::TempFile;
using Catch::Matchers::Contains;

TEST_CASE("MajorLoop loads the shipped elbow loop with its provenance") {
  const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop("elbow"));
  REQUIRE(loop.angles_rad().size() == 9);
  CHECK(loop.minAngle_rad() == 0.0);
  CHECK(loop.maxAngle_rad() == Approx(115 * kRadPerDeg).epsilon(1e-15));
  CHECK(loop.negativeSaturation_Nm() == -2.0);
  CHECK(loop.positiveSaturation_Nm() == 15.0);
  bool tagged = false;
  for (const auto& line : loop.provenance()) tagged = tagged || line.find("PLACEHOLDER_ESTIMATE") != std::string::npos;
  CHECK(tagged);
  // The interpolated branches pass through every tabulated value exactly.
  for (std::size_t i = 0; i < 9; ++i) {
    CHECK(loop.increasingTorque_Nm(loop.angles_rad()[i]) == loop.increasingTorques_Nm()[i]);
    CHECK(loop.decreasingTorque_Nm(loop.angles_rad()[i]) == loop.decreasingTorques_Nm()[i]);
  }
}

TEST_CASE("MajorLoop area equals a fine trapezoid integration of the two branches") {
  for (const char* joint : {"elbow", "shoulder", "knee"}) {
    const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop(joint));
    const int n = 200000;
    const double h = (loop.maxAngle_rad() - loop.minAngle_rad()) / n;
    double area = 0;
    for (int k = 0; k < n; ++k) {
      const double a = loop.minAngle_rad() + k * h, b = a + h;
      area += 0.5 * h * ((loop.increasingTorque_Nm(a) - loop.decreasingTorque_Nm(a)) +
                         (loop.increasingTorque_Nm(b) - loop.decreasingTorque_Nm(b)));
    }
    // Trapezoid error h^2/12 * int|f''| with h ~ 1e-5 rad: below 1e-9 J.
    CHECK(loop.loopArea_J() == Approx(area).margin(1e-9));
    CHECK(loop.loopArea_J() > 0.0);
  }
}

TEST_CASE("MajorLoop rejects a bad file with its name, line and value") {
  const std::string header = "angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n";
  {
    TempFile f("unsorted.csv", "# c\n" + header + "0,-2,-2\n30,1,-1\n20,2,0\n40,5,5\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()),
                      Contains(f.path() + ":5") && Contains("increase strictly") && Contains("20"));
  }
  {
    TempFile f("open_end.csv", header + "0,-2,-2\n30,1,-1\n60,5,4\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()), Contains(f.path() + ":4") && Contains("must meet"));
  }
  {
    TempFile f("counterclockwise.csv", header + "0,-2,-2\n30,-1,1\n60,5,5\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()),
                      Contains(f.path() + ":3") && Contains("below the decreasing branch"));
  }
  {
    TempFile f("missing.csv", "angle_deg,torque_increasing_Nm\n0,1\n1,2\n2,3\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()), Contains("missing column 'torque_decreasing_Nm'"));
  }
  {
    TempFile f("nan.csv", header + "0,-2,-2\n30,nan,-1\n60,5,5\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()), Contains(f.path() + ":3") && Contains("not finite"));
  }
  {
    TempFile f("short.csv", header + "0,-2,-2\n60,5,5\n");
    CHECK_THROWS_WITH(MajorLoop::fromCsvFile(f.path()), Contains("at least 3 angles"));
  }
  CHECK_THROWS_AS(MajorLoop::fromCsvFile("/nonexistent/elbow.csv"), Error);
}
