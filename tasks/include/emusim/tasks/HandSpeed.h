#pragma once
// The fastest a task may ask the hands to move (m/s), checked on every prescribed path before a
// scene is built. An estimate [E]: unsuited, a hand reaches a few m/s in fast reaching and more
// only in throwing; EVA work is far slower (the Spartan pull peaks at 0.05 m/s). A drive faster
// than this asks for more than a body, or the integrator following it, can do; it is refused
// up front rather than left to exhaust the step budget.
namespace emusim {

constexpr double kMaxHandSpeed_mPerS = 5.0;

}  // namespace emusim
