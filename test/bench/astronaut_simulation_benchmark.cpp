// Google Benchmark: a 10 s forward simulation of the astronaut (passive joints, zero gravity,
// thesis initial posture, arms set swinging), suited against unsuited, same integrator
// (Runge-Kutta-Merson) and accuracy. Run: build/bin/astronaut_simulation_benchmark
// The argument is the accuracy in units of 1e-6 (1000 = 1e-3 ... 1 = 1e-6): a step count that
// does not change with it shows the steps are limited by stability (stiffness), not accuracy.
#include "emusim/humanmodel/Posture.h"
#include "emusim/suitmodel/ModelFiles.h"
#include "emusim/tasks/Astronaut.h"

#include <benchmark/benchmark.h>

namespace {

using namespace emusim;

// suited: suit mass and suit joint torques; massOnly: the suit's mass bodies without its torques
// (isolates what the SuitJointForce elements and their events cost).
void simulate(benchmark::State& state, bool suited, bool massOnly = false) {
  AstronautOptions options;
  options.suited = suited;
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
  int steps = 0, realizations = 0, reversals = 0;
  for (auto _ : state) {
    SimTK::RungeKuttaMersonIntegrator integ(m.getSystem());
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
BENCHMARK(BM_Astronaut10s_Unsuited)->Arg(1000)->Arg(100)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Astronaut10s_Suited)->Arg(1000)->Arg(100)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Astronaut10s_SuitMassOnly)->Arg(1000)->Arg(100)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
