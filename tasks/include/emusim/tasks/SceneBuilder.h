#pragma once
// Assembles a Scene: the astronaut of a condition in its initial posture, then whatever a task
// adds, then finalize(). Every method that changes the system is here; the Scene it returns is
// read-only. Positions asked of the builder are those of the initial posture (before assembly):
// a task places its environment from them.
#include "emusim/tasks/Scene.h"
#include "emusim/tasks/TaskOptions.h"

#include <map>
#include <memory>
#include <string>

namespace emusim {

class SceneBuilder {
public:
  enum class GraspKind {
    Weld,  // the hand's centre of mass frame welded to the object (position and orientation)
    Ball,  // the hand's centre of mass held at a point of the object, the hand free to turn
  };

  // Builds the astronaut of options.condition and applies the initial posture
  // (options.postureFile, or models/astronaut/initial_posture.xml). Throws emusim::Error.
  SceneBuilder(const std::string& taskName, const TaskOptions& options);
  ~SceneBuilder();

  const HumanModel& human() const { return scene_->human(); }
  const TaskCondition& condition() const { return scene_->condition_; }
  // Where a point of a human body is in the initial posture (Ground, m).
  SimTK::Vec3 massCenter_G(const std::string& link) const;
  SimTK::Vec3 origin_G(const std::string& link) const;
  SimTK::Rotation rotation_G(const std::string& link) const;

  // Throws emusim::Error if `target_G` is beyond the reach of the hand: from the shoulder with a
  // rigid lower body, from the ankle of the same side (the whole chain) with a compliant one.
  // `what` names the target in the message (e.g. "at its end the r_hand target").
  void requireReach(const std::string& hand, const SimTK::Vec3& target_G, const std::string& what) const;

  // The system, to add the task's bodies, forces and constraints (in the initial posture's
  // frame of reference: Ground).
  SimTK::SimbodyMatterSubsystem& updMatter();
  SimTK::GeneralForceSubsystem& updForces();
  // A human body, e.g. to attach a constraint to it.
  SimTK::MobilizedBody& updBody(const std::string& link);

  // The hand grasps `object`, whose body frame is at X_GO in the initial posture: the hand's
  // centre of mass stays where it is now on the object. Its error is reported per frame.
  void grasp(const std::string& hand, SimTK::MobilizedBody& object, const SimTK::Transform& X_GO, GraspKind kind);
  // The task's drive: a prescribed Motion the task has put on `drive.body` (removed in the replay).
  void setDrive(const Drive& drive);
  // Held at zero speed in the kinematic phase only (e.g. a redundant arm rotation the hand path
  // does not determine); free in inverse dynamics and in the replay.
  void holdCoordinate(const std::string& coordinate);
  // Held at its initial-posture angle in the kinematic phase only (a ConstantCoordinate
  // constraint on that one coordinate: the other coordinates of a ball joint stay free); free in
  // inverse dynamics and in the replay. The rigid lower body's joints are locked by the builder.
  void lockCoordinate(const std::string& coordinate);
  // An environment force element acting on the astronaut or the environment (e.g. a wheel's
  // friction): a load in inverse dynamics.
  void addLoad(SimTK::ForceIndex force);
  // A point reported every frame (Ground, m).
  void reportPoint(const std::string& name, const SimTK::MobilizedBody& body, const SimTK::Vec3& station_B);

  // Adds the replay's force element, assembles the initial posture with every constraint,
  // initializes the suit and, with a compliant lower body and options.equilibriumStart, settles
  // to static equilibrium. The builder is spent afterwards. Throws emusim::Error if assembly
  // leaves a grasp more than 1e-8 m off or no equilibrium is found.
  std::unique_ptr<const Scene> finalize();

private:
  void addStickFigure();
  void lockForCondition(SimTK::State& state) const;
  void assemble();
  void settleToEquilibrium();
  std::string what() const;  // "task <name> <condition>" for messages

  std::unique_ptr<Scene> scene_;
  TaskOptions options_;
  SimTK::Vector postureQ_;  // the initial posture (before the task's additions)
  // Every human body's frame and centre of mass in the initial posture (Ground): the task's
  // additions change the topology, after which no State of the posture can be realized.
  std::map<std::string, SimTK::Transform> X_GB_;
  std::map<std::string, SimTK::Vec3> massCenter_B_;
  int forcesBefore_ = 0;  // force elements of the astronaut; the task's must be declared loads
  bool finalized_ = false;
};

}  // namespace emusim
