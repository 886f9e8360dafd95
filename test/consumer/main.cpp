// A user program against the installed package: the elbow suit torque from the installed
// loop file, and the suited astronaut (Simbody, built in the consumer's Release mode).
#include <emusim/suitmodel/PreisachModel.h>
#include <emusim/tasks/Astronaut.h>

#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const emusim::PreisachModel model = emusim::PreisachModel::fromMajorLoopFile(argv[1]);
  emusim::PreisachHistory history = model.makeHistory(emusim::InitialBranch::Ascending, 0.8);
  const double torque_Nm = model.torque_Nm(history, 0.8);
  std::cout << "elbow suit torque at 0.8 rad, ascending: " << torque_Nm << " N m\n";
  emusim::AstronautOptions options;
  options.suited = true;
  const auto astronaut = emusim::Astronaut::build(options);
  SimTK::State s = astronaut->model().getDefaultState();
  astronaut->model().getSystem().realize(s, SimTK::Stage::Acceleration);
  const double mass_kg = astronaut->model().calcTotalMass_kg(s);
  std::cout << "suited astronaut: " << mass_kg << " kg, " << astronaut->suitJoints().size() << " suit joints\n";
  return std::isfinite(torque_Nm) && std::abs(mass_kg - (72.945 + 146.4)) < 1e-6 ? 0 : 1;
}
