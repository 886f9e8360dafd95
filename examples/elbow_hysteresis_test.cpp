// elbow_hysteresis_test: the thesis's section 4.1 hysteresis test at the EMU elbow, run inside
// Simbody: a forearm on a pin (the elbow) whose angle is prescribed, with the suit joint as a
// SuitJointForce (history in the State, reversals found by events). Start at 35 deg, flex to 74, extend to 45, flex through 64 (t = 60 s,
// the instant of the thesis's Figure 4.2) and on past 74 to 90 (wiping out the 74/45 pair),
// then extend back to 35. Writes, in --output-dir:
//   elbow_trace.csv        time_s,angle_deg,torque_Nm (every turning point is a sample)
//   everett_surface.csv    alpha_deg,beta_deg,everett_Nm on a 1-degree grid
//   interface_t60.csv      the turning points of the history at t = 60 s (interface I(t))
// Plot them with examples/plot_elbow_hysteresis.py (Figures 4.1 and 4.2).
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/OutputFolder.h"
#include "emusim/suitmodel/MajorLoopFile.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/suitjoint/SuitJointForce.h"
#include "emusim/foundation/Units.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Leg {
  double from_deg, to_deg, duration_s;
};

// Half-cosine leg: zero speed at both ends, so each leg end is a true turning point.
double legAngle_deg(const Leg& leg, double s) {
  return leg.from_deg + (leg.to_deg - leg.from_deg) * 0.5 * (1.0 - std::cos(emusim::kPi * s));
}

// The legs as a Simbody position-level Motion (exact first and second derivatives).
class LegMotion : public SimTK::Motion::Custom::Implementation {
public:
  explicit LegMotion(std::vector<Leg> legs) : legs_(std::move(legs)) {}
  Implementation* clone() const override { return new LegMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = eval(s.getTime(), 0); }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = eval(s.getTime(), 1); }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = eval(s.getTime(), 2); }

private:
  // Angle (rad) or its time derivatives on the leg that contains t; constant after the last.
  double eval(double t, int derivative) const {
    double t0 = 0;
    for (const Leg& leg : legs_) {
      if (t <= t0 + leg.duration_s || &leg == &legs_.back()) {
        const double s = std::min((t - t0) / leg.duration_s, 1.0), w = emusim::kPi / leg.duration_s;
        const double amp = 0.5 * (leg.to_deg - leg.from_deg) * emusim::kRadPerDeg;
        if (derivative == 0) return legAngle_deg(leg, s) * emusim::kRadPerDeg;
        if (derivative == 1) return amp * w * std::sin(emusim::kPi * s);
        return amp * w * w * std::cos(emusim::kPi * s);
      }
      t0 += leg.duration_s;
    }
    return 0;
  }
  std::vector<Leg> legs_;
};

std::vector<Leg> thesisMotion() {
  // Third leg 45 -> 90 timed so that it passes 64 deg at t = 60 s, as in Figure 4.2.
  const double s64 = std::acos(1.0 - 2.0 * (64.0 - 45.0) / (90.0 - 45.0)) / emusim::kPi;
  return {{35, 74, 20}, {74, 45, 15}, {45, 90, 25.0 / s64}, {90, 35, 30}};
}

