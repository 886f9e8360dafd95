#include "emusim/suitmodel/RecordingLegs.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"

#include <algorithm>
#include <sstream>

namespace emusim {
namespace {

// Turning-point indices, first and last sample included. The direction is unknown until the
// angle has moved `threshold` away from its extreme so far; the first turning point is then
// moved to that extreme (the wiggle before it is noise on the first leg).
std::vector<std::size_t> turningPoints(const std::vector<double>& a, double threshold) {
  std::vector<std::size_t> tp{0};
  int direction = 0;
  std::size_t hi = 0, lo = 0, ext = 0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (direction == 0) {
      if (a[i] > a[hi]) hi = i;
      if (a[i] < a[lo]) lo = i;
      if (a[i] >= a[lo] + threshold || a[i] <= a[hi] - threshold) {
        direction = a[i] >= a[lo] + threshold ? 1 : -1;
        tp[0] = direction > 0 ? lo : hi;
        ext = i;
      }
    } else if (direction * (a[i] - a[ext]) > 0) {
      ext = i;  // a new extreme of the current leg
    } else if (direction * (a[ext] - a[i]) >= threshold) {
      tp.push_back(ext);  // came back far enough: ext was a reversal
      direction = -direction;
      ext = i;
    }
  }
  if (direction != 0) {
    // The last leg ends at its extreme if the recording stops on a short return (< threshold).
    if (ext != tp.back()) tp.push_back(ext);
  }
  return tp;
}

}  // namespace

std::size_t RecordingLegs::count(LegKind kind) const {
  return static_cast<std::size_t>(std::count_if(legs_.begin(), legs_.end(), [&](const RecordingLeg& l) { return l.kind == kind; }));
}

RecordingLegs RecordingLegs::find(const DynamometerRecording& rec, double threshold_rad, double band_rad) {
  const std::vector<double>& a = rec.angle_rad;
  const std::vector<std::size_t> tp = turningPoints(a, threshold_rad);
  if (tp.size() < 3) {
    std::ostringstream m;
    m << rec.source << ": no reversal: the angle never changes direction by more than the reversal threshold "
      << threshold_rad * kDegPerRad << " deg (a major loop needs an ascent and a descent)";
    throw Error(m.str());
  }
  RecordingLegs out;
  out.min_rad_ = out.max_rad_ = a[tp[0]];
  for (std::size_t k : tp) out.min_rad_ = std::min(out.min_rad_, a[k]), out.max_rad_ = std::max(out.max_rad_, a[k]);
  for (std::size_t k = 0; k + 1 < tp.size(); ++k) {
    RecordingLeg leg;
    leg.begin = tp[k];
    leg.end = tp[k + 1];
    leg.from_rad = a[leg.begin];
    leg.to_rad = a[leg.end];
    leg.rising = leg.to_rad > leg.from_rad;
    const bool fromBottom = leg.from_rad <= out.min_rad_ + band_rad;
    const bool fromTop = leg.from_rad >= out.max_rad_ - band_rad;
    if (leg.rising && fromBottom) leg.kind = LegKind::Increasing;
    else if (!leg.rising && fromTop) leg.kind = LegKind::MajorDecreasing;
    else if (!leg.rising && k > 0 && out.legs_.back().kind == LegKind::Increasing) leg.kind = LegKind::ReversalCurve;
    out.legs_.push_back(leg);
  }
  return out;
}

}  // namespace emusim
