// spartan_payload: the thesis's Spartan payload study (sections 3.3.2, 4.2): the astronaut pulls
// the 1200 kg Spartan payload 25 cm toward himself in 10 s (sinusoidal velocity, eq. 3.16), with a
// rigid or a compliant lower body, unsuited and suited. Writes, in --output DIR:
//   summary.csv, checks.csv, report.md (thesis Tables 4.1-4.3 side by side with ours),
//   <lower>_<suit>/coordinates.mot, inverse_dynamics.sto, cumulative_work.csv, stick_points.csv,
//   figures/*.png (via examples/plot_spartan_payload.py, Figures 4.3-4.10).
#include "emusim/Error.h"
#include "emusim/ToolMain.h"
#include "emusim/suitmodel/FileOutput.h"
#include "emusim/suitmodel/ModelFiles.h"
#include "emusim/suitmodel/Units.h"
#include "emusim/tasks/PayloadTranslationTask.h"
#include "emusim/tasks/StudyReport.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* kUsage =
    "usage: spartan_payload --output DIR [--conditions LIST] [--interval SECONDS] [--hold S] [--jobs N] [--replay] [--no-figures]\n"
    "\n"
    "Runs the Spartan payload translation task (thesis sections 3.3.2 and 4.2) for each condition\n"
    "and writes DIR/summary.csv, DIR/checks.csv, DIR/report.md, one folder per condition\n"
    "(coordinates.mot in degrees, inverse_dynamics.sto, cumulative_work.csv, stick_points.csv)\n"
    "and DIR/figures/*.png.\n"
    "  --conditions LIST  comma-separated subset of rigid_unsuited,rigid_suited,compliant_unsuited,\n"
    "                     compliant_suited (default: all four)\n"
    "  --interval S       recording interval in seconds, at most 0.01 (default 0.01)\n"
    "  --jobs N           conditions run on N threads (default: the number of cores)\n"
    "  --hold S           hold the payload still for S seconds before the pull (default 0, as the thesis)\n"
    "  --replay           also run the forward-dynamics round trip of the inverse-dynamics torques\n"
    "                     (replay_max_angle_error_deg in checks.csv; -1 when not run)\n"
    "  --no-figures       do not call the plotting script\n";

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

std::string scriptPath() {
  for (const std::string& p : {std::string(EMUSIM_EXAMPLES_DIR) + "/plot_spartan_payload.py",
                               std::string(EMUSIM_INSTALL_SCRIPTS_DIR) + "/plot_spartan_payload.py"})
    if (std::filesystem::exists(p)) return p;
  return "";
}

// Runs the figures script on DIR without a shell (any path is safe), its output in
// DIR/figures.log. The data files are already written when it runs.
void runPlotScript(const std::string& script, const std::string& dir) {
  const std::string log = dir + "/figures.log";
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, STDOUT_FILENO, STDERR_FILENO);
  const std::string python = "/usr/bin/python3";
  std::vector<char*> args{const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str()),
                          const_cast<char*>(dir.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), &io, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (spawned != 0)
    throw emusim::Error("the data files are written, but " + python + " could not be started for the figures (" +
                        std::strerror(spawned) + "); use --no-figures to skip them");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw emusim::Error("the data files are written, but the plotting script failed; see " + log);
}