int run(int argc, char** argv) {
  std::string dir = "elbow_hysteresis_test_output", tracePath;
  emusim::SurfaceOptions surface;
  auto app = emusim::makeCommandLine(
      "elbow_hysteresis_test",
      "elbow_hysteresis_test: thesis section 4.1, the suited elbow driven through 35 -> 74 -> 45 -> 90 -> 35 deg in Simbody",
      "Writes DIR/everett_surface.csv, DIR/interface_t60.csv and the trace (time_s,angle_deg,torque_Nm;\n"
      "DIR/elbow_trace.csv, or TRACE.csv with --output). DIR is written whole and replaced only if\n"
      "elbow_hysteresis_test wrote it and nothing in it changed since; a TRACE.csv outside DIR must not\n"
      "exist yet.\n");
  bool smooth = false;
  app->add_option("--output-dir", dir, "the folder to write")->type_name("DIR")->capture_default_str();
  app->add_option("--output", tracePath, "the trace")->type_name("TRACE.csv")->default_str("DIR/elbow_trace.csv");
  app->add_flag("--smooth", smooth, "C1 Everett cells instead of the thesis's bilinear ones");
  if (const auto exitNow = emusim::parseCommandLine(*app, argc, argv)) return *exitNow;  // --help, --version
  if (smooth) surface.interpolation = emusim::SurfaceInterpolation::SmoothMonotone;
  const std::string loopFile = emusim::majorLoopFileForJoint("elbow");
  const auto model = std::make_shared<const emusim::PreisachModel>(
      emusim::PreisachModel::fromMajorLoopFile(loopFile, {}, surface));
  const std::vector<Leg> legs = thesisMotion();
  const double sample_s = 0.1;

  // Minimal arm: forearm+hand (de Leva, models/SOURCES.md [S6] [D]: 1.672 kg, CM 0.1825 m from
  // the elbow, 0.0225 kg m^2) on a pin about z; the upper arm is ground. The inertia does not
  // affect the suit torque (the angle is prescribed); it makes the system a real arm.
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Vec3 com(0.1825, 0, 0);
  SimTK::Body::Rigid forearm(SimTK::MassProperties(1.672, com, SimTK::UnitInertia(0.0011, 0.01346, 0.01346).shiftFromCentroid(-com)));
  SimTK::MobilizedBody::Pin elbow(matter.Ground(), SimTK::Transform(), forearm, SimTK::Transform());
  SimTK::Motion::Custom(elbow, new LegMotion(legs));
  emusim::SuitJoint joint;
  joint.name = "elbow";
  joint.model = model;
  joint.initialBranch = emusim::InitialBranch::Ascending;
  const emusim::SuitJointForce& suit = emusim::SuitJointForce::addTo(system, forces, elbow, 0, joint);
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  system.realize(state, SimTK::Stage::Position);
  suit.initializeHistory(state);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-9);
  integrator.setMaximumStepSize(sample_s);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);

  std::string trace = "time_s,angle_deg,torque_Nm\n";
  std::string interface60;
  std::size_t traceRows = 0;
  auto record = [&](const SimTK::State& s) {
    system.realize(s, SimTK::Stage::Velocity);
    const double angle_deg = suit.getAngle_rad(s) * emusim::kDegPerRad;
    ++traceRows;
    trace += emusim::formatFullPrecision(s.getTime()) + "," + emusim::formatResult(angle_deg, "angle_deg", traceRows) + "," +
             emusim::formatResult(suit.getSuitTorque_Nm(s), "torque_Nm", traceRows) + "\n";
    if (interface60.empty() && s.getTime() >= 60.0) {
      const emusim::PreisachHistory h = suit.getCurrentHistory(s);
      interface60 = "index,turning_point_deg,torque_Nm,current_angle_deg,time_s\n";
      for (std::size_t p = 0; p < h.size(); ++p)
        interface60 += std::to_string(p) + "," + emusim::formatFullPrecision(h.turningPoints_rad()[p] * emusim::kDegPerRad) +
                       "," + emusim::formatFullPrecision(h.turningTorques_Nm()[p]) + "," +
                       emusim::formatFullPrecision(angle_deg) + "," + emusim::formatFullPrecision(s.getTime()) + "\n";
    }
  };
  record(stepper.getState());
  double t0 = 0.0;
  std::cout << "elbow hysteresis test in Simbody (" << loopFile << ")\n";
  for (const Leg& leg : legs) {
    // Uniform samples within each leg, so every turning point (leg end) is a sample.
    const int steps = static_cast<int>(std::ceil(leg.duration_s / sample_s));
    for (int k = 1; k <= steps; ++k) {
      stepper.stepTo(k == steps ? t0 + leg.duration_s : t0 + leg.duration_s * k / steps);
      record(stepper.getState());
    }
    t0 += leg.duration_s;
    const SimTK::State& s = stepper.getState();
    std::printf("  t = %6.2f s  %5.1f -> %5.1f deg  suit torque %8.4f N m  turning points %zu  absorbed %.4f J\n",
                s.getTime(), leg.from_deg, leg.to_deg, suit.getSuitTorque_Nm(s), suit.getCurrentHistory(s).size(),
                suit.getAbsorbedWork_J(s));
  }
  const SimTK::State& last = stepper.getState();
  std::printf("  work done on the suit: hysteresis %.4f J + damping %.4f J (c = %.1f N m s/rad)\n",
              suit.getHysteresisWork_J(last), suit.getDampingWork_J(last), joint.damping_NmsPerRad);

  const emusim::EverettSurface& s = model->surface();
  std::string everett = "alpha_deg,beta_deg,everett_Nm\n";
  const int lo = static_cast<int>(std::round(s.minAngle_rad() * emusim::kDegPerRad));
  const int hi = static_cast<int>(std::round(s.maxAngle_rad() * emusim::kDegPerRad));
  for (int a = lo; a <= hi; ++a)
    for (int b = lo; b <= a; ++b)
      everett += std::to_string(a) + "," + std::to_string(b) + "," +
                 emusim::formatResult(s.everett_Nm(a * emusim::kRadPerDeg, b * emusim::kRadPerDeg), "everett_Nm",
                                      static_cast<std::size_t>((a - lo) * (a - lo + 1) / 2 + (b - lo) + 1)) + "\n";

  // Only now, with every result computed, is the output folder written (OutputFolder.h: built
  // beside DIR, moved in whole; DIR replaced only if this example wrote it): a run that fails (a
  // bad model file, a failed simulation) leaves nothing behind. A trace outside DIR is a file of
  // its own: an existing one is never overwritten, and it is removed again if DIR fails.
  emusim::OutputFolder out(dir, "elbow_hysteresis_test");
  std::string traceOutside;
  if (tracePath.empty()) tracePath = dir + "/elbow_trace.csv";
  const std::filesystem::path traceRel =
      std::filesystem::weakly_canonical(std::filesystem::absolute(tracePath)).lexically_relative(std::filesystem::weakly_canonical(out.target()));
  if (!traceRel.empty() && *traceRel.begin() != "..") {
    std::filesystem::create_directories(std::filesystem::path(out.path(traceRel.string())).parent_path());
    emusim::writeFileAtomically(out.path(traceRel.string()), trace);
  } else {
    if (std::filesystem::exists(std::filesystem::symlink_status(tracePath)))
      throw emusim::Error("--output " + tracePath + " exists: elbow_hysteresis_test does not overwrite a file outside its " +
                          "--output-dir; remove it or choose another --output");
    emusim::writeFileAtomically(tracePath, trace);
    traceOutside = tracePath;
  }
  emusim::writeFileAtomically(out.path("everett_surface.csv"), everett);
  emusim::writeFileAtomically(out.path("interface_t60.csv"), interface60);
  try {
    out.commit();
  } catch (...) {
    if (!traceOutside.empty()) std::remove(traceOutside.c_str());
    throw;
  }
  for (const std::string& f : {tracePath, dir + "/everett_surface.csv", dir + "/interface_t60.csv"}) std::cout << "wrote: " << f << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
