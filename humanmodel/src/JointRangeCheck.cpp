#include "emusim/humanmodel/JointRangeCheck.h"

#include "emusim/foundation/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace emusim {

namespace {
bool inside(double v, double lo, double hi) { return v >= lo && v <= hi; }
}  // namespace

std::string RangeViolation::message() const {
  std::ostringstream m;
  m.precision(4);
  m << "coordinate '" << coordinate << "' at frame " << frame << " (t = " << time_s << " s) is " << value_rad * kDegPerRad
    << " deg, outside its range [" << lower_rad * kDegPerRad << ", " << upper_rad * kDegPerRad << "] deg";
  if (allowance_rad >= JointRangeCheck::kStopAllowance_rad)
    m << " + " << allowance_rad * kDegPerRad << " deg stop allowance";
  // The likely causes (issue 18). One angle alone cannot tell them apart when both fit (a
  // shoulder at 779.9 deg is two turns off, and 13.6 deg as degrees): then both are named.
  if (!std::isfinite(value_rad)) return m.str() + " (not a number)";
  const double turns = std::round((0.5 * (lower_rad + upper_rad) - value_rad) / (2 * kPi));
  const bool degrees = std::abs(value_rad) > 2 * kPi && inside(value_rad * kRadPerDeg, lower_rad, upper_rad);
  const bool wrapped = turns != 0 && inside(value_rad + turns * 2 * kPi, lower_rad - allowance_rad, upper_rad + allowance_rad);
  if (degrees || wrapped) m << " (likely cause: ";
  if (degrees) m << "degrees read as radians; check the file's inDegrees header";
  if (degrees && wrapped) m << "; or ";
  if (wrapped) m << "the angle is wrapped by " << -turns << " whole turn(s)";
  if (degrees || wrapped) m << ")";
  return m.str();
}

JointRangeCheck::JointRangeCheck(const HumanModel& model) {
  for (const HumanModel::Coordinate& c : model.getCoordinates())
    if (c.hasLimits && c.hasScalarQ) ranges_.push_back({c.name, c.q, c.lower, c.upper});
}

double JointRangeCheck::excess(double value, const Range& r, double allowance_rad) {
  if (std::isnan(value)) return std::numeric_limits<double>::infinity();
  if (value < r.lower_rad - allowance_rad) return r.lower_rad - allowance_rad - value;
  if (value > r.upper_rad + allowance_rad) return value - r.upper_rad - allowance_rad;
  return 0;
}

std::optional<RangeViolation> JointRangeCheck::check(const SimTK::State& state, double allowance_rad) const {
  std::optional<RangeViolation> worst;
  double worstExcess = 0;
  for (const Range& r : ranges_) {
    const double v = state.getQ()[r.q], e = excess(v, r, allowance_rad);
    if (e > worstExcess) {
      worstExcess = e;
      worst = RangeViolation{r.name, 0, state.getTime(), v, r.lower_rad, r.upper_rad, allowance_rad};
    }
  }
  return worst;
}

std::optional<RangeViolation> JointRangeCheck::check(const std::vector<std::string>& names,
                                                     const std::vector<double>& time_s,
                                                     const std::vector<std::vector<double>>& q_rad,
                                                     double allowance_rad) const {
  std::vector<std::pair<std::size_t, const Range*>> columns;
  for (const Range& r : ranges_)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == r.name) columns.push_back({i, &r});
  for (std::size_t k = 0; k < q_rad.size(); ++k) {
    std::optional<RangeViolation> worst;
    double worstExcess = 0;
    for (const auto& [i, r] : columns) {
      const double v = q_rad[k].at(i), e = excess(v, *r, allowance_rad);
      if (e > worstExcess) {
        worstExcess = e;
        worst = RangeViolation{r->name, k, k < time_s.size() ? time_s[k] : 0.0, v, r->lower_rad, r->upper_rad, allowance_rad};
      }
    }
    if (worst) return worst;
  }
  return std::nullopt;
}

double JointRangeCheck::maxExcess_rad(const std::vector<std::string>& names,
                                      const std::vector<std::vector<double>>& q_rad) const {
  double worst = 0;
  for (const Range& r : ranges_)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == r.name)
        for (const std::vector<double>& frame : q_rad) {
          if (std::isnan(frame.at(i))) return std::numeric_limits<double>::quiet_NaN();
          worst = std::max(worst, excess(frame[i], r, 0.0));
        }
  return worst;
}

}  // namespace emusim
