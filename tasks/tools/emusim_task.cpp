// emusim_task: runs any task file under its conditions and writes, per condition, the motion
// (.mot), the inverse-dynamics joint torques (.sto), cumulative joint work, the reported points
// and the suit's share; and for the whole run summary.csv (work and torque range per condition
// and coordinate) and checks.csv (drive, grasps, constraints, residual, energy balance, replay).
// The output goes through emusim::OutputFolder: built beside DIR, moved into place when complete,
// and it replaces only a DIR that emusim_task wrote and nobody changed.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/OutputFolder.h"
#include "emusim/foundation/Progress.h"
#include "emusim/foundation/PythonScripts.h"
#include "emusim/foundation/ShippedFiles.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/Units.h"
#include "emusim/replay/TaskReplay.h"
#include "emusim/replay/ReplayCurvesOf.h"
#include "emusim/replay/WriteReplay.h"
#include "emusim/tasks/EnergyBalance.h"
#include "emusim/tasks/ResultValidity.h"
#include "emusim/tasks/TaskWork.h"
#include "emusim/tasks/ConditionFiles.h"
#include "emusim/tasks/TaskBatch.h"
#include "emusim/tasks/TaskDefinition.h"
#include "emusim/tasks/TaskJobs.h"
#include "emusim/tasks/TaskPluginLoader.h"
#include "emusim/tasks/TaskSummary.h"
#include "emusim/tasks/TaskTypeRegistry.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using emusim::UsageError;

const char* kWhat = "emusim_task: runs a task file under its conditions and writes, per condition, the motion, the "
                    "inverse-dynamics joint torques and the joint work, and summary.csv and checks.csv";
const char* kModes =
    "Modes:\n"
    "  emusim_task --task FILE --output DIR [options]   run the task\n"
    "  emusim_task --task-types [--plugin LIB]...       list every task type and exit\n";

