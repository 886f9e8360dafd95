// Google Benchmark: one suit-torque evaluation (PreisachModel::torque_Nm) with histories of
// 1, 4, 16 and 64 turning points, bilinear and smooth Everett cells.
// Run: build/bin/preisach_benchmark   (see docs/performance.md)
#include "emusim/suitmodel/MajorLoopFile.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/foundation/Units.h"

#include <benchmark/benchmark.h>
#include <vector>

namespace {

using namespace emusim;

// A history of exactly `size` turning points: nested extrema closing in on 57.5 deg.
PreisachHistory nestedHistory(const PreisachModel& m, std::size_t size) {
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, 0.0);
  double hi = 114.0, lo = 1.0;
  bool up = true;
  while (h.size() < size) {
    m.advance(h, (up ? hi : lo) * kRadPerDeg);
    if (up) hi -= 0.8; else lo += 0.8;
    up = !up;
  }
  return h;
}

void evaluate(benchmark::State& state, SurfaceInterpolation interpolation) {
  SurfaceOptions surface;
  surface.interpolation = interpolation;
  const PreisachModel m = PreisachModel::fromMajorLoopFile(majorLoopFileForJoint("elbow"), {}, surface);
  const PreisachHistory h = nestedHistory(m, static_cast<std::size_t>(state.range(0)));
  if (h.size() != static_cast<std::size_t>(state.range(0))) state.SkipWithError("history size");
  // Angles inside the current leg (no wiping), so every call does the full evaluation.
  const double a = h.size() > 1 ? h.turningPoints_rad()[h.size() - 1] : 0.2;
  const double b = h.size() > 1 ? h.turningPoints_rad()[h.size() - 2] : 1.8;
  std::vector<double> angles(1024);
  for (std::size_t k = 0; k < angles.size(); ++k) angles[k] = a + (b - a) * (0.05 + 0.9 * k / angles.size());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.torque_Nm(h, angles[k]));
    k = (k + 1) & 1023;
  }
  state.counters["turning_points"] = static_cast<double>(h.size());
}

void BM_TorqueBilinear(benchmark::State& s) { evaluate(s, SurfaceInterpolation::Bilinear); }
void BM_TorqueSmooth(benchmark::State& s) { evaluate(s, SurfaceInterpolation::SmoothMonotone); }
BENCHMARK(BM_TorqueBilinear)->Arg(1)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_TorqueSmooth)->Arg(1)->Arg(4)->Arg(16)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
