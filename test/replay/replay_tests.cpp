// emusim::replay: the GLB container, the glTF document, the meshes, the segments' shapes and the
// scene's poses (synthetic motions whose answer is known: one joint turned, a point moved).
#include "MiniJson.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/replay/AstronautNodes.h"
#include "emusim/replay/GlbContainer.h"
#include "emusim/replay/GltfDocument.h"
#include "emusim/replay/JointNodes.h"
#include "emusim/replay/MeshShapes.h"
#include "emusim/replay/ReplayGlb.h"
#include "emusim/replay/SegmentShape.h"
#include "emusim/replay/TaskBodyNodes.h"
#include "emusim/replay/TaskReplay.h"
#include "emusim/tasks/TaskDefinition.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <iostream>
#include <set>

using namespace emusim;

namespace {

const std::string kModels = EMUSIM_MODELS_DIR_FOR_TESTS;

std::uint32_t word(const std::vector<std::uint8_t>& b, std::size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (std::uint32_t(b[at + 3]) << 24);
}

// Floats of an accessor (FLOAT components only), read through its buffer view.
std::vector<float> floatsOf(const minijson::Value& doc, const std::vector<std::uint8_t>& bin, int accessor) {
  const auto& a = doc["accessors"][accessor];
  REQUIRE(a["componentType"].n == 5126);
  const auto& v = doc["bufferViews"][static_cast<std::size_t>(a["bufferView"].n)];
  const std::map<std::string, int> width{{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
  const std::size_t n = static_cast<std::size_t>(a["count"].n) * width.at(a["type"].s);
  REQUIRE(v["byteLength"].n == 4.0 * n);
  std::vector<float> out(n);
  std::memcpy(out.data(), bin.data() + static_cast<std::size_t>(v["byteOffset"].n), 4 * n);
  return out;
}

double rotationAngle(const SimTK::Rotation& a, const SimTK::Rotation& b) {
  return (~a * b).convertRotationToAngleAxis()[0];
}

std::unique_ptr<HumanModel> kinematicAstronaut() {
  AstronautOptions o;
  o.loopClosures = false;
  o.passiveJoints = false;
  o.modelsDir = kModels;
  return HumanModel::makeAstronaut(o);
}

// Two frames, every coordinate 0 but `coordinate` = angle in the second.
RecordedCoordinates oneJointTurned(const HumanModel& model, const std::string& coordinate, double angle) {
  RecordedCoordinates m;
  for (const auto& c : model.getCoordinates()) m.names.push_back(c.name);
  m.q.assign(2, std::vector<double>(m.names.size(), 0.0));
  m.q[1][static_cast<std::size_t>(model.findCoordinateIndex(coordinate))] = angle;
  return m;
}

// A task result of two frames (1 s apart) at the zero pose, with the given recorded points.
TaskResult syntheticResult(const HumanModel& model, const std::string& condition,
                           const std::vector<std::pair<std::string, std::array<SimTK::Vec3, 2>>>& points) {
  TaskResult r;
  r.task = "synthetic";
  r.condition = condition;
  for (const auto& c : model.getCoordinates()) r.coordinates.push_back(c.name);
  r.time_s = {0.0, 1.0};
  r.q_rad.assign(2, std::vector<double>(r.coordinates.size(), 0.0));
  r.points_m.assign(2, {});
  for (const auto& [name, at] : points) {
    r.pointNames.push_back(name);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 3; ++k) r.points_m[f].push_back(at[f][k]);
  }
  return r;
}

}  // namespace

TEST_CASE("GLB container: header, two chunks padded to 4 bytes, read back") {
  const std::string json = "{\"a\":1}";  // 7 bytes: one space of padding
  const std::vector<std::uint8_t> bin{1, 2, 3, 4, 5};  // three zeros of padding
  const std::vector<std::uint8_t> glb = GlbContainer::pack(json, bin);
  CHECK(glb.size() == 12 + 8 + 8 + 8 + 8);
  CHECK(word(glb, 0) == 0x46546C67);
  CHECK(std::string(glb.begin(), glb.begin() + 4) == "glTF");
  CHECK(word(glb, 4) == 2);
  CHECK(word(glb, 8) == glb.size());
  CHECK(word(glb, 12) == 8);
  CHECK(word(glb, 16) == 0x4E4F534A);
  CHECK(glb[20 + 7] == ' ');
  CHECK(word(glb, 28) == 8);
  CHECK(word(glb, 32) == 0x004E4942);
  CHECK((glb[36 + 5] == 0 && glb[36 + 6] == 0 && glb[36 + 7] == 0));
  const GlbChunks c = GlbContainer::unpack(glb, "test");
  CHECK(c.json == json + " ");
  CHECK(std::vector<std::uint8_t>(c.bin.begin(), c.bin.begin() + 5) == bin);
  CHECK(GlbContainer::pack(json, {}).size() == 28);  // no BIN chunk
}

TEST_CASE("GLB container: a bad magic, version, length or chunk is refused naming the file") {
  const std::vector<std::uint8_t> good = GlbContainer::pack("{}", {9, 9, 9, 9});
  auto broken = [&](std::size_t at, std::uint8_t value) {
    std::vector<std::uint8_t> b = good;
    b[at] = value;
    return b;
  };
  CHECK_THROWS_WITH(GlbContainer::unpack(broken(0, 'x'), "f.glb"), Catch::Contains("f.glb") && Catch::Contains("magic"));
  CHECK_THROWS_WITH(GlbContainer::unpack(broken(4, 1), "f.glb"), Catch::Contains("version 1"));
  CHECK_THROWS_WITH(GlbContainer::unpack(broken(8, 99), "f.glb"), Catch::Contains("the header says"));
  CHECK_THROWS_WITH(GlbContainer::unpack(broken(12, 5), "f.glb"), Catch::Contains("not a multiple of 4"));
  CHECK_THROWS_WITH(GlbContainer::unpack(broken(16, 'X'), "f.glb"), Catch::Contains("not JSON"));
  CHECK_THROWS_WITH(GlbContainer::unpack({1, 2, 3}, "f.glb"), Catch::Contains("shorter"));
}

TEST_CASE("glTF document: aligned buffer views, POSITION and time min/max, an animation") {
  GltfDocument doc;
  const int m = doc.addMaterial({"grey", {{0.5, 0.5, 0.5, 1}}, 0, 1, false, false});
  const int mesh = doc.addMesh("box", boxMesh({0.2, 0.4, 0.6}), m);
  GltfNode n;
  n.name = "b\"ox";  // escaped in the JSON
  n.mesh = mesh;
  const int node = doc.addNode(n);
  doc.setAnimationTimes({0, 0.5, 1.5});
  doc.addTranslationChannel(node, {{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}}});
  doc.addRotationChannel(node, {{{0, 0, 0, 2}}, {{0, 0, 0, -1}}, {{0, 0, 1, 1}}});  // normalized, sign kept continuous
  const GlbChunks c = GlbContainer::unpack(GlbContainer::pack(doc.json(), doc.binary()), "doc");
  const minijson::Value j = minijson::parse(c.json);
  CHECK(j["asset"]["version"].s == "2.0");
  CHECK(j["nodes"][0]["name"].s == "b\"ox");
  const double bufferLength = j["buffers"][0]["byteLength"].n;
  CHECK(bufferLength <= c.bin.size());
  CHECK(c.bin.size() - bufferLength < 4);
  for (const auto& v : j["bufferViews"].a) {
    CHECK(std::fmod(v["byteOffset"].n, 4) == 0);
    CHECK(v["byteOffset"].n + v["byteLength"].n <= bufferLength);
  }
  const auto& prim = j["meshes"][0]["primitives"][0];
  const auto& pos = j["accessors"][static_cast<std::size_t>(prim["attributes"]["POSITION"].n)];
  CHECK(pos["min"][0].n == Approx(-0.1).epsilon(1e-6));
  CHECK(pos["max"][2].n == Approx(0.3).epsilon(1e-6));
  CHECK(j["accessors"][static_cast<std::size_t>(prim["indices"].n)]["componentType"].n == 5123);  // 24 vertices: ushort
  const auto& anim = j["animations"][0];
  CHECK(anim["name"].s == "motion");
  REQUIRE(anim["channels"].a.size() == 2);
  const auto& input = j["accessors"][static_cast<std::size_t>(anim["samplers"][0]["input"].n)];
  CHECK(input["min"][0].n == 0);
  CHECK(input["max"][0].n == 1.5);
  const std::vector<float> q = floatsOf(j, c.bin, static_cast<int>(anim["samplers"][1]["output"].n));
  CHECK(q[3] == 1.0f);
  CHECK(q[7] == 1.0f);  // -1 flipped to +1: the same rotation, the short way from the one before
  CHECK(q[10] == Approx(std::sqrt(0.5)).epsilon(1e-6));  // (0, 0, 1, 1) normalized
  CHECK(q[11] == Approx(std::sqrt(0.5)).epsilon(1e-6));
  CHECK_THROWS_WITH(doc.setAnimationTimes({0, 1}), Catch::Contains("set once"));
  GltfDocument other;
  CHECK_THROWS_WITH(other.setAnimationTimes({0, 1, 1}), Catch::Contains("not after the one before"));
  CHECK_THROWS_WITH(other.addMesh("x", boxMesh({1, 1, 1}), 0), Catch::Contains("no material"));
}

