#include "emusim/replay/MotionReplay.h"

#include "emusim/replay/AstronautNodes.h"
#include "emusim/replay/JointNodes.h"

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
  std::vector<JointTorqueSeries> joints;  // with --suit: each suit joint's torque along the motion
  for (std::size_t j = 0; j < cost.result.suit.size(); ++j) {
    const SuitJointSeries& s = cost.result.suit[j];
    JointTorqueSeries series{model.getCoordinates()[cost.result.suitCoordinate[j]].name, {}};
    for (std::size_t f = 0; f < s.hysteresis_Nm.size(); ++f) series.torque_Nm.push_back(s.hysteresis_Nm[f] + s.damping_Nm[f]);
    joints.push_back(std::move(series));
  }
  for (ReplayNode& n : jointNodes(model, scene.nodes, joints, scene.materials)) scene.nodes.push_back(std::move(n));
  scene.nodes.push_back(footRestraintNode(model));
  scene.check();
  return scene;
}

}  // namespace emusim
