#pragma once
// The physical bounds of the tasks' numbers, in one place: the task files' parameter specs
// (TaskDefinition.cpp) and the task constructors (parameters set in code) check the same ranges,
// with a message naming the parameter and its range. What the model can stand for, not what is
// likely: masses from 10 g to 10 t (the heaviest object moved by hand in EVA, Intelsat VI in
// 1992, was about 4 t); sizes and radii from 1 cm to 5 m; durations from 0.1 s to 1 h. Every
// length, mass and duration has both bounds, so that no product of them (an inertia is a mass
// times a size squared) can overflow or underflow into a NaN inside Simbody.
#include <string>

namespace emusim {

struct PhysicalRange {
  double min, max;  // inclusive
  // Throws emusim::Error "<who>: <name> = <value> <unit> is outside its physical bounds
  // [min, max] <unit>" (also for a NaN).
  void require(double value, const std::string& who, const std::string& name, const std::string& unit) const;
};

inline constexpr PhysicalRange kMassRange_kg{0.01, 1e4};
inline constexpr PhysicalRange kSizeRange_m{0.01, 5};
inline constexpr PhysicalRange kInertiaScaleRange{0.01, 100};  // sensitivity factors, not new bodies
inline constexpr PhysicalRange kGraspOffsetRange_m{-1, 1};     // within the arms' reach
inline constexpr PhysicalRange kDurationRange_s{0.1, 3600};
inline constexpr PhysicalRange kTurnRange_deg{-3600, 3600};    // ten revolutions either way

}  // namespace emusim
