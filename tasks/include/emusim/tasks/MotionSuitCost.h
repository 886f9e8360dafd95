#pragma once
// What inverse_dynamics computes for a recorded motion, as one call for the tool and the Python
// module alike: the model built as asked (feet, suit, passive impedance, gravity), the motion
// checked (range of motion, loop closure, finite results), its inverse dynamics and, suited, the
// same motion unsuited and the work summary per coordinate (what the suit costs).
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/humanmodel/KinematicsTable.h"
#include "emusim/humanmodel/UrdfDescription.h"
#include "emusim/tasks/MotionInverseDynamics.h"

#include <Simbody.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace emusim {

struct MotionModelOptions {
  std::string urdf;              // the model (URDF)
  bool bothFeet = true;          // both feet in the foot restraint (the pelvis weld); false: the URDF tree alone
  std::string loopClosures;      // empty: loop_closures.xml beside the URDF (bothFeet only)
  bool suit = false;             // the EMU's mass and joint torques
  std::string suitMass;          // empty: emu_mass_properties.xml beside the URDF
  std::string suitJoints;        // empty: models/emu/suit.csv
  bool passive = false;          // passive joint impedance as a load: the moments are the muscles'
  SimTK::Vec3 gravity_G{0, 0, 0};  // m/s^2 in the foot-restraint frame (0: orbit)
  double rangeAllowance_deg = 5.0;  // how far past its URDF range a coordinate may go
};

// One row of the work summary: the works of the net moments without and with the suit (|P| and
// signed), their differences, the work done on the suit on this coordinate and the passive law's.
struct SuitCostRow {
  std::string coordinate;  // or "total"
  double workUnsuited_J = 0, workSuited_J = 0, suitCost_J = 0;
  double netWorkUnsuited_J = 0, netWorkSuited_J = 0, netSuitCost_J = 0;
  double suitWork_J = 0, passiveWork_J = 0;
};

struct MotionSuitCost {
  std::unique_ptr<UrdfDescription> urdf;
  std::unique_ptr<HumanModel> model;  // suited when options.suit
  CoordinateTrajectory trajectory;    // on that model
  MotionInverseDynamicsResult result;                    // suited when options.suit
  std::optional<MotionInverseDynamicsResult> unsuited;  // options.suit only
  std::vector<SuitCostRow> rows;                         // options.suit only: per coordinate, then "total"
};

// Called during each solve: what ("suited", "unsuited", "inverse dynamics"), frames done, frames.
// It may throw (e.g. Stopped) to end the work.
using MotionProgress = std::function<void(const std::string&, std::size_t, std::size_t)>;

// Throws emusim::Error naming `motion.sourceName()`: a motion outside a joint's range (by more
// than the allowance), one that breaks the loop closure (1e-3 m or rad; speeds 1e-2), a result
// that is not finite; or naming the file that cannot be read (loop closures, suit files).
MotionSuitCost costMotion(const MotionModelOptions& options, const KinematicsTable& motion,
                          const MotionProgress& progress = {});

// The *_suit_cost.csv text of `rows` (full precision; a '#' line says what each column means).
std::string suitCostCsv(const std::vector<SuitCostRow>& rows);

// Largest loop-closure errors a recorded motion may have with both feet in the restraint: far
// above what a simulation records (1e-9 m; 1e-7 m/s for speeds) and below a real mismatch.
constexpr double kLoopClosureTolerance = 1e-3;       // m or rad
constexpr double kLoopClosureSpeedTolerance = 1e-2;  // m/s or rad/s

}  // namespace emusim
