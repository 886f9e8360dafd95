#pragma once
// The monotone legs of a dynamometer recording between its reversals, and which of them carry
// first-order information (the major branches and the first-order reversal curves of
// TransitionFamily's convention: up from the minimum angle to a reversal, then down).
#include "emusim/suitmodel/DynamometerRecording.h"

#include <cstddef>
#include <vector>

namespace emusim {

enum class LegKind {
  Increasing,      // rising from negative saturation (the recording's lowest angle): major increasing branch
  MajorDecreasing, // falling from positive saturation (the highest angle): major decreasing branch
  ReversalCurve,   // falling from an interior maximum reached from negative saturation: a FORC
  HigherOrder,     // anything else (not used for identification)
};

struct RecordingLeg {
  std::size_t begin = 0, end = 0;  // sample indices of its turning points (inclusive)
  bool rising = true;
  LegKind kind = LegKind::HigherOrder;
  double from_rad = 0, to_rad = 0;  // angles at begin and end
};

class RecordingLegs {
public:
  // Finds the turning points with the hysteresis rule of IdentificationOptions
  // (threshold_rad) and classifies the legs (saturation band band_rad). Throws emusim::Error
  // naming the file if the angle never reverses.
  static RecordingLegs find(const DynamometerRecording& rec, double threshold_rad, double band_rad);

  const std::vector<RecordingLeg>& legs() const { return legs_; }
  std::size_t reversalCount() const { return legs_.size() - 1; }  // interior turning points
  double minAngle_rad() const { return min_rad_; }  // lowest turning angle (incl. the ends)
  double maxAngle_rad() const { return max_rad_; }
  std::size_t count(LegKind kind) const;

private:
  std::vector<RecordingLeg> legs_;
  double min_rad_ = 0, max_rad_ = 0;
};

}  // namespace emusim
