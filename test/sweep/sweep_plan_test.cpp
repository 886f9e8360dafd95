// Sweep files: parsing, expansion (counts, values, order) and rejection of bad files.
#include "emusim/foundation/Error.h"
#include "emusim/sweep/SweepFile.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepPlan.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using emusim::SweepPlan;

std::string tempFolder() {
  const fs::path p = fs::temp_directory_path() / ("emusim_sweep_plan_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p.string();
}

std::string writeSweep(const std::string& name, const std::string& rows) {
  const std::string path = tempFolder() + "/" + name;
  std::ofstream(path) << "# test sweep\nparameter,value,unit,source\ntask,spartan_payload,-,test\n" << rows;
  return path;
}

SweepPlan plan(const std::string& rows) { return emusim::expandSweep(emusim::readSweepFile(writeSweep("s.csv", rows))); }

}  // namespace

TEST_CASE("a grid expands to the Cartesian product, the first row slowest") {
  const SweepPlan p = plan("grid:grasp_offset_x,-0.2:0.1:0,m,test\ngrid:payload_mass,1000 1200,kg,test\n");
  REQUIRE(p.parameters == std::vector<std::string>{"grasp_offset_x", "payload_mass"});
  REQUIRE_FALSE(p.oneAtATime);
  REQUIRE(p.runs.size() == 6);
  const std::vector<std::vector<double>> expected{{-0.2, 1000}, {-0.2, 1200}, {-0.1, 1000}, {-0.1, 1200}, {0, 1000}, {0, 1200}};
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(p.runs[k].values == expected[k]);  // exact: the range's values are rounded to 12 digits
    CHECK(p.runs[k].id == "r000" + std::to_string(k));
  }
}

TEST_CASE("a range includes its stop and gives clean decimal values") {
  const std::vector<double> v = emusim::parseSweepValues("0:0.1:0.3");
  REQUIRE(v == std::vector<double>{0, 0.1, 0.2, 0.3});
  CHECK(emusim::parseSweepValues("-0.15:0.05:0.15").size() == 7);
  CHECK(emusim::parseSweepValues("-0.15:0.05:0.15")[3] == 0.0);  // exactly: 0 is the task's own value
  CHECK(emusim::parseSweepValues("5:1:5") == std::vector<double>{5});
  CHECK(emusim::parseSweepValues("3:-1:1") == std::vector<double>{3, 2, 1});
  CHECK_THROWS_WITH(emusim::parseSweepValues("0:0.3:1"), Catch::Contains("whole number"));
  CHECK_THROWS_WITH(emusim::parseSweepValues("1:1:0"), Catch::Contains("whole number"));
  // A step far larger than the span gave [STOP] alone (landed main: [1200] and [1]).
  CHECK_THROWS_WITH(emusim::parseSweepValues("1000:1e12:1200"), Catch::Contains("the span 200 is 2e-10 steps of 1e+12"));
  CHECK_THROWS_WITH(emusim::parseSweepValues("0:1e308:1"), Catch::Contains("the span 1 is 1e-308 steps of 1e+308"));
  // Within 1e-9 relative of a whole number is whole; beyond it is not.
  CHECK(emusim::parseSweepValues("0:0.1:0.30000000001").size() == 4);
  CHECK_THROWS_WITH(emusim::parseSweepValues("0:1:1000.000002"), Catch::Contains("whole number >= 1 (to 1e-9 relative)"));
  CHECK_THROWS_WITH(emusim::parseSweepValues(""), Catch::Contains("empty grid"));
}

TEST_CASE("list rows are zipped and are the outermost axis of a grid") {
  const SweepPlan p = plan("list:payload_mass,1000 1400,kg,test\nlist:payload_size_x,1.5 2.5,m,test\n"
                           "grid:path_distance,0.1 0.2 0.3,m,test\n");
  REQUIRE(p.parameters == std::vector<std::string>{"payload_mass", "payload_size_x", "path_distance"});
  REQUIRE(p.runs.size() == 6);
  CHECK(p.runs[0].values == std::vector<double>{1000, 1.5, 0.1});
  CHECK(p.runs[2].values == std::vector<double>{1000, 1.5, 0.3});
  CHECK(p.runs[3].values == std::vector<double>{1400, 2.5, 0.1});
}

TEST_CASE("one-at-a-time: the baseline, then -X % and +X % per row in file order") {
  const SweepPlan p = plan("perturb:payload_mass,30,%,test\nperturb:arm_passive,10,%,test\n");
  REQUIRE(p.oneAtATime);
  REQUIRE(p.runs.size() == 5);
  CHECK(p.runs[0].group == "baseline");
  CHECK(p.runs[0].values == std::vector<double>{1200, 1});  // the task file's mass, a factor's 1
  CHECK(p.runs[1].group == "payload_mass");
  CHECK(p.runs[1].change == "-30 %");
  CHECK(p.runs[1].values[0] == Approx(840).epsilon(1e-15));
  CHECK(p.runs[1].values[1] == 1);
  CHECK(p.runs[2].change == "+30 %");
  CHECK(p.runs[2].values[0] == Approx(1560).epsilon(1e-15));
  CHECK(p.runs[3].group == "arm_passive");
  CHECK(p.runs[3].values == std::vector<double>{1200, 0.9});
  CHECK(p.runs[4].values == std::vector<double>{1200, 1.1});
}

TEST_CASE("sweep files name file, line and value in their errors") {
  const std::string dir = tempFolder();
  auto error = [&](const std::string& rows) {
    try {
      plan(rows);
    } catch (const emusim::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(error("grid:payload_colour,1,kg,test\n"), Catch::Contains("s.csv:4: 'grid:payload_colour' = '1'") &&
                                                          Catch::Contains("unknown sweep parameter"));
  CHECK_THAT(error("grid:grasp_offset_y,0 1.5,m,test\n"), Catch::Contains("s.csv:4:") && Catch::Contains("1.5 m is outside"));
  CHECK_THAT(error("grid:payload_mass,1200,kg,test\ngrid:payload_mass,1300,kg,test\n"), Catch::Contains("s.csv:5:") &&
                                                                                      Catch::Contains("given twice"));
  CHECK_THAT(error("grid:payload_mass,1200,,test\n"), Catch::Contains("unit must be 'kg'"));
  CHECK_THAT(error("perturb:grasp_offset_y,10,%,test\n"), Catch::Contains("base value is 0"));
  CHECK_THAT(error("record_interval,0.02,s,test\ngrid:payload_mass,1200,kg,test\n"), Catch::Contains("(0, 0.01]"));
  CHECK_THAT(error(""), Catch::Contains("nothing varies"));
}

TEST_CASE("a bad sweep file writes nothing") {
  const std::string dir = tempFolder() + "/out";
  fs::remove_all(dir);
  const std::string file = writeSweep("bad.csv", "grid:payload_mass,1200 0,kg,test\n");
  CHECK_THROWS_WITH(emusim::prepareSweep(file, dir), Catch::Contains("bad.csv:4:"));
  CHECK_FALSE(fs::exists(dir));
  for (const auto& e : fs::directory_iterator(tempFolder())) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}
