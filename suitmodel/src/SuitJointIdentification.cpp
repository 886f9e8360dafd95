#include "emusim/suitmodel/SuitJointIdentification.h"

#include "AngleGrid.h"
#include "BranchFit.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace emusim {
namespace {

using detail::BranchSamples;
using detail::NodeFit;

std::string deg(double angle_rad) { return detail::degreesText(angle_rad); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

struct Branches {
  std::vector<double> node_rad, inc_Nm, dec_Nm;
  std::vector<NodeFit> incFit, decFit;
  double noise_Nm = 0;
};

// Interior nodes need both branches; an end node needs one (the branches meet there).
void requireNodeData(const DynamometerRecording& rec, const std::vector<NodeFit>& fit, const std::vector<double>& node_rad,
                     const char* branch, const IdentificationOptions& o) {
  for (std::size_t j = 0; j < fit.size(); ++j) {
    const bool end = j == 0 || j + 1 == fit.size();
    if (end || fit[j].samples >= static_cast<std::size_t>(o.minSamplesPerNode)) continue;
    throw Error(rec.source + ": too few points: the " + branch + " branch has " + std::to_string(fit[j].samples) +
                " samples within " + num(o.fitWindow_spacings * o.gridSpacing_deg) + " deg of " + deg(node_rad[j]) +
                " deg, at least " + std::to_string(o.minSamplesPerNode) + " are needed (the data do not cover it)");
  }
}

double endValue(const NodeFit& a, const NodeFit& b, const std::string& where) {
  if (a.samples > 0 && b.samples > 0) return 0.5 * (a.value_Nm + b.value_Nm);
  if (a.samples > 0) return a.value_Nm;
  if (b.samples > 0) return b.value_Nm;
  throw Error(where + ": no samples of either branch near the loop end");
}

Branches fitBranches(const DynamometerRecording& rec, const BranchSamples& inc, const BranchSamples& dec,
                     const std::vector<double>& node_rad, const IdentificationOptions& o) {
  Branches b;
  b.node_rad = node_rad;
  const double window = o.fitWindow_spacings * o.gridSpacing_deg * kRadPerDeg;
  b.incFit = detail::localLinearFit(inc, node_rad, window);
  b.decFit = detail::localLinearFit(dec, node_rad, window);
  requireNodeData(rec, b.incFit, node_rad, "increasing", o);
  requireNodeData(rec, b.decFit, node_rad, "decreasing", o);
  const std::size_t n = node_rad.size();
  for (std::size_t j = 0; j < n; ++j) {
    b.inc_Nm.push_back(b.incFit[j].value_Nm);
    b.dec_Nm.push_back(b.decFit[j].value_Nm);
  }
  b.inc_Nm.front() = b.dec_Nm.front() = endValue(b.incFit.front(), b.decFit.front(), rec.source + ": " + deg(node_rad.front()) + " deg");
  b.inc_Nm.back() = b.dec_Nm.back() = endValue(b.incFit.back(), b.decFit.back(), rec.source + ": " + deg(node_rad.back()) + " deg");
  const double ri = detail::residualRms_Nm(inc, node_rad, b.inc_Nm), rd = detail::residualRms_Nm(dec, node_rad, b.dec_Nm);
  const double ni = static_cast<double>(inc.angle_rad.size()), nd = static_cast<double>(dec.angle_rad.size());
  b.noise_Nm = std::sqrt((ri * ri * ni + rd * rd * nd) / (ni + nd));
  return b;
}

// Trapezoid weight of node j (half the two neighbouring intervals).
double trapezoidWeight(const std::vector<double>& x, std::size_t j) {
  const double left = j > 0 ? x[j] - x[j - 1] : 0.0, right = j + 1 < x.size() ? x[j + 1] - x[j] : 0.0;
  return 0.5 * (left + right);
}

// Enclosed area and its standard error. A node's standard error is the branch noise over the
// square root of half its window's samples (the triangular weights halve the effective count).
void checkOrientation(const DynamometerRecording& rec, const Branches& b, const IdentificationOptions& o,
                      double& area_J, double& se_J) {
  area_J = 0;
  double var = 0;
  for (std::size_t j = 0; j < b.node_rad.size(); ++j) {
    const double w = trapezoidWeight(b.node_rad, j);
    area_J += w * (b.inc_Nm[j] - b.dec_Nm[j]);
    for (const NodeFit* f : {&b.incFit[j], &b.decFit[j]})
      if (f->samples > 0) var += w * w * b.noise_Nm * b.noise_Nm / std::max(1.0, 0.5 * static_cast<double>(f->samples));
  }
  se_J = std::sqrt(var);
  // Refused only if clearly negative: an area within the noise is "not hysteretic" below.
  if (area_J < -o.minLoopAreaStandardErrors * se_J)
    throw Error(rec.source + ": the torque-angle loop is traversed counter-clockwise (enclosed area " + num(area_J) +
                " J, standard error " + num(se_J) + " J: the torque while the angle rises lies below the torque while it falls); a passive suit "
                "joint's loop is clockwise, increasing branch above the decreasing one (check the torque sign)");
  if (!(area_J > 0) || area_J < o.minLoopAreaStandardErrors * se_J)
    throw Error(rec.source + ": the torque is not hysteretic: the enclosed area " + num(area_J) + " J is within " +
                num(o.minLoopAreaStandardErrors) + " standard errors (" + num(se_J) + " J) of zero");
}

// A branch made non-decreasing between its fixed end values (the loop's saturation torques):
// isotonic projection of the interior nodes, then clamped between the ends (which keeps it
// monotone), so a loop whose measured branches do not quite meet still gives monotone legs.
std::vector<double> monotoneBranch(const std::vector<double>& value, const std::vector<NodeFit>& fit, double first,
                                   double last) {
  const std::size_t n = value.size();
  std::vector<double> interior(value.begin() + 1, value.end() - 1), weight;
  for (std::size_t j = 1; j + 1 < n; ++j) weight.push_back(std::max(1e-9, fit[j].weight));
  interior = detail::isotonicNonDecreasing(interior, weight);
  std::vector<double> out{first};
  for (double v : interior) out.push_back(std::clamp(v, first, last));
  out.push_back(last);
  return out;
}

// A provisional loop: each branch monotone, the increasing one kept above.
MajorLoop monotoneLoop(const DynamometerRecording& rec, const Branches& b, std::vector<double>& inc,
                       std::vector<double>& dec) {
  const double first = b.inc_Nm.front(), last = b.inc_Nm.back();  // both branches' mean at the ends
  if (!(last > first))
    throw Error(rec.source + ": the torque at the highest angle (" + num(last) + " N m) is not above the torque at the "
                "lowest angle (" + num(first) + " N m): a suit joint's torque rises with the angle (check the torque sign)");
  inc = monotoneBranch(b.inc_Nm, b.incFit, first, last);
  dec = monotoneBranch(b.dec_Nm, b.decFit, first, last);
  for (std::size_t j = 0; j < inc.size(); ++j)
    if (inc[j] < dec[j]) inc[j] = dec[j] = 0.5 * (inc[j] + dec[j]);
  std::vector<double> angle_deg;
  for (double a : b.node_rad) angle_deg.push_back(a * kDegPerRad);
  return MajorLoop::fromTable(rec.source, angle_deg, inc, dec);
}

// One reversal-curve sample, precomputed for the exponent search: torque = dec + width * s^p.
struct CurveSample {
  double logS, dec_Nm, width_Nm, torque_Nm;
};

std::vector<CurveSample> curveSamples(const DynamometerRecording& rec, const RecordingLegs& legs, const MajorLoop& loop) {
  std::vector<CurveSample> out;
  const double m = loop.minAngle_rad();
  for (const RecordingLeg& leg : legs.legs()) {
    if (leg.kind != LegKind::ReversalCurve) continue;
    const double a = leg.from_rad;
    const double width = loop.increasingTorque_Nm(a) - loop.decreasingTorque_Nm(a);
    for (std::size_t i = leg.begin; i <= leg.end; ++i) {
      const double b = std::clamp(rec.angle_rad[i], m, a);
      const double s = (b - m) / (a - m);
      out.push_back({s > 0 ? std::log(s) : -1e300, loop.decreasingTorque_Nm(b), width, rec.torque_Nm[i]});
    }
  }
  return out;
}

double squaredResidual(const std::vector<CurveSample>& samples, double p) {
  double sum = 0;
  for (const CurveSample& c : samples) {
    const double r = c.torque_Nm - (c.dec_Nm + c.width_Nm * std::exp(p * c.logS));
    sum += r * r;
  }
  return sum;
}

// Least-squares exponent in [1, 12]: a scan in steps of 0.1, then golden-section refinement
// (the residual is smooth and, near the minimum, unimodal in p).
double fitExponent(const std::vector<CurveSample>& samples) {
  double best = 1, bestValue = squaredResidual(samples, 1);
  for (double p = 1.1; p <= 12.0 + 1e-9; p += 0.1) {
    const double v = squaredResidual(samples, p);
    if (v < bestValue) best = p, bestValue = v;
  }
  double lo = std::max(1.0, best - 0.1), hi = std::min(12.0, best + 0.1);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 60; ++k) {  // 0.2 * 0.618^60: p to 6e-14
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (squaredResidual(samples, x1) < squaredResidual(samples, x2)) hi = x2;
    else lo = x1;
  }
  return 0.5 * (lo + hi);
}

// Width made to satisfy the power-law family's validity condition for exponent q: w / (a - m)^q
// non-increasing (isotonic projection of the ratio, weighted so that it is least squares in the
// width), around the midline of the two branches.
MajorLoop regularisedLoop(const std::string& name, const std::vector<double>& node_rad, const std::vector<double>& inc,
                          const std::vector<double>& dec, double q) {
  const std::size_t n = node_rad.size();
  const double m = node_rad.front();
  std::vector<double> negRatio, weight;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const double scale = std::pow(node_rad[j] - m, q);
    negRatio.push_back(-(inc[j] - dec[j]) / scale);
    weight.push_back(scale * scale);
  }
  const std::vector<double> ratio = detail::isotonicNonDecreasing(negRatio, weight);
  std::vector<double> angle_deg{m * kDegPerRad}, up{inc.front()}, down{dec.front()};
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const double width = std::max(0.0, -ratio[j - 1]) * std::pow(node_rad[j] - m, q);
    const double mid = 0.5 * (inc[j] + dec[j]);
    angle_deg.push_back(node_rad[j] * kDegPerRad);
    up.push_back(mid + 0.5 * width);
    down.push_back(mid - 0.5 * width);
  }
  angle_deg.push_back(node_rad.back() * kDegPerRad);
  up.push_back(inc.back());
  down.push_back(dec.back());
  return MajorLoop::fromTable(name, angle_deg, up, down);
}

