#include "emusim/suitmodel/TransitionFamily.h"

#include "emusim/foundation/Error.h"
#include "AngleGrid.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Units.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace emusim {
namespace {



ReversalCurve majorDecreasingBranch(const MajorLoop& loop, double spacing_rad) {
  ReversalCurve c;
  c.reversal_rad = loop.maxAngle_rad();
  c.angle_rad = detail::uniformGridNodes(loop.minAngle_rad(), loop.maxAngle_rad(), spacing_rad, "reversal-curve point spacing");
  for (double a : c.angle_rad) c.torque_Nm.push_back(loop.decreasingTorque_Nm(a));
  return c;
}

std::vector<ReversalCurve> powerLawCurves(const MajorLoop& loop, const FamilyOptions& o) {
  if (!(o.powerLawExponent >= 1.0) || !std::isfinite(o.powerLawExponent))
    throw Error("family options: powerLawExponent must be >= 1, got " +
                std::to_string(o.powerLawExponent));
  if (!(o.curveSpacing_deg > 0.0) || !std::isfinite(o.curveSpacing_deg))
    throw Error("family options: curveSpacing_deg must be > 0");
  const double lo = loop.minAngle_rad();
  const std::vector<double> nodes =
      detail::uniformGridNodes(lo, loop.maxAngle_rad(), o.curveSpacing_deg * kRadPerDeg, "family options: curveSpacing_deg");
  std::vector<ReversalCurve> curves;
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const double reversal = nodes[k];
    const double width = loop.increasingTorque_Nm(reversal) - loop.decreasingTorque_Nm(reversal);
    if (width < -1e-12)
      throw Error(loop.name() + ": the interpolated increasing branch falls below the decreasing "
                  "branch at " + detail::degreesText(reversal) + " deg (width " + std::to_string(width) + " N m)");
    ReversalCurve c;
    c.reversal_rad = reversal;
    for (std::size_t j = 0; j <= k; ++j) {
      const double s = (nodes[j] - lo) / (reversal - lo);
      c.angle_rad.push_back(nodes[j]);
      c.torque_Nm.push_back(j == k ? loop.increasingTorque_Nm(reversal)
                                   : loop.decreasingTorque_Nm(nodes[j]) +
                                         width * std::pow(s, o.powerLawExponent));
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

// Thesis Appendix A, re-derived: curves rise from negative saturation in 1-degree steps with
// slopes between the branches' slopes and break off, highest first, toward the increasing branch.
std::vector<ReversalCurve> thesisCurves(const MajorLoop& loop, const FamilyOptions& o) {
  if (o.curveCount < 1) throw Error("family options: curveCount must be >= 1");
  if (!(o.bunching > 0.0)) throw Error("family options: bunching must be > 0");
  if (!(o.risetime > 1.0)) throw Error("family options: risetime must be > 1");
  const double lo = loop.minAngle_rad(), hi = loop.maxAngle_rad();
  // 1-degree steps: bounded like every grid before anything is allocated per step.
  const double range_deg = (hi - lo) * kDegPerRad;
  if (!(range_deg + 1 <= static_cast<double>(detail::kMaxGridNodes)) || !(hi - lo >= detail::kMinAngleRange_rad))
    throw Error(loop.name() + ": thesis construction: the loop's range of " + std::to_string(range_deg) +
                " deg needs 1-degree steps from " + detail::degreesText(detail::kMinAngleRange_rad) + " deg to " +
                std::to_string(detail::kMaxGridNodes - 1) + " deg");
  const int steps = std::max(1, static_cast<int>(std::ceil((hi - lo) / kRadPerDeg - 1e-9)));
  const double h = (hi - lo) / steps;
  const int n = o.curveCount;
  const double breakout = static_cast<double>(steps) / (n + 1);  // steps between break-offs
  std::vector<ReversalCurve> growing(n + 1);
  std::vector<double> slope(n + 1, 0.0), value(n + 1, loop.negativeSaturation_Nm());
  for (int c = 1; c <= n; ++c) {
    growing[c].angle_rad.push_back(lo);
    growing[c].torque_Nm.push_back(loop.negativeSaturation_Nm());
  }
  std::vector<ReversalCurve> done;
  int breakCurve = n;
  bool breaking = false;
  for (int i = 1; i <= steps && breakCurve > 0; ++i) {
    const double a0 = lo + (i - 1) * h, a1 = (i == steps) ? hi : lo + i * h;
    const double slopeDec = loop.decreasingTorque_Nm(a1) - loop.decreasingTorque_Nm(a0);
    const double slopeInc = loop.increasingTorque_Nm(a1) - loop.increasingTorque_Nm(a0);
    const double grouping = (slopeInc - slopeDec) / (n + 1) / o.bunching;  // eq. 3.12's g
    if (std::fmod(static_cast<double>(i), breakout) < 1.0) breaking = true;
    if (breaking) {
      const int c = breakCurve;
      slope[c] *= o.risetime;
      const double next = value[c] + slope[c];
      const double upper0 = loop.increasingTorque_Nm(a0), upper1 = loop.increasingTorque_Nm(a1);
      if (next >= upper1) {
        // Meets the increasing branch inside this step: intersect the two chords.
        const double gap0 = upper0 - value[c], gap1 = upper1 - next;
        const double t = gap0 / (gap0 - gap1);
        const double reversal = a0 + t * (a1 - a0);
        growing[c].angle_rad.push_back(reversal);
        growing[c].torque_Nm.push_back(loop.increasingTorque_Nm(reversal));
        growing[c].reversal_rad = reversal;
        done.push_back(std::move(growing[c]));
        breaking = false;
        --breakCurve;
      } else {
        value[c] = next;
        growing[c].angle_rad.push_back(a1);
        growing[c].torque_Nm.push_back(next);
      }
    }
    const int steady = breaking ? breakCurve - 1 : breakCurve;
    for (int c = 1; c <= steady; ++c) {
      slope[c] = slopeDec + grouping * c;
      value[c] += slope[c];
      if (value[c] > loop.increasingTorque_Nm(a1) + 1e-12)
        throw Error(loop.name() + ": thesis construction: curve " + std::to_string(c) + " crosses the increasing branch at " +
                    detail::degreesText(a1) + " deg before its break-off (raise bunching or lower curveCount)");
      growing[c].angle_rad.push_back(a1);
      growing[c].torque_Nm.push_back(value[c]);
    }
  }
  if (breakCurve > 0)
    throw Error(loop.name() + ": thesis construction: curve " + std::to_string(breakCurve) +
                " of " + std::to_string(n) + " does not reach the increasing branch before " +
                detail::degreesText(hi) + " deg (raise risetime or lower curveCount)");
  return done;
}

}  // namespace

TransitionFamily TransitionFamily::generate(const MajorLoop& loop, const FamilyOptions& options) {
  std::vector<ReversalCurve> curves = options.construction == FamilyConstruction::PowerLaw
                                          ? powerLawCurves(loop, options)
                                          : thesisCurves(loop, options);
  if (options.construction == FamilyConstruction::ThesisAppendixA)
    curves.push_back(majorDecreasingBranch(loop, kRadPerDeg));
  else if (curves.empty())
    throw Error(loop.name() + ": the reversal-curve grid has no curve");  // uniformGridNodes gives >= 2 nodes
  else
    curves.back() = majorDecreasingBranch(loop, options.curveSpacing_deg * kRadPerDeg);
  return fromCurves(loop.name(), std::move(curves), 1e-9);
}

TransitionFamily TransitionFamily::fromCurves(const std::string& name,
                                              std::vector<ReversalCurve> curves,
                                              double saturationTolerance_Nm) {
  if (curves.empty()) throw Error(name + ": no reversal curves");
  std::sort(curves.begin(), curves.end(), [](const ReversalCurve& a, const ReversalCurve& b) {
    return a.reversal_rad < b.reversal_rad;
  });
  const double lo = curves.front().angle_rad.empty() ? 0.0 : curves.front().angle_rad.front();
  for (std::size_t k = 0; k < curves.size(); ++k) {
    ReversalCurve& c = curves[k];
    const std::string id = name + ": curve reversing at " + detail::degreesText(c.reversal_rad) + " deg";
    if (c.angle_rad.size() < 2 || c.angle_rad.size() != c.torque_Nm.size())
      throw Error(id + ": needs at least 2 points with one torque per angle");
    for (std::size_t j = 0; j < c.angle_rad.size(); ++j) {
      if (!std::isfinite(c.angle_rad[j]) || !std::isfinite(c.torque_Nm[j]))
        throw Error(id + ": non-finite value at point " + std::to_string(j + 1));
      if (j > 0 && !(c.angle_rad[j] > c.angle_rad[j - 1]))
        throw Error(id + ": angles must increase strictly, found " + detail::degreesText(c.angle_rad[j]) +
                    " deg after " + detail::degreesText(c.angle_rad[j - 1]) + " deg");
    }
    if (std::abs(c.angle_rad.back() - c.reversal_rad) > 1e-9)
      throw Error(id + ": the curve must start at its reversal angle, its largest angle is " +
                  detail::degreesText(c.angle_rad.back()) + " deg");
    if (std::abs(c.angle_rad.front() - lo) > 1e-9)
      throw Error(id + ": the curve must reach down to the family's minimum angle " + detail::degreesText(lo) +
                  " deg, it stops at " + detail::degreesText(c.angle_rad.front()) + " deg");
    c.angle_rad.back() = c.reversal_rad;
    c.angle_rad.front() = lo;
    if (k > 0 && !(c.reversal_rad > curves[k - 1].reversal_rad))
      throw Error(id + ": two curves reverse at the same angle");
    const double sat = curves.front().torque_Nm.front();
    if (std::abs(c.torque_Nm.front() - sat) > saturationTolerance_Nm)
      throw Error(id + ": ends at " + std::to_string(c.torque_Nm.front()) +
                  " N m at the minimum angle, but the first curve ends at " + std::to_string(sat) +
                  " N m (all reversal curves end at negative saturation; tolerance " +
                  std::to_string(saturationTolerance_Nm) + " N m)");
  }
  TransitionFamily family;
  family.name_ = name;
  family.minAngle_rad_ = lo;
  family.maxAngle_rad_ = curves.back().reversal_rad;
  family.negativeSaturation_Nm_ = curves.front().torque_Nm.front();
  for (auto& c : curves) c.torque_Nm.front() = family.negativeSaturation_Nm_;
  family.curves_ = std::move(curves);
  return family;
}

TransitionFamily TransitionFamily::fromCsvFile(const std::string& path, double saturationTolerance_Nm) {
  const CsvTable table = CsvTable::readFile(path);
  const std::size_t cr = table.columnIndex("reversal_angle_deg");
  const std::size_t ca = table.columnIndex("angle_deg");
  const std::size_t ct = table.columnIndex("torque_Nm");
  struct Point { double angle_deg, torque_Nm; std::size_t line; };
  std::map<double, std::vector<Point>> byReversal;
  for (std::size_t r = 0; r < table.rowCount(); ++r)
    byReversal[table.value(r, cr)].push_back({table.value(r, ca), table.value(r, ct), table.lineOfRow(r)});
  std::vector<ReversalCurve> curves;
  for (auto& [reversal_deg, points] : byReversal) {
    std::sort(points.begin(), points.end(),
              [](const Point& a, const Point& b) { return a.angle_deg < b.angle_deg; });
    ReversalCurve c;
    c.reversal_rad = reversal_deg * kRadPerDeg;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (j > 0 && points[j].angle_deg == points[j - 1].angle_deg)
        throw Error(path + ":" + std::to_string(points[j].line) + ": curve reversing at " +
                    std::to_string(reversal_deg) + " deg repeats angle " +
                    std::to_string(points[j].angle_deg) + " deg");
      if (points[j].angle_deg > reversal_deg + 1e-9)
        throw Error(path + ":" + std::to_string(points[j].line) + ": angle " +
                    std::to_string(points[j].angle_deg) + " deg lies above its curve's reversal angle " +
                    std::to_string(reversal_deg) + " deg");
      c.angle_rad.push_back(points[j].angle_deg * kRadPerDeg);
      c.torque_Nm.push_back(points[j].torque_Nm);
    }
    curves.push_back(std::move(c));
  }
  return fromCurves(path, std::move(curves), saturationTolerance_Nm);
}

void TransitionFamily::writeCsvFile(const std::string& path) const {
  std::string text = "# first-order reversal curves of " + name_ + " (emusim)\n";
  text += "reversal_angle_deg,angle_deg,torque_Nm\n";
  for (const auto& c : curves_)
    for (std::size_t j = 0; j < c.angle_rad.size(); ++j)
      text += formatFullPrecision(c.reversal_rad * kDegPerRad) + "," +
              formatFullPrecision(c.angle_rad[j] * kDegPerRad) + "," +
              formatFullPrecision(c.torque_Nm[j]) + "\n";
  writeFileAtomically(path, text);
}

}  // namespace emusim
