#include "emusim/replay/MotionReplay.h"

#include "emusim/replay/AstronautNodes.h"

namespace emusim {

ReplayScene motionReplayScene(const MotionSuitCost& cost, const MotionModelOptions& options, const std::string& name) {
  const HumanModel& model = *cost.model;
  RecordedCoordinates motion;
  for (const HumanModel::Coordinate& c : model.getCoordinates()) motion.names.push_back(c.name);
  const CoordinateTrajectory& t = cost.trajectory;
  for (std::size_t f = 0; f < t.time_s.size(); ++f) {
    std::vector<double> q;
    for (int c = 0; c < t.q.ncol(); ++c) q.push_back(t.q(static_cast<int>(f), c));
    motion.q.push_back(std::move(q));
  }
  std::unique_ptr<EmuMassProperties> suit;
  if (options.suit) {
    const auto slash = options.urdf.find_last_of('/');
    const std::string beside = (slash == std::string::npos ? std::string(".") : options.urdf.substr(0, slash)) +
                               "/emu_mass_properties.xml";
    suit = std::make_unique<EmuMassProperties>(
        EmuMassProperties::readFile(options.suitMass.empty() ? beside : options.suitMass));
  }
  ReplayScene scene;
  scene.task = name;
  scene.condition = options.suit ? "suited" : "unsuited";
  scene.time_s = t.time_s;
  scene.materials = replayMaterials();
  scene.nodes = astronautNodes(model, motion, suit.get());
  scene.nodes.push_back(footRestraintNode(model));
  scene.check();
  return scene;
}

}  // namespace emusim
