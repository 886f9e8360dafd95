// HumanModel: the astronaut as a Simbody system (mass, dof, suit, loop closure, lookup,
// conventions checked against the thesis's planar geometry).
#include "TestPaths.h"
#include "UrdfFixtures.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/HumanModel.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using emusim::AstronautOptions;
using emusim::HumanModel;
using emusim_test::astronautFile;
using emusim_test::dataFile;

namespace {
AstronautOptions fromSource(bool suited) {
  AstronautOptions o;
  o.suited = suited;
  o.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
  return o;
}
}  // namespace

TEST_CASE("unsuited astronaut: 31 coordinates, total mass 72.945 kg, pelvis loop closure") {
  const auto model = HumanModel::makeAstronaut(fromSource(false));
  const SimTK::State& s = model->getDefaultState();
  CHECK(model->getNumCoordinates() == 31);
  CHECK(s.getNU() == 31);
  CHECK(s.getNQ() == 31);  // all pins: one q per u
  // 97.26 % of the 75 kg subject; 12-significant-digit file values -> 1e-9 kg.
  CHECK(model->calcTotalMass_kg(s) == Approx(72.945).margin(1e-9));
  CHECK(model->calcTotalMass_kg(s) ==
        Approx(model->getDescription().totalMass_kg()).margin(1e-12));
  REQUIRE(model->getLoopClosureConstraints().size() == 1);
  CHECK_FALSE(model->isSuited());
  // Six weld equations: 31 tree mobilities - 6 = 25 degrees of freedom of the closed model.
  SimTK::State st = s;
  model->getSystem().realize(st, SimTK::Stage::Position);
  CHECK(st.getNQErr() == 6);
  // The two pelvis halves coincide in the zero pose (both legs have the same geometry).
  CHECK(SimTK::max(SimTK::abs(st.getQErr())) < 1e-14);
}

TEST_CASE("suited astronaut adds exactly the EMU's 146.4 kg (thesis Table 3.1)") {
  const auto unsuited = HumanModel::makeAstronaut(fromSource(false));
  const auto suited = HumanModel::makeAstronaut(fromSource(true));
  const double m0 = unsuited->calcTotalMass_kg(unsuited->getDefaultState());
  const double m1 = suited->calcTotalMass_kg(suited->getDefaultState());
  // File values carry 12 significant digits: the sum is 146.4 to ~1e-11 kg.
  CHECK(m1 - m0 == Approx(146.4).margin(1e-9));
  CHECK(suited->isSuited());
  CHECK(suited->getNumCoordinates() == 31);  // the suit adds bodies, no degrees of freedom
  const emusim::EmuMassProperties emu =
      emusim::EmuMassProperties::readFile(astronautFile("emu_mass_properties.xml"));
  CHECK(emu.statedTotalMass_kg() == 146.4);
  // One welded body per carrying link, holding the composite of that link's components: its
  // mass, and its centre of mass, equal the components' (sum; mass-weighted mean; 1e-12).
  std::set<std::string> links;
  for (const auto& c : emu.components()) links.insert(c.link);
  REQUIRE(suited->getSuitBodies().size() == links.size());
  const SimTK::State& s = suited->getDefaultState();
  for (std::size_t k = 0; k < suited->getSuitBodies().size(); ++k) {
    const std::string& link = suited->getSuitBodyLinks()[k];
    double m = 0;
    SimTK::Vec3 mc(0);
    for (const auto& c : emu.components())
      if (c.link == link) {
        m += c.mass_kg;
        mc += c.mass_kg * SimTK::Vec3(c.com_L_m[0], c.com_L_m[1], c.com_L_m[2]);
      }
    const auto& body = suited->getMatter().getMobilizedBody(suited->getSuitBodies()[k]);
    CHECK(body.getBodyMass(s) == Approx(m).margin(1e-12));
    CHECK((body.getBodyMassCenterStation(s) - mc / m).norm() < 1e-12);
  }
  // The trunk carries PLSS, oxygen pack, avionics, HUT, helmet, LCVG part and the remainder.
  CHECK(links.count("trunk") == 1);
}

