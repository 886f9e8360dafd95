#pragma once
// What one run of any task produced: the recorded motion, the inverse-dynamics joint torques,
// the reported points and the self-checks, frame by frame, in the human model's coordinate
// order. SI units (rad, rad/s, N m, m, s). Writers, reports and plots take this type, whatever
// the task.
#include "emusim/tasks/ValidityCheck.h"

#include <string>
#include <vector>

namespace emusim {

struct TaskResult {
  std::string task;                            // e.g. "spartan_payload"
  std::string condition;                       // e.g. "rigid_suited"
  std::vector<std::string> coordinates;        // human coordinate names
  std::vector<double> time_s;
  // [frame][coordinate]
  std::vector<std::vector<double>> q_rad, u_radPerS, udot_radPerS2;
  // Net joint torque (muscles and tissues, passive impedance included), inverse dynamics.
  std::vector<std::vector<double>> jointTorque_Nm;
  // The passive-impedance part of it (the law at the recorded q, u) and the suit's generalized
  // force on the coordinate (a load, not part of the joint torque).
  std::vector<std::vector<double>> passiveTorque_Nm, suitTorque_Nm;

  // Reported points: the stick figure (joint centres, hand centres of mass) and the task's own
  // points, [frame][3 * point + axis] in Ground (m).
  std::vector<std::string> pointNames;
  std::vector<std::vector<double>> points_m;

  // The drive's progress (the task says what it is: m along a path, rad of a wheel) and its
  // value at the end of the motion, as prescribed.
  std::string driveName, driveUnit;
  double driveTarget = 0;
  std::vector<double> driveProgress;

  // Self-checks per frame.
  std::vector<double> graspError_m;            // max over the grasps: translational position error
  std::vector<double> constraintError;         // max |position error| of all enabled constraints
  std::vector<double> unactuatedResidual;      // |generalized force left on the environment| after ID (N, N m)
  std::vector<double> kineticEnergy_J;         // human + suit + environment
  std::vector<double> passiveElasticEnergy_J;  // of the passive joint law
  std::vector<double> suitWork_J;              // work done on the suit so far (all suit joints)
  std::vector<double> environmentPower_W;      // power of the loads other than the suit (gravity, environment forces) on the system
  // The suit joints' own share, [frame][suit joint] (suited runs only; empty otherwise):
  // suit angle theta and its rate, hysteresis torque f, damping torque c*thetadot (both in the
  // suit angle's sense: positive resists increasing theta) and the work the astronaut has done
  // on the joint so far, int (f + c thetadot) thetadot dt.
  std::vector<std::string> suitJoints, suitJointCoordinates;
  std::vector<std::vector<double>> suitAngle_rad, suitAngleRate_radPerS, suitHysteresisTorque_Nm,
      suitDampingTorque_Nm, suitJointWork_J;
  // The run's validity checks (ResultValidity.h), each with its tolerance and verdict.
  std::vector<ValidityCheck> validity;
  // Start posture minus the file's initial posture, per coordinate (rad; see equilibriumStart).
  std::vector<double> startShift_rad;
  int integratorSteps = 0;
  int equilibriumIterations = 0;               // Newton iterations of the equilibrium start (0: none)
  double sceneWall_s = 0;                      // building, assembling and settling the scene
  double simulationWall_s = 0, inverseDynamicsWall_s = 0;
};

}  // namespace emusim
