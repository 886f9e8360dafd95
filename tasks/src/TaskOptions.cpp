#include "emusim/tasks/TaskOptions.h"

#include "emusim/foundation/Error.h"

#include <cmath>
#include <sstream>

namespace emusim {
namespace {

constexpr long long kMaxFrames = 100000;  // recorded frames per condition (10 s at 0.1 ms)
constexpr double kMaxHold_s = 60.0;       // longest hold before the motion

std::string seconds(double t) {
  std::ostringstream s;
  s.precision(6);
  s << t << " s";
  return s.str();
}

// A frame count for a message: exact while it fits, else in scientific notation (a tiny
// interval must not overflow an integer conversion).
std::string countText(double n) {
  if (n < 1e15) return std::to_string(std::llround(n));
  std::ostringstream s;
  s.precision(3);
  s << n;
  return s.str();
}

}  // namespace

void TaskOptions::validate(double duration_s, const std::string& task) const {
  const std::string who = task.empty() ? "task: " : "task " + task + ": ";
  if (!(duration_s > 0) || !std::isfinite(duration_s)) throw Error(who + "the duration must be > 0 s");
  if (!(recordInterval_s > 0) || recordInterval_s > 0.01 + 1e-15)
    throw Error(who + "the recording interval must be in (0, 0.01] s");
  const double frames = duration_s / recordInterval_s;
  // Each frame keeps about 2 kB (q, u, udot, torques, points) per condition.
  if (frames > kMaxFrames)
    throw Error(who + "the recording interval " + seconds(recordInterval_s) + " gives " + countText(frames) +
                " frames over the task's " + seconds(duration_s) + "; at most " + std::to_string(kMaxFrames) +
                " are allowed");
  if (frames < 1 - 1e-9)
    throw Error(who + "the task's duration " + seconds(duration_s) + " is shorter than the recording interval " +
                seconds(recordInterval_s));
  if (std::abs(frames - std::round(frames)) > 1e-9 * std::max(1.0, frames))
    throw Error(who + "the recording interval " + seconds(recordInterval_s) + " does not divide the task's duration " +
                seconds(duration_s) + " (so the last frame would miss the end of the motion)");
  if (!(integratorAccuracy > 0) || integratorAccuracy > 1e-2)
    throw Error(who + "integrator accuracy must be in (0, 1e-2]");
  if (!(hold_s >= 0) || !(hold_s <= kMaxHold_s))
    throw Error(who + "the hold time must be in [0, " + std::to_string(static_cast<int>(kMaxHold_s)) + "] s");
}

int TaskOptions::frameCount(double duration_s) const {
  return static_cast<int>(std::llround(duration_s / recordInterval_s));
}

}  // namespace emusim
