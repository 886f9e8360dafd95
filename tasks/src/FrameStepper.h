#pragma once
// Integrates a system from a start State to the last of a list of frame times and hands over
// the integrator's State at each frame time (interpolated inside the integrator's own steps, so
// the frames do not limit the step size). The loop is TimeStepper's (Simbody 3.7) with the frame
// times as report times, `chunks` scheduled stops evenly spread up to the end (progress and the
// step sequence: one stop per chunk), and the triggered events (suit reversals) handled as
// TimeStepper handles them. Nothing is attached to the system, so any number of runs can step
// the same system at once.
#include <Simbody.h>

#include <functional>
#include <vector>

namespace emusim {

// onFrame(k, state) for every frame time k (frame 0 is the start, after the integrator's
// initialization); onChunk(c) after each chunk. Exceptions from the integrator propagate.
// maxSteps > 0: a step budget, checked every 500 internal steps at the latest; once the
// integrator has taken more steps, throws emusim::Error naming the time reached (a motion faster
// than the integrator can follow stops in seconds).
void integrateFrames(const SimTK::System& system, SimTK::Integrator& integrator, const SimTK::State& start,
                     const std::vector<double>& frameTimes_s, int chunks,
                     const std::function<void(std::size_t, const SimTK::State&)>& onFrame,
                     const std::function<void(int)>& onChunk = {}, long maxSteps = 0);

}  // namespace emusim
