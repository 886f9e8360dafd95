// spartan_payload: the thesis's Spartan payload study (sections 3.3.2, 4.2): the astronaut pulls
// the 1200 kg Spartan payload 25 cm toward himself in 10 s (sinusoidal velocity, eq. 3.16), with a
// rigid or a compliant lower body, unsuited and suited. Writes, in --output DIR:
//   summary.csv, checks.csv, report.md (thesis Tables 4.1-4.3 side by side with ours),
//   <lower>_<suit>/coordinates.mot, inverse_dynamics.sto, cumulative_work.csv, stick_points.csv,
//   figures/*.png (via examples/plot_spartan_payload.py, Figures 4.3-4.10).
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/OutputFolder.h"
#include "emusim/foundation/Progress.h"
#include "emusim/foundation/PythonScripts.h"
#include "emusim/foundation/Units.h"
#include "emusim/replay/TaskReplay.h"
#include "emusim/replay/ReplayCurvesOf.h"
#include "emusim/replay/WriteReplay.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "emusim/tasks/TaskBatch.h"
#include "emusim/spartan/SensitivityStudy.h"
#include "emusim/spartan/StudyReport.h"
#include "emusim/spartan/StudyBreakPoints.h"
#include "emusim/spartan/StudyConsoleSummary.h"
#include "emusim/spartan/StudyStarts.h"

#include <fcntl.h>
#include <cerrno>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* kWhat = "spartan_payload: the thesis's Spartan payload study (sections 3.3.2, 4.2), every condition from "
                    "both starts, with the thesis's tables beside ours";
const char* kNotes =
    "Runs the Spartan payload translation task for each condition from both starts (the static\n"
    "equilibrium, and the thesis's posture as it is) and writes DIR/summary.csv (both starts: column\n"
    "start; net, active, passive and suit work), DIR/checks.csv, DIR/report.md, one folder per\n"
    "condition of the main start (coordinates.mot in degrees, inverse_dynamics.sto,\n"
    "cumulative_work.csv, stick_points.csv) and the same of the other start in DIR/<start>_start/,\n"
    "DIR/suit_major_loops.csv and DIR/figures/*.png. The study is built in a staging folder beside DIR\n"
    "and moved into place only when complete; an existing DIR is replaced only if spartan_payload wrote\n"
    "it and nothing in it has changed since.\n";

using Usage = emusim::UsageError;

// Comma-separated items; an empty item (",," or a trailing comma) is kept, so it is reported.
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  for (char c : s) {
    if (c == ',') {
      out.push_back(item);
      item.clear();
    } else item += c;
  }
  if (!s.empty()) out.push_back(item);
  return out;
}

