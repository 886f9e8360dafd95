// UrdfDescription: the parsed description matches the file, and every class of bad URDF is
// rejected with a message naming the element.
#include "TestPaths.h"
#include "UrdfFixtures.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/UrdfDescription.h"

#include <catch2/catch.hpp>
#include <tinyxml.h>

#include <cmath>
#include <sstream>
#include <string>

using emusim::UrdfDescription;
using emusim::UrdfJointType;
using emusim_test::astronautFile;
using emusim_test::dataFile;

namespace {

std::array<double, 3> vec3(const char* text) {
  std::array<double, 3> v{{0, 0, 0}};
  if (!text) return v;
  std::istringstream in(text);
  in >> v[0] >> v[1] >> v[2];
  return v;
}

double attr(const TiXmlElement* e, const char* name) {
  double v = 0;
  REQUIRE(e);
  REQUIRE(e->QueryDoubleAttribute(name, &v) == TIXML_SUCCESS);
  return v;
}

std::string messageOf(const std::string& path) {
  try {
    UrdfDescription::readFile(path);
  } catch (const emusim::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("two-link arm description: masses, centres of mass, inertias, axes, limits, dynamics") {
  const UrdfDescription d = UrdfDescription::readFile(dataFile("two_link_arm.urdf"));
  CHECK(d.robotName() == "two_link_arm");
  CHECK(d.rootLinkName() == "base");
  REQUIRE(d.links().size() == 3);
  REQUIRE(d.joints().size() == 2);
  // Tree order: parents before children.
  CHECK(d.links()[0].name == "base");
  CHECK(d.links()[1].name == "upper");
  CHECK(d.links()[2].name == "lower");
  // Values are decimal literals of the file; parsed by strtod they are exact to the last bit.
  const auto& upper = d.link("upper");
  CHECK(upper.hasInertial);
  CHECK(upper.inertial.mass_kg == 2.0);
  CHECK(upper.inertial.X_LC.p_m[1] == -0.2);
  CHECK(upper.inertial.izz == 0.05);
  const auto& lower = d.link("lower");
  CHECK(lower.inertial.mass_kg == 1.5);
  CHECK(lower.inertial.iyy == 0.02);
  CHECK(lower.inertial.X_LC.rpy_rad[0] == Approx(M_PI / 2).margin(1e-15));
  CHECK_FALSE(d.link("base").hasInertial);
  const auto& shoulder = d.joint("shoulder");
  CHECK(shoulder.type == UrdfJointType::Revolute);
  CHECK(shoulder.parentLink == "base");
  CHECK(shoulder.childLink == "upper");
  CHECK(shoulder.axis == std::array<double, 3>{{0, 0, 1}});
  CHECK(shoulder.hasLimits);
  CHECK(shoulder.lower == -3.0);
  CHECK(shoulder.upper == 3.0);
  CHECK(shoulder.effort == 100.0);
  CHECK(shoulder.hasDynamics);
  CHECK(shoulder.damping == 0.1);
  const auto& elbow = d.joint("elbow");
  CHECK(elbow.X_PJ.p_m[1] == -0.5);
  CHECK_FALSE(elbow.hasDynamics);
  CHECK(d.totalMass_kg() == 3.5);
  CHECK(d.mobilityCount() == 2);
  CHECK_THROWS_WITH(d.link("nope"), Catch::Contains("no link named 'nope'"));
  CHECK_THROWS_WITH(d.joint("nope"), Catch::Contains("no joint named 'nope'"));
}

TEST_CASE("astronaut description matches the URDF file element by element") {
  const std::string path = astronautFile("astronaut.urdf");
  const UrdfDescription d = UrdfDescription::readFile(path);
  // Independent read of the same file with TinyXML.
  TiXmlDocument doc(path.c_str());
  REQUIRE(doc.LoadFile());
  int links = 0, joints = 0;
  for (const TiXmlElement* e = doc.RootElement()->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    ++links;
    const auto& l = d.link(e->Attribute("name"));
    const TiXmlElement* in = e->FirstChildElement("inertial");
    REQUIRE(l.hasInertial == (in != nullptr));
    if (!in) continue;
    // Exact: both sides parse the same decimal text with strtod.
    CHECK(l.inertial.mass_kg == attr(in->FirstChildElement("mass"), "value"));
    const auto com = vec3(in->FirstChildElement("origin")->Attribute("xyz"));
    CHECK(l.inertial.X_LC.p_m == com);
    const TiXmlElement* I = in->FirstChildElement("inertia");
    CHECK(l.inertial.ixx == attr(I, "ixx"));
    CHECK(l.inertial.iyy == attr(I, "iyy"));
    CHECK(l.inertial.izz == attr(I, "izz"));
    CHECK(l.inertial.ixy == attr(I, "ixy"));
  }
  for (const TiXmlElement* e = doc.RootElement()->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    ++joints;
    const auto& j = d.joint(e->Attribute("name"));
    CHECK(std::string(e->Attribute("type")) == "revolute");
    CHECK(j.type == UrdfJointType::Revolute);
    CHECK(j.parentLink == e->FirstChildElement("parent")->Attribute("link"));
    CHECK(j.childLink == e->FirstChildElement("child")->Attribute("link"));
    CHECK(j.X_PJ.p_m == vec3(e->FirstChildElement("origin")->Attribute("xyz")));
    // Axes are unit vectors in the file, so normalisation leaves them unchanged.
    CHECK(j.axis == vec3(e->FirstChildElement("axis")->Attribute("xyz")));
    CHECK(j.lower == attr(e->FirstChildElement("limit"), "lower"));
    CHECK(j.upper == attr(e->FirstChildElement("limit"), "upper"));
  }
  CHECK(links == 32);   // 12 segments (pelvis in 2 halves), the restraint, 9 x 2 intermediate
  CHECK(joints == 31);
  CHECK(static_cast<int>(d.links().size()) == links);
  CHECK(static_cast<int>(d.joints().size()) == joints);
  CHECK(d.rootLinkName() == "foot_restraint");
  CHECK(d.mobilityCount() == 31);  // 3-dof ankles, hips, lumbar, shoulders, wrists; knees, elbows
  // 97.26 % of 75 kg (no feet); the file holds 12 significant digits -> 1e-9 kg.
  CHECK(d.totalMass_kg() == Approx(0.9726 * 75.0).margin(1e-9));
  // Spot checks against the generator's arithmetic (de Leva shank 4.33 %, CM 43.95 % from the
  // knee, model shank 0.43 m): m = 3.2475 kg, COM 0.43 (1 - 0.4395) = 0.241015 m above the ankle.
  CHECK(d.link("r_shank").inertial.mass_kg == Approx(3.2475).margin(1e-12));
  CHECK(d.link("r_shank").inertial.X_LC.p_m[1] == Approx(0.241015).margin(1e-12));
  CHECK(d.joint("r_elbow_flexion").upper == Approx(150.0 * M_PI / 180.0).margin(1e-11));
  CHECK(d.joint("r_knee_flexion").X_PJ.p_m[1] == Approx(0.43).margin(1e-15));
  CHECK_FALSE(d.link("r_hip_link1").hasInertial);
}

TEST_CASE("bad URDF: a joint naming a missing link is rejected, naming link and joint") {
  const std::string m = messageOf(dataFile("bad_missing_link.urdf"));
  CHECK_THAT(m, Catch::Contains("bad_missing_link.urdf") && Catch::Contains("forearm") &&
                    Catch::Contains("elbow"));
}

TEST_CASE("bad URDF: a joint cycle is rejected, naming the links and joints of the cycle") {
  const std::string m = messageOf(dataFile("bad_cycle.urdf"));
  CHECK_THAT(m, Catch::Contains("cycle") && Catch::Contains("a -(ab)-> b") &&
                    Catch::Contains("b -(bc)-> c") && Catch::Contains("c -(ca)-> a"));
}

TEST_CASE("bad URDF: a terminal massless link is rejected, naming it") {
  const std::string m = messageOf(dataFile("bad_massless_terminal.urdf"));
  CHECK_THAT(m, Catch::Contains("link 'tip'") && Catch::Contains("massless") &&
                    Catch::Contains("joint 'wrist'"));
}

TEST_CASE("bad URDF: an inertia violating the triangle inequality is rejected, naming the link") {
  const std::string m = messageOf(dataFile("bad_inertia.urdf"));
  CHECK_THAT(m, Catch::Contains("link 'upper'") && Catch::Contains("triangle inequality") &&
                    Catch::Contains("izz=0.05"));
}

TEST_CASE("bad URDF: a negative mass is rejected, naming the link") {
  const std::string m = messageOf(dataFile("bad_negative_mass.urdf"));
  CHECK_THAT(m, Catch::Contains("link 'upper'") && Catch::Contains("mass"));
}

TEST_CASE("bad URDF: an unknown joint type is rejected, naming joint and type") {
  const std::string m = messageOf(dataFile("bad_joint_type.urdf"));
  CHECK_THAT(m, Catch::Contains("shoulder") && Catch::Contains("ball"));
}

TEST_CASE("bad URDF: unreadable file and malformed XML are rejected") {
  CHECK_THAT(messageOf(dataFile("no_such_file.urdf")), Catch::Contains("cannot open"));
  CHECK_THROWS_WITH(UrdfDescription::parse("<robot name='x'><link name='a'>", "inline"),
                    Catch::Contains("inline") && Catch::Contains("urdfdom"));
}

TEST_CASE("URDF joint types map onto the description (continuous, prismatic, fixed, planar, "
          "floating)") {
  const char* xml = emusim_test::jointTypesUrdf();
  const UrdfDescription d = UrdfDescription::parse(xml, "types");
  CHECK(d.joint("j1").type == UrdfJointType::Continuous);
  CHECK(d.joint("j1").axis == std::array<double, 3>{{0, 0, 1}});  // normalised
  CHECK(d.joint("j2").type == UrdfJointType::Prismatic);
  CHECK(d.joint("j2").axis == std::array<double, 3>{{0, 1, 0}});
  CHECK(d.joint("j3").type == UrdfJointType::Fixed);
  CHECK(d.joint("j4").type == UrdfJointType::Planar);
  CHECK(d.joint("j5").type == UrdfJointType::Floating);
  CHECK(d.mobilityCount() == 1 + 1 + 0 + 3 + 6);
  CHECK(std::string(emusim::toString(UrdfJointType::Planar)) == "planar");
}

TEST_CASE("tree order follows the file: right leg first in the astronaut, as written") {
  const UrdfDescription d = UrdfDescription::readFile(astronautFile("astronaut.urdf"));
  // The file lists the right leg's joints first (urdfdom itself sorts joints by name).
  CHECK(d.joints().front().name == "r_ankle_rotation");
  CHECK(d.links()[1].name == "r_ankle_link1");
  // Depth first: the whole right leg, the lumbar and both arms (children of the right pelvis
  // half) come before the left leg, which starts at the restraint again.
  std::size_t rArm = 0, lLeg = 0;
  for (std::size_t i = 0; i < d.joints().size(); ++i) {
    if (d.joints()[i].name == "r_shoulder_flexion") rArm = i;
    if (d.joints()[i].name == "l_ankle_rotation") lLeg = i;
  }
  CHECK(rArm < lLeg);
  CHECK(d.link("trunk").childJoints.front() == "r_shoulder_flexion");
}