TEST_CASE("thesis initial posture: right-hand centre of mass where the thesis's planar chain "
          "puts it") {
  auto model = HumanModel::makeAstronaut(fromSource(false));
  SimTK::State s = model->getDefaultState();
  model->applyPosture(s, emusim::Posture::readFile(astronautFile("initial_posture.xml")));
  model->getSystem().realize(s, SimTK::Stage::Position);
  // Thesis Appendix E: angles of each segment relative to the previous one, counter-clockwise.
  const double d = M_PI / 180;
  const double q[6] = {90 * d, 47 * d, -52 * d, 270 * d, 5 * d, 0 * d};
  const double len[6] = {0.43, 0.43, 0.575, 0.300, 0.28, 0.05515};
  double x = 0, y = 0, a = 0;
  for (int i = 0; i < 6; ++i) {
    a += q[i];
    x += len[i] * std::cos(a);
    y += len[i] * std::sin(a);
  }
  const SimTK::MobilizedBody& hand = model->getBody("r_hand");
  const SimTK::Vec3 com_G = hand.findStationLocationInGround(s, hand.getBodyMassCenterStation(s));
  const SimTK::MobilizedBody& shank = model->getBody("r_shank");
  const SimTK::Vec3 ankle_G = shank.getBodyOriginLocation(s);
  // Same lengths and angles, two independent computations: agreement to rounding (1e-12 m).
  CHECK(com_G[0] - ankle_G[0] == Approx(x).margin(1e-12));
  CHECK(com_G[1] - ankle_G[1] == Approx(y).margin(1e-12));
  CHECK(com_G[2] - ankle_G[2] == Approx(0.35 / 2 - 0.175 / 2).margin(1e-12));
  // The posture is symmetric, so the pelvis weld stays satisfied.
  CHECK(SimTK::max(SimTK::abs(s.getQErr())) < 1e-12);
  CHECK(model->getQ(s, "r_hip_flexion") == Approx(52 * d).margin(1e-15));
}

TEST_CASE("lookup of bodies and coordinates by name, with errors naming the element") {
  const auto model = HumanModel::makeAstronaut(fromSource(false));
  CHECK(model->hasBody("trunk"));
  CHECK(model->getBody("r_hand").getBodyMass(model->getDefaultState()) ==
        Approx(0.0061 * 75).margin(1e-12));
  const auto& c = model->getCoordinate("l_elbow_flexion");
  CHECK(c.joint == "l_elbow_flexion");
  CHECK(c.rotational);
  CHECK(c.hasLimits);
  CHECK(c.upper == Approx(150 * M_PI / 180).margin(1e-11));
  CHECK(model->findCoordinateIndex("nope") == -1);
  CHECK_THROWS_WITH(model->getBody("left_foot"), Catch::Contains("no link named 'left_foot'"));
  CHECK_THROWS_WITH(model->getCoordinate("r_neck"), Catch::Contains("no coordinate named 'r_neck'"));
  emusim::Posture bad;
  bad.set("r_neck", 0.1);
  SimTK::State s = model->getDefaultState();
  CHECK_THROWS_WITH(model->applyPosture(s, bad), Catch::Contains("r_neck"));
}

TEST_CASE("URDF axes become the pin axes: a +0.3 rad elbow rotates the forearm about the URDF "
          "axis") {
  const HumanModel model(emusim::UrdfDescription::readFile(dataFile("two_link_arm.urdf")));
  SimTK::State s = model.getDefaultState();
  model.setQ(s, "elbow", 0.3);
  model.getSystem().realize(s, SimTK::Stage::Position);
  const SimTK::Rotation R = model.getBody("lower").getBodyRotation(s);
  const SimTK::Rotation expected(0.3, SimTK::ZAxis);
  CHECK((~R * expected).convertRotationToAngleAxis()[0] == Approx(0).margin(1e-14));
  // Inertial frames honoured: link 2's rotated inertial gives Izz = 0.02 about its COM.
  const SimTK::MassProperties mp = model.getBody("lower").getBodyMassProperties(s);
  const SimTK::Inertia I_C = mp.calcCentralInertia();
  CHECK(I_C.getMoments()[2] == Approx(0.02).margin(1e-15));
  CHECK(I_C.getMoments()[1] == Approx(0.01).margin(1e-15));
  CHECK(mp.getMassCenter()[1] == Approx(-0.15).margin(1e-15));
}