// The figures script, started before the simulations so that Python and matplotlib load while
// they run (about 0.5 s of the main job): it waits on its standard input and draws when told
// "go", once the data files are written; if the study fails first, the pipe closes and it exits
// without drawing. Runs without a shell (any path is safe); its output goes to DIR/figures.log.
class PlotProcess {
public:
  PlotProcess(const std::string& script, const std::string& dir) {
    int fds[2];
    if (::pipe(fds) != 0) throw emusim::Error(std::string("cannot create a pipe for the figures script (") + std::strerror(errno) + ")");
    const std::string log = dir + "/figures.log";
    posix_spawn_file_actions_t io;
    posix_spawn_file_actions_init(&io);
    posix_spawn_file_actions_adddup2(&io, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&io, fds[1]);
    posix_spawn_file_actions_addopen(&io, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&io, STDOUT_FILENO, STDERR_FILENO);
    const std::string python = emusim::pythonInterpreter(), wait = "--wait-for-go";
    std::vector<char*> args{const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str()), const_cast<char*>(wait.c_str()),
                            const_cast<char*>(dir.c_str()), nullptr};
    const int spawned = posix_spawn(&pid_, python.c_str(), &io, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&io);
    ::close(fds[0]);
    if (spawned != 0) {
      ::close(fds[1]);
      throw emusim::Error(python + " could not be started for the figures (" + std::strerror(spawned) +
                          "); use --no-figures to skip them");
    }
    go_ = fds[1];
  }
  PlotProcess(const PlotProcess&) = delete;
  PlotProcess& operator=(const PlotProcess&) = delete;
  ~PlotProcess() {  // not told to draw: let it exit
    if (go_ >= 0) ::close(go_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  // The data files are complete: draws them and waits. Throws if the script fails.
  void draw() {
    const ssize_t n = ::write(go_, "go\n", 3);
    ::close(go_);
    go_ = -1;
    int status = 0;
    const bool waited = ::waitpid(pid_, &status, 0) == pid_;
    pid_ = -1;
    if (n != 3 || !waited || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw emusim::Error("the plotting script failed");
  }

private:
  pid_t pid_ = -1;
  int go_ = -1;
};

int run(int argc, char** argv) {
  std::string dir;
  std::vector<std::string> conditions = emusim::studyConditions();
  double interval = 0.01, hold = 0.0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool replay = false, figures = true, sensitivity = false, thesisStart = false, splitNet = false, replayPage = false;
  std::string strength, passiveJoints, breakPointDir;
  std::string conditionList, splitRule = "active";
  auto app = emusim::makeCommandLine("spartan_payload", kWhat, kNotes);
  app->add_option("--output", dir, "the study's folder; required")->type_name("DIR");
  app->add_option("--conditions", conditionList,
                  "comma-separated subset of rigid_unsuited,rigid_suited,compliant_unsuited,compliant_suited")
      ->type_name("LIST")->default_str("all four");
  emusim::addNumber(*app, "--interval", interval, emusim::numberIn(0, 0.01, true), "S", "recording interval, s");
  emusim::addNumber(*app, "--hold", hold, emusim::atLeast(0), "S",
                    "hold the payload still for S seconds before the pull, s (0: as the thesis)");
  emusim::addNumber(*app, "--jobs", jobs, emusim::integerIn(1, 64), "N", "conditions run on N threads", "the number of cores");
  app->add_flag("--replay", replay,
                "also run the forward-dynamics round trip of the inverse-dynamics torques (replay_max_angle_error_deg in "
                "checks.csv; -1 when not run)");
  app->add_flag("--replay-page", replayPage,
                "also write replay.glb in every condition's folder (both starts): its 3D replay (glTF 2.0: the astronaut, "
                "the EMU when suited, the payload and the foot restraint, animated at the recorded frames) (default off)");
  app->add_flag("--thesis-start", thesisStart,
                "make the thesis's start (its posture as it is: the body relaxes) the main one, whose condition folders, "
                "figures and tables lead (default: the static equilibrium)");
  app->add_flag("--sensitivity", sensitivity,
                "also rerun the four conditions with every estimated parameter group at -/+30 % (and the ankle suit sign "
                "flipped; plus diagnostic variants: the thesis's start, suit loops off): DIR/sensitivity.csv, "
                "sensitivity_findings.csv and a robustness mark per finding in report.md (needs all four conditions)");
  app->add_option("--strength", strength,
                  "weight the split of the loads by joint strength, 1/tau_max^2 ('shipped': "
                  "models/astronaut/joint_strength.csv)")
      ->type_name("FILE")->default_str("equal weights");
  app->add_option("--split-minimises", splitRule,
                  "active (the active torques, net minus passive) or net (the net torques, the rule before issue 20)")
      ->type_name("active|net")->capture_default_str();
  app->add_option("--passive-joints", passiveJoints,
                  "another passive-joint file; 'thesis-axes': models/astronaut/passive_joints_thesis_axes.xml, no passive "
                  "stiffness or damping on shoulder and wrist flexion, as the thesis's code")
      ->type_name("FILE|thesis-axes")->default_str("models/astronaut/passive_joints.xml");
  app->add_option("--breakpoints", breakPointDir,
                  "put the break points of every finding (BPDIR from emusim_sweep --breakpoints spartan_breakpoints "
                  "--output BPDIR) in report.md; their baseline must give this study's verdicts (the same model and options)")
      ->type_name("BPDIR");
  bool noFigures = false;
  app->add_flag("--no-figures", noFigures, "do not call the plotting script");
  if (const auto exitNow = emusim::parseCommandLine(*app, argc, argv)) return *exitNow;  // --help, --version
  figures = !noFigures;
  if (app->count("--conditions")) conditions = split(conditionList);
  if (splitRule != "active" && splitRule != "net")
    throw Usage{"--split-minimises must be 'active' or 'net', got '" + splitRule + "'"};
  splitNet = splitRule == "net";
  if (dir.empty()) throw Usage{"--output DIR is required"};
  if (conditions.empty()) throw Usage{"--conditions is empty"};
  for (std::size_t k = 0; k < conditions.size(); ++k) {
    const std::string& c = conditions[k];
    const auto& known = emusim::studyConditions();
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw Usage{"unknown condition '" + c + "' (known: rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited)"};
    if (std::find(conditions.begin(), conditions.begin() + static_cast<long>(k), c) != conditions.begin() + static_cast<long>(k))
      throw Usage{"condition '" + c + "' is given twice"};
  }
  if (sensitivity && conditions.size() != emusim::studyConditions().size()) throw Usage{"--sensitivity needs all four conditions"};
  // Locked and checked before the simulations: a folder that may not be replaced fails at once.
  // Everything goes into its staging folder, moved into place when complete (OutputFolder.h).
  emusim::OutputFolder study(dir, "spartan_payload");
  std::unique_ptr<emusim::StudyBreakPoints> breakPoints;
  if (!breakPointDir.empty()) {
    if (conditions.size() != emusim::studyConditions().size()) throw Usage{"--breakpoints needs all four conditions"};
    breakPoints = std::make_unique<emusim::StudyBreakPoints>(emusim::readStudyBreakPoints(breakPointDir));
  }

  const auto wall0 = std::chrono::steady_clock::now();
  const std::string taskFile = emusim::modelFile("tasks/spartan_payload.csv");
  emusim::PayloadTaskOptions base;
  base.payload = emusim::PayloadParameters::fromTaskFile(taskFile);
  base.recordInterval_s = interval;
  base.hold_s = hold;
  base.equilibriumStart = !thesisStart;
  base.strengthFile = strength == "shipped" ? emusim::modelFile("astronaut/joint_strength.csv") : strength;
  base.splitMinimises = splitNet ? emusim::TaskOptions::SplitMinimises::NetTorque : emusim::TaskOptions::SplitMinimises::ActiveTorque;
  base.passiveJointsFile =
      passiveJoints == "thesis-axes" ? emusim::modelFile("astronaut/passive_joints_thesis_axes.xml") : passiveJoints;
  study.refuseInputsInside({{"--strength", base.strengthFile}, {"--passive-joints", base.passiveJointsFile},
                            {"--breakpoints", breakPointDir}});
  // The other start: every condition is also run from it (the report sets the two side by side).
  emusim::PayloadTaskOptions otherBase = base;
  otherBase.equilibriumStart = !base.equilibriumStart;
  const std::string mainStart = thesisStart ? "thesis" : "equilibrium", otherStart = thesisStart ? "equilibrium" : "thesis";
  std::cout << "Spartan payload study: " << base.payload.path.description() << ", payload " << base.payload.mass_kg << " kg\n";
  namespace fs = std::filesystem;
  const fs::path tmp = study.stagingFolder(), target = study.target();
  std::error_code ec;
  // The figures script starts now, to load while the simulations run (it draws on "go").
  std::unique_ptr<PlotProcess> plotter;
  if (figures) {
    const std::string script = emusim::scriptBesideProgram("plot_spartan_payload.py");
    plotter = std::make_unique<PlotProcess>(script, tmp.string());
  }
  std::vector<emusim::PayloadTaskOptions> options;  // the main start's conditions, then the other's
  std::vector<emusim::TaskJob> jobList;
  for (const emusim::PayloadTaskOptions* b : {&base, &otherBase})
    for (const std::string& c : conditions) {
      options.push_back(b->withCondition(c));
      jobList.push_back({options.back().makeTask(), options.back()});
    }
  const auto phase0 = std::chrono::steady_clock::now();
  emusim::Progress progress("spartan_payload", jobList.size(), "conditions", emusim::Progress::onStderr());
  std::vector<emusim::TaskRun> runs =
      emusim::runTasks(jobList, jobs, replay, [&](std::size_t k, const emusim::TaskRun& run) {
        const emusim::TaskResult& r = run.result;
        progress.whilePrinting([&] { std::printf("  %-11s %-20s done: scene %.2f s (%d equilibrium iterations), %d integrator steps, simulation %.2f s, "
                    "inverse dynamics %.2f s%s\n",
                    (k < conditions.size() ? mainStart : otherStart).c_str(), conditions[k % conditions.size()].c_str(), r.sceneWall_s, r.equilibriumIterations, r.integratorSteps, r.simulationWall_s,
                    r.inverseDynamicsWall_s,
                    replay ? (", replay " + std::to_string(run.replayWall_s).substr(0, 4) + " s").c_str() : "");
        std::fflush(stdout); });
      }, &progress);
  progress.finish();
  const double phase_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - phase0).count();
  std::vector<emusim::ConditionOutcome> outcomes, otherOutcomes;
  std::vector<emusim::JointSummary> summary;
  double simulation_s = 0, id_s = 0, replay_s = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const emusim::PayloadTaskOptions& o = options[k];
    const bool main = k < conditions.size();
    std::vector<emusim::ConditionOutcome>& into = main ? outcomes : otherOutcomes;
    into.push_back(emusim::makeConditionOutcome(runs[k].result, o.condition.lowerBodyName(), o.condition.suitName()));
    into.back().replayMaxAngleError_deg = runs[k].replayMaxAngleError_deg;
    for (emusim::JointSummary& j : into.back().joints) j.start = main ? mainStart : otherStart;
    simulation_s += runs[k].result.simulationWall_s;
    id_s += runs[k].result.inverseDynamicsWall_s;
    replay_s += runs[k].replayWall_s;
  }
  for (const auto* list : {&outcomes, &otherOutcomes})
    for (const emusim::ConditionOutcome& c : *list) summary.insert(summary.end(), c.joints.begin(), c.joints.end());
  emusim::requireFiniteSummary(summary);
  if (breakPoints)  // break points of another model would be misread as this study's
    for (const emusim::Finding& f : emusim::evaluateFindings(outcomes))
      if (emusim::holdsAtBaseline(*breakPoints, f.number) != f.holds)
        throw emusim::Error("--breakpoints " + breakPointDir + ": finding " + std::to_string(f.number) + (f.holds ? " holds" : " fails") +
                            " in this study but " + (f.holds ? "fails" : "holds") +
                            " at the break-point run's baseline: it was made with another model or other options (its scan "
                            "file's task, start or scaling)");
  std::unique_ptr<emusim::SensitivitySummary> sens;
  if (sensitivity) {
    std::cout << "sensitivity: " << emusim::standardSensitivityVariants().size() << " variants x 4 conditions on " << jobs
              << " thread(s)...\n";
    std::fflush(stdout);
    const emusim::Progress::Options sensitivityProgress = emusim::Progress::onStderr();
    sens = std::make_unique<emusim::SensitivitySummary>(emusim::runSensitivityStudy(base, jobs, 0.3, &sensitivityProgress));
    std::printf("sensitivity: %.1f s wall\n", sens->wall_s);
  }

  // The condition folders are written in parallel (formatting ~1 million numbers is ~0.3 s).
  {
    std::vector<std::future<void>> writers;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string folder = tmp.string() + "/" + (k < conditions.size() ? "" : otherStart + "_start/") +
                                 conditions[k % conditions.size()];
      fs::create_directories(folder, ec);
      writers.push_back(std::async(std::launch::async, [&runs, k, folder] { emusim::writeConditionFiles(runs[k].result, folder); }));
    }
    for (std::future<void>& w : writers) w.get();  // rethrows a writer's error
  }
  // The replays one after another: each builds the astronaut model (urdfdom's console handler is
  // global, so models are not built concurrently).
  if (replayPage)
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
      const emusim::replay::ReplayCurves curves = emusim::taskReplayCurves(runs[k].result);
      emusim::writeReplay(tmp.string() + "/" + (k < conditions.size() ? "" : otherStart + "_start/") + conditions[k % conditions.size()],
                          emusim::taskReplayScene(runs[k].result, taskFile), "replay", &curves);
    }
  std::ostringstream setup;
  setup << "Task (" << taskFile << "): " << base.payload.path.description() << "; payload " << base.payload.mass_kg << " kg, uniform box "
        << base.payload.size_m[0] << " x " << base.payload.size_m[1] << " x " << base.payload.size_m[2]
        << " m [E], welded to both hand centres of mass; feet in the foot restraint; zero gravity. States recorded every "
        << interval << " s; the pull starts "
        << (thesisStart ? std::string("from the thesis's initial posture at rest (--thesis-start; the equilibrium start beside it)")
                        : std::string("from the static equilibrium reached from the thesis's initial posture (compliant; see the start section for how far it lies) or from "
                                      "that posture (rigid); the thesis's start beside it"))
        << (hold > 0 ? ", after holding the payload still for " + std::to_string(hold) + " s" : std::string())
        << "; Runge-Kutta-Merson, accuracy " << base.integratorAccuracy
        << ". Joint torques: inverse dynamics with the hand/pelvis constraint multipliers chosen to minimise the sum of "
        << (splitNet ? "squared net joint torques (--split-minimises net)" : "squared active joint torques (net minus passive)")
        << (base.strengthFile.empty() ? std::string(", equal weights") : ", weighted 1/tau_max^2 by " + base.strengthFile)
        << (base.passiveJointsFile.empty() ? std::string() : "; passive joints from " + base.passiveJointsFile)
        << ", no force left on the payload (drive removed); passive impedance is part of the net joint torque, the suit is "
           "a load.\n";
  const std::string out = tmp.string();
  const std::string equilibriumText =
      "the static equilibrium of the whole body reached from the thesis's posture, the payload held at its start "
      "(compliant; rigid: that posture), so the pull starts without a transient (the default)";
  const std::string thesisText =
      "the thesis's Appendix E procedure: its posture as it is, speeds zeroed, no settling, so the compliant body "
      "relaxes under its passive joints while the pull runs";
  const std::vector<emusim::StudyStart> starts{
      {mainStart, thesisStart ? thesisText : equilibriumText, outcomes},
      {otherStart, thesisStart ? equilibriumText : thesisText, otherOutcomes}};
  emusim::writeFileAtomically(out + "/summary.csv", emusim::summaryCsv(summary));
  emusim::writeFileAtomically(out + "/checks.csv", emusim::checksCsv(outcomes));
  emusim::writeFileAtomically(
      out + "/suit_major_loops.csv",
      emusim::suitMajorLoopsCsv(emusim::SuitDefinition::readFile(emusim::modelFile("emu/suit.csv")).joints()));
  if (sens) {
    emusim::writeFileAtomically(out + "/sensitivity.csv", emusim::sensitivityCsv(*sens));
    emusim::writeFileAtomically(out + "/sensitivity_findings.csv", emusim::sensitivityFindingsCsv(*sens));
  }
  emusim::writeFileAtomically(out + "/report.md",
                              emusim::studyReportMarkdown(outcomes, emusim::modelFile("tasks/spartan_thesis_work.csv"),
                                                          emusim::modelFile("tasks/spartan_thesis_torque_differential.csv"),
                                                          setup.str(), sens.get(),
                                                          emusim::modelFile("tasks/spartan_thesis_torque_ranges.csv"),
                                                          emusim::startsAndReadingsMarkdown(starts, emusim::modelFile("tasks/spartan_thesis_work.csv")),
                                                          breakPoints.get()));
  double figures_s = 0;
  std::string figureError;
  if (plotter) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      plotter->draw();
    } catch (const emusim::Error& e) {
      figureError = e.what();
    }
    figures_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  study.commit();
  if (!figureError.empty())
    throw emusim::Error(figureError + "; the study's data files are in " + target.string() + ", see " + target.string() +
                        "/figures.log");
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // The summary for people (ConsoleTable's rounding), from the summary.csv just written.
  std::cout << "\n" << emusim::studyConsoleSummary((target / "summary.csv").string()).text() << std::flush;
  std::printf("\nchecks: ");
  for (const emusim::ConditionOutcome& o : outcomes) {
    std::printf("%s %s: payload %.4f m, hand error %.2e mm", o.lowerBody.c_str(), o.suit.c_str(), o.payloadDisplacement_m,
                o.maxHandError_mm);
    if (replay) std::printf(", replay %.2e deg", o.replayMaxAngleError_deg);
    std::printf("; ");
  }
  std::printf("\ntime (summed over conditions): simulations %.2f s, inverse dynamics %.2f s, replays %.2f s\n",
              simulation_s, id_s, replay_s);
  std::printf("wall: the %zu runs (%zu conditions x 2 starts) on %d thread(s) %.2f s, figures %.2f s, total %.2f s\n",
              runs.size(), conditions.size(), std::min<int>(jobs, static_cast<int>(runs.size())), phase_s, figures_s, total_s);
  std::cout << "\n";
  for (const char* f : {"summary.csv", "checks.csv", "report.md", "suit_major_loops.csv"})
    std::cout << "wrote: " << (target / f).string() << "\n";
  if (sens)
    for (const char* f : {"sensitivity.csv", "sensitivity_findings.csv"}) std::cout << "wrote: " << (target / f).string() << "\n";
  if (figures) std::cout << "wrote: " << (target / "figures").string() << "/\n";
  if (replayPage) {
    const std::string pageMissing = emusim::replayPageMissing();
    for (const std::string& c : conditions) {
      std::cout << "wrote: " << (target / c / "replay.glb").string() << "\n";
      if (pageMissing.empty()) std::cout << "wrote: " << (target / c / "replay.html").string() << "\n";
    }
    if (!pageMissing.empty()) std::cerr << "note: " << pageMissing << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
