#include "emusim/tasks/PayloadTranslationTask.h"

#include "emusim/tasks/StaticEquilibrium.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/Posture.h"
#include "emusim/foundation/ModelFiles.h"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

namespace emusim {
namespace {

constexpr long long kMaxFrames = 100000;  // recorded frames per condition (10 s at 0.1 ms)
constexpr double kMaxHold_s = 60.0;       // longest hold before the pull

// Payload on a Free mobilizer: translation from the path, orientation held (quaternion q[0..3]).
class PathMotion : public SimTK::Motion::Custom::Implementation {
public:
  explicit PathMotion(PayloadPath path) : path_(std::move(path)) {}
  Implementation* clone() const override { return new PathMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.displacement_G(s.getTime()), 1.0);
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.velocity_G(s.getTime()), 0.0);
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.acceleration_G(s.getTime()), 0.0);
  }

private:
  static void fill(int nq, SimTK::Real* q, const SimTK::Vec3& p, double w) {
    for (int i = 0; i < nq; ++i) q[i] = 0;
    q[0] = w;  // quaternion (w, x, y, z) = identity, or its zero derivatives
    for (int i = 0; i < 3; ++i) q[nq - 3 + i] = p[i];
  }
  PayloadPath path_;
};

std::string mm(double m) {
  std::ostringstream s;
  s.precision(4);
  s << m * 1e3 << " mm";
  return s.str();
}

// A frame count for a message: exact while it fits, else in scientific notation (a tiny
// interval must not overflow an integer conversion).
std::string countText(double n) {
  if (n < 1e15) return std::to_string(std::llround(n));
  std::ostringstream s;
  s.precision(3);
  s << n;
  return s.str();
}

std::string seconds(double t) {
  std::ostringstream s;
  s.precision(6);
  s << t << " s";
  return s.str();
}

const char* kHands[2] = {"r_hand", "l_hand"};

}  // namespace

// Records the States the integrator reports every interval. Reports are interpolated inside the
// integrator's own steps (Simbody does not shorten steps for reports), so the recording interval
// does not limit the step size. The target vector is set for the duration of one run.
class PayloadTranslationTask::StateRecorder : public SimTK::PeriodicEventReporter {
public:
  explicit StateRecorder(double interval) : SimTK::PeriodicEventReporter(interval) {}
  void handleEvent(const SimTK::State& s) const override {
    if (target_) (*target_)(s);
  }
  void setTarget(const std::function<void(const SimTK::State&)>* target) const { target_ = target; }

private:
  mutable const std::function<void(const SimTK::State&)>* target_ = nullptr;
};

// Joint torques minus their passive part, tabulated per frame, interpolated in time between
// frames, applied to the human coordinates. Disabled by default; only the round-trip replay switches it on. The table is
// set by the replay (not State data: it is the replay's input, like a controller's).
class PayloadTranslationTask::ReplayTorques : public SimTK::Force::Custom::Implementation {
public:
  explicit ReplayTorques(const HumanModel& m) : model_(m) {}
  void setTable(const PayloadTaskResult* table) const { table_ = table; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    if (!table_ || table_->time_s.size() < 2) return;
    const auto& t = table_->time_s;
    const double time = std::clamp(s.getTime(), t.front(), t.back());
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()), t.size() - 1) - 1;
    const double w = (time - t[k]) / (t[k + 1] - t[k]);
    // Cubic (Catmull-Rom) through the neighbouring frames, linear at the ends: O(dt^3) between
    // frames for a smooth torque, where linear interpolation is O(dt^2); it can overshoot where
    // the torque has a kink (a suit reversal).
    const std::size_t k0 = k > 0 ? k - 1 : k, k3 = k + 2 < t.size() ? k + 2 : k + 1;
    const double w2 = w * w, w3 = w2 * w;
    const double c0 = -0.5 * w3 + w2 - 0.5 * w, c1 = 1.5 * w3 - 2.5 * w2 + 1, c2 = -1.5 * w3 + 2 * w2 + 0.5 * w,
                 c3 = 0.5 * w3 - 0.5 * w2;
    const bool cubic = k0 != k && k3 != k + 1;
    const auto& coords = model_.getCoordinates();
    // The passive element stays on in the replay (it is the astronaut's own stiffness and
    // damping, and its feedback keeps the open-loop replay stable), so only the rest of the
    // joint torque is tabulated: tau - tau_passive.
    const auto& tau = table_->jointTorque_Nm;
    const auto& passive = table_->passiveTorque_Nm;
    for (std::size_t i = 0; i < coords.size(); ++i) {
      auto active = [&](std::size_t f) { return tau[f][i] - passive[f][i]; };
      mobilityForces[coords[i].u] += cubic ? c0 * active(k0) + c1 * active(k) + c2 * active(k + 1) + c3 * active(k3)
                                           : (1 - w) * active(k) + w * active(k + 1);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
  const HumanModel& model_;
  mutable const PayloadTaskResult* table_ = nullptr;
};