struct Arguments {
  std::string task, output;
  std::vector<std::string> conditions;
  int jobs = std::max(1u, std::thread::hardware_concurrency());
  double interval_s = 0.01;
  bool replay = false;
  bool replayPage = false;
  bool video = false;
  int videoFrames = emusim::kDefaultVideoFrames;
  bool figures = true;
  bool thesisStart = false;
  bool listTypes = false;
  std::vector<std::string> plugins;
  std::string strength;  // empty: equal split weights
  emusim::TaskOptions::SplitMinimises split = emusim::TaskOptions::SplitMinimises::ActiveTorque;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Arguments parse(int argc, char** argv, std::optional<int>& exitNow) {
  Arguments a;
  auto app = emusim::makeCommandLine("emusim_task", kWhat, kModes);
  std::string conditions, splitRule = "active";
  app->add_option("--task", a.task, "a task file (models/tasks/*.csv), or the name of a shipped one (e.g. handwheel); required")
      ->type_name("FILE");
  app->add_option("--output", a.output,
                  "folder to write (created; replaced only if emusim_task wrote it and nothing in it changed); required")
      ->type_name("DIR");
  app->add_option("--conditions", conditions,
                  "comma-separated: rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited")
      ->type_name("LIST")->default_str("the task file's");
  emusim::addNumber(*app, "--jobs", a.jobs, emusim::integerIn(1, 64), "N", "threads", "all cores");
  emusim::addNumber(*app, "--interval", a.interval_s, emusim::numberIn(0, 0.01, true), "S", "recording interval, s");
  app->add_flag("--replay", a.replay, "also run the ID -> FD round trip of every condition (checks.csv)");
  app->add_flag("--replay-page", a.replayPage,
                "also write DIR/<condition>/replay.glb, the condition's 3D replay (glTF 2.0: the astronaut, the EMU when "
                "suited, the task's bodies and the foot restraint, animated at the recorded frames), and replay.html, a "
                "page that plays it beside the joint torque and work curves, opened from the file with no network "
                "(default off)");
  app->add_flag("--video", a.video,
                "with --replay-page, also DIR/<condition>/replay.mp4: the page rendered in headless chromium and encoded "
                "by ffmpeg, for a machine without a display (default off)");
  emusim::addNumber(*app, "--video-frames", a.videoFrames, emusim::integerIn(2, 1000), "N",
                    "frames of the video, spread over the motion (about 1.3 s each to render)");
  app->add_flag("--thesis-start", a.thesisStart,
                "start in the task's initial posture as it is (the thesis's procedure), not in static equilibrium "
                "(the default): the body then relaxes under its passive joints");
  app->add_option("--strength", a.strength,
                  "weight the inverse-dynamics split by joint strength, 1/tau_max^2 (FILE: coordinate,max_torque_Nm,source; "
                  "'shipped' for models/astronaut/joint_strength.csv)")
      ->type_name("FILE")->default_str("equal weights");
  app->add_option("--split-minimises", splitRule,
                  "what the split of the loads between hands and feet minimises: active (the active torques, net minus "
                  "passive) or net (the net torques, the rule before issue 20, for comparison)")
      ->type_name("active|net")->capture_default_str();
  bool noFigures = false;
  app->add_flag("--no-figures", noFigures, "do not draw DIR/figures (plot_task.py, matplotlib)");
  app->add_option("--plugin", a.plugins,
                  "load a plugin's task types first (a shared library built with EMUSIM_TASK_PLUGIN; repeatable; also "
                  "every plugin of EMUSIM_PLUGIN_PATH, a ':'-separated list of plugin files or folders)")
      ->type_name("LIB")->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_flag("--task-types", a.listTypes, "list every task type (shipped and loaded) with its parameters, and exit");
  if ((exitNow = emusim::parseCommandLine(*app, argc, argv))) return a;
  a.figures = !noFigures;
  if (app->count("--conditions")) {
    a.conditions = split(conditions);
    if (a.conditions.empty()) throw UsageError{"--conditions needs at least one condition"};
  }
  if (splitRule != "active" && splitRule != "net")
    throw UsageError{"--split-minimises must be 'active' or 'net', got '" + splitRule + "'"};
  a.split = splitRule == "net" ? emusim::TaskOptions::SplitMinimises::NetTorque : emusim::TaskOptions::SplitMinimises::ActiveTorque;
  if (a.listTypes) return a;
  if (a.video && !a.replayPage) throw UsageError{"--video needs --replay-page (the video is the page's)"};
  if (app->count("--video-frames") && !a.video) throw UsageError{"--video-frames needs --video"};
  if (a.task.empty()) throw UsageError{"--task FILE is required"};
  if (a.output.empty()) throw UsageError{"--output DIR is required"};
  return a;
}

// A shipped task's name, or a path.
std::string taskPath(const std::string& task) { return emusim::shippedFileOrPath("--task", task, "tasks", "task"); }

// Runs plot_task.py (beside this program) on the output folder; the task file gives the driven body's
// size to draw. Its error line is passed on.
void drawFigures(const std::string& folder, const std::string& taskFile) {
  emusim::runPythonScript(emusim::scriptBesideProgram("plot_task.py"), {folder, "--task", taskFile},
                          "nothing written (use --no-figures to skip the figures)");
}

// Per condition and coordinate: the work of the net joint torque and of its active and passive
// parts (integral |P| dt), the work done on the suit, and the net and active torque ranges.
std::string summaryCsv(const std::vector<emusim::TaskRun>& runs) {
  std::string s = "condition,coordinate,work_J,active_work_J,passive_work_J,suit_work_J,positive_work_J,negative_work_J,"
                  "max_torque_Nm,min_torque_Nm,max_active_torque_Nm,min_active_torque_Nm,initial_angle_deg,final_angle_deg\n";
  for (const emusim::TaskRun& run : runs) {
    const emusim::TaskResult& r = run.result;
    for (std::size_t i = 0; i < r.coordinates.size(); ++i) {
      const emusim::CoordinateWorkSplit w = emusim::coordinateWorkSplit(r, i);
      std::vector<double> net;
      for (const auto& frame : r.jointTorque_Nm) net.push_back(frame[i]);
      const std::vector<double> active = emusim::activeTorque_Nm(r, i);
      const auto [netLo, netHi] = std::minmax_element(net.begin(), net.end());
      const auto [activeLo, activeHi] = std::minmax_element(active.begin(), active.end());
      const double values[] = {w.net.work_J, w.active.work_J, w.passive.work_J, w.suit_J, w.net.positiveWork_J,
                               w.net.negativeWork_J, *netHi, *netLo, *activeHi, *activeLo,
                               r.q_rad.front()[i] * emusim::kDegPerRad, r.q_rad.back()[i] * emusim::kDegPerRad};
      s += r.condition + "," + r.coordinates[i];
      for (double v : values) {
        emusim::checkResultFinite(v, "summary of " + r.condition + " " + r.coordinates[i]);
        s += "," + emusim::formatFullPrecision(v);
      }
      s += "\n";
    }
  }
  return s;
}

double maxOf(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::string checksCsv(const std::vector<emusim::TaskRun>& runs) {
  std::string s = std::string("condition,drive,drive_unit,drive_final,drive_target,max_grasp_error_m,max_constraint_error,"
                  "max_unactuated_residual,joint_energy_net_J,kinetic_energy_change_J,suit_work_J,environment_work_J,"
                  "energy_residual_J,replay_max_angle_error_deg,replay_max_drive_error,") +
                  emusim::validityCsvHeader() + "\n";
  for (const emusim::TaskRun& run : runs) {
    const emusim::TaskResult& r = run.result;
    const emusim::EnergyBalance e = emusim::calcEnergyBalance(r);
    const double values[] = {r.driveProgress.back(), r.driveTarget, maxOf(r.graspError_m), maxOf(r.constraintError),
                             maxOf(r.unactuatedResidual), e.jointEnergyNet_J, e.kineticEnergyChange_J, e.suitWork_J,
                             e.environmentWork_J, e.residual_J, run.replayMaxAngleError_deg, run.replayMaxDriveError};
    s += r.condition + "," + r.driveName + "," + r.driveUnit;
    for (double v : values) {
      emusim::checkResultFinite(v, "checks of " + r.condition);
      s += "," + emusim::formatFullPrecision(v);
    }
    s += "," + emusim::validityCsvCells(r) + "\n";
  }
  return s;
}

// Every registered type: its name, origin, driven body and parameters (unit, required or default, bounds).
void listTaskTypes() {
  for (const emusim::TaskType& t : emusim::TaskTypeRegistry::global().types()) {
    std::cout << t.name << " (from " << t.origin << "): drives the " << t.drivenBody << "; " << t.description << "\n";
    for (const emusim::ParameterSpec& p : t.parameters) {
      std::cout << "  " << p.name << " [" << p.unit << "] " << (p.required ? "required" : "optional");
      if (p.hasDefault()) std::cout << ", default " << p.defaultValue;
      if (p.isNumber()) std::cout << ", bounds [" << p.min << ", " << p.max << "]";
      if (p.sweepable()) std::cout << ", sweep range [" << p.sweepMin << ", " << p.sweepMax << "]";
      if (!p.meaning.empty()) std::cout << ": " << p.meaning;
      std::cout << "\n";
    }
  }
}

int run(int argc, char** argv) {
  std::optional<int> exitNow;
  const Arguments a = parse(argc, argv, exitNow);
  if (exitNow) return *exitNow;  // --help, --version
  emusim::loadTaskPlugins(a.plugins);
  if (a.listTypes) {
    listTaskTypes();
    return 0;
  }
  const emusim::TaskDefinition def = emusim::loadTaskFile(taskPath(a.task));
  const std::vector<std::string> conditions = a.conditions.empty() ? def.conditions : a.conditions;
  for (std::size_t i = 0; i < conditions.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (conditions[i] == conditions[j]) throw UsageError{"condition '" + conditions[i] + "' is given twice"};
  emusim::TaskRunChoices choices;
  choices.recordInterval_s = a.interval_s;
  choices.thesisStart = a.thesisStart;
  choices.splitMinimises = a.split;
  choices.strength = a.strength;
  const std::vector<emusim::TaskJob> jobs = emusim::taskJobs(def, conditions, choices);
  // Locked and checked before the simulations: a folder that may not be replaced fails at once.
  emusim::OutputFolder out(a.output, "emusim_task");
  out.refuseInputsInside({{"--task", def.file}, {"--strength", jobs.front().options.strengthFile}});
  std::cout << "task " << def.task->name() << " (" << def.type << ", " << def.file << "): " << conditions.size()
            << " condition(s) on " << a.jobs << " thread(s)\n";
  std::vector<emusim::TaskRun> runs;
  emusim::Progress progress("emusim_task", jobs.size(), "conditions", emusim::Progress::onStderr());
  try {
    runs = emusim::runTasks(jobs, a.jobs, a.replay, [&](std::size_t k, const emusim::TaskRun& r) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-20s done: %d integrator steps, simulation %.2f s, inverse dynamics %.2f s\n",
                    conditions[k].c_str(), r.result.integratorSteps, r.result.simulationWall_s, r.result.inverseDynamicsWall_s);
      progress.print(std::cout, line);
    }, &progress);
    progress.finish();
  } catch (const emusim::Error& e) {
    throw emusim::Error(def.file + ": " + e.what());  // e.g. an unreachable target: name the task file
  }
  const std::string summary = summaryCsv(runs), checks = checksCsv(runs);  // non-finite: an error, nothing written
  for (const emusim::TaskRun& r : runs) {
    fs::create_directory(out.path(r.result.condition));
    emusim::writeConditionFiles(r.result, out.path(r.result.condition));
    if (a.replayPage) {
      const emusim::replay::ReplayCurves curves = emusim::taskReplayCurves(r.result);
      emusim::writeReplay(out.path(r.result.condition), emusim::taskReplayScene(r.result, def.file, def.astronautDir),
                          "replay", &curves, a.video ? a.videoFrames : 0);
    }
  }
  emusim::writeFileAtomically(out.path("summary.csv"), summary);
  emusim::writeFileAtomically(out.path("checks.csv"), checks);
  if (a.figures) drawFigures(out.stagingFolder().string(), def.file);
  out.commit();
  // The summary for people (ConsoleTable's rounding); the CSVs hold the full-precision numbers.
  std::cout << "\n" << emusim::conditionSummaryTable(emusim::summarizeConditions(runs)).text() << "\n";
  for (const char* f : {"summary.csv", "checks.csv"}) std::cout << "wrote: " << (out.target() / f).string() << "\n";
  for (const emusim::TaskRun& r : runs) std::cout << "wrote: " << (out.target() / r.result.condition).string() << "/\n";
  if (a.figures) std::cout << "wrote: " << (out.target() / "figures").string() << "/\n";
  if (a.replayPage) {
    const std::string pageMissing = emusim::replayPageMissing();
    for (const emusim::TaskRun& r : runs) {
      std::cout << "wrote: " << (out.target() / r.result.condition / "replay.glb").string() << "\n";
      if (pageMissing.empty()) std::cout << "wrote: " << (out.target() / r.result.condition / "replay.html").string() << "\n";
      if (pageMissing.empty() && a.video)
        std::cout << "wrote: " << (out.target() / r.result.condition / "replay.mp4").string() << "\n";
    }
    if (!pageMissing.empty()) std::cerr << "note: " << pageMissing << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
