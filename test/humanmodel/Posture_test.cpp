// Posture: the thesis's initial posture in our coordinates (Appendix E mapped; see the
// astronaut README), degrees converted to radians.
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/Posture.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

TEST_CASE("thesis initial posture: ankle 0, knee 47, hip 52, shoulder 90, elbow 5, wrist 0 deg, "
          "both sides") {
  const auto p = emusim::Posture::readFile(emusim_test::astronautFile("initial_posture.xml"));
  CHECK(p.name() == "thesis_initial");
  std::map<std::string, double> v(p.values_rad().begin(), p.values_rad().end());
  CHECK(v.size() == 12);
  const double d = M_PI / 180;
  for (const char* side : {"r_", "l_"}) {
    const std::string s = side;
    // Degrees times pi/180: one rounding -> 1e-15 rad.
    CHECK(v.at(s + "ankle_flexion") == Approx(0.0).margin(1e-15));
    CHECK(v.at(s + "knee_flexion") == Approx(47 * d).margin(1e-15));
    CHECK(v.at(s + "hip_flexion") == Approx(52 * d).margin(1e-15));
    CHECK(v.at(s + "shoulder_flexion") == Approx(90 * d).margin(1e-15));
    CHECK(v.at(s + "elbow_flexion") == Approx(5 * d).margin(1e-15));
    CHECK(v.at(s + "wrist_flexion") == Approx(0.0).margin(1e-15));
  }
  emusim::Posture q = p;
  q.set("r_knee_flexion", 0.5);
  q.set("lumbar_flexion", 0.1);
  CHECK(q.values_rad().size() == 13);
  CHECK_THROWS_WITH(emusim::Posture::readFile("no_such_posture.xml"),
                    Catch::Contains("no_such_posture.xml"));
}
