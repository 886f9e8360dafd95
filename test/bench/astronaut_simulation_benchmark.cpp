// Google Benchmark: a 10 s forward simulation of the astronaut (passive joints, zero gravity,
// thesis initial posture, arms set swinging), suited against unsuited, same integrator
// (Runge-Kutta-Merson) and accuracy. Run: build/bin/astronaut_simulation_benchmark
// The first argument is the accuracy in units of 1e-6 (1000 = 1e-3 ... 1 = 1e-6): a step count
// that does not change with it shows the steps are limited by stability (stiffness), not
// accuracy. The second is the integrator (see integratorName).
#include "emusim/humanmodel/Posture.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/tasks/Astronaut.h"

#include <SimTKmath.h>
#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace emusim;

// The integrators compared (second benchmark argument); 0 is the project's default.
const char* integratorName(int kind) {
  static const char* names[] = {"RungeKuttaMerson", "RungeKutta3", "RungeKutta2", "RungeKuttaFeldberg", "CPodes(BDF)"};
  return names[kind];
}

std::unique_ptr<SimTK::Integrator> makeIntegrator(int kind, const SimTK::System& system) {
  switch (kind) {
    case 1: return std::make_unique<SimTK::RungeKutta3Integrator>(system);
    case 2: return std::make_unique<SimTK::RungeKutta2Integrator>(system);
    case 3: return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
    case 4: return std::make_unique<SimTK::CPodesIntegrator>(system);
    default: return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  }
}

// suited: suit mass and suit joint torques; massOnly: the suit's mass bodies without its torques
// (isolates what the SuitJointForce elements and their events cost).
void simulate(benchmark::State& state, bool suited, bool massOnly = false) {
  AstronautOptions options;
  options.suited = suited && !massOnly;
  const auto astronaut = Astronaut::build(options);
  // Mass only: the suited HumanModel (EMU bodies) without Astronaut's suit joint forces.
  AstronautOptions massOptions;
  massOptions.suited = true;
  const auto massModel = massOnly ? HumanModel::makeAstronaut(massOptions) : nullptr;
  const HumanModel& m = massOnly ? *massModel : astronaut->model();
  SimTK::State start = m.getDefaultState();
  m.applyPosture(start, Posture::readFile(modelFile("astronaut/initial_posture.xml")));
  for (const char* c : {"r_elbow_flexion", "l_elbow_flexion"}) m.setQ(start, c, 0.7);
  if (!massOnly) astronaut->initializeSuit(start);
  for (const char* c : {"r_elbow_flexion", "l_elbow_flexion", "r_shoulder_flexion", "l_shoulder_flexion"})
    start.updU()[m.getCoordinate(c).u] = 0.5;  // rad/s
  const double accuracy = static_cast<double>(state.range(0)) * 1e-6;
  const int kind = static_cast<int>(state.range(1));
  state.SetLabel(integratorName(kind));
  int steps = 0, realizations = 0, reversals = 0;
  for (auto _ : state) {
    const std::unique_ptr<SimTK::Integrator> integrator = makeIntegrator(kind, m.getSystem());
    SimTK::Integrator& integ = *integrator;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.getSystem(), integ);
    ts.initialize(start);
    ts.stepTo(10.0);
    steps = integ.getNumStepsTaken();
    realizations = integ.getNumRealizations();  // one per evaluation of the equations of motion
    reversals = 0;
    if (!massOnly)
      for (const SuitJointForce* f : astronaut->suitJoints()) reversals += static_cast<int>(f->getHistory(ts.getState()).size()) - 1;
    benchmark::DoNotOptimize(ts.getState().getQ()[0]);
  }
  state.counters["steps"] = steps;
  state.counters["realizations"] = realizations;
  state.counters["suit_turning_points_at_end"] = reversals;
}

void BM_Astronaut10s_Unsuited(benchmark::State& s) { simulate(s, false); }
void BM_Astronaut10s_Suited(benchmark::State& s) { simulate(s, true); }
void BM_Astronaut10s_SuitMassOnly(benchmark::State& s) { simulate(s, true, true); }
// Arguments: {accuracy in units of 1e-6, integrator}. First the accuracy sweep on the default
// integrator, then every integrator at accuracy 1e-5.
void sweeps(benchmark::internal::Benchmark* b) {
  for (int accuracy : {1000, 100, 10, 1}) b->Args({accuracy, 0});
  for (int kind = 1; kind <= 4; ++kind) b->Args({10, kind});
  b->Unit(benchmark::kMillisecond)->Iterations(3);
}
BENCHMARK(BM_Astronaut10s_Unsuited)->Apply(sweeps);
BENCHMARK(BM_Astronaut10s_Suited)->Apply(sweeps);
BENCHMARK(BM_Astronaut10s_SuitMassOnly)->Apply(sweeps);

}  // namespace

BENCHMARK_MAIN();
