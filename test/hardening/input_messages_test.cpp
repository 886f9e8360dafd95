// Issue 19: every bad input gets one error naming the parameter, file or value. Each case
// here failed on the code before the fix: read without bound, "file is empty?", a bare Simbody
// NaN, "must not be zero" for a huge angle, a path refused only by the integrator, a NUL byte or
// an empty source accepted, a reversal threshold of 1e-9 deg accepted silently.
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/StorageTable.h"
#include "emusim/foundation/TextFile.h"
#include "emusim/humanmodel/UrdfDescription.h"
#include "emusim/suitmodel/DynamometerRecording.h"
#include "emusim/suitmodel/SuitJointIdentification.h"
#include "emusim/tasks/HandwheelTask.h"
#include "emusim/tasks/PayloadPath.h"
#include "emusim/tasks/PayloadTranslationTask.h"
#include "emusim/tasks/TaskDefinition.h"

#include "../suitmodel/test_support.h"
#include "HardeningSupport.h"

#include "../tasks/OneSecondWheel.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using namespace emusim;
using Catch::Matchers::Contains;
using emusim::test::messageOf;
using emusim::test::TempFile;

namespace {

// A scratch directory, removed at the end (it holds no files).
struct TempDir {
  std::string path = "/tmp/emusim_test_" + std::to_string(::getpid()) + "_dir.csv";
  TempDir() { ::mkdir(path.c_str(), 0700); }
  ~TempDir() { ::rmdir(path.c_str()); }
};

std::string shippedTask(const std::string& name) {
  std::ifstream in(std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/tasks/" + name);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The shipped task's text with the row of `parameter` replaced by `row`.
std::string withRow(const std::string& text, const std::string& parameter, const std::string& row) {
  const std::size_t at = text.find("\n" + parameter + ",");
  REQUIRE(at != std::string::npos);
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + row + text.substr(end);
}

// The tests' quick wheel, turned a quarter turn in 4 s.
HandwheelParameters wheel() {
  HandwheelParameters p = emusim_test::oneSecondWheel();
  p.angle_rad = M_PI / 2;
  p.duration_s = 4;
  return p;
}

}  // namespace

TEST_CASE("Input files must be regular files: a directory or a device is named as such") {
  const TempDir dir;
  CHECK_THAT(messageOf([&] { CsvTable::readFile(dir.path); }), Contains(dir.path + ": the CSV file is a directory"));
  CHECK_THAT(messageOf([&] { StorageTable::readFile(dir.path); }), Contains(dir.path + ": the storage file is a directory"));
  CHECK_THAT(messageOf([&] { UrdfDescription::readFile(dir.path); }), Contains(dir.path + ": the URDF file is a directory"));
  CHECK_THAT(messageOf([] { CsvTable::readFile("/dev/null"); }),
             Contains("/dev/null: the CSV file is not a regular file (character device)"));
  CHECK_THAT(messageOf([] { PayloadPath::fromWaypointFile("/dev/null"); }),
             Contains("/dev/null: the CSV file is not a regular file (character device)"));
  // /dev/zero was read until memory ran out; now refused before one byte is read, also behind a symlink.
  CHECK_THAT(messageOf([] { readTextFile("/dev/zero", "task file"); }),
             Contains("/dev/zero: the task file is not a regular file (character device)"));
  const std::string link = "/tmp/emusim_test_" + std::to_string(::getpid()) + "_zero.csv";
  REQUIRE(::symlink("/dev/zero", link.c_str()) == 0);
  CHECK_THAT(messageOf([&] { CsvTable::readFile(link); }), Contains(link + ": the CSV file is not a regular file (character device)"));
  std::remove(link.c_str());
}

TEST_CASE("Input files: empty, too large, CR-only and NUL bytes are named, and LF and CRLF read alike") {
  const TempFile empty("empty.csv", "");
  CHECK_THAT(messageOf([&] { CsvTable::readFile(empty.path()); }), Contains(empty.path() + ": the CSV file is empty"));
  const TempFile cr("cr.csv", "a,b\r1,2\r3,4\r");
  CHECK_THAT(messageOf([&] { CsvTable::readFile(cr.path()); }),
             Contains(cr.path() + ": the CSV file uses CR-only line endings: save it with LF or CRLF"));
  const TempFile nul("nul.csv", std::string("a,b\n1,2\n0.12\0junk,1\n", 20));
  CHECK_THAT(messageOf([&] { CsvTable::readFile(nul.path()); }), Contains(nul.path() + ":3: the CSV file contains a NUL byte"));
  // A sparse file one byte over the limit: refused from its size, nothing read.
  const TempFile huge("huge.csv");
  {
    std::ofstream(huge.path()) << "a\n";
  }
  REQUIRE(::truncate(huge.path().c_str(), static_cast<off_t>(kMaxTextFileBytes + 1)) == 0);
  CHECK_THAT(messageOf([&] { CsvTable::readFile(huge.path()); }),
             Contains(huge.path() + ": the CSV file has 536870913 bytes, more than the 512 MiB"));
  // Valid files: LF, CRLF, and a symlink to a regular file.
  const TempFile lf("lf.csv", "a,b\n1,2\n3,4\n"), crlf("crlf.csv", "a,b\r\n1,2\r\n3,4\r\n");
  const CsvTable a = CsvTable::readFile(lf.path()), b = CsvTable::readFile(crlf.path());
  CHECK(a.column("b") == b.column("b"));
  CHECK(b.text(1, 1) == "4");
  const std::string link = lf.path() + ".link";
  REQUIRE(::symlink(lf.path().c_str(), link.c_str()) == 0);
  CHECK(CsvTable::readFile(link).column("a") == a.column("a"));
  std::remove(link.c_str());
}

TEST_CASE("Payload parameters set in code get the task file's physical bounds, named") {
  for (double size : {1e154, 1e308}) {
    PayloadParameters p;
    p.size_m[1] = size;
    CHECK_THAT(messageOf([&] { PayloadTranslationTask t(p); }),
               Contains("payload size (payload_size_y) = ") && Contains("is outside its physical bounds [0.01, 5] m"));
  }
  PayloadParameters inertia;
  inertia.inertiaScale = 1e300;
  CHECK_THAT(messageOf([&] { PayloadTranslationTask t(inertia); }),
             Contains("payload inertia scale (payload_inertia_scale) = 1e+300 1 is outside its physical bounds [0.01, 100]"));
  PayloadParameters denormal;
  denormal.mass_kg = 4.9e-324;
  CHECK_THAT(messageOf([&] { PayloadTranslationTask t(denormal); }),
             Contains("payload mass (payload_mass) = 4.94066e-324 kg is outside its physical bounds [0.01, 10000] kg"));
}

TEST_CASE("Handwheel: a huge turn angle is out of range, not zero, and a huge axis is normalised") {
  HandwheelParameters p = wheel();
  p.angle_rad = 1e308 * M_PI / 180;  // turn_angle 1e308 deg: infinite in radians
  const std::string m = messageOf([&] { HandwheelTask t(p, "wheel"); });
  CHECK_THAT(m, Contains("task wheel: turn angle") && Contains("outside its physical bounds [-62.8319, 62.8319] rad"));
  CHECK_THAT(m, !Contains("zero"));
  p = wheel();
  p.axis_G = SimTK::Vec3(0, 0, 1e200);
  CHECK(HandwheelTask(p, "wheel").parameters().axis_G[2] == 1.0);
}

TEST_CASE("Task files: an empty source and a NUL byte in a value are named with file and line") {
  const std::string text = shippedTask("handwheel.csv");
  const TempFile noSource("no_source.csv", withRow(text, "wheel_radius", "wheel_radius,0.12,m,"));
  CHECK_THAT(messageOf([&] { loadTaskFile(noSource.path()); }),
             Contains(noSource.path() + ":11: parameter 'wheel_radius': the source column is empty"));
  const TempFile nul("nul_value.csv", withRow(text, "wheel_radius", std::string("wheel_radius,0.12\0junk,m,[E]", 28)));
  CHECK_THAT(messageOf([&] { loadTaskFile(nul.path()); }), Contains(nul.path() + ":11: the CSV file contains a NUL byte"));
}

TEST_CASE("Waypoint files: a path that does not start and end at rest is refused at load, at its row") {
  // Two rows: a straight line at 0.025 m/s, which failed in the integrator at t = 10 s.
  const TempFile two("two_rows.csv", "time_s,x_m,y_m,z_m\n0,0,0,0\n10,-0.25,0,0\n");
  std::string text = shippedTask("spartan_payload.csv");
  for (const char* row : {"path_distance", "path_duration", "path_direction_x", "path_direction_y", "path_direction_z"})
    text = withRow(text, row, "");
  text = withRow(text, "settle_duration", "path_waypoints," + two.path() + ",-,test: two rows");
  const TempFile task("two_rows_task.csv", text);
  CHECK_THAT(messageOf([&] { loadTaskFile(task.path()); }),
             Contains(two.path() + ": first row (time_s = 0): the path through the waypoints moves at 0.025 m/s") &&
                 Contains("must start and end at rest"));
}

TEST_CASE("Identification options: a reversal threshold below the angle resolution is named") {
  IdentificationOptions o;
  o.reversalThreshold_deg = 1e-9;
  const DynamometerRecording rec =
      DynamometerRecording::readFile(std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/samples/elbow_dynamometer_synthetic.csv");
  CHECK_THAT(messageOf([&] { SuitJointIdentification::fromRecording(rec, o); }),
             Contains("reversalThreshold_deg = 1e-09 deg is below the smallest accepted, 0.01 deg"));
}
