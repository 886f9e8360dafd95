// Inverse dynamics per frame on the astronaut (Google Benchmark). One State reused; the
// solver does not allocate per frame, which the "allocs_per_frame" counter shows (global
// operator new is counted in this program).
//   build/bin/humanmodel_inverse_dynamics_benchmark --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include "emusim/humanmodel/InverseDynamicsSolver.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

// Replacing the global allocation functions with malloc/free is legal C++, but GCC 12 flags
// the pairing (-Wmismatched-new-delete) once both are inlined; it is a false positive here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocations{0};
}

// Every plain form is replaced, so that each allocation and its release go through the same
// pair (malloc/free). Replacing only operator new/delete left new[]/delete[] and the nothrow
// forms to the runtime, and AddressSanitizer reported "alloc-dealloc-mismatch".
namespace {
void* countedAllocation(std::size_t n) {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = countedAllocation(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = countedAllocation(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return countedAllocation(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return countedAllocation(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

struct Frames {
  std::vector<SimTK::Vector> q, u, a;
};

Frames makeFrames(int n, int count) {
  Frames f;
  SimTK::Random::Uniform rng(-1.0, 1.0);
  rng.setSeed(42);
  for (int k = 0; k < count; ++k) {
    SimTK::Vector q(n), u(n), a(n);
    for (int i = 0; i < n; ++i) {
      q[i] = 0.8 * rng.getValue();
      u[i] = 2.0 * rng.getValue();
      a[i] = 10.0 * rng.getValue();
    }
    f.q.push_back(q);
    f.u.push_back(u);
    f.a.push_back(a);
  }
  return f;
}

std::unique_ptr<emusim::HumanModel> astronaut(bool suited, bool full) {
  emusim::AstronautOptions o;
  o.modelsDir = EMUSIM_MODELS_DIR_FOR_TESTS;
  o.suited = suited;
  o.loopClosures = full;
  o.passiveJoints = full;
  if (full) o.gravity_G = SimTK::Vec3(0, -9.81, 0);
  return emusim::HumanModel::makeAstronaut(o);
}

// range(0): suited; range(1): full (pelvis weld, passive torques, gravity) vs the tool's
// default (URDF tree, zero gravity, no passive).
void BM_InverseDynamicsPerFrame(benchmark::State& st) {
  const bool suited = st.range(0) != 0, full = st.range(1) != 0;
  auto model = astronaut(suited, full);
  emusim::InverseDynamicsSolver solver(*model, {true, full});
  const Frames f = makeFrames(model->getNumCoordinates(), 64);
  std::size_t i = 0;
  solver.solve(0, f.q[0], f.u[0], f.a[0]);
  const long before = g_allocations.load();
  for (auto _ : st) {
    const SimTK::Vector& tau = solver.solve(1e-3 * static_cast<double>(i), f.q[i], f.u[i], f.a[i]);
    benchmark::DoNotOptimize(tau[0]);
    i = (i + 1) % f.q.size();
  }
  st.counters["allocs_per_frame"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(st.iterations());
  st.counters["bodies"] = model->getMatter().getNumBodies();
}
BENCHMARK(BM_InverseDynamicsPerFrame)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"suited", "full"})
    ->Unit(benchmark::kMicrosecond);

// The parts: realizing position and velocity kinematics, and the bare inverse-dynamics call.
void BM_RealizeVelocityOnly(benchmark::State& st) {
  auto model = astronaut(st.range(0) != 0, false);
  SimTK::State s = model->getDefaultState();
  const Frames f = makeFrames(model->getNumCoordinates(), 64);
  std::size_t i = 0;
  for (auto _ : st) {
    s.updQ() = f.q[i];
    s.updU() = f.u[i];
    model->getSystem().realize(s, SimTK::Stage::Velocity);
    i = (i + 1) % f.q.size();
  }
}
BENCHMARK(BM_RealizeVelocityOnly)->Arg(0)->Arg(1)->ArgName("suited")->Unit(benchmark::kMicrosecond);

void BM_BareResidualCall(benchmark::State& st) {
  auto model = astronaut(st.range(0) != 0, false);
  SimTK::State s = model->getDefaultState();
  const Frames f = makeFrames(model->getNumCoordinates(), 1);
  s.updQ() = f.q[0];
  s.updU() = f.u[0];
  model->getSystem().realize(s, SimTK::Stage::Velocity);
  SimTK::Vector tau(s.getNU());
  const SimTK::Vector noMob;
  const SimTK::Vector_<SimTK::SpatialVec> noBody;
  for (auto _ : st) {
    model->getMatter().calcResidualForceIgnoringConstraints(s, noMob, noBody, f.a[0], tau);
    benchmark::DoNotOptimize(tau[0]);
  }
}
BENCHMARK(BM_BareResidualCall)->Arg(0)->Arg(1)->ArgName("suited")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
