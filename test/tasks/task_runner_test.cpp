// The generic runner and scene builder: runs are deterministic, repeatable on one scene and
// independent of the thread they run on; misuse of the builder is an error naming the task.
#include "emusim/foundation/Error.h"
#include "emusim/tasks/HandwheelTask.h"
#include "emusim/tasks/PathMotion.h"
#include "emusim/tasks/TaskBatch.h"
#include "emusim/tasks/TaskDefinition.h"
#include "emusim/tasks/TaskRunner.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "OneSecondWheel.h"

#include <catch2/catch.hpp>

#include <thread>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {

HandwheelParameters wheel() { return emusim_test::oneSecondWheel(); }

// A task that breaks one rule of the builder.
class Misuse : public Task {
public:
  enum Kind { NoDrive, TwoDrives, UnknownHand, UnknownCoordinate, UndeclaredForce, ZeroDirection };
  explicit Misuse(Kind k) : kind_(k) {}
  std::string name() const override { return "misuse"; }
  double duration_s() const override { return 1.0; }
  void addToScene(SceneBuilder& scene) const override {
    if (kind_ == UnknownCoordinate) scene.lockCoordinate("r_tail_flexion");
    if (kind_ == UnknownHand) scene.requireReach("r_foot", SimTK::Vec3(0), "x");
    if (kind_ == NoDrive) return;
    const SimTK::Transform X_GB(scene.massCenter_G("r_hand"));
    SimTK::MobilizedBody::Free box(scene.updMatter().updGround(), X_GB,
                                   SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(0.01))),
                                   SimTK::Transform());
    SimTK::Motion::Custom(box, new PathMotion(PayloadPath::sinusoidalVelocity(SimTK::Vec3(-1, 0, 0), 0.01, 1.0)));
    scene.grasp("r_hand", box, X_GB, SceneBuilder::GraspKind::Weld);
    if (kind_ == UndeclaredForce) SimTK::Force::MobilityLinearDamper(scene.updForces(), box, SimTK::MobilizerUIndex(3), 1.0);
    Drive d;
    d.body = box.getMobilizedBodyIndex();
    if (kind_ == ZeroDirection) d.direction_G = SimTK::Vec3(0);
    scene.setDrive(d);
    if (kind_ == TwoDrives) scene.setDrive(d);
  }

private:
  Kind kind_;
};

}  // namespace

TEST_CASE("Runs are deterministic and do not depend on the thread: one scene per thread, as runTasks does") {
  const HandwheelTask task(wheel(), "wheel");
  TaskOptions o;
  o.condition = TaskCondition::fromName("compliant_suited");  // suit histories and events in the State
  const TaskRunner runner(task, o);
  const TaskResult sequential = runner.run();
  const auto replayed = runner.replay(sequential);
  const TaskResult again = runner.run();  // the same scene, again: per-run data lives in the run's States
  CHECK(again.q_rad == sequential.q_rad);
  CHECK(again.jointTorque_Nm == sequential.jointTorque_Nm);
  CHECK(again.suitJointWork_J == sequential.suitJointWork_J);
  // Two more scenes, run at the same time on two threads, give the same numbers bit for bit.
  // (Two threads on ONE scene do not, with Simbody 3.7: see TaskRunner.h.)
  TaskResult a, b;
  std::vector<std::vector<double>> ra, rb;
  const TaskRunner runnerA(task, o), runnerB(task, o);
  std::thread ta([&] { a = runnerA.run(); ra = runnerA.replay(sequential); });
  std::thread tb([&] { b = runnerB.run(); rb = runnerB.replay(sequential); });
  ta.join();
  tb.join();
  for (const TaskResult* r : {&a, &b}) {
    REQUIRE(r->time_s.size() == sequential.time_s.size());
    CHECK(r->q_rad == sequential.q_rad);
    CHECK(r->jointTorque_Nm == sequential.jointTorque_Nm);
    CHECK(r->suitJointWork_J == sequential.suitJointWork_J);
  }
  CHECK(ra == replayed);
  CHECK(rb == replayed);
  CHECK(std::abs(sequential.driveProgress.back() - M_PI / 8) < 1e-12);
}

