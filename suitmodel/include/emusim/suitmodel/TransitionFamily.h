#pragma once
// The family of first-order reversal curves that identifies a suit joint's Preisach
// model (thesis eq. 3.4-3.5): generated from the major loop, or read from a lab's
// measured curves. The curve that reverses at the maximum angle is the major
// decreasing branch; every curve ends at negative saturation at the minimum angle.
#include "emusim/suitmodel/FamilyOptions.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/ReversalCurve.h"

#include <string>
#include <vector>

namespace emusim {

class TransitionFamily {
public:
  // Generates the family from a major loop (see FamilyOptions); throws emusim::Error if the
  // options are out of range or the construction fails to close a curve.
  static TransitionFamily generate(const MajorLoop& loop, const FamilyOptions& options = {});

  // Reads measured curves: CSV `reversal_angle_deg,angle_deg,torque_Nm`, one row per point,
  // rows of one curve share reversal_angle_deg. Each curve must contain its reversal angle and
  // reach down to the family's minimum angle; a curve reversing at the maximum angle is
  // required; all curves must end at the same negative-saturation torque (within
  // `saturationTolerance_Nm`). Errors name the file, line and curve.
  static TransitionFamily fromCsvFile(const std::string& path, double saturationTolerance_Nm = 1e-6);

  // Validates and adopts in-memory curves (same rules; `name` is used in errors).
  static TransitionFamily fromCurves(const std::string& name, std::vector<ReversalCurve> curves,
                                     double saturationTolerance_Nm = 1e-6);

  const std::string& name() const { return name_; }
  const std::vector<ReversalCurve>& curves() const { return curves_; }  // by reversal angle
  double minAngle_rad() const { return minAngle_rad_; }
  double maxAngle_rad() const { return maxAngle_rad_; }
  double negativeSaturation_Nm() const { return negativeSaturation_Nm_; }

  // Writes the curves as CSV `reversal_angle_deg,angle_deg,torque_Nm` (readable by fromCsvFile).
  void writeCsvFile(const std::string& path) const;

private:
  std::string name_;
  std::vector<ReversalCurve> curves_;
  double minAngle_rad_ = 0, maxAngle_rad_ = 0, negativeSaturation_Nm_ = 0;
};

}  // namespace emusim
