// test/consumer/snippets/new_task.cpp
// A new task: a 15 kg tool caddy pulled 10 cm toward the astronaut in 4 s by the right hand,
// the left hand free; the joint work with a rigid lower body, unsuited and suited.
#include <emusim/tasks/EnergyBalance.h>
#include <emusim/tasks/PathMotion.h>
#include <emusim/tasks/TaskRunner.h>
#include <emusim/tasks/TaskWork.h>

#include <cmath>
#include <iostream>

class CaddyPull : public emusim::Task {
public:
  std::string name() const override { return "caddy_pull"; }
  double duration_s() const override { return path_.duration_s(); }

  void addToScene(emusim::SceneBuilder& scene) const override {
    const SimTK::Vec3 hand_G = scene.massCenter_G("r_hand");
    scene.requireReach("r_hand", hand_G + path_.displacement_G(duration_s()), "the caddy at the end");
    const SimTK::Transform X_GC(hand_G + SimTK::Vec3(0.15, 0, 0));  // its centre 15 cm beyond the hand
    const double mass_kg = 15.0;
    SimTK::Body::Rigid body(SimTK::MassProperties(mass_kg, SimTK::Vec3(0),
                                                  mass_kg * SimTK::UnitInertia::brick(0.15, 0.1, 0.1)));
    SimTK::MobilizedBody::Free caddy(scene.updMatter().updGround(), X_GC, body, SimTK::Transform());
    SimTK::Motion::Custom(caddy, new emusim::PathMotion(path_));  // the drive: translation along the path
    scene.grasp("r_hand", caddy, X_GC, emusim::SceneBuilder::GraspKind::Weld);
    emusim::Drive drive;
    drive.name = "caddy displacement";
    drive.body = caddy.getMobilizedBodyIndex();
    drive.direction_G = SimTK::Vec3(-1, 0, 0);
    drive.target = 0.10;  // m
    scene.setDrive(drive);
    scene.reportPoint("caddy_cm", caddy, SimTK::Vec3(0));
  }

private:
  emusim::PayloadPath path_ = emusim::PayloadPath::sinusoidalVelocity(SimTK::Vec3(-1, 0, 0), 0.10, 4.0);
};

int main() {
  const CaddyPull task;
  for (const char* condition : {"rigid_unsuited", "rigid_suited"}) {
    emusim::TaskOptions options;
    options.condition = emusim::TaskCondition::fromName(condition);
    const emusim::TaskRunner runner(task, options);  // builds and finalizes the scene
    const emusim::TaskResult result = runner.run();    // kinematic phase, then inverse dynamics
    const emusim::EnergyBalance energy = emusim::calcEnergyBalance(result);
    std::cout << condition << ": joint work " << emusim::totalJointWork_J(result) << " J (sum of integral |P| dt), "
              << energy.suitWork_J << " J of it done on the suit; caddy moved " << result.driveProgress.back() << " m\n";
    if (std::abs(result.driveProgress.back() - 0.10) > 1e-9) return 1;
  }
  return 0;
}