TEST_CASE("meshes: unit normals and counter-clockwise faces turned outward") {
  struct Shape {
    const char* name;
    TriangleMesh mesh;
    std::array<double, 3> halfExtent;
  };
  const std::vector<Shape> shapes{{"capsule", capsuleMesh(0.05, 0.3), {0.05, 0.2, 0.05}},
                                  {"ellipsoid", ellipsoidMesh({0.1, 0.2, 0.3}), {0.1, 0.2, 0.3}},
                                  {"box", boxMesh({0.2, 0.4, 0.6}), {0.1, 0.2, 0.3}},
                                  {"cylinder", cylinderMesh(0.1, 0.5), {0.1, 0.25, 0.1}},
                                  {"sphere", sphereMesh(0.07), {0.07, 0.07, 0.07}}};
  for (const Shape& s : shapes) {
    INFO(s.name);
    s.mesh.check(s.name);
    std::array<double, 3> extent{0, 0, 0};
    for (std::size_t v = 0; v < s.mesh.vertexCount(); ++v) {
      const auto& n = s.mesh.normal[v];
      CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == Approx(1).epsilon(1e-6));
      for (int k = 0; k < 3; ++k) extent[k] = std::max(extent[k], double(std::abs(s.mesh.position_m[v][k])));
    }
    for (int k = 0; k < 3; ++k) CHECK(extent[k] == Approx(s.halfExtent[k]).epsilon(1e-6));
    // Convex and centred on the origin: every counter-clockwise face's normal points away from it.
    int inward = 0;
    for (std::size_t t = 0; t < s.mesh.triangleCount(); ++t) {
      const auto& a = s.mesh.position_m[s.mesh.indices[3 * t]];
      const auto& b = s.mesh.position_m[s.mesh.indices[3 * t + 1]];
      const auto& c = s.mesh.position_m[s.mesh.indices[3 * t + 2]];
      const SimTK::Vec3 A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), C(c[0], c[1], c[2]);
      if (~((B - A) % (C - A)) * (A + B + C) <= 0) ++inward;
    }
    CHECK(inward == 0);
  }
  const TriangleMesh torus = torusMesh(0.2, 0.02);
  for (const auto& n : torus.normal) CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == Approx(1).epsilon(1e-6));
  CHECK_THROWS_WITH(capsuleMesh(0, 1), Catch::Contains("capsule radius"));
  CHECK_THROWS_WITH(torusMesh(0.1, 0.2), Catch::Contains("ring radius"));
}

