#pragma once
// What one run of the payload translation task produced: the recorded motion, the
// inverse-dynamics joint torques and the self-checks, frame by frame, in the human model's
// coordinate order. SI units (rad, rad/s, N m, m, s).
#include <string>
#include <vector>

namespace emusim {

struct PayloadTaskResult {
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
  // Self-checks per frame.
  std::vector<double> payloadDisplacement_m;   // along the path from the start
  std::vector<double> handPositionError_m;     // max over both hands: hand CM vs its payload point
  std::vector<double> constraintError;         // max |position error| of all enabled constraints
  std::vector<double> payloadResidual_N;       // |generalized force left on the payload| after ID
  std::vector<double> kineticEnergy_J;         // human + suit + payload
  std::vector<double> passiveElasticEnergy_J;  // of the passive joint law
  std::vector<double> suitWork_J;              // work done on the suit so far (all suit joints)
  // The suit joints' own share, [frame][suit joint] (suited runs only; empty otherwise):
  // suit angle theta and its rate, hysteresis torque f, damping torque c*thetadot (both in the
  // suit angle's sense: positive resists increasing theta) and the work the astronaut has done
  // on the joint so far, int (f + c thetadot) thetadot dt.
  std::vector<std::string> suitJoints, suitJointCoordinates;
  std::vector<std::vector<double>> suitAngle_rad, suitAngleRate_radPerS, suitHysteresisTorque_Nm,
      suitDampingTorque_Nm, suitJointWork_J;
  // Start posture minus the thesis's posture, per coordinate (rad; see equilibriumStart).
  std::vector<double> startShift_rad;
  // Named points for stick figures: [frame][point] = x, y, z in Ground (m).
  std::vector<std::string> stickPointNames;
  std::vector<std::vector<double>> stickPoints_m;
  int integratorSteps = 0;
  int equilibriumIterations = 0;               // Newton iterations of the equilibrium start (0: none)
  double sceneWall_s = 0;                      // building, assembling and settling the scene
  double simulationWall_s = 0, inverseDynamicsWall_s = 0;
};

}  // namespace emusim