TEST_CASE("every URDF joint type builds the matching Simbody mobilizer") {
  const char* xml = emusim_test::jointTypesUrdf();
  const HumanModel model(emusim::UrdfDescription::parse(xml, "types"));
  const SimTK::State& s0 = model.getDefaultState();
  CHECK(s0.getNU() == 1 + 1 + 3 + 6);
  CHECK(s0.getNQ() == 1 + 1 + 3 + 7);  // the free joint's rotation is a quaternion
  CHECK(model.getCoordinate("j2").rotational == false);
  CHECK(model.getCoordinate("j4_rz").rotational);
  CHECK_FALSE(model.getCoordinate("j5_wx").hasScalarQ);
  SimTK::State s = s0;
  model.setQ(s, "j2", 0.25);  // slider along the URDF axis +y
  model.getSystem().realize(s, SimTK::Stage::Position);
  CHECK(model.getBody("b").getBodyOriginLocation(s)[1] == Approx(0.25).margin(1e-15));
  CHECK(model.getBody("c").getBodyOriginLocation(s)[2] == Approx(1.0).margin(1e-15));
}

TEST_CASE("passive joint element is switchable per State") {
  auto model = HumanModel::makeAstronaut(fromSource(false));
  SimTK::State s = model->getDefaultState();
  CHECK(model->hasPassiveJoints());
  CHECK(model->isPassiveJointsEnabled(s));
  model->getSystem().realize(s, SimTK::Stage::Dynamics);
  // Zero pose: the elbow sits 90 deg below its bias -> +k * pi/2 = 2 * pi/2 N m (file values).
  const auto& c = model->getCoordinate("r_elbow_flexion");
  const SimTK::Vector& f = model->getSystem().getMobilityForces(s, SimTK::Stage::Dynamics);
  CHECK(f[c.u] == Approx(2.0 * M_PI / 2).margin(1e-12));
  model->setPassiveJointsEnabled(s, false);
  CHECK_FALSE(model->isPassiveJointsEnabled(s));
  model->getSystem().realize(s, SimTK::Stage::Dynamics);
  CHECK(model->getSystem().getMobilityForces(s, SimTK::Stage::Dynamics)[c.u] == 0.0);
}

TEST_CASE("bad side files: a loop closure or suit component naming a missing link") {
  emusim::HumanModelOptions o;
  emusim::LoopClosure lc;
  lc.name = "x";
  lc.link1 = "upper";
  lc.link2 = "hand";
  o.loopClosures.push_back(lc);
  const auto arm = emusim::UrdfDescription::readFile(dataFile("two_link_arm.urdf"));
  CHECK_THROWS_WITH(HumanModel(arm, o), Catch::Contains("loop closure 'x'") &&
                                           Catch::Contains("link 'hand'"));
  emusim::HumanModelOptions o2;
  o2.suit = emusim::EmuMassProperties::readFile(astronautFile("emu_mass_properties.xml"));
  CHECK_THROWS_WITH(HumanModel(arm, o2), Catch::Contains("primary_life_support_system") &&
                                            Catch::Contains("'trunk'"));
  emusim::HumanModelOptions o3;
  emusim::PassiveJointParameters p;
  p.coordinate = "wrist";
  o3.passiveJoints.push_back(p);
  CHECK_THROWS_WITH(HumanModel(arm, o3), Catch::Contains("'wrist'"));
}