PayloadTranslationTask::PayloadTranslationTask(const PayloadTaskOptions& options) : options_(options) {
  if (!(options_.payloadMass_kg > 0) || !std::isfinite(options_.payloadMass_kg))
    throw Error("payload task: payload mass must be > 0 kg");
  for (int i = 0; i < 3; ++i)
    if (!(options_.payloadSize_m[i] > 0) || !std::isfinite(options_.payloadSize_m[i]))
      throw Error("payload task: payload box sizes must be > 0 m");
  if (!(options_.payloadInertiaScale > 0) || !std::isfinite(options_.payloadInertiaScale))
    throw Error("payload task: the payload inertia scale must be > 0");
  if (!(options_.recordInterval_s > 0) || options_.recordInterval_s > 0.01 + 1e-15)
    throw Error("payload task: the recording interval must be in (0, 0.01] s");
  {
    const double frames = options_.path.duration_s() / options_.recordInterval_s;
    // Each frame keeps about 2 kB (States' q, u, udot, torques, stick points) per condition.
    if (frames > kMaxFrames)
      throw Error("payload task: the recording interval " + seconds(options_.recordInterval_s) + " gives " +
                  countText(frames) + " frames over the path's " +
                  seconds(options_.path.duration_s()) + "; at most " + std::to_string(kMaxFrames) + " are allowed");
    if (std::abs(frames - std::round(frames)) > 1e-9 * std::max(1.0, frames))
      throw Error("payload task: the recording interval " + seconds(options_.recordInterval_s) +
                  " does not divide the path's duration " + seconds(options_.path.duration_s()) +
                  " (so the last frame would miss the end of the path)");
  }
  if (!(options_.integratorAccuracy > 0) || options_.integratorAccuracy > 1e-2)
    throw Error("payload task: integrator accuracy must be in (0, 1e-2]");
  if (!(options_.hold_s >= 0) || !(options_.hold_s <= kMaxHold_s))
    throw Error("payload task: the hold time must be in [0, " + std::to_string(static_cast<int>(kMaxHold_s)) + "] s");
  const auto wall0 = std::chrono::steady_clock::now();
  buildScene();
  sceneWall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

std::string PayloadTranslationTask::conditionName() const {
  return std::string(options_.lowerBody == LowerBody::Rigid ? "rigid" : "compliant") + "_" +
         (options_.suited ? "suited" : "unsuited");
}

void PayloadTranslationTask::buildScene() {
  AstronautOptions ao;
  ao.suited = options_.suited;
  ao.loopClosures = true;
  ao.passiveJoints = true;
  astronaut_ = Astronaut::build(ao, options_.suitFile, options_.scaling);
  HumanModel& m = astronaut_->model();
  const Posture posture =
      Posture::readFile(options_.postureFile.empty() ? modelFile("astronaut/initial_posture.xml") : options_.postureFile);

  // Hand centres of mass in the initial posture: the payload's attachment points.
  SimTK::State s = m.getDefaultState();
  m.applyPosture(s, posture);
  m.getSystem().realize(s, SimTK::Stage::Position);
  SimTK::Vec3 hand_G[2];
  SimTK::Rotation R_GH[2];
  SimTK::Vec3 station_H[2];
  for (int k = 0; k < 2; ++k) {
    const SimTK::MobilizedBody& hand = m.getBody(kHands[k]);
    station_H[k] = hand.getBodyMassCenterStation(s);
    hand_G[k] = hand.findStationLocationInGround(s, station_H[k]);
    R_GH[k] = hand.getBodyRotation(s);
  }
  // Reach check: a hand target must be within its arm's length of the shoulder (trunk fixed in
  // the rigid case; the compliant lower body can add reach, so there it is checked from the
  // ankle with the whole chain's length).
  const SimTK::Vec3 end = options_.path.displacement_G(options_.path.duration_s());
  for (int k = 0; k < 2; ++k) {
    const std::string side = k == 0 ? "r_" : "l_";
    const SimTK::Vec3 shoulder = m.getBody(side + "upper_arm").getBodyOriginLocation(s);
    const SimTK::Vec3 elbow = m.getBody(side + "forearm").getBodyOriginLocation(s);
    const SimTK::Vec3 wrist = m.getBody(side + "hand").getBodyOriginLocation(s);
    const double arm = (elbow - shoulder).norm() + (wrist - elbow).norm() + (hand_G[k] - wrist).norm();
    const SimTK::Vec3 ankle = m.getBody(side + "shank").getBodyOriginLocation(s);
    const double chain = arm + (shoulder - ankle).norm();
    const bool rigid = options_.lowerBody == LowerBody::Rigid;
    const double reach = rigid ? arm : chain;
    const double distance = ((hand_G[k] + end) - (rigid ? shoulder : ankle)).norm();
    if (distance > reach)
      throw Error("payload task: unreachable path: at its end the " + std::string(kHands[k]) + " target is " +
                  mm(distance) + " from the " + (rigid ? "shoulder" : "ankle") + ", beyond the reach of " + mm(reach));
  }

  // Payload: uniform box, near face through the hands, in front of the astronaut (+x).
  SimTK::SimbodyMatterSubsystem& matter = m.updMatter();
  const SimTK::Vec3 half = options_.payloadSize_m / 2;
  const SimTK::Vec3 p_GP0 = (hand_G[0] + hand_G[1]) / 2 + SimTK::Vec3(half[0], 0, 0);
  SimTK::Inertia inertia = options_.payloadMass_kg * SimTK::UnitInertia::brick(half);
  inertia *= options_.payloadInertiaScale;
  SimTK::Body::Rigid box(SimTK::MassProperties(options_.payloadMass_kg, SimTK::Vec3(0), inertia));
  SimTK::MobilizedBody::Free payload(matter.updGround(), SimTK::Transform(p_GP0), box, SimTK::Transform());
  SimTK::Motion::Custom(payload, new PathMotion(options_.path));
  payload_ = payload;
  for (int k = 0; k < 2; ++k) {
    SimTK::MobilizedBody& hand = matter.updMobilizedBody(m.getBody(kHands[k]).getMobilizedBodyIndex());
    SimTK::Constraint::Weld weld(hand, SimTK::Transform(station_H[k]), payload,
                                 SimTK::Transform(R_GH[k], hand_G[k] - p_GP0));
    handWelds_.push_back(weld.getConstraintIndex());
  }
  if (options_.lowerBody == LowerBody::Rigid) {
    for (const char* c : {"r_shoulder_rotation", "l_shoulder_rotation"}) {
      const HumanModel::Coordinate& coord = m.getCoordinate(c);
      SimTK::Constraint::ConstantSpeed hold(matter.updMobilizedBody(coord.mobod), SimTK::MobilizerUIndex(coord.indexInMobilizer), 0.0);
      axialHolds_.push_back(hold.getConstraintIndex());
    }
  }
  auto* replay = new ReplayTorques(m);
  SimTK::Force::Custom replayForce(m.updForces(), replay);
  replayForce.setDisabledByDefault(true);
  replay_ = replay;
  replayForce_ = replayForce.getForceIndex();
  auto* recorder = new StateRecorder(options_.recordInterval_s);
  m.updSystem().addEventReporter(recorder);  // the system owns it
  recorder_ = recorder;
  m.updSystem().realizeTopology();

  initial_ = m.getDefaultState();
  m.applyPosture(initial_, posture);
  lockForCondition(initial_);
  m.getSystem().realize(initial_, SimTK::Stage::Position);
  try {
    SimTK::Assembler assembler(m.getSystem());
    assembler.setErrorTolerance(1e-10);
    assembler.setAccuracy(1e-10);
    assembler.assemble(initial_);
  } catch (const std::exception& e) {
    throw Error(std::string("payload task: assembly failed (hands cannot be placed at the path's start): ") + e.what());
  }
  m.getSystem().realize(initial_, SimTK::Stage::Position);
  double worst = 0;
  for (SimTK::ConstraintIndex cx : handWelds_) {
    const SimTK::Vector err = matter.getConstraint(cx).getPositionErrorsAsVector(initial_);
    for (int i = 0; i < err.size(); ++i) worst = std::max(worst, std::abs(err[i]));
  }
  if (worst > 1e-8)
    throw Error("payload task: assembly left the hands " + mm(worst) + " from the payload (unreachable start?)");
  astronaut_->initializeSuit(initial_);
  startShift_rad_.assign(m.getCoordinates().size(), 0.0);
  if (options_.equilibriumStart && options_.lowerBody == LowerBody::Compliant) settleToEquilibrium();
}

// The compliant body's rest posture with the payload held at its start: the thesis's posture is
// the initial guess. Every suit joint's history is the one the move from the thesis's posture
// implies: its initial branch up to the thesis's angle, then a monotone leg to the candidate
// angle (a first-order reversal curve if the leg runs against the initial branch).
void PayloadTranslationTask::settleToEquilibrium() {
  const HumanModel& m = astronaut_->model();
  std::vector<SimTK::QIndex> freeQ;
  std::vector<SimTK::UIndex> freeU;
  for (const HumanModel::Coordinate& c : m.getCoordinates()) {
    if (!c.hasScalarQ) throw Error("payload task: coordinate '" + c.name + "' is not a scalar angle (equilibrium start)");
    freeQ.push_back(c.q);
    freeU.push_back(c.u);
  }
  struct Leg {
    const SuitJointForce* joint;
    double start_rad;
    PreisachHistory start;
  };
  std::vector<Leg> legs;
  for (const SuitJointForce* j : astronaut_->suitJoints())
    legs.push_back({j, j->getAngle_rad(initial_), j->getHistory(initial_)});
  const auto onLegs = [&legs](SimTK::State& s) {
    for (const Leg& leg : legs) {
      PreisachHistory h = leg.start;
      const double move = leg.joint->getAngle_rad(s) - leg.start_rad;
      if ((h.rising() ? move : -move) < 0) leg.joint->joint().model->recordReversal(h, leg.start_rad);
      leg.joint->setHistory(s, h);
    }
  };
  const SimTK::Vector thesisQ = initial_.getQ();
  try {
    equilibrium_ = solveStaticEquilibrium(m.getSystem(), initial_, freeQ, freeU, onLegs);
  } catch (const Error& e) {
    throw Error("payload task " + conditionName() + ": no equilibrium start found from the thesis's posture (" + e.what() + ")");
  }
  for (std::size_t i = 0; i < freeQ.size(); ++i) startShift_rad_[i] = initial_.getQ()[freeQ[i]] - thesisQ[freeQ[i]];
}

void PayloadTranslationTask::lockForCondition(SimTK::State& state) const {
  const HumanModel& m = astronaut_->model();
  if (options_.lowerBody != LowerBody::Rigid) return;
  std::set<SimTK::MobilizedBodyIndex> locked;
  for (const HumanModel::Coordinate& c : m.getCoordinates())
    if (isLowerBodyCoordinate(c.name) && locked.insert(c.mobod).second)
      m.getMatter().getMobilizedBody(c.mobod).lock(state, SimTK::Motion::Position);
  // The pelvis loop is then made of locked mobilizers only, whose multipliers Simbody leaves
  // undefined (NaN, models/SOURCES.md [B5]): the loop carries no information while locked.
  for (SimTK::ConstraintIndex cx : m.getLoopClosureConstraints()) m.getMatter().getConstraint(cx).disable(state);
}

SimTK::State PayloadTranslationTask::stateAtStart() const {
  const SimTK::MultibodySystem& system = astronaut_->model().getSystem();
  SimTK::State s = initial_;
  s.setTime(-options_.hold_s);
  if (options_.hold_s > 0) {
    SimTK::RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(options_.integratorAccuracy);
    integrator.setConstraintTolerance(1e-10);
    SimTK::TimeStepper stepper(system, integrator);
    stepper.initialize(s);
    try {
      stepper.stepTo(0.0);
    } catch (const std::exception& e) {
      throw Error("payload task " + conditionName() + ": holding the payload still failed (" + e.what() + ")");
    }
    s = stepper.getState();
  }
  s.setTime(0.0);
  return s;
}

PayloadTaskResult PayloadTranslationTask::run(const std::function<void(double)>& progress) const {
  const HumanModel& m = astronaut_->model();
  const SimTK::MultibodySystem& system = m.getSystem();
  const SimTK::SimbodyMatterSubsystem& matter = m.getMatter();
  PayloadTaskResult r;
  r.condition = conditionName();
  for (const HumanModel::Coordinate& c : m.getCoordinates()) r.coordinates.push_back(c.name);
  for (const SuitJointForce* sj : astronaut_->suitJoints()) {
    r.suitJoints.push_back(sj->joint().name);
    r.suitJointCoordinates.push_back(sj->joint().coordinate);
  }
  r.startShift_rad = startShift_rad_;
  r.equilibriumIterations = equilibrium_.iterations;
  r.sceneWall_s = sceneWall_s_;
  const int nc = m.getNumCoordinates();
  const double tEnd = options_.path.duration_s();
  const int frames = static_cast<int>(std::llround(tEnd / options_.recordInterval_s));

  // What phase 3 needs from each recorded State (copying whole States costs more than the
  // integration itself).
  struct Snapshot {
    double t;
    SimTK::Vector q, u, udot, fSuit;
  };
  const auto& laws = m.getPassiveJointLaws();
  const auto& lawCoords = m.getPassiveCoordinateIndices();
  const SimTK::Vec3 dir = options_.path.displacement_G(options_.path.duration_s());
  const SimTK::Vec3 pathDir = dir.norm() > 0 ? dir / dir.norm() : SimTK::Vec3(1, 0, 0);
  static const char* stick[][2] = {{"r_ankle", "r_shank"}, {"r_knee", "r_thigh"}, {"r_hip", "pelvis_r"},
                                   {"l_ankle", "l_shank"}, {"l_knee", "l_thigh"}, {"l_hip", "pelvis_l"},
                                   {"lumbar", "trunk"}, {"r_shoulder", "r_upper_arm"}, {"r_elbow", "r_forearm"},
                                   {"r_wrist", "r_hand"}, {"l_shoulder", "l_upper_arm"}, {"l_elbow", "l_forearm"},
                                   {"l_wrist", "l_hand"}};
  for (const auto& p : stick) r.stickPointNames.push_back(p[0]);
  r.stickPointNames.push_back("r_hand_cm");
  r.stickPointNames.push_back("l_hand_cm");
  r.stickPointNames.push_back("payload_cm");
  const SimTK::Vec3 payloadStart = payload_.getBodyOriginLocation(initial_);  // held still until t = 0
  std::vector<Snapshot> snaps;
  snaps.reserve(frames + 2);
  const std::function<void(const SimTK::State&)> record = [&](const SimTK::State& rec) {
    if (!snaps.empty() && rec.getTime() <= snaps.back().t + 1e-9) return;  // repeated report
    system.realize(rec, SimTK::Stage::Acceleration);
    Snapshot snap{rec.getTime(), rec.getQ(), rec.getU(), rec.getUDot(), SimTK::Vector(rec.getNU(), 0.0)};
    for (const SuitJointForce* suit : astronaut_->suitJoints())
      suit->mobilizedBody().applyOneMobilityForce(rec, suit->qIndex(), suit->getGeneralizedForce_Nm(rec), snap.fSuit);
    snaps.push_back(std::move(snap));
    r.kineticEnergy_J.push_back(system.calcKineticEnergy(rec));
    double suitWork = 0;
    std::vector<double> angle, rate, hysteresis, damping, work;
    for (const SuitJointForce* sj : astronaut_->suitJoints()) {
      suitWork += sj->getAbsorbedWork_J(rec);
      angle.push_back(sj->getAngle_rad(rec));
      rate.push_back(sj->getAngleRate_radPerS(rec));
      hysteresis.push_back(sj->getSuitTorque_Nm(rec));
      damping.push_back(sj->joint().damping_NmsPerRad * rate.back());
      work.push_back(sj->getAbsorbedWork_J(rec));
    }
    r.suitWork_J.push_back(suitWork);
    if (!astronaut_->suitJoints().empty()) {
      r.suitAngle_rad.push_back(std::move(angle));
      r.suitAngleRate_radPerS.push_back(std::move(rate));
      r.suitHysteresisTorque_Nm.push_back(std::move(hysteresis));
      r.suitDampingTorque_Nm.push_back(std::move(damping));
      r.suitJointWork_J.push_back(std::move(work));
    }
    const SimTK::Vec3 pP = payload_.getBodyOriginLocation(rec);
    r.payloadDisplacement_m.push_back(~(pP - payloadStart) * pathDir);
    double handErr = 0, consErr = 0;
    for (SimTK::ConstraintIndex cx : handWelds_) {
      const SimTK::Vector err = matter.getConstraint(cx).getPositionErrorsAsVector(rec);
      handErr = std::max(handErr, SimTK::Vec3(err[3], err[4], err[5]).norm());  // translational part
    }
    for (int i = 0; i < rec.getQErr().size(); ++i) consErr = std::max(consErr, std::abs(rec.getQErr()[i]));
    r.handPositionError_m.push_back(handErr);
    r.constraintError.push_back(consErr);
    std::vector<double> pts;
    for (const auto& p : stick) {
      const SimTK::Vec3 x = m.getBody(p[1]).getBodyOriginLocation(rec);
      pts.insert(pts.end(), {x[0], x[1], x[2]});
    }
    for (const char* h : kHands) {
      const SimTK::Vec3 x = m.getBody(h).findMassCenterLocationInGround(rec);
      pts.insert(pts.end(), {x[0], x[1], x[2]});
    }
    pts.insert(pts.end(), {pP[0], pP[1], pP[2]});
    r.stickPoints_m.push_back(pts);
  };

  // Phase 2: kinematic phase.
  const auto wall0 = std::chrono::steady_clock::now();
  const SimTK::State start = stateAtStart();  // before the recorder is attached
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(options_.integratorAccuracy);
  integrator.setConstraintTolerance(1e-10);
  SimTK::TimeStepper stepper(system, integrator);
  recorder_->setTarget(&record);
  struct Detach {
    const StateRecorder* rec;
    ~Detach() { rec->setTarget(nullptr); }
  } detach{recorder_};
  stepper.initialize(start);
  const int chunks = 20;  // progress granularity
  for (int k = 1; k <= chunks; ++k) {
    try {
      stepper.stepTo(tEnd * k / chunks);
    } catch (const std::exception& e) {
      throw Error("payload task " + r.condition + ": the kinematic phase failed near t = " +
                  std::to_string(stepper.getState().getTime()) + " s (" + e.what() + ")");
    }
    if (progress) progress(0.8 * k / chunks);
  }
  recorder_->setTarget(nullptr);
  if (static_cast<int>(snaps.size()) != frames + 1)
    throw Error("payload task " + r.condition + ": recorded " + std::to_string(snaps.size()) + " frames, expected " +
                std::to_string(frames + 1));
  r.integratorSteps = integrator.getNumStepsTaken();
  const auto wall1 = std::chrono::steady_clock::now();

  // Phase 3: inverse dynamics per frame, on a State with every multiplier the split needs:
  // the pelvis weld on (both legs share the load), the axial holds off (held by muscles).
  SimTK::State idState = initial_;
  for (SimTK::ConstraintIndex cx : m.getLoopClosureConstraints()) matter.getConstraint(cx).enable(idState);
  for (SimTK::ConstraintIndex cx : axialHolds_) matter.getConstraint(cx).disable(idState);
  system.realize(idState, SimTK::Stage::Instance);
  std::vector<int> humanU, payloadU;
  for (const HumanModel::Coordinate& c : m.getCoordinates()) humanU.push_back(c.u);
  for (int i = 0; i < payload_.getNumU(idState); ++i) payloadU.push_back(payload_.getFirstUIndex(idState) + i);
  SimTK::Vector residual;
  SimTK::Matrix Gt;
  for (std::size_t f = 0; f < snaps.size(); ++f) {
    const Snapshot& rec = snaps[f];
    idState.setTime(rec.t);
    idState.updQ() = rec.q;
    idState.updU() = rec.u;
    system.realize(idState, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& fBody = m.getGravity().getBodyForces(idState);
    matter.calcResidualForceIgnoringConstraints(idState, rec.fSuit, fBody, rec.udot, residual);
    // G^T by columns: one multiplyByGTranspose per constraint equation (mc = 18 here), fewer
    // operator calls than calcG's one per mobility (nu = 37).
    matter.calcGTranspose(idState, Gt);
    const int mc = Gt.ncol(), nh = static_cast<int>(humanU.size()), np = static_cast<int>(payloadU.size());
    Eigen::MatrixXd A(nh, mc), C(np, mc);
    Eigen::VectorXd rH(nh), rP(np);
    for (int i = 0; i < nh; ++i) {
      rH[i] = residual[humanU[i]];
      for (int j = 0; j < mc; ++j) A(i, j) = Gt(humanU[i], j);
    }
    for (int i = 0; i < np; ++i) {
      rP[i] = residual[payloadU[i]];
      for (int j = 0; j < mc; ++j) C(i, j) = Gt(payloadU[i], j);
    }
    // min |rH + A l|^2  s.t.  rP + C l = 0   (KKT system, minimum-norm solution).
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(mc + np, mc + np);
    K.topLeftCorner(mc, mc) = A.transpose() * A;
    K.topRightCorner(mc, np) = C.transpose();
    K.bottomLeftCorner(np, mc) = C;
    Eigen::VectorXd rhs(mc + np);
    rhs << -A.transpose() * rH, -rP;
    const Eigen::VectorXd lambda = K.completeOrthogonalDecomposition().solve(rhs).head(mc);
    const Eigen::VectorXd tau = rH + A * lambda;
    r.payloadResidual_N.push_back((rP + C * lambda).norm());

    std::vector<double> q(nc), u(nc), ud(nc), t(nc), passive(nc, 0.0), suitT(nc, 0.0);
    for (int i = 0; i < nc; ++i) {
      const HumanModel::Coordinate& c = m.getCoordinates()[i];
      q[i] = rec.q[c.q];
      u[i] = rec.u[c.u];
      ud[i] = rec.udot[c.u];
      t[i] = tau[i];
      suitT[i] = rec.fSuit[c.u];
    }
    double pe = 0;
    for (std::size_t k = 0; k < laws.size(); ++k) {
      passive[lawCoords[k]] = laws[k].torque_Nm(q[lawCoords[k]], u[lawCoords[k]]);
      pe += laws[k].potentialEnergy_J(q[lawCoords[k]]);
    }
    r.time_s.push_back(rec.t);
    r.q_rad.push_back(q);
    r.u_radPerS.push_back(u);
    r.udot_radPerS2.push_back(ud);
    r.jointTorque_Nm.push_back(t);
    r.passiveTorque_Nm.push_back(passive);
    r.suitTorque_Nm.push_back(suitT);
    r.passiveElasticEnergy_J.push_back(pe);
    if (progress && f % 100 == 0) progress(0.8 + 0.2 * f / snaps.size());
  }
  const auto wall2 = std::chrono::steady_clock::now();
  r.simulationWall_s = std::chrono::duration<double>(wall1 - wall0).count();
  r.inverseDynamicsWall_s = std::chrono::duration<double>(wall2 - wall1).count();
  return r;
}

std::vector<std::vector<double>> PayloadTranslationTask::replayWithJointTorques(const PayloadTaskResult& result) const {
  const HumanModel& m = astronaut_->model();
  const SimTK::MultibodySystem& system = m.getSystem();
  const SimTK::SimbodyMatterSubsystem& matter = m.getMatter();
  if (result.coordinates.size() != static_cast<std::size_t>(m.getNumCoordinates()) || result.time_s.size() < 2 ||
      result.jointTorque_Nm.size() != result.time_s.size() || result.passiveTorque_Nm.size() != result.time_s.size())
    throw Error("payload task: the result to replay does not come from this task's model");
  SimTK::State s = stateAtStart();
  for (const HumanModel::Coordinate& c : m.getCoordinates()) matter.getMobilizedBody(c.mobod).unlock(s);
  for (SimTK::ConstraintIndex cx : m.getLoopClosureConstraints()) matter.getConstraint(cx).enable(s);
  for (SimTK::ConstraintIndex cx : axialHolds_) matter.getConstraint(cx).disable(s);
  payload_.getMotion().disable(s);
  m.getForces().getForce(replayForce_).enable(s);
  replay_->setTable(&result);
  struct Reset {
    const ReplayTorques* r;
    ~Reset() { r->setTable(nullptr); }
  } reset{replay_};
  system.realize(s, SimTK::Stage::Velocity);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(options_.integratorAccuracy);
  integrator.setConstraintTolerance(1e-10);
  SimTK::TimeStepper stepper(system, integrator);
  std::vector<std::vector<double>> q;
  const std::function<void(const SimTK::State&)> record = [&](const SimTK::State& rec) {
    if (q.size() >= result.time_s.size() || rec.getTime() < result.time_s[q.size()] - 1e-9) return;
    std::vector<double> row;
    for (const HumanModel::Coordinate& c : m.getCoordinates()) row.push_back(rec.getQ()[c.q]);
    q.push_back(std::move(row));
  };
  recorder_->setTarget(&record);  // reports are interpolated: steps are not cut at every frame
  struct Detach {
    const StateRecorder* rec;
    ~Detach() { rec->setTarget(nullptr); }
  } detach{recorder_};
  stepper.initialize(s);
  stepper.stepTo(result.time_s.back());
  if (q.size() != result.time_s.size())
    throw Error("payload task " + result.condition + ": the replay reported " + std::to_string(q.size()) + " of " +
                std::to_string(result.time_s.size()) + " frames");
  return q;
}

}  // namespace emusim