std::vector<MeasuredReversalCurve> averagedCurves(const DynamometerRecording& rec, const RecordingLegs& legs,
                                                  const std::vector<double>& node_rad, double window_rad) {
  std::vector<MeasuredReversalCurve> out;
  for (const RecordingLeg& leg : legs.legs()) {
    if (leg.kind != LegKind::ReversalCurve) continue;
    BranchSamples s;
    for (std::size_t i = leg.begin; i <= leg.end; ++i) s.add(rec.angle_rad[i], rec.torque_Nm[i]);
    MeasuredReversalCurve c;
    c.reversal_rad = leg.from_rad;
    c.lowest_rad = leg.to_rad;
    std::vector<double> at;
    for (double x : node_rad)
      if (x >= leg.to_rad && x < leg.from_rad) at.push_back(x);
    at.push_back(leg.from_rad);
    const std::vector<NodeFit> fit = detail::localLinearFit(s, at, window_rad);
    for (std::size_t k = 0; k < at.size(); ++k)
      if (fit[k].samples > 0) c.angle_rad.push_back(at[k]), c.torque_Nm.push_back(fit[k].value_Nm);
    out.push_back(std::move(c));
  }
  return out;
}

// Area fractions on a 400 x 400 sub-grid of the triangle (cell centres).
TriangleCoverage triangleCoverage(const RecordingLegs& legs, double m, double M, double spacing_rad) {
  struct Descent { double top, bottom; };
  std::vector<Descent> descents;
  TriangleCoverage c;
  c.lowestReversal_rad = M;
  c.highestReversal_rad = m;
  for (const RecordingLeg& leg : legs.legs())
    if (leg.kind == LegKind::ReversalCurve || leg.kind == LegKind::MajorDecreasing) {
      descents.push_back({leg.from_rad, leg.to_rad});
      c.lowestReversal_rad = std::min(c.lowestReversal_rad, leg.from_rad);
      c.highestReversal_rad = std::max(c.highestReversal_rad, leg.from_rad);
    }
  const int k = 400;
  const double h = (M - m) / k;
  double measured = 0, between = 0, outside = 0;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < i; ++j) {  // beta cell below the alpha cell: inside the triangle
      const double alpha = m + (i + 0.5) * h, beta = m + (j + 0.5) * h;
      bool seen = false;
      for (const Descent& d : descents)
        seen = seen || (std::abs(alpha - d.top) <= 0.5 * spacing_rad && beta >= d.bottom && beta <= d.top);
      if (seen) measured += 1;
      else if (alpha >= c.lowestReversal_rad) between += 1;
      else outside += 1;
    }
  const double total = measured + between + outside;
  c.measuredFraction = measured / total;
  c.interpolatedFraction = between / total;
  c.extrapolatedFraction = outside / total;
  return c;
}