int run(int argc, char** argv) {
  std::string dir;
  std::vector<std::string> conditions{"rigid_unsuited", "rigid_suited", "compliant_unsuited", "compliant_suited"};
  double interval = 0.01, hold = 0.0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool replay = false, figures = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Usage{a + " needs a value"};
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--output") dir = value();
    else if (a == "--conditions") conditions = split(value());
    else if (a == "--interval") {
      const std::string v = value();
      char* end = nullptr;
      interval = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !(interval > 0) || interval > 0.01) throw Usage{"--interval must be a number in (0, 0.01], got '" + v + "'"};
    } else if (a == "--hold") {
      const std::string v = value();
      char* end = nullptr;
      hold = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !(hold >= 0) || !std::isfinite(hold)) throw Usage{"--hold must be a number >= 0, got '" + v + "'"};
    } else if (a == "--jobs") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > 64) throw Usage{"--jobs must be an integer in [1, 64], got '" + v + "'"};
      jobs = static_cast<int>(n);
    } else if (a == "--replay") replay = true;
    else if (a == "--no-figures") figures = false;
    else throw Usage{"unknown option '" + a + "'"};
  }
  if (dir.empty()) throw Usage{"--output DIR is required"};
  if (conditions.empty()) throw Usage{"--conditions is empty"};
  for (std::size_t k = 0; k < conditions.size(); ++k) {
    const std::string& c = conditions[k];
    if (c != "rigid_unsuited" && c != "rigid_suited" && c != "compliant_unsuited" && c != "compliant_suited")
      throw Usage{"unknown condition '" + c + "' (known: rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited)"};
    if (std::find(conditions.begin(), conditions.begin() + static_cast<long>(k), c) != conditions.begin() + static_cast<long>(k))
      throw Usage{"condition '" + c + "' is given twice"};
  }

  const auto wall0 = std::chrono::steady_clock::now();
  std::vector<emusim::PayloadTaskResult> results;
  std::vector<emusim::ConditionOutcome> outcomes;
  std::vector<emusim::JointSummary> summary;
  double simulation_s = 0, id_s = 0, replay_s = 0;
  const std::string taskFile = emusim::modelFile("tasks/spartan_payload.csv");
  emusim::PayloadTaskOptions base = emusim::PayloadTaskOptions::fromTaskFile(taskFile);
  base.recordInterval_s = interval;
  base.hold_s = hold;
  std::cout << "Spartan payload study: " << base.path.description() << ", payload " << base.payloadMass_kg << " kg\n";
  // Build the tasks one after the other (model files, urdfdom's global console handler), then
  // run them on `jobs` threads: each task owns its Simbody system, the suit surfaces are shared
  // read-only.
  std::vector<std::unique_ptr<emusim::PayloadTranslationTask>> tasks;
  for (const std::string& c : conditions) {
    emusim::PayloadTaskOptions o = base;
    o.lowerBody = c.rfind("rigid", 0) == 0 ? emusim::LowerBody::Rigid : emusim::LowerBody::Compliant;
    o.suited = c.find("_suited") != std::string::npos;
    tasks.push_back(std::make_unique<emusim::PayloadTranslationTask>(o));
  }
  results.resize(conditions.size());
  outcomes.resize(conditions.size());
  std::vector<double> replayWall(conditions.size(), 0.0);
  std::vector<std::string> failures(conditions.size());
  // Longest first (compliant before rigid, suited before unsuited: measured run times), so the
  // threads finish together; results keep the requested order.
  std::vector<std::size_t> order(conditions.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto expectedCost = [&](std::size_t k) {
    return 2 * (tasks[k]->options().lowerBody == emusim::LowerBody::Compliant) + tasks[k]->options().suited;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return expectedCost(a) > expectedCost(b); });
  std::atomic<std::size_t> next{0};
  std::mutex printing;
  const auto phase0 = std::chrono::steady_clock::now();
  auto worker = [&]() {
    for (std::size_t n = next++; n < order.size(); n = next++) {
      const std::size_t k = order[n];
      try {
        const emusim::PayloadTranslationTask& task = *tasks[k];
        results[k] = task.run();
        const emusim::PayloadTaskResult& r = results[k];
        emusim::ConditionOutcome& out = outcomes[k];
        out.lowerBody = task.options().lowerBody == emusim::LowerBody::Rigid ? "rigid" : "compliant";
        out.suit = task.options().suited ? "suited" : "unsuited";
        out.result = &r;
        out.joints = emusim::summarizeJoints(r, out.lowerBody, out.suit);
        out.payloadDisplacement_m = r.payloadDisplacement_m.back();
        for (double v : r.handPositionError_m) out.maxHandError_mm = std::max(out.maxHandError_mm, 1e3 * v);
        for (double v : r.constraintError) out.maxConstraintError = std::max(out.maxConstraintError, v);
        for (double v : r.payloadResidual_N) out.maxPayloadResidual_N = std::max(out.maxPayloadResidual_N, v);
        if (replay) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto q = task.replayWithJointTorques(r);
          replayWall[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          double worst = 0;
          for (std::size_t f = 0; f < q.size(); ++f)
            for (std::size_t i = 0; i < q[f].size(); ++i) worst = std::max(worst, std::abs(q[f][i] - r.q_rad[f][i]));
          out.replayMaxAngleError_deg = worst * emusim::kDegPerRad;
        }
        const std::lock_guard<std::mutex> lock(printing);
        std::printf("  %-20s done: %d integrator steps, simulation %.2f s, inverse dynamics %.2f s%s\n",
                    conditions[k].c_str(), r.integratorSteps, r.simulationWall_s, r.inverseDynamicsWall_s,
                    replay ? (", replay " + std::to_string(replayWall[k]).substr(0, 4) + " s").c_str() : "");
        std::fflush(stdout);
      } catch (const std::exception& e) {
        failures[k] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(conditions.size())); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (const std::string& f : failures)
    if (!f.empty()) throw emusim::Error(f);
  const double phase_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - phase0).count();
  for (std::size_t k = 0; k < conditions.size(); ++k) {
    simulation_s += results[k].simulationWall_s;
    id_s += results[k].inverseDynamicsWall_s;
    replay_s += replayWall[k];
    summary.insert(summary.end(), outcomes[k].joints.begin(), outcomes[k].joints.end());
  }
  // Files only once every condition has run: a failure leaves no partial study behind.
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw emusim::Error(dir + ": cannot create the output directory");
  for (std::size_t k = 0; k < conditions.size(); ++k) {
    const std::string folder = dir + "/" + conditions[k];
    std::filesystem::create_directories(folder, ec);
    emusim::writeConditionFiles(results[k], folder);
  }
  std::ostringstream setup;
  setup << "Task (" << taskFile << "): " << base.path.description() << "; payload " << base.payloadMass_kg << " kg, uniform box "
        << base.payloadSize_m[0] << " x " << base.payloadSize_m[1] << " x " << base.payloadSize_m[2]
        << " m [E], welded to both hand centres of mass; feet in the foot restraint; zero gravity. States recorded every "
        << interval << " s; the pull starts " << (hold > 0 ? "after holding the payload still for " + std::to_string(hold) + " s" : std::string("from the thesis's initial posture at rest"))
        << "; Runge-Kutta-Merson, accuracy " << base.integratorAccuracy
        << ". Joint torques: inverse dynamics with the hand/pelvis constraint multipliers chosen to minimise the sum of "
           "squared joint torques, no force left on the payload (drive removed); passive impedance is part of the joint "
           "torque, the suit is a load.\n";
  emusim::writeFileAtomically(dir + "/summary.csv", emusim::summaryCsv(summary));
  emusim::writeFileAtomically(dir + "/checks.csv", emusim::checksCsv(outcomes));
  emusim::writeFileAtomically(dir + "/report.md",
                              emusim::studyReportMarkdown(outcomes, emusim::modelFile("tasks/spartan_thesis_work.csv"),
                                                          emusim::modelFile("tasks/spartan_thesis_torque_differential.csv"),
                                                          setup.str()));
  double figures_s = 0;
  if (figures) {
    const std::string script = scriptPath();
    if (script.empty()) throw emusim::Error("plot_spartan_payload.py not found (use --no-figures to skip the figures)");
    const auto t0 = std::chrono::steady_clock::now();
    runPlotScript(script, dir);
    figures_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::printf("\n%-10s %-9s %-9s %10s %10s %10s %12s %12s %10s\n", "lower", "suit", "joint", "work_J", "pos_J", "neg_J",
              "max_tau_Nm", "min_tau_Nm", "final_deg");
  for (const emusim::JointSummary& j : summary)
    std::printf("%-10s %-9s %-9s %10.4f %10.4f %10.4f %12.4f %12.4f %10.2f\n", j.lowerBody.c_str(), j.suit.c_str(),
                j.joint.c_str(), j.work.work_J, j.work.positiveWork_J, j.work.negativeWork_J, j.maxTorque_Nm, j.minTorque_Nm,
                j.finalAngle_deg);
  std::printf("\nchecks: ");
  for (const emusim::ConditionOutcome& o : outcomes) {
    std::printf("%s %s: payload %.4f m, hand error %.2e mm", o.lowerBody.c_str(), o.suit.c_str(), o.payloadDisplacement_m,
                o.maxHandError_mm);
    if (replay) std::printf(", replay %.2e deg", o.replayMaxAngleError_deg);
    std::printf("; ");
  }
  std::printf("\ntime (summed over conditions): simulations %.2f s, inverse dynamics %.2f s, replays %.2f s\n",
              simulation_s, id_s, replay_s);
  std::printf("wall: the %zu conditions on %d thread(s) %.2f s, figures %.2f s, total %.2f s\n", conditions.size(),
              std::min<int>(jobs, static_cast<int>(conditions.size())), phase_s, figures_s, total_s);
  std::cout << "wrote " << dir << "/summary.csv, checks.csv, report.md" << (figures ? ", figures/" : "") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
