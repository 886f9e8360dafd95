// The workspace map's unreachable cells are exactly those the task's own reach check rejects
// (SceneBuilder::requireReach at the grasp points at the start and at the path's end).
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/sweep/SweepCollect.h"
#include "emusim/sweep/SweepFile.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepRunner.h"
#include "emusim/tasks/PayloadTranslationTask.h"
#include "emusim/tasks/SceneBuilder.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// The reach check alone, for one grasp offset under one condition.
bool reachable(double x_m, double y_m, const std::string& condition) {
  emusim::TaskOptions o;
  o.condition = emusim::TaskCondition::fromName(condition);
  const emusim::SceneBuilder scene("reach", o);
  const emusim::PayloadParameters p;
  const SimTK::Vec3 offset(x_m, y_m, 0), end = p.path.displacement_G(p.path.duration_s());
  try {
    for (const char* hand : {"r_hand", "l_hand"}) {
      scene.requireReach(hand, scene.massCenter_G(hand) + offset, "start");
      scene.requireReach(hand, scene.massCenter_G(hand) + offset + end, "end");
    }
  } catch (const emusim::Error&) {
    return false;
  }
  return true;
}

// The shipped map's grid rows, with a shorter path (reach depends on the path's end, not its
// duration) and the rigid conditions, whose reach is the arm's.
std::string mapSweepForTest(const std::string& dir) {
  std::ifstream in(emusim::modelFile("sweeps/spartan_workspace_map.csv"));
  std::string text = "parameter,value,unit,source\ntask,spartan_payload,-,test\nconditions,rigid_unsuited,-,test\n"
                     "grid:path_duration,2,s,test\n";
  for (std::string line; std::getline(in, line);)
    if (line.rfind("grid:grasp_offset", 0) == 0) text += line + "\n";
  const std::string path = dir + "/map_test.csv";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("the workspace map's unreachable cells are the reach check's") {
  const std::string dir = (fs::temp_directory_path() / ("emusim_sweep_reach_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = dir + "/map";
  const emusim::PreparedSweep prepared = emusim::prepareSweep(mapSweepForTest(dir), out);
  const std::size_t n = prepared.manifest.runs.size();
  REQUIRE(n == 49);  // the shipped map's 7 x 7 grid
  emusim::runSweepRuns(out, 0, n - 1, 2);
  emusim::collectSweep(out);
  const emusim::CsvTable t = emusim::CsvTable::readFile(out + "/sweep.csv");
  const std::size_t x = t.columnIndex("grasp_offset_x"), y = t.columnIndex("grasp_offset_y"), status = t.columnIndex("status"),
                    error = t.columnIndex("error");
  int unreachable = 0, cells = 0;
  std::string lastRun;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    if (t.text(r, 0) == lastRun) continue;  // one verdict per run (the first row of the run)
    lastRun = t.text(r, 0);
    ++cells;
    const bool reach = reachable(t.value(r, x), t.value(r, y), "rigid_unsuited");
    const bool failedReach = t.text(r, status) == "failed" && t.text(r, error).find("unreachable target") != std::string::npos;
    INFO("offset " << t.text(r, x) << ", " << t.text(r, y) << ": " << t.text(r, status) << " " << t.text(r, error));
    CHECK(failedReach == !reach);
    unreachable += !reach;
  }
  CHECK(cells == static_cast<int>(n));
  CHECK(unreachable > 0);                     // the grid extends beyond the arms' reach...
  CHECK(unreachable < static_cast<int>(n));   // ...and includes reachable points
  fs::remove_all(dir);
}

TEST_CASE("a grasp offset must be finite") {
  emusim::PayloadParameters p;
  p.graspOffsetY_m = std::nan("");
  CHECK_THROWS_WITH(emusim::PayloadTranslationTask(p), Catch::Contains("grasp offset must be finite"));
}
