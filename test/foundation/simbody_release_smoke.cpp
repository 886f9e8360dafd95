// Realizes a one-pendulum Simbody system through Acceleration. Built in the Release
// configuration: with -DNDEBUG against Debian's Simbody 3.7 this segfaults (State layout
// mismatch); emusim_use_simbody adds -UNDEBUG so it must run and return 0.
#include <Simbody.h>
#include <cmath>
#include <iostream>

int main() {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::YAxis, 9.81);
  SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
  SimTK::MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(), body,
                                     SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  SimTK::State state = system.realizeTopology();
  pendulum.setOneQ(state, 0, 0.5);
  system.realizeModel(state);
  system.realize(state, SimTK::Stage::Acceleration);
  // Pendulum of unit length, unit mass, inertia 1 about its centre: I_pin = 1 + 1 = 2,
  // udot = -g sin(q) * 1 / 2.
  const double expected = -9.81 * std::sin(0.5) / 2.0;
  const double got = pendulum.getOneUDot(state, 0);
  std::cout << "udot = " << got << " expected " << expected << "\n";
  return std::abs(got - expected) < 1e-12 ? 0 : 1;
}
