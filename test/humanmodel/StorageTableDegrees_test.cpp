// The storage-file round trip in degrees (issue 25): StorageTable writes inDegrees=yes when told,
// reads the flag back, keeps the numbers as written (it converts nothing), and KinematicsTable
// then converts rotational columns, and only those files, by pi/180 (KinematicsTable.h). A .sto
// is used: without the header line it would be taken as radians, so only the written flag can
// make its angles degrees.
#include "TestPaths.h"

#include "emusim/foundation/StorageTable.h"
#include "emusim/humanmodel/KinematicsTable.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using emusim::KinematicsTable;
using emusim::StorageTable;

namespace {

std::string scratch(const std::string& name) {
  return "/tmp/emusim_degrees_" + std::to_string(::getpid()) + "_" + name;
}

std::vector<std::string> linesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Angles of the two-link arm's shoulder and elbow with their speeds and accelerations (given,
// so that no spline is fitted and every value is one multiplication from the file's).
StorageTable armMotion(bool inDegrees) {
  StorageTable t;
  t.name = "Coordinates";
  t.inDegrees = inDegrees;
  t.inDegreesGiven = true;
  t.labels = {"time",        "shoulder",    "elbow",          "shoulder_speed", "elbow_speed", "shoulder_acceleration",
              "elbow_acceleration"};
  t.rows = {{0.0, 0.0, 52.609447851477313, 90.0, -12.5, 1.0 / 3.0, 0.0},
            {0.01, 0.89985196323949379, 53.970862788789645, 89.5, -12.25, 1.0 / 3.0, -720.0},
            {0.02, 1.7988158812317143, 55.300175600245524, 89.0, -12.0, 2.0 / 3.0, 1e-3}};
  return t;
}

}  // namespace

TEST_CASE("storage file in degrees: the flag is written and read back, the numbers kept as written") {
  for (bool degrees : {true, false}) {
    INFO("inDegrees " << degrees);
    const StorageTable t = armMotion(degrees);
    const std::string path = scratch(degrees ? "deg.sto" : "rad.sto");
    t.writeFile(path);
    // The header line itself, exactly as documented for the legacy format.
    const std::vector<std::string> lines = linesOf(path);
    REQUIRE(lines.size() >= 6);
    CHECK(lines[0] == "Coordinates");
    CHECK(lines[1] == "version=1");
    CHECK(lines[2] == "nRows=3");
    CHECK(lines[3] == "nColumns=7");
    CHECK(lines[4] == (degrees ? "inDegrees=yes" : "inDegrees=no"));
    CHECK(lines[5] == "endheader");
    const StorageTable r = StorageTable::readFile(path);
    CHECK(r.inDegreesGiven);
    CHECK(r.inDegrees == degrees);
    CHECK(r.labels == t.labels);
    CHECK(r.rows == t.rows);  // exact: 17 significant digits round-trip every double
    std::remove(path.c_str());
  }
}

TEST_CASE("storage file in degrees: KinematicsTable converts every rotational value by pi/180, exactly once") {
  emusim::HumanModelOptions o;
  o.gravity_G = SimTK::Vec3(0, -9.81, 0);
  const emusim::HumanModel model(emusim::UrdfDescription::readFile(emusim_test::dataFile("two_link_arm.urdf")), o);
  for (bool degrees : {true, false}) {
    INFO("inDegrees " << degrees);
    const StorageTable t = armMotion(degrees);
    const std::string path = scratch(degrees ? "kin_deg.sto" : "kin_rad.sto");
    t.writeFile(path);
    const KinematicsTable k = KinematicsTable::readFile(path);
    std::remove(path.c_str());
    CHECK(k.inDegrees() == degrees);
    const emusim::CoordinateTrajectory c = k.toCoordinates(model);
    CHECK(c.speedsFromSpline == 0);
    CHECK(c.accelerationsFromSpline == 0);
    CHECK(c.time_s == std::vector<double>{0.0, 0.01, 0.02});  // time is never converted
    // Exact: the reader multiplies each value by the one double pi/180 (1 for radians).
    const double scale = degrees ? M_PI / 180.0 : 1.0;
    const auto& coords = model.getCoordinates();
    REQUIRE(coords.size() == 2);
    for (std::size_t i = 0; i < coords.size(); ++i) {
      REQUIRE(coords[i].rotational);
      const std::size_t q = t.columnIndex(coords[i].name), u = t.columnIndex(coords[i].name + "_speed"),
                        a = t.columnIndex(coords[i].name + "_acceleration");
      for (std::size_t f = 0; f < t.rows.size(); ++f) {
        INFO(coords[i].name << ", frame " << f);
        const int r = static_cast<int>(f), col = static_cast<int>(i);
        CHECK(c.q(r, col) == t.rows[f][q] * scale);
        CHECK(c.qdot(r, col) == t.rows[f][u] * scale);
        CHECK(c.qddot(r, col) == t.rows[f][a] * scale);
      }
    }
  }
}