TEST_CASE("coordinate signs follow the documented anatomical conventions on both sides") {
  emusim::AstronautOptions o = fromSource(false);
  o.loopClosures = false;  // kinematics of the tree only; no assembly involved
  const auto model = HumanModel::makeAstronaut(o);
  // Displacement (m, Ground) of a body's origin (or mass centre) when one coordinate moves by
  // +0.3 rad from the given start posture.
  auto move = [&](const std::string& coordinate, const std::string& link, bool com,
                  const std::vector<std::pair<std::string, double>>& start = {}) {
    SimTK::State s = model->getDefaultState();
    for (const auto& kv : start) model->setQ(s, kv.first, kv.second);
    auto where = [&](const SimTK::State& st) {
      model->getSystem().realize(st, SimTK::Stage::Position);
      const SimTK::MobilizedBody& b = model->getBody(link);
      return com ? b.findStationLocationInGround(st, b.getBodyMassCenterStation(st))
                 : b.getBodyOriginLocation(st);
    };
    const SimTK::Vec3 before = where(s);
    model->setQ(s, coordinate, model->getQ(s, coordinate) + 0.3);
    return SimTK::Vec3(where(s) - before);
  };
  for (const char* side : {"r_", "l_"}) {
    const std::string sd = side;
    const double lateral = sd == "r_" ? +1.0 : -1.0;  // +z is the subject's right
    // Leg chains (the tree runs from the foot up): dorsiflexion tilts the shank forward, knee
    // flexion tilts the thigh back, hip flexion tilts the pelvis and trunk forward.
    CHECK(move(sd + "ankle_flexion", sd + "thigh", false)[0] > 0.05);
    const std::string pelvis = sd == "r_" ? "pelvis_r" : "pelvis_l";  // origin: the hip centre
    CHECK(move(sd + "knee_flexion", pelvis, false)[0] < -0.05);
    CHECK(move(sd + "hip_flexion", pelvis, true)[0] > 0.0);
    // Stance-hip adduction drops the contralateral (midline) side of the pelvis.
    CHECK(move(sd + "hip_adduction", pelvis, true)[1] < 0.0);
    // Inversion (sole toward the midline, relative to the shank) with the foot flat in the
    // restraint means the shank leans medially: the knee moves toward the midline.
    CHECK(lateral * move(sd + "ankle_inversion", sd + "thigh", false)[2] < -0.05);
    // Arms: flexion brings the hanging arm forward; adduction toward the midline; elbow and
    // wrist flexion bring the forearm and hand forward.
    CHECK(move(sd + "shoulder_flexion", sd + "hand", true)[0] > 0.1);
    CHECK(lateral * move(sd + "shoulder_adduction", sd + "hand", true)[2] < -0.1);
    CHECK(move(sd + "elbow_flexion", sd + "hand", true)[0] > 0.05);
    CHECK(move(sd + "wrist_flexion", sd + "hand", true)[0] > 0.005);
    // Internal rotation with the elbow at 90 deg swings the forearm toward the midline.
    CHECK(lateral * move(sd + "shoulder_rotation", sd + "hand", true,
                         {{sd + "elbow_flexion", M_PI / 2}})[2] < -0.05);
    // Ulnar deviation (palm forward): the hand swings toward the little-finger (medial) side.
    CHECK(lateral * move(sd + "wrist_deviation", sd + "hand", true)[2] < -0.005);
  }
  // Lumbar: flexion leans the trunk forward, bending to the right, rotation turns to the left
  // (the right shoulder comes forward).
  CHECK(move("lumbar_flexion", "trunk", true)[0] > 0.05);
  CHECK(move("lumbar_bending", "trunk", true)[2] > 0.05);
  CHECK(move("lumbar_rotation", "r_upper_arm", false)[0] > 0.02);
}

TEST_CASE("bodies added after construction (a payload) keep the coordinates' q and u indices") {
  auto model = HumanModel::makeAstronaut(fromSource(false));
  SimTK::MobilizedBody::Slider payload(
      model->updMatter().Ground(), SimTK::Transform(),
      SimTK::Body::Rigid(SimTK::MassProperties(1200, SimTK::Vec3(0), SimTK::Inertia(300))),
      SimTK::Transform());
  model->updSystem().realizeTopology();
  SimTK::State s = model->getDefaultState();
  CHECK(s.getNU() == 32);
  for (const auto& c : model->getCoordinates()) {
    const SimTK::MobilizedBody& mb = model->getMatter().getMobilizedBody(c.mobod);
    CHECK(mb.getFirstQIndex(s) + c.indexInMobilizer == c.q);
    CHECK(mb.getFirstUIndex(s) + c.indexInMobilizer == c.u);
  }
  CHECK(payload.getFirstUIndex(s) == 31);
}
