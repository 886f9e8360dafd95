#pragma once
// A suit joint's Preisach model identified from a dynamometer recording.
//
// Method (each step a documented parameter of IdentificationOptions):
// 1. Reversals by a hysteresis threshold on the angle; legs classified (RecordingLegs): rising
//    from the lowest angle = major increasing branch, falling from the highest = major
//    decreasing branch, falling from an interior maximum reached from the lowest angle = a
//    first-order reversal curve (TransitionFamily's convention).
// 2. Each major branch averaged onto a uniform grid from the lowest to the highest angle by a
//    weighted local linear fit of all its samples near each node, made non-decreasing
//    (isotonic projection); the branches meet at both ends (their mean there).
// 3. Orientation: the loop must be clockwise (increasing above decreasing, MajorLoop) with an
//    enclosed area significantly above zero, else the data are not a passive suit joint.
// 4. The measured reversal curves fix the family's shape: the power-law family of
//    TransitionFamily::generate whose exponent p minimises the squared torque residual of every
//    reversal-curve sample. Why not the resampled curves themselves: the Everett surface's
//    validity rule is a rule on the mixed second differences of the curves on the 2-degree
//    grid, of order 1e-3 N m per cell for an EMU-sized loop (median 2e-3 for the elbow), far
//    below any dynamometer's noise after averaging (1e-2..1e-1 N m), so noisy curves taken as
//    they are fail it almost everywhere. Even noise-free (a trial on the shipped sample's
//    programme without noise: the averaged measured curves at their reversal angles, this
//    family between them) the grid fit's own bias on the curving branches broke the rule by
//    1.5e-3 N m, and by 5e-5 N m with a quarter of the window at 200 Hz. Without interior
//    reversal curves, p is FamilyOptions' default (2): the model is then exactly the generated
//    family of the extracted major loop.
// 5. Width regularised so that width / (angle - min)^q does not increase, q = min(p, 2): the
//    validity condition of the power-law family for p and for the default exponent, so the
//    major-loop file alone is also a valid model.
// 6. Family (TransitionFamily::generate with the fitted p) -> EverettSurface::fromFamily (validity rule checked).
#include "emusim/suitmodel/DynamometerRecording.h"
#include "emusim/suitmodel/EverettSurface.h"
#include "emusim/suitmodel/IdentificationOptions.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/PreisachHistory.h"
#include "emusim/suitmodel/RecordingLegs.h"
#include "emusim/suitmodel/TransitionFamily.h"

#include <memory>
#include <vector>

namespace emusim {

// A measured first-order reversal curve averaged onto the grid nodes it spans (for the report
// and the figure; noisy, not a model file).
struct MeasuredReversalCurve {
  double reversal_rad = 0, lowest_rad = 0;
  std::vector<double> angle_rad, torque_Nm;
};

// The part of the Preisach triangle min <= beta <= alpha <= max that the data determine.
struct TriangleCoverage {
  double measuredFraction = 0;      // within half a grid spacing (in alpha) of a measured descent
  double interpolatedFraction = 0;  // between the lowest and highest measured reversal angles
  double extrapolatedFraction = 0;  // below the lowest measured reversal angle (near the diagonal)
  double lowestReversal_rad = 0, highestReversal_rad = 0;  // measured descents' reversal angles
};

class SuitJointIdentification {
public:
  // Throws emusim::Error naming the recording and what is missing or wrong.
  static SuitJointIdentification fromRecording(const DynamometerRecording& rec, const IdentificationOptions& options = {});

  const MajorLoop& majorLoop() const { return loop_; }
  const TransitionFamily& family() const { return family_; }
  std::shared_ptr<const EverettSurface> surface() const { return surface_; }
  const RecordingLegs& legs() const { return legs_; }
  const std::vector<MeasuredReversalCurve>& measuredCurves() const { return measured_; }
  const TriangleCoverage& coverage() const { return coverage_; }
  // True if interior reversal curves fixed the exponent; false: the generated family (p = 2).
  bool usesMeasuredCurves() const { return !measured_.empty(); }
  double powerLawExponent() const { return exponent_; }
  double loopArea_J() const { return area_J_; }
  double loopAreaStandardError_J() const { return areaSe_J_; }
  double branchNoise_Nm() const { return noise_Nm_; }  // RMS residual of the branch samples
  // Angle noise estimated from the second differences of the recorded angle (median absolute
  // value / 0.6745 / sqrt(6): robust to the few large ones at the reversals). The range ends
  // are extreme samples, biased outward by a few times this.
  double angleNoise_rad() const { return angleNoise_rad_; }
  // RMS torque residual of the reversal-curve samples about the fitted family (0 if none).
  double reversalCurveFitRms_Nm() const { return forcRms_Nm_; }
  // Where the recording starts: rising first -> Ascending (came up from the minimum).
  InitialBranch initialBranch() const { return initial_; }

private:
  MajorLoop loop_;
  TransitionFamily family_;
  std::shared_ptr<const EverettSurface> surface_;
  RecordingLegs legs_;
  std::vector<MeasuredReversalCurve> measured_;
  TriangleCoverage coverage_;
  double exponent_ = 2, area_J_ = 0, areaSe_J_ = 0, noise_Nm_ = 0, forcRms_Nm_ = 0, angleNoise_rad_ = 0;
  InitialBranch initial_ = InitialBranch::Ascending;
};

}  // namespace emusim
