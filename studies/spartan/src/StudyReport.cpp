#include "emusim/spartan/StudyReport.h"

#include "StudyReportSupport.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/Units.h"
#include "emusim/tasks/ResultValidity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace emusim {
namespace detail {

std::string withoutNegativeZero(const std::string& text) {
  // A value that rounds to zero is printed without a sign: "-0.00" and "+0" are "0.00" and "0".
  if (!text.empty() && (text[0] == '-' || text[0] == '+') && std::strtod(text.c_str(), nullptr) == 0.0) return text.substr(1);
  return text;
}

std::string fmt(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return withoutNegativeZero(b);
}

std::string fmtSigned(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%+.*f", digits, v);
  return withoutNegativeZero(b);
}

std::string sci(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2e", v);
  return withoutNegativeZero(b);
}

std::string ratioText(double ratio) { return fmt(ratio, std::abs(ratio) >= 10 ? 1 : 2) + "x"; }

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

const ConditionOutcome* find(const std::vector<ConditionOutcome>& o, const std::string& lower, const std::string& suit) {
  for (const ConditionOutcome& c : o)
    if (c.lowerBody == lower && c.suit == suit) return &c;
  return nullptr;
}

const JointSummary& joint(const ConditionOutcome& c, const std::string& name) {
  for (const JointSummary& j : c.joints)
    if (j.joint == name) return j;
  throw Error("payload study report: no joint '" + name + "'");
}

double work(const ConditionOutcome& c, const std::string& name) { return joint(c, name).work.work_J; }

std::size_t frameNear(const std::vector<double>& times, double t) {
  std::size_t best = 0;
  for (std::size_t f = 0; f < times.size(); ++f)
    if (std::abs(times[f] - t) < std::abs(times[best] - t)) best = f;
  return best;
}

}  // namespace detail

