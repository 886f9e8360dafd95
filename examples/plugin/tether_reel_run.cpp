// tether_reel_run: the tether reel task run directly through emusim's C++ API, no plugin
// loading: the program registers the type itself, reads the same task file, runs its conditions
// with emusim::runTasks (the options emusim_task uses by default) and writes
//   DIR/summary.csv  condition,coordinate,work_J,max_torque_Nm,min_torque_Nm,peak_torque_Nm
//                    (net joint torque; work_J = integral |tau qdot| dt, as emusim_task's work_J)
//   DIR/reel.csv     per condition: the tether paid out, the reel's tension at the start and end
//                    of the pull, the work the reel's spring takes, F0 d + k d^2/2, beside the
//                    environment's work and the energy balance the run computed, and the verdict.
// usage: tether_reel_run --task FILE --output DIR [--conditions C1,C2,...] [--jobs N]
#include "TetherReelTask.h"
#include "TetherReelTaskType.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/tasks/EnergyBalance.h"
#include "emusim/tasks/TaskBatch.h"
#include "emusim/tasks/TaskDefinition.h"
#include "emusim/tasks/TaskTypeRegistry.h"
#include "emusim/tasks/TaskWork.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

std::vector<std::string> commaList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string cell(double v) { return "," + emusim::formatFullPrecision(v); }

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw emusim::Error("cannot write " + file.string());
}

int run(int argc, char** argv) {
  std::string taskFile, output;
  std::vector<std::string> conditions;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    if (i + 1 >= argc) throw emusim::UsageError{"usage: tether_reel_run --task FILE --output DIR [--conditions C1,C2,...] [--jobs N]"};
    const std::string v = argv[++i];
    if (f == "--task") taskFile = v;
    else if (f == "--output") output = v;
    else if (f == "--conditions") conditions = commaList(v);
    else if (f == "--jobs") threads = std::max(1, std::atoi(v.c_str()));
    else throw emusim::UsageError{"unknown option '" + f + "'"};
  }
  if (taskFile.empty() || output.empty()) throw emusim::UsageError{"--task FILE and --output DIR are required"};

  // The type joins the registry task files are read against, as the plugin's would.
  tether_reel::registerTetherReelTaskType(emusim::TaskTypeRegistry::global());
  const emusim::TaskDefinition def = emusim::loadTaskFile(taskFile);
  if (conditions.empty()) conditions = def.conditions;
  std::vector<emusim::TaskJob> jobs;
  for (const std::string& c : conditions) {
    emusim::TaskOptions o;  // emusim_task's defaults: 10 ms frames, equilibrium start, equal split weights
    o.condition = emusim::TaskCondition::fromName(c);
    o.astronautDir = def.astronautDir;
    jobs.push_back({def.task, o});
  }
  const std::vector<emusim::TaskRun> runs = emusim::runTasks(jobs, threads);  // an invalid run throws

  // The reel's tension and work from the task's own parameters (the file as the type read it).
  const tether_reel::TetherReelTask reel(tether_reel::parametersOf(emusim::checkedTaskFile(taskFile)), def.task->name());
  std::string summary = "condition,coordinate,work_J,max_torque_Nm,min_torque_Nm,peak_torque_Nm\n";
  std::string reelCsv = "condition,paid_out_m,tension_start_N,tension_end_N,reel_work_J,environment_work_J,joint_energy_net_J,"
                        "energy_residual_J,verdict\n";
  for (const emusim::TaskRun& run : runs) {
    const emusim::TaskResult& r = run.result;
    for (std::size_t i = 0; i < r.coordinates.size(); ++i) {
      double lo = r.jointTorque_Nm.front()[i], hi = lo;
      for (const auto& frame : r.jointTorque_Nm) {
        lo = std::min(lo, frame[i]);
        hi = std::max(hi, frame[i]);
      }
      summary += r.condition + "," + r.coordinates[i] + cell(emusim::coordinateWork(r, i).work_J) + cell(hi) + cell(lo) +
                 cell(std::max(std::abs(hi), std::abs(lo))) + "\n";
    }
    const emusim::EnergyBalance e = emusim::calcEnergyBalance(r);
    const double paidOut = r.driveProgress.back();
    bool valid = true;
    for (const emusim::ValidityCheck& c : r.validity) valid = valid && c.pass();
    reelCsv += r.condition + cell(paidOut) + cell(reel.tension_N(0)) + cell(reel.tension_N(paidOut)) + cell(reel.reelWork_J()) +
               cell(e.environmentWork_J) + cell(e.jointEnergyNet_J) + cell(e.residual_J) + (valid ? ",valid\n" : ",invalid\n");
  }
  std::filesystem::create_directories(output);
  write(std::filesystem::path(output) / "summary.csv", summary);
  write(std::filesystem::path(output) / "reel.csv", reelCsv);
  std::cout << "wrote " << output << "/summary.csv and reel.csv\n" << reelCsv;
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
