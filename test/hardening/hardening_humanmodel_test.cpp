// Hardening regressions of the astronaut loaders (issue 10): URDF, .sto/.mot, kinematics,
// model lookup. Each test failed (crashed, hung or asserted) on the code before the fix.
#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/EmuMassProperties.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/humanmodel/KinematicsTable.h"
#include "emusim/foundation/StorageTable.h"
#include "emusim/humanmodel/UrdfDescription.h"
#include "emusim/foundation/ModelFiles.h"

#include "../suitmodel/test_support.h"
#include "HardeningSupport.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

using namespace emusim;
using emusim::test::messageOf;
using emusim::test::TempFile;

namespace {

const char* kInertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";

// base -> (j1) -> a -> (j2) -> b, with a's mass and inertia given as text.
std::string chainUrdf(const std::string& massA, const std::string& inertiaA, const std::string& j1 = "j1",
                      const std::string& j2 = "j2", const std::string& originA = "0 0 0") {
  return "<robot name='chain'><link name='base'/>"
         "<link name='a'><inertial><origin xyz='" + originA + "'/><mass value='" + massA + "'/>" + inertiaA +
         "</inertial></link>"
         "<link name='b'><inertial><mass value='1'/>" + kInertia + "</inertial></link>"
         "<joint name='" + j1 + "' type='continuous'><parent link='base'/><child link='a'/><axis xyz='0 0 1'/></joint>"
         "<joint name='" + j2 + "' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint>"
         "</robot>";
}

}  // namespace

TEST_CASE("Hardening: a URDF nested tens of thousands of elements deep is rejected before parsing", "[hardening]") {
  // Before: TinyXML's recursive parser (inside urdfdom) overflowed the stack (segfault).
  std::string deep = "<robot name='deep'><link name='base'/>";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  for (int i = 0; i < 100000; ++i) deep += "</a>";
  deep += "</robot>";
  CHECK_THAT(messageOf([&] { UrdfDescription::parse(deep, "deep.urdf"); }),
             Catch::Contains("deep.urdf") && Catch::Contains("nest more than"));
  // Comments, quoted '>' and self-closing elements do not count as depth.
  const std::string ok = "<robot name='r'><!-- <a><a><a> --><link name='base' x='>'/></robot>";
  CHECK(UrdfDescription::parse(ok, "ok.urdf").links().size() == 1);
}

TEST_CASE("Hardening: an astronaut side file nested tens of thousands deep is rejected before parsing", "[hardening]") {
  // The side files (EMU mass, passive joints, loop closures, posture) are read by TinyXML too.
  std::string deep = "<emu_mass_properties total_mass_kg='1'>";
  for (int i = 0; i < 100000; ++i) deep += "<component>";
  const TempFile file("deep_emu.xml", deep);
  CHECK_THAT(messageOf([&] { EmuMassProperties::readFile(file.path()); }),
             Catch::Contains("deep_emu.xml") && Catch::Contains("nest more than"));
}

TEST_CASE("Hardening: an unparsable mass or inertia that urdfdom reports is fatal, naming the link", "[hardening]") {
  // Before: urdfdom logged "Could not parse inertial element for Link [a]", dropped the
  // inertial and the model loaded with link a massless: wrong torques, exit 0.
  for (const auto& [mass, inertia] : {std::pair<std::string, std::string>{"abc", kInertia},
                                      {"nan", kInertia},
                                      {"1", R"(<inertia ixx="nan" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)"},
                                      {"1", R"(<inertia ixx="one" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)"}}) {
    CHECK_THAT(messageOf([&] { UrdfDescription::parse(chainUrdf(mass, inertia), "chain.urdf"); }),
               Catch::Contains("chain.urdf") && Catch::Contains("Link [a]"));
  }
  CHECK(UrdfDescription::parse(chainUrdf("2", kInertia), "chain.urdf").totalMass_kg() == 3.0);
}

TEST_CASE("Hardening: an inertia Simbody rejects names the file and the link", "[hardening]") {
  // Passes emusim's inertia checks, but shifting 1e300 kg by 1e10 m overflows: Simbody's
  // exception used to reach the user without naming the file or the link.
  const UrdfDescription d = UrdfDescription::parse(chainUrdf("1e300", kInertia, "j1", "j2", "1e10 0 0"), "heavy.urdf");
  CHECK_THAT(messageOf([&] { HumanModel model(d); }), Catch::Contains("heavy.urdf") && Catch::Contains("link 'a'"));
}