namespace {

using detail::find;
using detail::fmt;
using detail::frameNear;
using detail::joint;
using detail::joined;
using detail::ratioText;
using detail::sci;
using detail::work;

// The rule for a number the thesis states: ours within a factor of 2 of it (same sign).
bool withinFactor2(double ours, double thesis) { return ours * thesis > 0 && std::abs(ours) >= std::abs(thesis) / 2 && std::abs(ours) <= 2 * std::abs(thesis); }

// Appends one finding.
void add(std::vector<Finding>& out, int n, const std::string& thesis, const std::string& rule, const std::string& ours,
         bool ok) {
  out.push_back({n, thesis, rule, ours, ok});
}

// Findings 1-3: the rigid lower body, suited against unsuited.
void addRigidFindings(const ConditionOutcome* ru, const ConditionOutcome* rs, std::vector<Finding>& out) {
  double lowMax = 0;
  for (const ConditionOutcome* c : {ru, rs})
    for (const char* j : {"ankle", "knee", "hip", "wrist"}) lowMax = std::max(lowMax, work(*c, j));
  const double active = std::min({work(*ru, "shoulder"), work(*ru, "elbow"), work(*rs, "shoulder"), work(*rs, "elbow")});
  add(out, 1, "Rigid: ankle, knee, hip and wrist do no net work; shoulder and elbow do appreciable work (4.2.1)",
      "max work of ankle/knee/hip/wrist < 5 % of the smaller shoulder/elbow work (ankle, knee, hip: true by "
      "construction, they are locked; the wrist is the real test)",
      sci(lowMax) + " J vs " + fmt(active, 3) + " J", lowMax < 0.05 * active);
  const double rsh = work(*rs, "shoulder") / std::max(work(*ru, "shoulder"), 1e-12);
  const double rel = work(*rs, "elbow") / std::max(work(*ru, "elbow"), 1e-12);
  const double rtot = thesisTotalWork_J(*rs, "4.1") / std::max(thesisTotalWork_J(*ru, "4.1"), 1e-12);
  add(out, 2, "Rigid: the suit multiplies shoulder work (4.40 / 0.16 = 27.5x), elbow work (3.1x) and total work (5.65x) (Table 4.1, 5.2)",
      "suited/unsuited of each within a factor of 2 of the thesis's ratio",
      "shoulder " + ratioText(rsh) + ", elbow " + ratioText(rel) + ", total " + ratioText(rtot),
      withinFactor2(rsh, 4.40 / 0.16) && withinFactor2(rel, 4.25 / 1.37) && withinFactor2(rtot, 8.65 / 1.53));
  double dq = 0;
  for (std::size_t k = 0; k < ru->joints.size(); ++k)
    for (std::size_t f = 0; f < std::min(ru->joints[k].angle_deg.size(), rs->joints[k].angle_deg.size()); ++f)
      dq = std::max(dq, std::abs(ru->joints[k].angle_deg[f] - rs->joints[k].angle_deg[f]));
  add(out, 3, "Rigid: suited and unsuited postures are identical (Figure 4.3)",
      "max angle difference < 0.01 deg (expected by construction: the locks and axial holds leave the arms no free "
      "degree of freedom; this checks the integration)",
      sci(dq) + " deg", dq < 0.01);
}

// Findings 4-9: the compliant lower body, suited against unsuited.
void addCompliantFindings(const ConditionOutcome* cu, const ConditionOutcome* cs, std::vector<Finding>& out) {
  const double dk = std::abs(joint(*cs, "knee").finalAngle_deg - joint(*cu, "knee").finalAngle_deg);
  const double dh = std::abs(joint(*cs, "hip").finalAngle_deg - joint(*cu, "hip").finalAngle_deg);
  add(out, 4, "Compliant: knee and hip angles differ by less than 2 deg suited vs unsuited (4.2.2)",
      "final |difference| below twice the thesis's bound: < 4 deg", "knee " + fmt(dk, 2) + " deg, hip " + fmt(dh, 2) + " deg",
      dk < 4 && dh < 4);
  const double plantar = joint(*cu, "ankle").finalAngle_deg - joint(*cs, "ankle").finalAngle_deg;
  add(out, 5, "Compliant: the suited ankle ends about 12 deg more plantar-flexed than the unsuited (4.2.2)",
      "suited final ankle angle below unsuited by 12 deg within a factor of 2 (6 to 24 deg; + = dorsiflexion)",
      fmt(plantar, 2) + " deg more plantar-flexed", withinFactor2(plantar, 12.0));
  const ConditionOutcome* c2[2] = {cu, cs};
  const std::size_t at = frameNear(cu->result->time_s, 0.805 * cu->result->time_s.back());  // the Table 4.2 instant
  bool pattern = true;
  std::vector<std::string> ours;
  for (const char* j : {"ankle", "knee", "hip", "shoulder", "elbow"}) {
    double peak[2];
    for (int k = 0; k < 2; ++k) peak[k] = std::abs(joint(*c2[k], j).torque_Nm[at]);
    const bool suitedLarger = peak[1] > peak[0];
    pattern = pattern && suitedLarger == (std::string(j) != "elbow");
    ours.push_back(std::string(j) + (suitedLarger ? " S" : " U"));
  }
  add(out, 6, "Compliant: peak torques larger suited at ankle, knee, hip and shoulder, unsuited at the elbow (Table 4.2, 5.2)",
      "which condition has the larger |torque| per joint at the Table 4.2 instant (S/U)", joined(ours, "; "), pattern);
  const double tu = thesisTotalWork_J(*cu, "4.3"), ts = thesisTotalWork_J(*cs, "4.3");
  add(out, 7, "Compliant: total work lower suited than unsuited (2.01 vs 2.55 J, Table 4.3)",
      "suited total < unsuited total (the six joints of Table 4.3)", fmt(ts, 2) + " vs " + fmt(tu, 2) + " J", ts < tu);
  const double ankleRatio = work(*cs, "ankle") / std::max(work(*cu, "ankle"), 1e-12);
  const double ankleShare = work(*cs, "ankle") / std::max(ts, 1e-12);
  add(out, 8, "Compliant: suited ankle work about 3x unsuited (1.71 / 0.56 = 3.05x) and most of the suited work (85 %) (Table 4.3, 5.3)",
      "suited/unsuited ankle work within a factor of 2 of 3.05 and the ankle's share of suited work within a factor of 2 of 85 %",
      ratioText(ankleRatio) + ", share " + fmt(100 * ankleShare, 0) + " %",
      withinFactor2(ankleRatio, 1.71 / 0.56) && withinFactor2(ankleShare, 0.85));
  const double elbowShare = work(*cu, "elbow") / std::max(tu, 1e-12);
  add(out, 9, "Compliant, unsuited: the elbow does most of the work (60 %) (5.3)",
      "elbow share of unsuited work within a factor of 2 of 60 %", fmt(100 * elbowShare, 0) + " %", withinFactor2(elbowShare, 0.60));
}

// Finding 10: compliant against rigid, all four conditions.
void addLowerBodyFinding(const ConditionOutcome* ru, const ConditionOutcome* rs, const ConditionOutcome* cu,
                         const ConditionOutcome* cs, std::vector<Finding>& out) {
  const double rigidS = thesisTotalWork_J(*rs, "4.1"), compliantS = work(*cs, "shoulder") + work(*cs, "elbow");
  const double rigidU = thesisTotalWork_J(*ru, "4.1"), compliantU = work(*cu, "shoulder") + work(*cu, "elbow");
  add(out, 10,
      "A compliant lower body substantially reduces shoulder and elbow work (5.2). The thesis's own tables support this "
      "only suited (8.65 -> 0.08 J); unsuited they give 1.53 -> 1.65 J, an increase",
      "suited shoulder+elbow work compliant < 50 % of rigid (unsuited shown for information)",
      "suited " + fmt(rigidS, 2) + " -> " + fmt(compliantS, 2) + " J; unsuited " + fmt(rigidU, 2) + " -> " + fmt(compliantU, 2) + " J",
      compliantS < 0.5 * rigidS);
}

}  // namespace

