#include "emusim/replay/TaskReplay.h"

#include "emusim/humanmodel/HumanModel.h"
#include "emusim/replay/AstronautNodes.h"
#include "emusim/replay/JointNodes.h"
#include "emusim/replay/TaskBodyNodes.h"
#include "emusim/tasks/TaskCondition.h"
#include "emusim/tasks/TaskDefinition.h"

namespace emusim {

ReplayScene taskReplayScene(const TaskResult& result, const std::string& taskFile, const std::string& astronautDir) {
  // Kinematics only: no suit mass, loop closure or passive joints are needed to place the
  // segments (the recorded coordinates already satisfy the loop closure).
  AstronautOptions o;
  o.loopClosures = false;
  o.passiveJoints = false;
  o.astronautDir = astronautDir;
  const std::unique_ptr<HumanModel> model = HumanModel::makeAstronaut(o);
  const std::string folder = astronautDir.empty() ? HumanModel::findModelsDir() + "/astronaut" : astronautDir;
  std::unique_ptr<EmuMassProperties> suit;
  if (TaskCondition::fromName(result.condition).suited)
    suit = std::make_unique<EmuMassProperties>(EmuMassProperties::readFile(folder + "/emu_mass_properties.xml"));

  ReplayScene scene;
  scene.task = result.task;
  scene.condition = result.condition;
  scene.time_s = result.time_s;
  scene.materials = replayMaterials();
  scene.nodes = astronautNodes(*model, {result.coordinates, result.q_rad}, suit.get());
  std::vector<JointTorqueSeries> joints;  // suited runs record their suit joints' torques
  for (std::size_t j = 0; j < result.suitJointCoordinates.size(); ++j) {
    JointTorqueSeries s{result.suitJointCoordinates[j], {}};
    for (std::size_t f = 0; f < result.time_s.size(); ++f)
      s.torque_Nm.push_back(result.suitHysteresisTorque_Nm.at(f).at(j) + result.suitDampingTorque_Nm.at(f).at(j));
    joints.push_back(std::move(s));
  }
  for (ReplayNode& n : jointNodes(*model, scene.nodes, joints, scene.materials)) scene.nodes.push_back(std::move(n));
  scene.nodes.push_back(footRestraintNode(*model));
  for (ReplayNode& n : taskBodyNodes(checkedTaskFile(taskFile), result)) scene.nodes.push_back(std::move(n));
  scene.check();
  return scene;
}

}  // namespace emusim
