// Loads the installed elbow major loop and evaluates the suit torque once.
#include <emusim/suitmodel/PreisachModel.h>
#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const emusim::PreisachModel model = emusim::PreisachModel::fromMajorLoopFile(argv[1]);
  emusim::PreisachHistory history = model.makeHistory(emusim::InitialBranch::Ascending, 0.8);
  const double torque_Nm = model.torque_Nm(history, 0.8);
  std::cout << "elbow suit torque at 0.8 rad, ascending: " << torque_Nm << " N m\n";
  return std::isfinite(torque_Nm) ? 0 : 1;
}
