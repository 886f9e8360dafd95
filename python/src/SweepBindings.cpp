// emusim.run_sweep's engine: a sweep file prepared, run and collected in one process, as
// `emusim_sweep --sweep FILE --output DIR` does with its local engine (and with the same studies
// plugged in: the Spartan study's tables). python/emusim/sweeps.py reads DIR/sweep.csv back.
#include "Bindings.h"
#include "Interruptible.h"

#include "emusim/foundation/ShippedFiles.h"
#include "emusim/spartan/SpartanSweepAnalysis.h"
#include "emusim/sweep/SweepCollect.h"
#include "emusim/sweep/SweepManifest.h"
#include "emusim/sweep/SweepRunner.h"

#include <pybind11/stl.h>

#include <thread>

namespace py = pybind11;

namespace emusim::python {

namespace {

struct SweepOutcome {
  SweepRunStats runs;
  SweepCollectStats collected;
  bool resumed = false;
};

py::dict runSweep(const std::string& sweep, const std::string& output, std::optional<int> jobs) {
  const int threads = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (threads < 1) throw py::value_error("jobs must be >= 1");
  const SweepOutcome outcome = runInterruptibly<SweepOutcome>([&](const StopRequest& stop) {
    const SweepRunAnalyses analyses{spartanSweepAnalysis()};
    PreparedSweep p = prepareSweep(shippedFileOrPath("sweep", sweep, "sweeps", "sweep"), output);  // holds DIR's lock
    SweepOutcome o;
    o.resumed = p.existed;
    o.runs = runSweepRuns(output, 0, p.manifest.runs.size() - 1, threads, {}, analyses, nullptr, &stop);
    o.collected = collectSweep(output, analyses);
    return o;
  });
  py::dict d;
  d["resumed"] = outcome.resumed;
  d["runs"] = outcome.collected.runs;
  d["ok"] = outcome.collected.ok;
  d["failed"] = outcome.collected.failed;
  d["missing"] = outcome.collected.missing;
  d["damaged"] = outcome.collected.damaged;
  d["ran"] = outcome.runs.ran;
  d["skipped"] = outcome.runs.skipped;
  d["reused_conditions"] = outcome.runs.reused;
  d["wall_s"] = outcome.runs.wall_s;
  return d;
}

}  // namespace

void bindSweeps(py::module_& m) {
  m.def("_run_sweep", &runSweep, py::arg("sweep"), py::arg("output"), py::arg("jobs") = py::none());
}

}  // namespace emusim::python
