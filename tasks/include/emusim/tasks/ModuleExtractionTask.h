#pragma once
// A Hubble-style module (orbital replacement unit, ORU) extraction: the module slides on guide
// rails (a prismatic joint to the telescope, here Ground) and both hands, welded to handles on
// its near face, pull it out along the rails toward the astronaut. The rails' friction is a
// viscous damper on the travel (a load the hands must overcome). Parameters and their sources:
// models/tasks/hubble_module_extraction.csv.
#include "emusim/tasks/PayloadPath.h"
#include "emusim/tasks/Task.h"

#include <string>

namespace emusim {

struct ModuleParameters {
  double mass_kg = 0;
  SimTK::Vec3 size_m{0, 0, 0};            // box: depth along the rail (x), width, height
  SimTK::Vec3 railDirection_G{-1, 0, 0};  // the pull's direction (unit after construction)
  double distance_m = 0, duration_s = 0;  // travel on the rails, sinusoidal velocity (eq. 3.16 form)
  double railDamping_NsPerM = 0;          // viscous friction of the rails
};

class ModuleExtractionTask : public Task {
public:
  // Throws emusim::Error naming a non-positive or non-finite parameter.
  ModuleExtractionTask(const ModuleParameters& parameters, std::string name);
  std::string name() const override { return name_; }
  double duration_s() const override { return p_.duration_s; }
  void addToScene(SceneBuilder& scene) const override;

private:
  ModuleParameters p_;
  std::string name_;
};

}  // namespace emusim
