#include "emusim/suitmodel/IdentificationReport.h"

#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Units.h"

#include <sstream>
#include <vector>

namespace emusim {
namespace {

struct Row {
  std::string quantity;
  double value;
  std::string unit, meaning;
};

std::string shortNumber(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::vector<Row> rows(const IdentificationReport& r) {
  const SuitJointIdentification& id = *r.identification;
  const TriangleCoverage& c = id.coverage();
  const double n = static_cast<double>(r.replay.modelTorque_Nm.size());
  return {
      {"samples", n, "1", "samples in the recording"},
      {"reversals", static_cast<double>(id.legs().reversalCount()), "1",
       "turning points between the first and last sample"},
      {"increasing_legs_used", static_cast<double>(id.legs().count(LegKind::Increasing)), "1",
       "ascents from the lowest angle (major increasing branch)"},
      {"decreasing_legs_used", static_cast<double>(id.legs().count(LegKind::MajorDecreasing)), "1",
       "descents from the highest angle (major decreasing branch)"},
      {"reversal_curves_used", static_cast<double>(id.legs().count(LegKind::ReversalCurve)), "1",
       "first-order reversal curves (descents from an interior maximum reached from the lowest angle)"},
      {"higher_order_legs_unused", static_cast<double>(id.legs().count(LegKind::HigherOrder)), "1",
       "legs that start from a partial history (not used)"},
      {"min_angle_deg", id.majorLoop().minAngle_rad() * kDegPerRad, "deg",
       "lowest turning angle: negative saturation"},
      {"max_angle_deg", id.majorLoop().maxAngle_rad() * kDegPerRad, "deg",
       "highest turning angle: positive saturation"},
      {"grid_spacing_deg", r.options.gridSpacing_deg, "deg",
       "grid of the major loop; the reversal curves and the Everett nodes"},
      {"reversal_threshold_deg", r.options.reversalThreshold_deg, "deg",
       "hysteresis threshold of the reversal rule"},
      {"power_law_exponent", id.powerLawExponent(), "1",
       id.usesMeasuredCurves() ? "fitted to the measured reversal curves" : "default (no measured reversal curves)"},
      {"measured_reversal_curves", id.usesMeasuredCurves() ? 1.0 : 0.0, "1",
       "1: exponent from measured curves; 0: generated family"},
      {"loop_area_J", id.loopArea_J(), "J", "area enclosed by the extracted major loop (work per major cycle)"},
      {"loop_area_standard_error_J", id.loopAreaStandardError_J(), "J", "estimate from the branch noise"},
      {"branch_noise_Nm", id.branchNoise_Nm(), "N m", "RMS residual of the branch samples about the grid fit (noise estimate)"},
      {"angle_noise_deg", id.angleNoise_rad() * kDegPerRad, "deg",
       "estimate from second differences; the range ends are extreme samples: biased outward by a few times this"},
      {"reversal_curve_fit_rms_Nm", id.reversalCurveFitRms_Nm(), "N m", "RMS residual of the reversal-curve samples about the identified family"},
      {"replay_rms_error_Nm", r.replay.rms_Nm, "N m", "RMS of the model replayed on the recorded angles minus the measured torque"},
      {"replay_max_error_Nm", r.replay.max_Nm, "N m", "same; largest absolute error"},
      {"triangle_measured_fraction", c.measuredFraction, "1",
       "Preisach triangle area within half a grid spacing of a measured descent"},
      {"triangle_interpolated_fraction", c.interpolatedFraction, "1",
       "area between measured reversal angles (from the fitted family)"},
      {"triangle_extrapolated_fraction", c.extrapolatedFraction, "1",
       "area below the lowest measured reversal angle (from the fitted family)"},
      {"lowest_reversal_deg", c.lowestReversal_rad * kDegPerRad, "deg",
       "lowest reversal angle of a measured descent"},
      {"highest_reversal_deg", c.highestReversal_rad * kDegPerRad, "deg",
       "highest reversal angle of a measured descent"},
  };
}

}  // namespace

std::string IdentificationReport::modelSummary() const {
  const SuitJointIdentification& id = *identification;
  if (!id.usesMeasuredCurves())
    return "no interior reversal curves in the data: the model is the generated family (TransitionFamily::generate, "
           "power law p = " + shortNumber(id.powerLawExponent()) + ", the default) from the extracted major loop";
  return std::to_string(id.legs().count(LegKind::ReversalCurve)) +
         " measured reversal curves: the model is the power-law family with exponent p = " +
         shortNumber(id.powerLawExponent()) + " fitted to them, on the extracted major loop";
}

// The CSV has one field per column: a meaning never holds a comma (checked by the CLI test).
std::string IdentificationReport::csv() const {
  std::string s = "quantity,value,unit,meaning\n";
  for (const Row& row : rows(*this))
    s += row.quantity + "," + formatFullPrecision(row.value) + "," + row.unit + "," + row.meaning + "\n";
  return s;
}

std::string IdentificationReport::markdown() const {
  const SuitJointIdentification& id = *identification;
  const TriangleCoverage& c = id.coverage();
  std::ostringstream s;
  s << "# Identification of the suit joint '" << joint << "'\n\n"
    << "Data: `" << dataFile << "`. Model files: `" << majorLoopFile << "` (major loop) and `" << reversalCurveFile
    << "` (reversal curves; name it as `reversal_curve_file` in suit.csv).\n\n"
    << "**Model:** " << modelSummary() << ".\n\n"
    << "**Replay** of the model read back from the written files along the recorded angles (PreisachModel::advance, "
    << "starting " << (id.initialBranch() == InitialBranch::Ascending ? "ascending" : "descending")
    << " at the first angle): RMS error " << shortNumber(replay.rms_Nm) << " N m, max error " << shortNumber(replay.max_Nm)
    << " N m. With a correct model the RMS error is about the torque noise (branch-noise estimate "
    << shortNumber(id.branchNoise_Nm()) << " N m).\n\n"
    << "**Coverage** of the Preisach triangle: " << shortNumber(100 * c.measuredFraction)
    << " % of its area lies within half a grid spacing of a measured descent (reversal angles "
    << shortNumber(c.lowestReversal_rad * kDegPerRad) << " .. " << shortNumber(c.highestReversal_rad * kDegPerRad)
    << " deg), " << shortNumber(100 * c.interpolatedFraction) << " % is interpolated between them and "
    << shortNumber(100 * c.extrapolatedFraction)
    << " % extrapolated below the lowest one by the fitted family's shape. These are estimates of how much of the "
       "model the data determine, not error bounds.\n\n"
    << "| quantity | value | unit | meaning |\n|---|---|---|---|\n";
  for (const Row& row : rows(*this))
    s << "| " << row.quantity << " | " << shortNumber(row.value) << " | " << row.unit << " | " << row.meaning << " |\n";
  return s.str();
}

}  // namespace emusim
