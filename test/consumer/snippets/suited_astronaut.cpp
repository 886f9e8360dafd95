// test/consumer/snippets/suited_astronaut.cpp
// The astronaut without and with the EMU: total mass, and the right-elbow torque that inverse
// dynamics gives for 1 rad/s^2 of elbow flexion from rest at 90 degrees (zero g, EVA).
#include <emusim/foundation/Units.h>
#include <emusim/humanmodel/HumanModel.h>
#include <emusim/humanmodel/InverseDynamicsSolver.h>

#include <cstdio>

int main() {
  for (const bool suited : {false, true}) {
    emusim::AstronautOptions options;
    options.suited = suited;  // adds the EMU's 146.4 kg as bodies welded to the segments
    const auto astronaut = emusim::HumanModel::makeAstronaut(options);
    const int n = astronaut->getNumCoordinates();
    const int elbow = astronaut->findCoordinateIndex("r_elbow_flexion");
    SimTK::Vector q(n, 0.0), qdot(n, 0.0), qddot(n, 0.0);  // rad, rad/s, rad/s^2
    q[elbow] = 90 * emusim::kRadPerDeg;
    qddot[elbow] = 1.0;
    emusim::InverseDynamicsSolver inverseDynamics(*astronaut);
    const SimTK::Vector& tau_Nm = inverseDynamics.solve(0.0, q, qdot, qddot);
    std::printf("%-8s %6.2f kg, elbow torque %.4f N m\n", suited ? "suited" : "unsuited",
                astronaut->calcTotalMass_kg(inverseDynamics.getState()), tau_Nm[elbow]);
  }
}