// For white noise of sigma on smooth motion, a second difference has sigma * sqrt(6) and its
// median absolute value is 0.6745 of that.
double secondDifferenceNoise(const std::vector<double>& a) {
  std::vector<double> d2;
  for (std::size_t i = 1; i + 1 < a.size(); ++i) d2.push_back(std::abs(a[i + 1] - 2.0 * a[i] + a[i - 1]));
  if (d2.empty()) return 0.0;
  std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2), d2.end());
  return d2[d2.size() / 2] / 0.6745 / std::sqrt(6.0);
}

}  // namespace

SuitJointIdentification SuitJointIdentification::fromRecording(const DynamometerRecording& rec,
                                                               const IdentificationOptions& o) {
  o.validate();
  SuitJointIdentification id;
  id.legs_ = RecordingLegs::find(rec, o.reversalThreshold_deg * kRadPerDeg, o.saturationBand_deg * kRadPerDeg);
  const double m = id.legs_.minAngle_rad(), M = id.legs_.maxAngle_rad(), h = o.gridSpacing_deg * kRadPerDeg;
  id.initial_ = id.legs_.legs().front().rising ? InitialBranch::Ascending : InitialBranch::Descending;
  BranchSamples inc, dec;
  for (const RecordingLeg& leg : id.legs_.legs())
    for (std::size_t i = leg.begin; i <= leg.end; ++i) {
      if (leg.kind == LegKind::Increasing) inc.add(rec.angle_rad[i], rec.torque_Nm[i]);
      if (leg.kind == LegKind::MajorDecreasing) dec.add(rec.angle_rad[i], rec.torque_Nm[i]);
    }
  if (id.legs_.count(LegKind::Increasing) == 0)
    throw Error(rec.source + ": too few curves: no ascent starts at the lowest angle " + deg(m) + " deg (within " +
                num(o.saturationBand_deg) + " deg): the major increasing branch is missing");
  if (id.legs_.count(LegKind::MajorDecreasing) == 0)
    throw Error(rec.source + ": too few curves: no descent starts at the highest angle " + deg(M) + " deg (within " +
                num(o.saturationBand_deg) + " deg): the major decreasing branch, the reversal curve at the maximum "
                "that every family needs, is missing");
  const std::vector<double> node_rad = detail::uniformGridNodes(m, M, h, rec.source + ": grid spacing");
  if (node_rad.size() < 3 || M - m < 2 * h)
    throw Error(rec.source + ": the angle range " + deg(m) + " .. " + deg(M) + " deg is shorter than two grid spacings (" +
                num(2 * o.gridSpacing_deg) + " deg)" +
                (M - m < 2 * kPi * kRadPerDeg ? "; a loop recorded in radians in the angle_deg column would look like this" : ""));
  const Branches b = fitBranches(rec, inc, dec, node_rad, o);
  id.noise_Nm_ = b.noise_Nm;
  checkOrientation(rec, b, o, id.area_J_, id.areaSe_J_);
  std::vector<double> incMono, decMono;
  const MajorLoop provisional = monotoneLoop(rec, b, incMono, decMono);
  const std::vector<CurveSample> samples = curveSamples(rec, id.legs_, provisional);
  FamilyOptions family;
  family.curveSpacing_deg = o.gridSpacing_deg;
  if (!samples.empty()) family.powerLawExponent = fitExponent(samples);
  id.exponent_ = family.powerLawExponent;
  id.loop_ = regularisedLoop(rec.source, node_rad, incMono, decMono, std::min(id.exponent_, 2.0));
  if (!samples.empty())
    id.forcRms_Nm_ = std::sqrt(squaredResidual(curveSamples(rec, id.legs_, id.loop_), id.exponent_) /
                               static_cast<double>(samples.size()));
  try {
    id.family_ = TransitionFamily::generate(id.loop_, family);
    SurfaceOptions surface;
    surface.nodeSpacing_deg = o.gridSpacing_deg;
    id.surface_ = std::make_shared<const EverettSurface>(EverettSurface::fromFamily(id.family_, surface));
  } catch (const Error& e) {
    throw Error(rec.source + ": the data do not give a valid Everett surface: " + e.what());
  }
  id.measured_ = averagedCurves(rec, id.legs_, node_rad, o.fitWindow_spacings * h);
  id.coverage_ = triangleCoverage(id.legs_, m, M, h);
  id.angleNoise_rad_ = secondDifferenceNoise(rec.angle_rad);
  return id;
}

}  // namespace emusim