TEST_CASE("segment shapes: lengths to the child joints and radii of a body, in metres") {
  const UrdfDescription urdf = UrdfDescription::readFile(kModels + "/astronaut/astronaut.urdf");
  const std::vector<SegmentShape> shapes = segmentShapes(urdf);
  std::set<std::string> links;
  for (const SegmentShape& s : shapes) {
    links.insert(s.link);
    std::cout << "segment " << s.link << ": length " << s.length_m() << " m, radius " << s.radius_m << " m";
    if (s.extensionRadius_m > 0) std::cout << ", continued to " << s.extensionEnd_L << " (radius " << s.extensionRadius_m << " m)";
    std::cout << "\n";
    // An adult's segments (1.75 m stature): a hand's 0.1 m to a thigh's 0.45 m; limb radii 3 to 10
    // cm, the trunk's 15 cm.
    CHECK(s.length_m() > 0.05);
    CHECK(s.length_m() < 0.6);
    CHECK(s.radius_m > 0.02);
    CHECK(s.radius_m < 0.2);
  }
  CHECK(links == std::set<std::string>{"r_shank", "r_thigh", "pelvis_r", "l_shank", "l_thigh", "pelvis_l", "trunk",
                                       "r_upper_arm", "r_forearm", "r_hand", "l_upper_arm", "l_forearm", "l_hand"});
  for (const SegmentShape& s : shapes) {
    if (s.link == "r_upper_arm") CHECK(s.length_m() == Approx(0.3).margin(1e-12));  // the elbow's origin in the URDF
    if (s.link == "trunk") {
      // The trunk carries the head (de Leva's head and neck): drawn on to 0.7-0.9 m above the lumbar joint.
      CHECK(s.extensionRadius_m > 0);
      CHECK(s.extensionEnd_L[1] + s.extensionRadius_m > 0.6);
      CHECK(s.extensionEnd_L[1] + s.extensionRadius_m < 0.9);
    }
    if (s.link != "trunk") CHECK(s.extensionRadius_m == 0);
  }
}