TEST_CASE("The scene builder rejects a task that breaks its rules, naming the task") {
  TaskOptions o;
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::NoDrive), o), Contains("task misuse rigid_unsuited: the task set no drive"));
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::TwoDrives), o), Contains("exactly one drive"));
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::UnknownHand), o), Contains("unknown hand 'r_foot'"));
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::UnknownCoordinate), o), Contains("r_tail_flexion"));
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::UndeclaredForce), o), Contains("not declared with addLoad"));
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::ZeroDirection), o), Contains("finite non-zero vector"));
  o.recordInterval_s = 0.03;
  CHECK_THROWS_WITH(TaskRunner(Misuse(Misuse::NoDrive), o), Contains("task misuse: the recording interval"));
  o.recordInterval_s = 0.01;
  HandwheelParameters p = wheel();
  p.duration_s = 0.004;  // shorter than one frame
  p.angle_rad = 0.01;    // slow enough for a hand (HandSpeed.h): the interval is what is wrong
  CHECK_THROWS_WITH(TaskRunner(HandwheelTask(p, "wheel"), o), Contains("shorter than the recording interval"));
}

TEST_CASE("A task file's locks hold one coordinate of a ball joint, its holds one speed, in every condition") {
  // The handwheel for 1 s, with the right shoulder's axial rotation locked and the left's held.
  const std::string file = "/tmp/emusim_locks_" + std::to_string(::getpid()) + ".csv";
  std::ifstream in(std::string(EMUSIM_MODELS_DIR_FOR_TESTS) + "/tasks/handwheel.csv");
  std::ofstream out(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("turn_duration,", 0) == 0) line = "turn_duration,1,s,test";
    if (line.rfind("turn_angle,", 0) == 0) line = "turn_angle,20,deg,test";
    out << line << "\n";
  }
  out << "locks,r_shoulder_rotation,-,test\nholds,l_shoulder_rotation,-,test\n";
  out.close();
  const TaskDefinition def = loadTaskFile(file);
  std::remove(file.c_str());
  for (const char* condition : {"rigid_unsuited", "compliant_suited"}) {
    TaskOptions o;
    o.condition = TaskCondition::fromName(condition);
    const TaskRunner runner(*def.task, o);  // compliant: the equilibrium start runs with a hold
    const TaskResult r = runner.run();
    const auto index = [&](const char* c) { return std::find(r.coordinates.begin(), r.coordinates.end(), c) - r.coordinates.begin(); };
    const auto range = [&](const char* c) {
      double lo = 1e9, hi = -1e9;
      for (const auto& q : r.q_rad) lo = std::min(lo, q[index(c)]), hi = std::max(hi, q[index(c)]);
      return hi - lo;
    };
    INFO(condition);
    CHECK(range("r_shoulder_rotation") < 1e-8);  // locked (constraint tolerance 1e-10)
    CHECK(range("l_shoulder_rotation") < 1e-8);  // held at zero speed from rest
    CHECK(range("r_shoulder_flexion") > 1e-3);   // the same ball joint's other coordinates move
    CHECK(range("r_elbow_flexion") > 1e-3);
  }
}

TEST_CASE("A stop request ends the task pool with Stopped: before it starts, inside a running job, between jobs") {
  const auto task = std::make_shared<const HandwheelTask>(wheel(), "wheel");
  TaskOptions o;
  o.condition = TaskCondition::fromName("rigid_suited");
  const std::vector<TaskJob> jobs{{task, o}, {task, o}};
  std::size_t finished = 0;
  std::vector<std::string> failed;
  const auto onDone = [&](std::size_t, TaskRun&) { ++finished; };
  const auto onFailed = [&](std::size_t, const std::string& m) { failed.push_back(m); };
  SECTION("requested before: no job runs") {
    StopRequest stop;
    stop.request();
    CHECK_THROWS_AS(runTasks(jobs, 2, false, {}, nullptr, &stop), Stopped);
  }
  SECTION("requested while the first job simulates (as a Python caller's Ctrl-C lands at any time)") {
    // The progress reporter's clock is read at each progress report of the running job: it
    // requests the stop there, and the job must end at its next check without a result.
    StopRequest stop;
    Progress::Options options;
    std::ostringstream sink;
    options.out = &sink;
    options.clock_s = [&] {
      stop.request();
      return 0.0;
    };
    Progress progress("test", jobs.size(), "runs", options);
    CHECK_THROWS_AS(runTaskJobs(jobs, 1, false, onDone, onFailed, true, &progress, &stop), Stopped);
    CHECK(finished == 0);
  }
  SECTION("requested when the first job is done: the second does not start") {
    StopRequest stop;
    CHECK_THROWS_AS(runTaskJobs(jobs, 1, false, [&](std::size_t k, TaskRun& r) { onDone(k, r); stop.request(); },
                                onFailed, true, nullptr, &stop), Stopped);
    CHECK(finished == 1);
  }
  CHECK(failed.empty());  // a stopped job is not a failure
}
