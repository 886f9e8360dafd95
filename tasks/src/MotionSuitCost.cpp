#include "emusim/tasks/MotionSuitCost.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/EmuMassProperties.h"
#include "emusim/humanmodel/LoopClosure.h"
#include "emusim/humanmodel/PassiveJointLaw.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "emusim/tasks/JointWork.h"

#include <fstream>

namespace emusim {

namespace {

std::string besideUrdf(const MotionModelOptions& o, const std::string& file) {
  const auto slash = o.urdf.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : o.urdf.substr(0, slash)) + "/" + file;
}

std::unique_ptr<HumanModel> buildModel(const MotionModelOptions& o, const UrdfDescription& urdf, bool suited) {
  HumanModelOptions h;
  h.gravity_G = o.gravity_G;
  if (o.bothFeet) {
    const std::string file = o.loopClosures.empty() ? besideUrdf(o, "loop_closures.xml") : o.loopClosures;
    if (!std::ifstream(file))
      throw Error("--feet both (the default) needs the loop closures that join the legs, and " + file +
                  " cannot be read; give --loop-closures FILE, or --feet right for the URDF tree alone");
    h.loopClosures = LoopClosure::readFile(file);
  }
  if (suited) h.suit = EmuMassProperties::readFile(o.suitMass.empty() ? besideUrdf(o, "emu_mass_properties.xml") : o.suitMass);
  if (o.passive) h.passiveJoints = PassiveJointLaw::readFile(besideUrdf(o, "passive_joints.xml"));
  return std::make_unique<HumanModel>(urdf, h);
}

// A motion that breaks the loop closure is not a motion of this model with both feet in the
// restraint: its torques would be meaningless.
MotionInverseDynamicsResult solveChecked(const MotionModelOptions& o, const std::string& source, const HumanModel& model,
                                         std::vector<SuitJoint> suitJoints, const CoordinateTrajectory& traj,
                                         const std::string& what, const MotionProgress& progress) {
  const MotionInverseDynamics id(model, std::move(suitJoints), o.passive);
  if (const auto v = id.rangeViolation(traj, o.rangeAllowance_deg * kRadPerDeg))
    throw Error(source + ": the motion leaves a joint's range: " + v->message() +
                " (--range-allowance widens the allowance for a body known to move further)");
  std::function<void(std::size_t, std::size_t)> onProgress;
  if (progress) onProgress = [&](std::size_t done, std::size_t frames) { progress(what, done, frames); };
  MotionInverseDynamicsResult r = id.solve(traj, onProgress);
  if (r.maxLoopClosureError > kLoopClosureTolerance)
    throw Error(source + ": the motion does not keep both feet in the foot restraint: the loop closure is off by " +
                formatFullPrecision(r.maxLoopClosureError) + " (m or rad; tolerance 1e-3); use --feet right " +
                "if only the right foot is fixed");
  if (r.maxLoopClosureSpeedError > kLoopClosureSpeedTolerance)
    throw Error(source + ": the motion's speeds do not keep both feet in the foot restraint: the loop closure's " +
                "velocity error is " + formatFullPrecision(r.maxLoopClosureSpeedError) +
                " (m/s or rad/s; tolerance 1e-2); use --feet right if only the right foot is fixed");
  for (std::size_t f = 0; f < r.moment.size(); ++f)
    for (std::size_t c = 0; c < r.moment[f].size(); ++c)
      checkResultFinite(r.moment[f][c], "generalized force at coordinate '" + model.getCoordinates()[c].name + "', time " +
                                            formatFullPrecision(traj.time_s[f]) + " s");
  return r;
}

JointWork workOf(const CoordinateTrajectory& traj, const std::vector<std::vector<double>>& torque, int c) {
  std::vector<double> tau, speed;
  for (std::size_t f = 0; f < traj.time_s.size(); ++f) {
    tau.push_back(torque[f][c]);
    speed.push_back(traj.qdot(static_cast<int>(f), c));
  }
  return calcJointWork(traj.time_s, tau, speed);
}

// Per coordinate: the work of the net moments without and with the suit, and the difference.
std::vector<SuitCostRow> suitCostRows(const HumanModel& model, const CoordinateTrajectory& traj,
                                      const MotionInverseDynamicsResult& unsuited, const MotionInverseDynamicsResult& suited) {
  std::vector<SuitCostRow> rows;
  SuitCostRow total;
  total.coordinate = "total";
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    const JointWork wu = workOf(traj, unsuited.moment, c), ws = workOf(traj, suited.moment, c);
    SuitCostRow row;
    row.coordinate = model.getCoordinates()[c].name;
    row.workUnsuited_J = wu.work_J;
    row.workSuited_J = ws.work_J;
    row.suitCost_J = ws.work_J - wu.work_J;
    row.netWorkUnsuited_J = wu.signedWork_J;
    row.netWorkSuited_J = ws.signedWork_J;
    row.netSuitCost_J = ws.signedWork_J - wu.signedWork_J;
    for (std::size_t j = 0; j < suited.suit.size(); ++j)  // no suit joint: the suit takes no work here (0)
      if (suited.suitCoordinate[j] == c) row.suitWork_J += suited.suit[j].work_J.back();
    row.passiveWork_J = workOf(traj, suited.passive, c).work_J;
    total.workUnsuited_J += row.workUnsuited_J;
    total.workSuited_J += row.workSuited_J;
    total.suitCost_J += row.suitCost_J;
    total.netWorkUnsuited_J += row.netWorkUnsuited_J;
    total.netWorkSuited_J += row.netWorkSuited_J;
    total.netSuitCost_J += row.netSuitCost_J;
    total.suitWork_J += row.suitWork_J;
    total.passiveWork_J += row.passiveWork_J;
    rows.push_back(row);
  }
  rows.push_back(total);
  return rows;
}

}  // namespace

