// emusim.run_task and emusim.shipped_tasks: a task file's run under chosen conditions (the jobs of
// emusim_task, TaskJobs.h), with keyword overrides of its parameters; each condition's result as
// a dict of NumPy arrays (python/emusim/results.py wraps it).
#include "Arrays.h"
#include "Bindings.h"
#include "Interruptible.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/ShippedFiles.h"
#include "emusim/tasks/EnergyBalance.h"
#include "emusim/tasks/TaskDefinition.h"
#include "emusim/tasks/TaskFile.h"
#include "emusim/tasks/TaskJobs.h"
#include "emusim/tasks/TaskTypeRegistry.h"
#include "emusim/tasks/TaskWork.h"

#include <pybind11/stl.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace emusim::python {

namespace {

// A scratch folder for a task file with overrides, removed when done.
class ScratchFolder {
public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "emusim-python-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error("run_task: cannot create a scratch folder under " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

// A keyword value as task-file text: a number at full precision, a string as it is, a list or
// tuple of strings space-separated (conditions, locks, holds).
std::string settingText(const std::string& name, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) throw py::type_error("run_task: " + name + " must be a number or text, got a bool");
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return formatFullPrecision(value.cast<double>());
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text;
    for (const py::handle& item : value) text += (text.empty() ? "" : " ") + py::str(item).cast<std::string>();
    return text;
  }
  throw py::type_error("run_task: " + name + " must be a number, text or a list of names, got " +
                       py::str(py::type::handle_of(value)).cast<std::string>());
}

// The unit a parameter of the file's type (or a common row) is written in.
const ParameterSpec& specOf(const std::string& path, const std::string& type, const std::string& name) {
  static const std::vector<ParameterSpec>& common = TaskTypeRegistry::commonParameters();
  const std::vector<ParameterSpec>& own = TaskTypeRegistry::global().find(type).parameters;
  for (const auto* specs : {&own, &common})
    for (const ParameterSpec& p : *specs)
      if (p.name == name) return p;
  std::string known;
  for (const auto* specs : {&own, &common})
    for (const ParameterSpec& p : *specs) known += (known.empty() ? "" : ", ") + p.name;
  throw Error("run_task keyword " + name + ": task type '" + type + "' (" + path + ") has no parameter '" + name +
              "'; its parameters: " + known);
}

// The task definition, with the overrides written into a copy of the file (TaskFile::rewritten:
// the rows replaced, path rows made absolute) under the same file name, so the task keeps its name.
TaskDefinition loadWithOverrides(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides,
                                 const ScratchFolder& scratch) {
  if (overrides.empty()) return loadTaskFile(path);
  const TaskFile file = checkedTaskFile(path);
  const std::string type = file.text("task_type");
  std::vector<TaskFile::Setting> settings;
  std::string described;
  for (const auto& [name, value] : overrides) {
    settings.push_back({name, value, specOf(path, type, name).unit, "run_task keyword"});
    described += (described.empty() ? "" : ", ") + name + "=" + value;
  }
  const fs::path copy = scratch.path() / fs::path(path).filename();
  std::ofstream(copy) << file.rewritten(settings, "emusim.run_task: " + path + " with " + described);
  try {
    TaskDefinition def = loadTaskFile(copy.string());
    def.file = path;
    return def;
  } catch (const Error& e) {  // name the user's file and keywords, not the scratch copy
    std::string message = e.what();
    for (std::size_t at; (at = message.find(copy.string())) != std::string::npos;)
      message.replace(at, copy.string().size(), path + " (with " + described + ")");
    throw Error(message);
  }
}

