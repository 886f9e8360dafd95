// A user program against the installed package: prints the models folder the library uses
// (the install test checks it is the installed one, also after the prefix was moved) and checks
// that the suit and the astronaut are read from it, in the consumer's Release mode.
#include <emusim/foundation/ModelFiles.h>
#include <emusim/humanmodel/HumanModel.h>
#include <emusim/suitmodel/MajorLoopFile.h>
#include <emusim/suitmodel/PreisachModel.h>

#include <cmath>
#include <iostream>

int main() {
  const std::string models = emusim::modelsDirectory();
  std::cout << "models directory: " << models << "\n";
  const std::string loop = emusim::majorLoopFileForJoint("elbow");
  const emusim::PreisachModel elbow = emusim::PreisachModel::fromMajorLoopFile(loop);
  emusim::PreisachHistory history = elbow.makeHistory(emusim::InitialBranch::Ascending, 0.8);
  const double torque_Nm = elbow.torque_Nm(history, 0.8);
  emusim::AstronautOptions options;
  options.suited = true;
  const auto astronaut = emusim::HumanModel::makeAstronaut(options);
  SimTK::State s = astronaut->getDefaultState();
  astronaut->getSystem().realize(s, SimTK::Stage::Position);
  const double mass_kg = astronaut->calcTotalMass_kg(s);
  std::cout << "elbow loop " << loop << ": " << torque_Nm << " N m at 0.8 rad; suited astronaut "
            << mass_kg << " kg\n";
  const bool sameFolder = loop == models + "/emu/elbow.csv" && emusim::HumanModel::findModelsDir() == models;
  return sameFolder && std::isfinite(torque_Nm) && std::abs(mass_kg - (72.945 + 146.4)) < 1e-6 ? 0 : 1;
}