MotionSuitCost costMotion(const MotionModelOptions& o, const KinematicsTable& motion, const MotionProgress& progress) {
  MotionSuitCost out;
  out.urdf = std::make_unique<UrdfDescription>(UrdfDescription::readFile(o.urdf));
  out.model = buildModel(o, *out.urdf, o.suit);
  out.trajectory = motion.toCoordinates(*out.model);
  std::vector<SuitJoint> suitJoints;
  if (o.suit)
    suitJoints = SuitDefinition::readFile(o.suitJoints.empty() ? modelFile("emu/suit.csv") : o.suitJoints).joints();
  const std::string source = motion.sourceName();
  out.result = solveChecked(o, source, *out.model, suitJoints, out.trajectory, o.suit ? "suited" : "inverse dynamics", progress);
  if (o.suit) {
    const std::unique_ptr<HumanModel> unsuitedModel = buildModel(o, *out.urdf, false);
    out.unsuited = solveChecked(o, source, *unsuitedModel, {}, out.trajectory, "unsuited", progress);
    out.rows = suitCostRows(*out.model, out.trajectory, *out.unsuited, out.result);
  }
  return out;
}

std::string suitCostCsv(const std::vector<SuitCostRow>& rows) {
  std::string s =
      "# What the suit costs for this motion, per coordinate (written by emusim inverse_dynamics). work: integral |tau*qdot| dt (thesis eq. 4.2), "
      "net_work: integral tau*qdot dt; tau the net moment (N m) without the suit (no EMU mass, no suit torques) and "
      "with it; suit_cost = suited - unsuited. suit_work: the work done on the suit joint on this coordinate (J; 0 where no suit joint acts). "
      "With --passive the moments are the active (muscle) moments, net minus the passive law's torque, and passive_work "
      "is integral |tau_passive*qdot| dt of the passive law along the motion (J; the same suited and unsuited); "
      "without it there is no passive law: active = net, passive_work = 0.\n"
      "coordinate,work_unsuited_J,work_suited_J,suit_cost_J,net_work_unsuited_J,net_work_suited_J,net_suit_cost_J,suit_work_J,"
      "passive_work_J\n";
  for (const SuitCostRow& r : rows) {
    s += r.coordinate;
    for (double v : {r.workUnsuited_J, r.workSuited_J, r.suitCost_J, r.netWorkUnsuited_J, r.netWorkSuited_J, r.netSuitCost_J,
                     r.suitWork_J, r.passiveWork_J})
      s += "," + formatFullPrecision(v);
    s += "\n";
  }
  return s;
}

}  // namespace emusim