TEST_CASE("astronaut nodes: the forearm turns by the elbow angle, about the elbow") {
  const auto model = kinematicAstronaut();
  const double angle = 0.7;
  const std::vector<ReplayNode> nodes = astronautNodes(*model, oneJointTurned(*model, "r_elbow_flexion", angle), nullptr);
  auto pose = [&](const std::string& name) -> const std::vector<SimTK::Transform>& {
    for (const ReplayNode& n : nodes)
      if (n.name == name) return n.X_GN;
    FAIL("no node " << name);
    throw 0;
  };
  CHECK(nodes.size() == 13);
  CHECK(rotationAngle(pose("r_forearm")[0].R(), pose("r_forearm")[1].R()) == Approx(angle).margin(1e-12));
  CHECK(rotationAngle(pose("r_hand")[0].R(), pose("r_hand")[1].R()) == Approx(angle).margin(1e-12));
  CHECK(rotationAngle(pose("r_upper_arm")[0].R(), pose("r_upper_arm")[1].R()) == Approx(0).margin(1e-12));
  CHECK(rotationAngle(pose("l_forearm")[0].R(), pose("l_forearm")[1].R()) == Approx(0).margin(1e-12));
  // The forearm's origin is the elbow: it stays; the wrist swings on a chord of 2 L sin(angle/2).
  CHECK((pose("r_forearm")[1].p() - pose("r_forearm")[0].p()).norm() == Approx(0).margin(1e-12));
  const double forearm = (pose("r_hand")[0].p() - pose("r_forearm")[0].p()).norm();
  CHECK((pose("r_hand")[1].p() - pose("r_hand")[0].p()).norm() == Approx(2 * forearm * std::sin(angle / 2)).epsilon(1e-12));
  // The elbow sits the upper arm's length (0.3 m) from the shoulder.
  CHECK((pose("r_forearm")[0].p() - pose("r_upper_arm")[0].p()).norm() == Approx(0.3).epsilon(1e-12));

  const EmuMassProperties suit = EmuMassProperties::readFile(kModels + "/astronaut/emu_mass_properties.xml");
  const std::vector<ReplayNode> suited = astronautNodes(*model, oneJointTurned(*model, "r_elbow_flexion", angle), &suit);
  std::size_t parts = 0;
  for (const ReplayNode& n : suited)
    if (n.name.rfind("suit:", 0) == 0) {
      parts += n.parts.size();
      for (std::size_t f = 0; f < 2; ++f) {  // a shell moves with its segment
        const std::string link = n.name.substr(5);
        for (const ReplayNode& s : suited)
          if (s.name == link) CHECK((s.X_GN[f].p() - n.X_GN[f].p()).norm() == 0);
      }
    }
  CHECK(parts == suit.components().size());
  CHECK_THROWS_WITH(astronautNodes(*model, {{"no_such_joint"}, {{0.0}}}, nullptr), Catch::Contains("no_such_joint"));
}