py::dict resultDict(const TaskRun& run) {
  const TaskResult& r = run.result;
  py::dict d;
  d["task"] = r.task;
  d["condition"] = r.condition;
  d["coordinates"] = r.coordinates;
  d["time_s"] = arrayOf(r.time_s);
  d["q_rad"] = arrayOf(r.q_rad);
  d["u_rad_per_s"] = arrayOf(r.u_radPerS);
  d["udot_rad_per_s2"] = arrayOf(r.udot_radPerS2);
  d["joint_torque_Nm"] = arrayOf(r.jointTorque_Nm);
  d["passive_torque_Nm"] = arrayOf(r.passiveTorque_Nm);
  d["suit_torque_Nm"] = arrayOf(r.suitTorque_Nm);
  std::vector<std::vector<double>> active(r.time_s.size(), std::vector<double>(r.coordinates.size()));
  std::vector<std::vector<double>> cumulative = active;
  py::dict work;
  for (std::size_t c = 0; c < r.coordinates.size(); ++c) {
    const std::vector<double> a = activeTorque_Nm(r, c);
    const CoordinateWorkSplit w = coordinateWorkSplit(r, c);
    for (std::size_t f = 0; f < r.time_s.size(); ++f) {
      active[f][c] = a[f];
      cumulative[f][c] = w.net.cumulativeWork_J[f];
    }
    py::dict wc;  // summary.csv's columns, from the same function
    wc["work_J"] = w.net.work_J;
    wc["active_work_J"] = w.active.work_J;
    wc["passive_work_J"] = w.passive.work_J;
    wc["suit_work_J"] = w.suit_J;
    wc["positive_work_J"] = w.net.positiveWork_J;
    wc["negative_work_J"] = w.net.negativeWork_J;
    wc["signed_work_J"] = w.net.signedWork_J;
    work[py::str(r.coordinates[c])] = wc;
  }
  d["active_torque_Nm"] = arrayOf(active);
  d["cumulative_work_J"] = arrayOf(cumulative);
  d["work"] = work;
  d["total_work_J"] = totalJointWork_J(r);
  py::dict checks;
  bool valid = true;
  for (const ValidityCheck& v : r.validity) {
    py::dict c;
    c["value"] = v.value;
    c["tolerance"] = v.tolerance;
    c["passed"] = v.pass();
    checks[py::str(v.name)] = c;
    valid = valid && v.pass();
  }
  d["checks"] = checks;
  d["valid"] = valid;
  const EnergyBalance e = calcEnergyBalance(r);
  py::dict energy;
  energy["joint_energy_net_J"] = e.jointEnergyNet_J;
  energy["kinetic_energy_change_J"] = e.kineticEnergyChange_J;
  energy["suit_work_J"] = e.suitWork_J;
  energy["environment_work_J"] = e.environmentWork_J;
  energy["energy_residual_J"] = e.residual_J;
  d["energy"] = energy;
  py::dict drive;
  drive["name"] = r.driveName;
  drive["unit"] = r.driveUnit;
  drive["final"] = r.driveProgress.empty() ? 0.0 : r.driveProgress.back();
  drive["target"] = r.driveTarget;
  d["drive"] = drive;
  d["drive_progress"] = arrayOf(r.driveProgress);
  d["replay_max_angle_error_deg"] = run.replayMaxAngleError_deg;
  d["replay_max_drive_error"] = run.replayMaxDriveError;
  d["suit_joints"] = r.suitJoints;
  d["suit_joint_coordinates"] = r.suitJointCoordinates;
  const std::size_t frames = r.time_s.size(), joints = r.suitJoints.size();
  const auto suitTable = [&](const std::vector<std::vector<double>>& t) {
    if (!t.empty()) return arrayOf(t);
    return DoubleArray({static_cast<py::ssize_t>(frames), static_cast<py::ssize_t>(joints)});  // (N, 0) unsuited
  };
  d["suit_angle_rad"] = suitTable(r.suitAngle_rad);
  d["suit_angle_rate_rad_per_s"] = suitTable(r.suitAngleRate_radPerS);
  d["suit_hysteresis_torque_Nm"] = suitTable(r.suitHysteresisTorque_Nm);
  d["suit_damping_torque_Nm"] = suitTable(r.suitDampingTorque_Nm);
  d["suit_joint_work_J"] = suitTable(r.suitJointWork_J);
  d["point_names"] = r.pointNames;
  d["points_m"] = pointsArrayOf(r.points_m, r.pointNames.size());
  return d;
}

py::dict runTask(const std::string& task, const std::optional<std::vector<std::string>>& conditions, double interval_s,
                 std::optional<int> jobs, bool thesisStart, bool replay, const std::string& splitMinimises,
                 const std::optional<std::string>& strength, const py::kwargs& overrides) {
  std::vector<std::pair<std::string, std::string>> settings;
  for (const auto& [key, value] : overrides) settings.emplace_back(key.cast<std::string>(), settingText(key.cast<std::string>(), value));
  TaskRunChoices choices;
  choices.recordInterval_s = interval_s;
  choices.thesisStart = thesisStart;
  if (splitMinimises == "net") choices.splitMinimises = TaskOptions::SplitMinimises::NetTorque;
  else if (splitMinimises != "active") throw py::value_error("split_minimises must be 'active' or 'net', got '" + splitMinimises + "'");
  choices.strength = strength.value_or("");
  const int threads = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (threads < 1) throw py::value_error("jobs must be >= 1");
  const std::vector<TaskRun> runs = runInterruptibly<std::vector<TaskRun>>([&](const StopRequest& stop) {
    const ScratchFolder scratch;
    const std::string path = shippedFileOrPath("task", task, "tasks", "task");
    const TaskDefinition def = loadWithOverrides(path, settings, scratch);
    const std::vector<std::string> names = conditions.value_or(def.conditions);
    if (names.empty()) throw Error("run_task: conditions is empty; give at least one");
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (names[i] == names[j]) throw Error("run_task: condition '" + names[i] + "' is given twice");
    const std::vector<TaskJob> taskRuns = taskJobs(def, names, choices);  // an unknown condition: as emusim_task says it
    try {
      return runTasks(taskRuns, threads, replay, {}, nullptr, &stop);
    } catch (const Stopped&) {
      throw;
    } catch (const Error& e) {
      throw Error(def.file + ": " + e.what());  // as emusim_task: name the task file
    }
  });
  py::dict out;
  for (const TaskRun& run : runs) out[py::str(run.result.condition)] = resultDict(run);
  return out;
}

}  // namespace

void bindTasks(py::module_& m) {
  m.def("shipped_tasks", [] { return shippedNames("tasks"); }, "The names of the shipped task files (models/tasks).");
  m.def("_run_task", &runTask, py::arg("task"), py::arg("conditions") = py::none(), py::arg("interval_s") = 0.01,
        py::arg("jobs") = py::none(), py::arg("thesis_start") = false, py::arg("replay") = false,
        py::arg("split_minimises") = "active", py::arg("strength") = py::none());
}

}  // namespace emusim::python
