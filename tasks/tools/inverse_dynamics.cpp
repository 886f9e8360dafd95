// inverse_dynamics: the net generalized force at every coordinate of a URDF model for each frame
// of a recorded motion, and with --suit what the EMU costs in it: the suit's moment, power and
// work per suit joint, and per coordinate the joint work suited, unsuited and their difference.
// See --help, and docs/tools/inverse_dynamics.md.
// Bad input: one "error: ..." line on stderr, exit status 1 (2 for usage errors), and no output
// file is written.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Progress.h"
#include "emusim/foundation/StorageTable.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/humanmodel/KinematicsTable.h"
#include "emusim/replay/MotionReplay.h"
#include "emusim/replay/ReplayCurvesOf.h"
#include "emusim/replay/WriteReplay.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "emusim/tasks/JointWork.h"
#include "emusim/tasks/MotionSuitCost.h"
#include "emusim/tasks/SuitCostSummary.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

namespace {

using emusim::UsageError;

const char* kWhat = "inverse_dynamics: the net generalized force at every coordinate of a URDF model for each frame of "
                    "a recorded motion, and with --suit what the EMU costs in it";
const char* kNotes =
    "Outputs: FILE.sto and the summary are replaced only if inverse_dynamics wrote them, and never\n"
    "when one is an input (--kinematics, --urdf, ...).\n"
    "Kinematics: CSV (rad, m) or OpenSim .mot/.sto; missing speeds and accelerations from a quintic GCV\n"
    "smoothing spline. Every coordinate needs a column.\n";

// Frames a run may hold by default: the result takes about 3.2 kB per frame (1e6 frames: 3.2 GB
// and 200 s on one core here), so 200000 frames (33 min at 100 Hz) is about 0.7 GB and 40 s.
constexpr std::size_t kDefaultMaxFrames = 200000, kLargestMaxFrames = 10000000;
// Every file this tool writes holds this text in its first lines: an existing file without it
// is not replaced (FileOutput.h requireReplaceableFile).
const char* kSignature = "emusim inverse_dynamics";

struct Arguments {
  std::string urdf, kinematics, output, loopClosures, suitMass, suitJoints, summary;
  std::string replay;  // the .glb of --replay-page; empty: none
  std::string feet = "both";
  bool suit = false, passive = false;
  SimTK::Vec3 gravity{0, 0, 0};
  std::string gravityText = "0,0,0";
  double rangeAllowance_deg = 5.0;
  std::size_t maxFrames = kDefaultMaxFrames;
};

SimTK::Vec3 parseGravity(const std::string& text) {
  const UsageError bad{"--gravity expects three comma-separated numbers (m/s^2), got '" + text + "'"};
  if (text.empty() || text.back() == ',') throw bad;  // getline would drop an empty last item
  std::stringstream ss(text);
  SimTK::Vec3 g;
  int i = 0;
  for (std::string part; std::getline(ss, part, ',');) {
    double v = 0;
    if (i >= 3 || !emusim::parseFiniteNumber(part, v)) throw bad;
    g[i++] = v;
  }
  if (i != 3) throw bad;
  return g;
}

Arguments parseArguments(int argc, char** argv, std::optional<int>& exitNow) {
  Arguments a;
  auto app = emusim::makeCommandLine("inverse_dynamics", kWhat, kNotes);
  app->add_option("--urdf", a.urdf, "the model (URDF); required")->type_name("FILE");
  app->add_option("--kinematics", a.kinematics, "the recorded motion (CSV in rad and m, or OpenSim .mot/.sto); required")
      ->type_name("FILE");
  app->add_option("--output", a.output, "the generalized forces (OpenSim .sto); required")->type_name("FILE.sto");
  app->add_option("--feet", a.feet,
                  "both: both feet in the foot restraint; the pelvis weld of loop_closures.xml beside the URDF (or "
                  "--loop-closures FILE) closes the legs' loop, the load split minimises the sum of squared active joint "
                  "torques. right: the URDF tree alone; everything above the pelvis stands on the right leg")
      ->type_name("both|right")->capture_default_str();
  app->add_option("--loop-closures", a.loopClosures, "the loop closures for --feet both")
      ->type_name("FILE")->default_str("loop_closures.xml beside the URDF");
  app->add_flag("--suit", a.suit,
                "the EMU: its mass (emu_mass_properties.xml beside the URDF, or --suit-mass) and its joint torques "
                "(models/emu/suit.csv, or --suit-joints); adds per suit joint <coordinate>_suit_moment (N m), "
                "_suit_power (W), _suit_work (J) and writes the work summary");
  app->add_option("--suit-mass", a.suitMass, "EMU mass properties XML (implies --suit)")->type_name("FILE");
  app->add_option("--suit-joints", a.suitJoints, "suit joint file (suit.csv format; implies --suit)")->type_name("FILE");
  app->add_option("--summary", a.summary, "with --suit: the work summary CSV")
      ->type_name("FILE")->default_str("OUTPUT with .sto -> _suit_cost.csv");
  app->add_flag("--passive", a.passive,
                "passive joint impedance (passive_joints.xml beside the URDF) as a load: the moments are then what is "
                "left for the muscles");
  app->add_option("--gravity", a.gravityText, "uniform gravity in the foot-restraint frame, m/s^2, three finite numbers (0,0,0: orbit)")
      ->type_name("GX,GY,GZ")->capture_default_str();
  bool replayPage = false;
  app->add_flag("--replay-page", replayPage,
                "also write OUTPUT with .sto -> _replay.glb, the motion's 3D replay (glTF 2.0: the segments, the EMU "
                "with --suit and the foot restraint, animated at the motion's frames) (default off)");
  emusim::addNumber(*app, "--range-allowance", a.rangeAllowance_deg, emusim::numberIn(0, 90), "DEG",
                    "how far a coordinate may go past its URDF range before the motion is refused, deg (5: the passive "
                    "stop's allowance)");
  emusim::addNumber(*app, "--max-frames", a.maxFrames, emusim::integerIn(1, static_cast<long long>(kLargestMaxFrames)), "N",
                    "refuse a motion of more than N frames (200000: about 0.7 GB and 40 s; each frame holds about "
                    "3.2 kB); a motion of more than 20000 frames prints its progress on stderr");
  if ((exitNow = emusim::parseCommandLine(*app, argc, argv))) return a;
  a.gravity = parseGravity(a.gravityText);
  a.suit = a.suit || app->count("--suit-mass") || app->count("--suit-joints");
  if (a.urdf.empty() || a.kinematics.empty() || a.output.empty())
    throw UsageError{"--urdf, --kinematics and --output are required"};
  if (a.feet != "both" && a.feet != "right") throw UsageError{"--feet expects both or right, got '" + a.feet + "'"};
  if (a.feet == "right" && !a.loopClosures.empty()) throw UsageError{"--loop-closures needs --feet both"};
  if (!a.summary.empty() && !a.suit) throw UsageError{"--summary needs --suit (it compares suited and unsuited)"};
  const std::string stem = a.output.size() > 4 && a.output.compare(a.output.size() - 4, 4, ".sto") == 0
                               ? a.output.substr(0, a.output.size() - 4) : a.output;
  if (a.suit && a.summary.empty()) a.summary = stem + "_suit_cost.csv";
  if (replayPage) a.replay = stem + "_replay.glb";
  // "r.sto" and "./r.sto" are one file, which may not exist yet.
  const auto same = [](const std::string& x, const std::string& y) {
    return std::filesystem::weakly_canonical(std::filesystem::absolute(x)) == std::filesystem::weakly_canonical(std::filesystem::absolute(y));
  };
  if (a.suit && same(a.summary, a.output)) throw UsageError{"--summary and --output name the same file"};
  return a;
}

// Progress on stderr for a long motion (over 20000 frames; MotionInverseDynamics reports every
// kProgressFrames): Progress.h's updating line on a terminal, a line every 10 s in a log.
emusim::MotionProgress progressPrinter() {
  auto progress = std::make_shared<std::unique_ptr<emusim::Progress>>();
  return [progress](const std::string& what, std::size_t done, std::size_t frames) {
    if (frames <= 20000) return;
    if (!*progress) *progress = std::make_unique<emusim::Progress>("inverse_dynamics " + what, 1, "motions", emusim::Progress::onStderr());
    (*progress)->itemProgress(0, static_cast<double>(done) / static_cast<double>(frames));
    if (done == frames) {
      (*progress)->finish();  // the last line
      progress->reset();
    }
  };
}

emusim::StorageTable momentTable(const Arguments& a, const emusim::HumanModel& model, const emusim::CoordinateTrajectory& traj,
                                 const emusim::MotionInverseDynamicsResult& r) {
  emusim::StorageTable out;
  out.name = "Inverse Dynamics";
  out.inDegrees = false;
  out.description = {
      "Generalized forces from emusim inverse_dynamics: N m for rotational (_moment), N for translational (_force) coordinates.",
      "urdf=" + a.urdf, "kinematics=" + a.kinematics, "gravity_m_per_s2=" + a.gravityText,
      "feet=" + a.feet + (a.feet == "both" ? " (loop closures share the load; minimum sum of squared active joint torques)" : " (URDF tree)") +
          " loop_closure_max_error=" + emusim::formatFullPrecision(r.maxLoopClosureError) +
          " loop_closure_max_speed_error=" + emusim::formatFullPrecision(r.maxLoopClosureSpeedError),
      std::string("suit=") + (a.suit ? "mass and joint torques" : "none") + " passive=" + (a.passive ? "load" : "none"),
      "speeds_from_spline=" + std::to_string(traj.speedsFromSpline) + " accelerations_from_spline=" +
          std::to_string(traj.accelerationsFromSpline) + " (quintic GCV smoothing spline, SimTK::SplineFitter)"};
  if (a.suit)
    out.description.push_back("<coordinate>_suit_moment: sign*(f + c*thetadot), the moment the suit costs the joint (N m); "
                              "_suit_power: power into the suit (W); _suit_work: its integral since the first frame (J)");
  const auto& coords = model.getCoordinates();
  out.labels.push_back("time");
  for (const auto& c : coords) out.labels.push_back(c.name + (c.rotational ? "_moment" : "_force"));
  for (int c : r.suitCoordinate)
    for (const char* tail : {"_suit_moment", "_suit_power", "_suit_work"}) out.labels.push_back(coords[c].name + tail);
  for (std::size_t f = 0; f < traj.time_s.size(); ++f) {
    std::vector<double> row{traj.time_s[f]};
    row.insert(row.end(), r.moment[f].begin(), r.moment[f].end());
    for (const emusim::SuitJointSeries& s : r.suit) {
      row.push_back(s.moment_Nm[f]);
      row.push_back(s.power_W[f]);
      row.push_back(s.work_J[f]);
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

int run(int argc, char** argv) {
  std::optional<int> exitNow;
  const Arguments a = parseArguments(argc, argv, exitNow);
  if (exitNow) return *exitNow;  // --help, --version
  const std::vector<std::pair<std::string, std::string>> inputs{{"--kinematics", a.kinematics}, {"--urdf", a.urdf},
      {"--loop-closures", a.loopClosures}, {"--suit-mass", a.suitMass}, {"--suit-joints", a.suitJoints}};
  emusim::requireReplaceableFile("--output", a.output, kSignature, inputs);
  if (a.suit) emusim::requireReplaceableFile("--summary", a.summary, kSignature, inputs);
  // The .glb's first bytes are its JSON, whose asset.generator carries the signature.
  if (!a.replay.empty()) {
    emusim::requireReplaceableFile("--replay-page", a.replay, kSignature, inputs);
    // The page's head names its generator (replay/web/replay.html.in): only a page emusim wrote is replaced.
    emusim::requireReplaceableFile("--replay-page", a.replay.substr(0, a.replay.size() - 4) + ".html",
                                   "emusim replay page", inputs);
  }
  const emusim::KinematicsTable table = emusim::KinematicsTable::readFile(a.kinematics);
  if (table.frameCount() > a.maxFrames)
    throw emusim::Error(a.kinematics + ": " + std::to_string(table.frameCount()) + " frames, more than --max-frames " +
                        std::to_string(a.maxFrames) + " (about 3.2 kB of memory per frame); raise --max-frames or split the motion");
  emusim::MotionModelOptions options;
  options.urdf = a.urdf;
  options.bothFeet = a.feet == "both";
  options.loopClosures = a.loopClosures;
  options.suit = a.suit;
  options.suitMass = a.suitMass;
  options.suitJoints = a.suitJoints;
  options.passive = a.passive;
  options.gravity_G = a.gravity;
  options.rangeAllowance_deg = a.rangeAllowance_deg;
  const emusim::MotionSuitCost cost = emusim::costMotion(options, table, progressPrinter());
  const std::string summary = a.suit ? emusim::suitCostCsv(cost.rows) : "";
  std::optional<emusim::ReplayScene> replay;  // built before anything is written: its errors leave no file
  if (!a.replay.empty()) {
    replay = emusim::motionReplayScene(cost, options, std::filesystem::path(a.kinematics).filename().string());
    replay->generator = std::string(kSignature) + " (emusim replay)";
  }
  // Both files or neither: the summary first, removed again if the table cannot be written.
  if (a.suit) emusim::writeFileAtomically(a.summary, summary);
  try {
    momentTable(a, *cost.model, cost.trajectory, cost.result).writeFile(a.output);
    if (replay) {
      const std::filesystem::path glb(a.replay);
      const std::string folder = glb.has_parent_path() ? glb.parent_path().string() : ".";
      const emusim::replay::ReplayCurves curves = emusim::motionReplayCurves(cost);
      emusim::writeReplay(folder, *replay, glb.stem().string(), &curves);
    }
  } catch (...) {
    if (a.suit) std::remove(a.summary.c_str());
    if (replay) std::remove(a.output.c_str());
    throw;
  }
  // The summary for people (ConsoleTable's rounding); the files hold the full-precision numbers.
  if (a.suit)
    std::cout << emusim::suitCostTable(a.summary).text() << "\n  (coordinates with at least 1 % of the suited work, and the "
              << "total; every coordinate in the file)\n\nwrote: " << a.summary << "\n";
  std::cout << "wrote: " << a.output << "\n";
  if (replay) {
    std::cout << "wrote: " << a.replay << "\n";
    if (emusim::replayPageMissing().empty())
      std::cout << "wrote: " << a.replay.substr(0, a.replay.size() - 4) << ".html\n";
    else
      std::cerr << "note: " << emusim::replayPageMissing() << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