TEST_CASE("task bodies: the payload follows payload_cm, the wheel's spoke points at the knob") {
  const auto model = kinematicAstronaut();
  const TaskFile spartan = checkedTaskFile(kModels + "/tasks/spartan_payload.csv");
  const SimTK::Vec3 start(0.6, 1.2, 0.0), end = start + SimTK::Vec3(-0.25, 0, 0);
  const TaskResult payload = syntheticResult(*model, "rigid_unsuited", {{"payload_cm", {start, end}}});
  const std::vector<ReplayNode> p = taskBodyNodes(spartan, payload);
  REQUIRE(p.size() == 1);
  CHECK(p[0].name == "payload");
  CHECK((p[0].X_GN[1].p() - p[0].X_GN[0].p()).norm() == Approx(spartan.number("path_distance")).epsilon(1e-12));
  CHECK((p[0].X_GN[0].p() - start).norm() == 0);
  float hi = 0;
  for (const auto& v : p[0].parts[0].mesh.position_m) hi = std::max(hi, v[0]);
  CHECK(hi == Approx(spartan.number("payload_size_x") / 2).epsilon(1e-6));

  const TaskFile wheelFile = checkedTaskFile(kModels + "/tasks/handwheel.csv");
  const double radius = wheelFile.number("wheel_radius");
  const SimTK::Vec3 centre(0.4, 1.0, 0.2);
  const TaskResult wheel = syntheticResult(*model, "rigid_unsuited",
      {{"wheel_centre", {centre, centre}}, {"knob", {centre + SimTK::Vec3(radius, 0, 0), centre + SimTK::Vec3(0, radius, 0)}}});
  const std::vector<ReplayNode> w = taskBodyNodes(wheelFile, wheel);
  REQUIRE(w.size() == 2);
  CHECK(w[0].name == "wheel");
  CHECK(w[1].name == "knob");
  CHECK(rotationAngle(w[0].X_GN[0].R(), w[0].X_GN[1].R()) == Approx(SimTK::Pi / 2).epsilon(1e-12));  // a quarter turn
  for (std::size_t f = 0; f < 2; ++f)
    CHECK((w[0].X_GN[f] * SimTK::Vec3(radius, 0, 0) - w[1].X_GN[f].p()).norm() == Approx(0).margin(1e-12));
  CHECK_THROWS_WITH(taskBodyNodes(wheelFile, payload), Catch::Contains("recorded no point 'knob'"));
}

