// LoopClosure: the astronaut's pelvis weld is read as declared; malformed files are rejected
// naming file, line and element.
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/LoopClosure.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

using emusim::LoopClosure;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "humanmodel_test_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("astronaut loop closure: right and left pelvis halves welded, frames one hip width "
          "apart") {
  const auto all = LoopClosure::readFile(emusim_test::astronautFile("loop_closures.xml"));
  REQUIRE(all.size() == 1);
  CHECK(all[0].name == "pelvis_closure");
  CHECK(all[0].link1 == "pelvis_r");
  CHECK(all[0].link2 == "pelvis_l");
  // Hip joint centres 0.175 m apart [E]: the left hip is 0.175 m toward -z (left) of the right.
  CHECK(all[0].X_L1F.p_m[2] == Approx(-0.175).margin(1e-15));
  CHECK(all[0].X_L1F.quaternion_wxyz[0] == 1.0);
  CHECK(all[0].X_L2M.p_m == std::array<double, 3>{{0, 0, 0}});
}

TEST_CASE("loop closure rpy follows the URDF convention (same quaternion as urdfdom)") {
  const auto p = emusim::makeUrdfPose({{0, 0, 0}}, {{0.0, 0.0, M_PI / 2}});
  // Yaw of 90 deg about z: q = (cos 45, 0, 0, sin 45).
  CHECK(p.quaternion_wxyz[0] == Approx(std::sqrt(0.5)).margin(1e-15));
  CHECK(p.quaternion_wxyz[3] == Approx(std::sqrt(0.5)).margin(1e-15));
}

TEST_CASE("malformed loop-closure files are rejected with file, line and element") {
  const std::string a = writeTemp("lc1.xml", "<loop_closures>\n  <ball name='x' link1='a' link2='b'/>\n</loop_closures>\n");
  CHECK_THROWS_WITH(LoopClosure::readFile(a), Catch::Contains(a + ":2") && Catch::Contains("<weld>"));
  const std::string b = writeTemp("lc2.xml", "<loop_closures>\n  <weld name='x' link1='a'/>\n</loop_closures>\n");
  CHECK_THROWS_WITH(LoopClosure::readFile(b), Catch::Contains("'link2'"));
  const std::string c = writeTemp("lc3.xml", "<loop_closures>\n <weld name='x' link1='a' link2='b'><origin1 xyz='0 0'/></weld>\n</loop_closures>\n");
  CHECK_THROWS_WITH(LoopClosure::readFile(c), Catch::Contains("'xyz'") && Catch::Contains("3"));
  const std::string d = writeTemp("lc4.xml", "<closures/>\n");
  CHECK_THROWS_WITH(LoopClosure::readFile(d), Catch::Contains("<loop_closures>"));
  CHECK_THROWS_WITH(LoopClosure::readFile("no_such.xml"), Catch::Contains("no_such.xml"));
  for (const auto& p : {a, b, c, d}) std::remove(p.c_str());
}
