// suit.csv's optional reversal_curve_file column: measured reversal curves per joint.
#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "test_support.h"

#include <catch2/catch.hpp>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {

const std::string kModels = EMUSIM_MODELS_DIR_FOR_TESTS;
const std::string kCurves = kModels + "/samples/elbow_identified/elbow_reversal_curves.csv";
const std::string kHeader =
    "suit_joint,coordinate,major_loop_file,sign,offset_deg,damping_Nms_per_rad,initial_branch,reversal_curve_file\n";

// Torques of two models along one angle sequence with minor loops, each from the ascending branch.
std::vector<double> trace(const PreisachModel& m) {
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, test::rad(5));
  std::vector<double> out;
  for (double a : {5.0, 70.0, 30.0, 95.0, 60.0, 80.0, 10.0, 112.0, 0.0})
    for (int k = 0; k <= 10; ++k) out.push_back(m.advance(h, test::rad(a + 0.3 * k)));
  return out;
}

void requireSameNodes(const EverettSurface& a, const EverettSurface& b) {
  REQUIRE(a.nodes_rad() == b.nodes_rad());
  for (std::size_t i = 0; i < a.nodeCount(); ++i)
    for (std::size_t j = 0; j < a.nodeCount(); ++j) REQUIRE(a.nodeValue_Nm(i, j) == b.nodeValue_Nm(i, j));
}

}  // namespace

TEST_CASE("A suit joint naming measured reversal curves uses them") {
  test::TempFile suit("curves_suit.csv", "# test\n" + kHeader +
                                             "r_elbow,r_elbow_flexion," + kModels + "/emu/elbow.csv,1,0,10,ascending," + kCurves + "\n" +
                                             "l_elbow,l_elbow_flexion," + kModels + "/emu/elbow.csv,1,0,10,ascending,\n" +
                                             "r_knee,r_knee_flexion,,1,0,10,ascending," + kCurves + "\n");
  const SuitDefinition def = SuitDefinition::readFile(suit.path());
  REQUIRE(def.joints().size() == 3);
  const PreisachModel direct = PreisachModel::fromReversalCurveFile(kCurves);
  // Bit for bit the model of the curves file (same reader, same default surface options).
  CHECK(trace(*def.joints()[0].model) == trace(direct));
  // An empty cell keeps the generated family of the major loop, and the two differ.
  CHECK(trace(*def.joints()[1].model) == trace(PreisachModel::fromMajorLoopFile(kModels + "/emu/elbow.csv")));
  CHECK(trace(*def.joints()[1].model) != trace(direct));
  // One file, one shared model (the major-loop file may be empty when curves are given).
  CHECK(def.joints()[2].model == def.joints()[0].model);
}

TEST_CASE("A bad reversal_curve_file is an error naming the suit file and line") {
  test::TempFile suit("badcurves_suit.csv", "# test\n" + kHeader + "r_elbow,r_elbow_flexion,elbow.csv,1,0,10,ascending,absent.csv\n");
  CHECK_THROWS_WITH(SuitDefinition::readFile(suit.path()),
                    Contains(suit.path() + ":3: suit joint 'r_elbow': reversal_curve_file:") && Contains("absent.csv"));
  // A file that is not a reversal-curve file: the curves reader's message, after the suit file's line.
  test::TempFile loopAsCurves("loopascurves_suit.csv", "# test\n" + kHeader + "r_elbow,r_elbow_flexion,elbow.csv,1,0,10,ascending," +
                                                           kModels + "/emu/elbow.csv\n");
  CHECK_THROWS_WITH(SuitDefinition::readFile(loopAsCurves.path()),
                    Contains(":3: suit joint 'r_elbow': reversal_curve_file:") && Contains("missing column 'reversal_angle_deg'"));
  test::TempFile none("nofile_suit.csv", "# test\n" + kHeader + "r_elbow,r_elbow_flexion,,1,0,10,ascending,\n");
  CHECK_THROWS_WITH(SuitDefinition::readFile(none.path()), Contains(":3: suit joint 'r_elbow': major_loop_file is empty"));
}

TEST_CASE("Suit files without the new column give the same models as before") {
  const SuitDefinition shipped = SuitDefinition::readFile(kModels + "/emu/suit.csv");
  for (const SuitJoint& j : shipped.joints()) {
    const std::string loop = j.name.substr(2);  // r_elbow -> elbow.csv
    CAPTURE(j.name);
    requireSameNodes(j.model->surface(), PreisachModel::fromMajorLoopFile(test::shippedLoop(loop)).surface());
  }
}
