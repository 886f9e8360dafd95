#include "FrameStepper.h"

#include "emusim/foundation/Error.h"

#include <string>

namespace emusim {
namespace {

// The events of one stop, handled as TimeStepper does; then the integrator restarts from the
// lowest stage the handlers changed.
void handle(const SimTK::System& system, SimTK::Integrator& integrator, SimTK::Event::Cause cause,
            const SimTK::Array_<SimTK::EventId>& ids) {
  SimTK::HandleEventsOptions options(integrator.getConstraintToleranceInUse());
  if (integrator.isInfinityNormInUse()) options.setOption(SimTK::HandleEventsOptions::UseInfinityNorm);
  SimTK::HandleEventsResults results;
  system.handleEvents(integrator.updAdvancedState(), cause, ids, options, results);
  integrator.reinitialize(results.getLowestModifiedStage(),
                          results.getExitStatus() == SimTK::HandleEventsResults::ShouldTerminate);
}

}  // namespace

void integrateFrames(const SimTK::System& system, SimTK::Integrator& integrator, const SimTK::State& start,
                     const std::vector<double>& frameTimes_s, int chunks,
                     const std::function<void(std::size_t, const SimTK::State&)>& onFrame,
                     const std::function<void(int)>& onChunk, long maxSteps) {
  // stepTo returns after at most this many internal steps, so the budget is checked within a
  // frame too, not only between frames.
  constexpr int kStepsPerCheck = 500;
  if (maxSteps > 0) integrator.setInternalStepLimit(kStepsPerCheck);
  integrator.initialize(start);
  if (frameTimes_s.empty()) return;
  onFrame(0, integrator.getState());
  const double t0 = frameTimes_s.front(), tEnd = frameTimes_s.back();
  std::size_t k = 1;
  int c = 1;
  const SimTK::Array_<SimTK::EventId> none;
  while (k < frameTimes_s.size() && !integrator.isSimulationOver()) {
    if (maxSteps > 0 && integrator.getNumStepsTaken() > maxSteps)
      throw Error("the integrator took more than its budget of " + std::to_string(maxSteps) + " steps and reached only t = " +
                  std::to_string(integrator.getTime()) + " s of " + std::to_string(tEnd) +
                  " s: the motion changes faster than it can follow (slow the drive: a longer duration)");
    const double stop = c < chunks ? t0 + (tEnd - t0) * c / chunks : tEnd;
    switch (integrator.stepTo(frameTimes_s[k], stop)) {
      case SimTK::Integrator::ReachedReportTime:
        onFrame(k, integrator.getState());
        ++k;
        break;
      case SimTK::Integrator::ReachedScheduledEvent:
        handle(system, integrator, SimTK::Event::Cause::Scheduled, none);
        if (onChunk) onChunk(c);
        ++c;
        break;
      case SimTK::Integrator::ReachedEventTrigger:
        handle(system, integrator, SimTK::Event::Cause::Triggered, integrator.getTriggeredEvents());
        break;
      case SimTK::Integrator::TimeHasAdvanced:
        handle(system, integrator, SimTK::Event::Cause::TimeAdvanced, none);
        break;
      case SimTK::Integrator::EndOfSimulation:
        handle(system, integrator, SimTK::Event::Cause::Termination, none);
        break;
      default:  // ReachedStepLimit, StartOfContinuousInterval: go on
        break;
    }
  }
}

}  // namespace emusim