ConditionOutcome makeConditionOutcome(const TaskResult& r, const std::string& lowerBody, const std::string& suit) {
  ConditionOutcome out;
  out.lowerBody = lowerBody;
  out.suit = suit;
  out.result = &r;
  out.joints = summarizeJoints(r, lowerBody, suit);
  out.payloadDisplacement_m = r.driveProgress.empty() ? 0.0 : r.driveProgress.back();
  for (double v : r.graspError_m) out.maxHandError_mm = std::max(out.maxHandError_mm, 1e3 * v);
  for (double v : r.constraintError) out.maxConstraintError = std::max(out.maxConstraintError, v);
  for (double v : r.unactuatedResidual) out.maxPayloadResidual_N = std::max(out.maxPayloadResidual_N, v);
  return out;
}

double thesisTotalWork_J(const ConditionOutcome& c, const std::string& table) {
  if (table == "4.1") return work(c, "shoulder") + work(c, "elbow");
  if (table != "4.3") throw Error("payload study report: no thesis table '" + table + "'");
  double sum = 0;
  for (const char* j : {"ankle", "knee", "hip", "shoulder", "elbow", "wrist"}) sum += work(c, j);
  return sum;
}

std::string premiumText(double suited, double unsuited, double threshold) {
  if (!(std::abs(suited) >= threshold) || !(std::abs(unsuited) >= threshold)) return "--";
  return detail::ratioText(suited / unsuited);
}

StartUpCheck checkStartUp(const ConditionOutcome& c, double window_s, double floor_Nm) {
  const TaskResult& r = *c.result;
  StartUpCheck s;
  for (std::size_t i = 0; i < r.coordinates.size(); ++i) {
    double early = 0, late = 0;
    for (std::size_t f = 0; f < r.time_s.size(); ++f) {
      double& peak = r.time_s[f] < window_s ? early : late;
      peak = std::max(peak, std::abs(r.jointTorque_Nm[f][i]));
    }
    s.maxTorqueEarly_Nm = std::max(s.maxTorqueEarly_Nm, early);
    s.maxTorqueLate_Nm = std::max(s.maxTorqueLate_Nm, late);
    if (late >= floor_Nm && early / late > s.worstRatio) {
      s.worstRatio = early / late;
      s.worstCoordinate = r.coordinates[i];
    }
    if (!r.udot_radPerS2.empty()) s.maxAbsUDotAtStart = std::max(s.maxAbsUDotAtStart, std::abs(r.udot_radPerS2[0][i]));
    const double shift = i < r.startShift_rad.size() ? std::abs(r.startShift_rad[i]) * kDegPerRad : 0.0;
    if (shift > s.maxStartShift_deg) {
      s.maxStartShift_deg = shift;
      s.maxStartShiftCoordinate = r.coordinates[i];
    }
  }
  const std::size_t cut = frameNear(r.time_s, window_s);
  for (const JointSummary& j : c.joints) {
    s.workEarly_J += j.work.cumulativeWork_J[cut];
    s.workTotal_J += j.work.work_J;
  }
  return s;
}

std::vector<Finding> evaluateFindings(const std::vector<ConditionOutcome>& outcomes) {
  std::vector<Finding> out;
  const ConditionOutcome* ru = find(outcomes, "rigid", "unsuited");
  const ConditionOutcome* rs = find(outcomes, "rigid", "suited");
  const ConditionOutcome* cu = find(outcomes, "compliant", "unsuited");
  const ConditionOutcome* cs = find(outcomes, "compliant", "suited");
  if (ru && rs) addRigidFindings(ru, rs, out);
  if (cu && cs) addCompliantFindings(cu, cs, out);
  if (ru && cu && rs && cs) addLowerBodyFinding(ru, rs, cu, cs, out);
  return out;
}

std::string checksCsv(const std::vector<ConditionOutcome>& outcomes) {
  std::string s = std::string("lower_body,suit,payload_displacement_m,max_hand_position_error_mm,max_constraint_error,"
                  "max_payload_residual_N,replay_max_angle_error_deg,max_torque_first_0_5s_Nm,max_torque_after_0_5s_Nm,"
                  "work_first_0_5s_J,work_total_J,max_abs_udot_t0_rad_per_s2,max_start_shift_deg,") +
                  validityCsvHeader() + "\n";
  for (const ConditionOutcome& c : outcomes) {
    const StartUpCheck su = checkStartUp(c);
    s += c.lowerBody + "," + c.suit + "," + formatFullPrecision(c.payloadDisplacement_m) + "," +
         formatFullPrecision(c.maxHandError_mm) + "," + formatFullPrecision(c.maxConstraintError) + "," +
         formatFullPrecision(c.maxPayloadResidual_N) + "," + formatFullPrecision(c.replayMaxAngleError_deg) + "," +
         formatFullPrecision(su.maxTorqueEarly_Nm) + "," + formatFullPrecision(su.maxTorqueLate_Nm) + "," +
         formatFullPrecision(su.workEarly_J) + "," + formatFullPrecision(su.workTotal_J) + "," +
         formatFullPrecision(su.maxAbsUDotAtStart) + "," + formatFullPrecision(su.maxStartShift_deg) + "," +
         validityCsvCells(*c.result) + "\n";
  }
  return s;
}

}  // namespace emusim