TEST_CASE("replay glb of a task result: nodes, the suit only when suited, an animation of every frame") {
  const auto model = kinematicAstronaut();
  const SimTK::Vec3 start(0.6, 1.2, 0.0), end = start + SimTK::Vec3(-0.25, 0, 0);
  for (const std::string condition : {"rigid_suited", "compliant_unsuited"}) {
    INFO(condition);
    TaskResult r = syntheticResult(*model, condition, {{"payload_cm", {start, end}}});
    r.task = "spartan_payload";
    const ReplayScene scene = taskReplayScene(r, kModels + "/tasks/spartan_payload.csv", kModels + "/astronaut");
    const std::vector<std::uint8_t> glb = replayGlb(scene);
    const GlbChunks c = GlbContainer::unpack(glb, condition);
    const minijson::Value j = minijson::parse(c.json);
    const auto& e = j["asset"]["extras"]["emusim"];
    CHECK(e["task"].s == "spartan_payload");
    CHECK(e["condition"].s == condition);
    CHECK(e["frames"].n == 2);
    CHECK(e["duration_s"].n == 1);
    CHECK(e["up"].s == "+y");
    CHECK(e["units"].s == "m");
    std::set<std::string> names;
    for (const auto& n : j["nodes"].a) names.insert(n["name"].s);
    for (const char* n : {"r_upper_arm", "r_forearm", "trunk", "payload", "foot_restraint"}) CHECK(names.count(n) == 1);
    CHECK(names.count("suit:trunk") == (condition == "rigid_suited" ? 1u : 0u));
    std::size_t animated = 0;
    for (const ReplayNode& n : scene.nodes) animated += n.animated() ? 1 : 0;
    CHECK(j["animations"].a.size() == 1);
    CHECK(j["animations"][0]["channels"].a.size() == 2 * animated);
    CHECK(j["scenes"].a.size() == 1);
    // Every node of the scene is reachable from the scene's roots.
    std::size_t reached = 0;
    std::vector<std::size_t> stack;
    for (const auto& root : j["scenes"][0]["nodes"].a) stack.push_back(static_cast<std::size_t>(root.n));
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++reached;
      if (j["nodes"][k].has("children"))
        for (const auto& ch : j["nodes"][k]["children"].a) stack.push_back(static_cast<std::size_t>(ch.n));
    }
    CHECK(reached == j["nodes"].a.size());
  }
}

TEST_CASE("joint nodes: at the joint's centre, coloured by the peak suit torque, the torque per frame in extras") {
  const auto model = kinematicAstronaut();
  const RecordedCoordinates motion = oneJointTurned(*model, "r_shoulder_flexion", 0.4);
  const std::vector<ReplayNode> segments = astronautNodes(*model, motion, nullptr);
  std::vector<GltfMaterial> materials;
  const std::vector<ReplayNode> joints =
      jointNodes(*model, segments, {{"r_elbow_flexion", {1.0, -2.0}}, {"r_shoulder_flexion", {4.0, 0.5}}}, materials);
  REQUIRE(joints.size() == 2);
  CHECK(joints[0].name == "joint:r_elbow_flexion");
  const ReplayNode* forearm = nullptr;
  for (const ReplayNode& n : segments)
    if (n.name == "r_forearm") forearm = &n;
  REQUIRE(forearm);
  for (std::size_t f = 0; f < 2; ++f) CHECK((joints[0].X_GN[f].p() - forearm->X_GN[f].p()).norm() == 0);
  // The shoulder turned the arm: the elbow moved with it.
  CHECK((joints[0].X_GN[1].p() - joints[0].X_GN[0].p()).norm() == Approx(2 * 0.3 * std::sin(0.2)).epsilon(1e-12));
  REQUIRE(materials.size() == 2);
  CHECK(materials[0].baseColor_rgba[0] == Approx(0.5));  // peak 2 of the largest peak 4
  CHECK(materials[0].baseColor_rgba[2] == Approx(0.5));
  CHECK(materials[1].baseColor_rgba[0] == Approx(1.0));
  const minijson::Value e = minijson::parse(joints[0].extras);
  CHECK(e["coordinate"].s == "r_elbow_flexion");
  REQUIRE(e["torque_Nm"].a.size() == 2);
  CHECK(e["torque_Nm"][1].n == -2.0);
  CHECK(e["peak_abs_torque_Nm"].n == 2.0);
  CHECK_THROWS_WITH(jointNodes(*model, segments, {{"r_elbow_flexion", {1.0}}}, materials), Catch::Contains("1 torques for 2 frames"));
}
