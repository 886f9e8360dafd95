// KinematicsTable: CSV in radians and .mot in degrees give the same torques; spline
// derivatives; bad input rejected with file and line.
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/InverseDynamicsSolver.h"
#include "emusim/humanmodel/KinematicsTable.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

using emusim::HumanModel;
using emusim::KinematicsTable;
using emusim_test::dataFile;

namespace {
std::unique_ptr<HumanModel> arm() {
  emusim::HumanModelOptions o;
  o.gravity_G = SimTK::Vec3(0, -9.81, 0);
  return std::make_unique<HumanModel>(
      emusim::UrdfDescription::readFile(dataFile("two_link_arm.urdf")), o);
}

SimTK::Matrix torques(const HumanModel& model, const emusim::CoordinateTrajectory& t) {
  emusim::InverseDynamicsSolver solver(model);
  const int n = model.getNumCoordinates();
  SimTK::Matrix out(static_cast<int>(t.time_s.size()), n);
  for (int r = 0; r < out.nrow(); ++r) {
    SimTK::Vector q = ~t.q[r], u = ~t.qdot[r], a = ~t.qddot[r];
    const SimTK::Vector& tau = solver.solve(t.time_s[static_cast<std::size_t>(r)], q, u, a);
    for (int c = 0; c < n; ++c) out(r, c) = tau[c];
  }
  return out;
}

double maxAbs(const SimTK::Matrix& m) {
  double x = 0;
  for (int r = 0; r < m.nrow(); ++r)
    for (int c = 0; c < m.ncol(); ++c) x = std::max(x, std::abs(m(r, c)));
  return x;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string("humanmodel_test_") + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE(".mot in degrees and CSV in radians give the same torques") {
  const auto model = arm();
  const auto rad = KinematicsTable::readFile(dataFile("two_link_arm_motion_rad.csv"));
  const auto deg = KinematicsTable::readFile(dataFile("two_link_arm_motion_deg.mot"));
  CHECK_FALSE(rad.inDegrees());
  CHECK(deg.inDegrees());
  const auto tr = rad.toCoordinates(*model);
  const auto td = deg.toCoordinates(*model);
  CHECK(tr.speedsFromSpline == 2);
  CHECK(td.accelerationsFromSpline == 2);
  // Degrees -> radians costs one rounding per value (17 significant digits in both files).
  CHECK(maxAbs(tr.q - td.q) < 1e-15);
  const SimTK::Matrix a = torques(*model, tr), b = torques(*model, td);
  // The splines see inputs that differ by ~1e-16 rad; torques of order 1 N m agree to 1e-9.
  CHECK(maxAbs(a - b) < 1e-9);
}

TEST_CASE("GCV quintic spline derivatives approach the exact ones on a smooth motion") {
  const auto model = arm();
  const auto exact = KinematicsTable::readFile(dataFile("two_link_arm_motion.csv"))
                         .toCoordinates(*model);
  CHECK(exact.speedsFromSpline == 0);
  CHECK(exact.accelerationsFromSpline == 0);
  const auto fitted = KinematicsTable::readFile(dataFile("two_link_arm_motion_rad.csv"))
                          .toCoordinates(*model);
  // Interior frames (10 ms sampling of an exact smooth motion, data to 17 digits): the GCV
  // spline is nearly interpolating; speeds to 1e-6 rad/s, accelerations to 1e-3 rad/s^2
  // (accelerations peak at 16 rad/s^2).
  double du = 0, da = 0;
  for (int r = 10; r < 91; ++r)
    for (int c = 0; c < 2; ++c) {
      du = std::max(du, std::abs(fitted.qdot(r, c) - exact.qdot(r, c)));
      da = std::max(da, std::abs(fitted.qddot(r, c) - exact.qddot(r, c)));
    }
  CHECK(du < 1e-6);
  CHECK(da < 1e-3);
}

TEST_CASE("kinematics files with missing, unknown or misordered data are rejected") {
  const auto model = arm();
  CHECK_THROWS_WITH(KinematicsTable::readFile(dataFile("bad_motion_missing_column.csv"))
                        .toCoordinates(*model),
                    Catch::Contains("no column for coordinate 'elbow'"));
  const std::string unknown =
      writeTemp("unknown.csv", "time,shoulder,elbow,elbw_speed\n0,0,0,0\n0.1,0,0,0\n");
  CHECK_THROWS_WITH(KinematicsTable::readFile(unknown).toCoordinates(*model),
                    Catch::Contains("'elbw_speed' matches no coordinate"));
  const std::string backwards = writeTemp("backwards.csv", "time,shoulder,elbow\n0,0,0\n0.2,0,0\n0.1,0,0\n");
  CHECK_THROWS_WITH(KinematicsTable::readFile(backwards), Catch::Contains(":4: time must increase"));
  const std::string few = writeTemp("few.csv", "time,shoulder,elbow\n0,0,0\n0.1,0,0\n0.2,0,0\n");
  CHECK_THROWS_WITH(KinematicsTable::readFile(few).toCoordinates(*model),
                    Catch::Contains("too few") && Catch::Contains("need 6"));
  CHECK_THROWS_WITH(KinematicsTable::readFile("motion.txt"), Catch::Contains("unknown kinematics format"));
  for (const auto& p : {unknown, backwards, few}) std::remove(p.c_str());
}

TEST_CASE("every missing coordinate column is named in one error, with the file") {
  const auto model = arm();
  const std::string none = writeTemp("no_coordinates.csv", "time\n0\n0.1\n0.2\n0.3\n0.4\n0.5\n");
  CHECK_THROWS_WITH(KinematicsTable::readFile(none).toCoordinates(*model),
                    Catch::Contains(none + ": no column for coordinates 'shoulder', 'elbow'") &&
                        Catch::Contains("2 of the 2 coordinates"));
  std::remove(none.c_str());

  // The astronaut: three columns dropped from a full motion, all three named.
  const HumanModel astronaut(emusim::UrdfDescription::readFile(emusim_test::astronautFile("astronaut.urdf")), {});
  std::string header = "time", row = "0";
  const std::vector<std::string> dropped{"r_knee_flexion", "lumbar_bending", "l_wrist_rotation"};
  for (const auto& c : astronaut.getCoordinates()) {
    if (std::find(dropped.begin(), dropped.end(), c.name) != dropped.end()) continue;
    header += "," + c.name + "," + c.name + "_speed," + c.name + "_acceleration";
    row += ",0,0,0";
  }
  const std::string three = writeTemp("three_missing.csv", header + "\n" + row + "\n");
  CHECK_THROWS_WITH(KinematicsTable::readFile(three).toCoordinates(astronaut),
                    Catch::Contains(three + ": no column for coordinates 'r_knee_flexion', 'lumbar_bending', "
                                            "'l_wrist_rotation'") &&
                        Catch::Contains("3 of the 31 coordinates"));
  std::remove(three.c_str());
}

TEST_CASE("a table from memory equals the file with the same numbers, in radians and in degrees") {
  const auto model = arm();
  const auto rad = KinematicsTable::readFile(dataFile("two_link_arm_motion_rad.csv"));
  const auto fromFile = rad.toCoordinates(*model);
  std::vector<std::vector<double>> columns(static_cast<std::size_t>(fromFile.q.ncol())), degrees = columns;
  std::vector<std::string> labels;
  for (int c = 0; c < fromFile.q.ncol(); ++c) {
    labels.push_back(model->getCoordinates()[static_cast<std::size_t>(c)].name);
    for (int r = 0; r < fromFile.q.nrow(); ++r) {
      columns[static_cast<std::size_t>(c)].push_back(fromFile.q(r, c));
      degrees[static_cast<std::size_t>(c)].push_back(fromFile.q(r, c) * 180.0 / M_PI);
    }
  }
  const auto memory = KinematicsTable::fromColumns("arrays", fromFile.time_s, labels, columns, false).toCoordinates(*model);
  CHECK(maxAbs(memory.q - fromFile.q) == 0);  // the same numbers through the same spline: bit for bit
  CHECK(maxAbs(memory.qdot - fromFile.qdot) == 0);
  CHECK(maxAbs(memory.qddot - fromFile.qddot) == 0);
  // Degrees: x * 180/pi * pi/180 is x within an ulp or two. The GCV spline chooses its smoothing
  // by minimising a criterion, which those ulps move a little: the accelerations then differ by
  // 7e-8 of their largest value (measured), so 1e-6 of it is required, speeds likewise.
  const auto deg = KinematicsTable::fromColumns("arrays", fromFile.time_s, labels, degrees, true).toCoordinates(*model);
  CHECK(deg.speedsFromSpline == fromFile.speedsFromSpline);
  CHECK(maxAbs(deg.q - fromFile.q) < 1e-14);
  CHECK(maxAbs(deg.qdot - fromFile.qdot) < 1e-6 * maxAbs(fromFile.qdot));
  CHECK(maxAbs(deg.qddot - fromFile.qddot) < 1e-6 * maxAbs(fromFile.qddot));
}

TEST_CASE("a table from memory rejects what a file would be rejected for, naming the source and frame") {
  using Catch::Matchers::Contains;
  const std::vector<double> t{0, 0.1, 0.2};
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", t, {"a"}, {{0, 1}}, false), Contains("column 'a' has 2 values for 3 frames"));
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", t, {"a"}, {{0, NAN, 1}}, false),
                    Contains("arrays: column 'a' at frame 2") && Contains("not a finite number"));
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", t, {"a", "a"}, {{0, 1, 2}, {0, 1, 2}}, false), Contains("appears twice"));
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", {0, 0.2, 0.1}, {"a"}, {{0, 1, 2}}, false),
                    Contains("arrays:3: time must increase strictly"));
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", {}, {"a"}, {{}}, false), Contains("no frames"));
  CHECK_THROWS_WITH(KinematicsTable::fromColumns("arrays", t, {"a"}, {}, false), Contains("1 labels but 0 columns"));
}
