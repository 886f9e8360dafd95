#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "test_support.h"

#include <catch2/catch.hpp>

using namespace emusim;
using Catch::Matchers::Contains;

TEST_CASE("The shipped suit definition maps eight suit joints, sharing one model per loop") {
  const SuitDefinition suit = SuitDefinition::readFile(std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/emu/suit.csv");
  REQUIRE(suit.joints().size() == 8);
  const auto find = [&](const std::string& name) -> const SuitJoint& {
    for (const SuitJoint& j : suit.joints())
      if (j.name == name) return j;
    FAIL("no suit joint " << name);
    throw;
  };
  CHECK(find("r_elbow").coordinate == "r_elbow_flexion");
  CHECK(find("r_elbow").model == find("l_elbow").model);
  CHECK(find("r_elbow").model != find("r_knee").model);
  CHECK(find("r_knee").damping_NmsPerRad == 10.0);
  CHECK(find("r_ankle").damping_NmsPerRad == 0.0);
  CHECK(find("r_shoulder").initialBranch == InitialBranch::Ascending);
  // The ankle is the thesis's linear fit, 0.068 N m/deg, whatever the history (zero-width loop).
  const PreisachModel& ankle = *find("l_ankle").model;
  PreisachHistory h = ankle.makeHistory(InitialBranch::Ascending, test::rad(-20));
  for (double a : {10.0, -30.0, 5.0, -7.0, 12.0})
    CHECK(ankle.advance(h, test::rad(a)) == Approx(0.068 * a).margin(1e-12));
}

TEST_CASE("Bad suit definitions are rejected with file, line and joint") {
  const std::string dir = std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/emu/";
  const std::string header = "suit_joint,coordinate,major_loop_file,sign,offset_deg,damping_Nms_per_rad,initial_branch\n";
  const std::string elbow = dir + "elbow.csv";
  auto check = [&](const std::string& name, const std::string& rows, const std::string& message) {
    test::TempFile f(name, "# test\n" + header + rows);
    CHECK_THROWS_WITH(SuitDefinition::readFile(f.path()), Contains(message));
  };
  check("branch.csv", "r_elbow,r_elbow_flexion," + elbow + ",1,0,10,sideways\n", "initial_branch must be ascending or descending");
  check("sign.csv", "r_elbow,r_elbow_flexion," + elbow + ",2,0,10,ascending\n", ":3: suit joint 'r_elbow': sign must be 1 or -1");
  check("damping.csv", "r_elbow,r_elbow_flexion," + elbow + ",1,0,-1,ascending\n", "damping_Nms_per_rad must be >= 0");
  check("twice.csv", "a,r_elbow_flexion," + elbow + ",1,0,10,ascending\nb,r_elbow_flexion," + elbow + ",1,0,10,ascending\n",
        ":4: suit joint 'b': coordinate 'r_elbow_flexion' already has a suit joint");
  check("loop.csv", "r_elbow,r_elbow_flexion,/nonexistent/loop.csv,1,0,10,ascending\n", "/nonexistent/loop.csv");
  check("offset.csv", "r_elbow,r_elbow_flexion," + elbow + ",1,ten,10,ascending\n", "column 'offset_deg'");
}
