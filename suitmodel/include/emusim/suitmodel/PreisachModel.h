#pragma once
// The suit-joint torque model: thesis eq. 3.10 evaluated on an Everett surface identified
// from the joint's own reversal curves, so the loop's clockwise orientation comes from the
// data. Stateless: the memory lives in a separate PreisachHistory.
//
// Torque f(theta, history) is the torque with which the suit resists the joint, positive
// when it pushes toward smaller angles (the generalized force on the joint is -f - c*thetadot).
//
// History policy (documented parameters):
// - Reversal tolerance: a reversal whose leg is shorter than `reversalTolerance_rad`
//   (the new turning point lies within it of the previous one) records nothing and erases
//   that previous turning point instead, so chatter never grows the history. The torque
//   then jumps by at most 2 E(previous + tolerance, previous) (small: about tolerance
//   times the reversal-curve slope).
// - Capacity: at most `capacity` turning points (>= 3). Recording one more first forgets the
//   newest maximum/minimum pair before the current leg (the innermost, hence smallest, pair of
//   extrema): the output can jump by at most the Everett value of that pair.
// - Wiping-out: an input that passes a previous extremum erases every turning point it
//   dominates (any nesting depth). Inputs outside [min, max] saturate.
#include "emusim/suitmodel/EverettSurface.h"
#include "emusim/suitmodel/FamilyOptions.h"
#include "emusim/suitmodel/PreisachHistory.h"
#include "emusim/suitmodel/SurfaceOptions.h"

#include <memory>
#include <string>

namespace emusim {

struct HistoryOptions {
  double reversalTolerance_rad = 1e-6;  // ~5.7e-5 deg: below any measurable joint motion
  std::size_t capacity = 64;            // turning points (>= 3); MSL's Preisach uses 100
};

class PreisachModel {
public:
  PreisachModel(std::shared_ptr<const EverettSurface> surface, const HistoryOptions& options = {});

  // Major loop CSV -> generated family -> surface -> model, with the given options.
  static PreisachModel fromMajorLoopFile(const std::string& path, const FamilyOptions& family = {},
                                         const SurfaceOptions& surface = {},
                                         const HistoryOptions& history = {});
  // Measured reversal curves CSV -> surface -> model.
  static PreisachModel fromReversalCurveFile(const std::string& path, const SurfaceOptions& surface = {},
                                             const HistoryOptions& history = {});

  // A history on the given initial branch, with the input at `angle_rad`.
  PreisachHistory makeHistory(InitialBranch branch, double angle_rad) const;

  // Suit torque at `angle_rad` for a history whose input moved there monotonically from
  // history.input_rad() (in the history's current direction). Cost independent of the
  // history length; passing k dominated extrema costs O(k). Does not change the history.
  // A NaN angle gives NaN.
  double torque_Nm(const PreisachHistory& history, double angle_rad) const;

  // Moves the input to `angle_rad`: a change of direction records history.input_rad() as a
  // turning point (see the tolerance and capacity policies), then dominated extrema are wiped.
  // Returns the torque at the new input. Throws emusim::Error on a non-finite angle.
  double advance(PreisachHistory& history, double angle_rad) const;

  // Records a reversal exactly at `angle_rad` (e.g. located by a Simbody event); the input
  // is set there and the direction flips. Same policies as advance().
  void recordReversal(PreisachHistory& history, double angle_rad) const;

  const EverettSurface& surface() const { return *surface_; }
  std::shared_ptr<const EverettSurface> sharedSurface() const { return surface_; }
  const HistoryOptions& historyOptions() const { return options_; }

private:
  double clamp(double angle_rad) const;
  void wipe(PreisachHistory& h, double angle_rad) const;

  std::shared_ptr<const EverettSurface> surface_;
  HistoryOptions options_;
};

}  // namespace emusim
