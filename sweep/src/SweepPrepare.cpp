#include "SweepText.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepParameter.h"
#include "emusim/sweep/SweepRunFolder.h"
#include "emusim/tasks/TaskDefinition.h"

#include <unistd.h>

#include <filesystem>

namespace emusim {
namespace {

namespace fs = std::filesystem;

// The base task file with the run's task-file values set (rows replaced, or added after the
// others), a relative waypoint file made absolute (the run's file lives elsewhere).
std::string runTaskText(const CsvTable& base, const std::string& basePath, const SweepManifest& m, const SweepRun& run) {
  std::string s = "# " + run.id + " of an emusim_sweep: " + basePath + " with the run's values\nparameter,value,unit,source\n";
  std::vector<bool> used(m.parameters.size(), false);
  for (std::size_t r = 0; r < base.rowCount(); ++r) {
    std::vector<std::string> row{base.text(r, 0), base.text(r, 1), base.text(r, 2), base.text(r, 3)};
    for (std::size_t p = 0; p < m.parameters.size(); ++p)
      if (m.parameters[p] == row[0]) {
        row[1] = shortNumberText(run.values[p]);
        row[3] = "sweep value";
        used[p] = true;
      }
    if (row[0] == "path_waypoints" && !fs::path(row[1]).is_absolute())
      row[1] = (fs::absolute(basePath).parent_path() / row[1]).lexically_normal().string();
    s += csvRow(row);
  }
  for (std::size_t p = 0; p < m.parameters.size(); ++p) {
    const SweepParameter& sp = sweepParameter(m.parameters[p]);
    if (!used[p] && sp.target == SweepParameter::Target::TaskFile)
      s += csvRow({sp.name, shortNumberText(run.values[p]), sp.unit, "sweep value"});
  }
  return s;
}

SweepManifest manifestOf(const SweepDefinition& d) {
  SweepManifest m;
  const SweepPlan plan = expandSweep(d);
  m.parameters = plan.parameters;
  m.oneAtATime = plan.oneAtATime;
  m.conditions = d.conditions;
  m.recordInterval_s = d.recordInterval_s;
  m.equilibriumStart = d.equilibriumStart;
  m.conditionFiles = d.conditionFiles;
  // Through the manifest's own text, so the runs use exactly what any engine reads back.
  for (SweepRun r : plan.runs) {
    for (double& v : r.values) v = parseExactNumber(shortNumberText(v), "sweep value");
    m.runs.push_back(r);
  }
  return m;
}

void checkSame(const fs::path& dir, const std::string& file, const std::string& text, const std::string& what) {
  std::string stored;
  try {
    stored = readWholeFile((dir / file).string());
  } catch (const Error&) {
  }
  if (stored != text)
    throw Error(dir.string() + " was prepared from a different " + what + " (" + (dir / file).string() +
                "); rerun with the sweep file it was made from, or choose another --output");
}

void writeAll(const fs::path& tmp, const SweepDefinition& d, const SweepManifest& m, const std::string& sweepText,
              const std::string& baseText) {
  const CsvTable base = CsvTable::readFile(d.taskFile);
  fs::create_directories(tmp / "tasks");
  fs::create_directories(tmp / "runs");
  for (const SweepRun& r : m.runs) {
    const std::string path = (tmp / "tasks" / (r.id + ".csv")).string();
    writeFileAtomically(path, runTaskText(base, d.taskFile, m, r));
    try {
      loadTaskFile(path);
    } catch (const Error& e) {
      throw Error(d.file + ": run " + r.id + ": " + e.what());
    }
  }
  writeFileAtomically((tmp / "sweep_file.csv").string(), sweepText);
  writeFileAtomically((tmp / "base_task.csv").string(), baseText);
  writeFileAtomically((tmp / "setup.csv").string(), m.setupCsv(d.taskFile));
  writeFileAtomically((tmp / "manifest.csv").string(), m.manifestCsv());  // last: marks DIR as prepared
}

}  // namespace

PreparedSweep prepareSweep(const std::string& sweepFile, const std::string& dirName) {
  const SweepDefinition d = readSweepFile(sweepFile);
  PreparedSweep out;
  out.manifest = manifestOf(d);
  const std::string sweepText = readWholeFile(sweepFile), baseText = readWholeFile(d.taskFile);
  fs::path dir = fs::path(dirName).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  std::error_code ec;
  if (fs::exists(dir / "manifest.csv", ec)) {
    checkSame(dir, "sweep_file.csv", sweepText, "sweep file");
    checkSame(dir, "base_task.csv", baseText, "base task file");
    checkSame(dir, "manifest.csv", out.manifest.manifestCsv(), "expansion");
    out.existed = true;
    return out;
  }
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw Error(dir.string() + " exists and is not a prepared sweep folder; it is left as it is: choose another --output");
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  const fs::path tmp = dir.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(tmp, ec);
  try {
    writeAll(tmp, d, out.manifest, sweepText, baseText);
    fs::remove(dir, ec);  // an empty folder
    fs::rename(tmp, dir);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return out;
}

bool runComplete(const std::string& dir, const std::string& id) {
  std::string marker;
  try {
    marker = readWholeFile(dir + "/runs/" + id + "/DONE");
  } catch (const Error&) {
    return false;
  }
  return marker.rfind("ok\n", 0) == 0 && runSummaryCurrent(dir + "/runs/" + id);
}

}  // namespace emusim
