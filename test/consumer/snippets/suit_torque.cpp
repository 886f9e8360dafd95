// test/consumer/snippets/suit_torque.cpp
// The elbow's suit torque along a short flexion-extension, from the shipped elbow major loop.
#include <emusim/foundation/Units.h>
#include <emusim/suitmodel/MajorLoopFile.h>
#include <emusim/suitmodel/PreisachModel.h>

#include <cstdio>

int main() {
  using namespace emusim;
  // Major loop -> generated reversal curves -> Everett surface (2-degree cells) -> model.
  const PreisachModel elbow = PreisachModel::fromMajorLoopFile(majorLoopFileForJoint("elbow"));
  // The joint's memory: it came up from full extension to 35 degrees.
  PreisachHistory history = elbow.makeHistory(InitialBranch::Ascending, 35 * kRadPerDeg);
  for (double angle_deg : {50.0, 74.0, 45.0, 64.0}) {
    // Positive: the suit pushes the elbow toward extension.
    const double torque_Nm = elbow.advance(history, angle_deg * kRadPerDeg);
    std::printf("%5.1f deg: %6.3f N m\n", angle_deg, torque_Nm);
  }
}