TEST_CASE("Hardening: .sto header keys are matched whatever their case, and a repeated key is an error", "[hardening]") {
  const std::string body = "endheader\ntime\tq\n0\t1\n1\t2\n";
  // Before: "indegrees=yes" was kept as free text and the angles were read as radians.
  for (const char* line : {"indegrees=yes", "INDEGREES = Yes", "in_degrees=true"}) {
    const StorageTable t = StorageTable::parse(std::string("motion\n") + line + "\n" + body, "m.mot");
    CHECK(t.inDegreesGiven);
    CHECK(t.inDegrees);
  }
  CHECK_THAT(messageOf([&] { StorageTable::parse("motion\ninDegrees=yes\nindegrees=no\n" + body, "r.mot"); }),
             Catch::Contains("r.mot:3") && Catch::Contains("repeats"));
  CHECK_THAT(messageOf([&] { StorageTable::parse("motion\nnRows=2\nnrows=3\n" + body, "r.sto"); }),
             Catch::Contains("repeats"));
  // Unknown keys stay free description text.
  CHECK(StorageTable::parse("motion\nurdf=a.urdf\n" + body, "u.sto").description.size() == 1);
}

TEST_CASE("Hardening: a header text with a line break is written so that it reads back", "[hardening]") {
  // Before: a path with "\nendheader\n" in it ended the header early; the file could not be read.
  StorageTable t;
  t.name = "Inverse Dynamics";
  t.description = {"kinematics=/tmp/a\nendheader\nb.mot", "urdf=x\r\ny"};
  t.labels = {"time", "q_moment"};
  t.rows = {{0.0, 1.0}, {1.0, 2.0}};
  const TempFile out("newline.sto");
  t.writeFile(out.path());
  const StorageTable back = StorageTable::readFile(out.path());
  REQUIRE(back.rows.size() == 2);
  CHECK(back.description.size() == 2);
  CHECK(back.description[0] == "kinematics=/tmp/a\\nendheader\\nb.mot");
}

TEST_CASE("Hardening: a storage file never gets a non-finite value", "[hardening]") {
  StorageTable t;
  t.labels = {"time", "q_moment"};
  t.rows = {{0.0, 1.0}, {1.0, std::nan("")}};
  const TempFile out("nan.sto");
  CHECK_THAT(messageOf([&] { t.writeFile(out.path()); }), Catch::Contains("q_moment") && Catch::Contains("row 2"));
  CHECK_FALSE(std::ifstream(out.path()).good());
}

TEST_CASE("Hardening: coordinates x and x_speed make the kinematics columns ambiguous", "[hardening]") {
  // Before: column x_speed was taken as coordinate x_speed and as the speed of x at once.
  const HumanModel model(UrdfDescription::parse(chainUrdf("1", kInertia, "x", "x_speed"), "xs.urdf"));
  const TempFile motion("xs.csv", "time,x,x_speed\n0,0,0\n1,1,1\n2,2,2\n3,3,3\n4,4,4\n5,5,5\n6,6,6\n");
  const KinematicsTable k = KinematicsTable::readFile(motion.path());
  CHECK_THAT(messageOf([&] { k.toCoordinates(model); }), Catch::Contains("ambiguous") && Catch::Contains("x_speed"));
}

TEST_CASE("Hardening: kinematics with huge time values are differentiated, not looped on forever", "[hardening]") {
  // Before: SimTK's GCV spline search never returned for times around 1e80 s (a hang).
  const HumanModel model(UrdfDescription::parse(chainUrdf("1", kInertia), "c.urdf"));
  std::string csv = "time,j1,j2\n";
  for (int i = 0; i < 12; ++i) {
    char row[128];
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g\n", 1e80 * (1 + i), 0.1 * i, 0.2 * i);
    csv += row;
  }
  const TempFile motion("bigtime.csv", csv);
  const CoordinateTrajectory tr = KinematicsTable::readFile(motion.path()).toCoordinates(model);
  for (int r = 0; r < 12; ++r) {
    CHECK(tr.qdot(r, 0) == Approx(0.1 / 1e80));
    CHECK(std::abs(tr.qddot(r, 0)) < 1e-150);
  }
}

TEST_CASE("Hardening: an empty EMUSIM_MODELS_DIR is unset for both model lookups", "[hardening]") {
  // Before: the suit lookup ignored an empty value, the astronaut lookup returned "".
  const char* old = std::getenv("EMUSIM_MODELS_DIR");
  const std::string saved = old ? old : "";
  ::setenv("EMUSIM_MODELS_DIR", "", 1);
  std::string astronaut, suit;
  try {
    astronaut = HumanModel::findModelsDir();
  } catch (const Error&) {
    astronaut = "(throws)";
  }
  suit = modelsDirectory();
  if (old) ::setenv("EMUSIM_MODELS_DIR", saved.c_str(), 1);
  else ::unsetenv("EMUSIM_MODELS_DIR");
  CHECK(astronaut == suit);
  CHECK_FALSE(suit.empty());
}
