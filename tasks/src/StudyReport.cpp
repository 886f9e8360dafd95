#include "emusim/tasks/StudyReport.h"

#include "emusim/Error.h"
#include "emusim/suitmodel/CsvTable.h"
#include "emusim/suitmodel/FileOutput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace emusim {
namespace {

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string percent(double larger, double smaller) {
  if (!(std::abs(smaller) > 1e-12)) return "--";
  return fmt(100.0 * (larger - smaller) / std::abs(smaller), 0) + " %";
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

// "total" is what the thesis's table sums: shoulder and elbow (Table 4.1), the six joints (4.3).
double jointWork(const ConditionOutcome& c, const std::string& name, const std::string& table = "4.3") {
  if (name != "total") return joint(c, name).work.work_J;
  double sum = 0;
  if (table == "4.1") return joint(c, "shoulder").work.work_J + joint(c, "elbow").work.work_J;
  for (const char* j : {"ankle", "knee", "hip", "shoulder", "elbow", "wrist"}) sum += joint(c, j).work.work_J;
  return sum;
}

std::string yesNo(bool reproduced) { return reproduced ? "**reproduced**" : "**not reproduced**"; }

}  // namespace

std::string checksCsv(const std::vector<ConditionOutcome>& outcomes) {
  std::string s = "lower_body,suit,payload_displacement_m,max_hand_position_error_mm,max_constraint_error,"
                  "max_payload_residual_N,replay_max_angle_error_deg\n";
  for (const ConditionOutcome& c : outcomes)
    s += c.lowerBody + "," + c.suit + "," + formatFullPrecision(c.payloadDisplacement_m) + "," +
         formatFullPrecision(c.maxHandError_mm) + "," + formatFullPrecision(c.maxConstraintError) + "," +
         formatFullPrecision(c.maxPayloadResidual_N) + "," + formatFullPrecision(c.replayMaxAngleError_deg) + "\n";
  return s;
}

std::string studyReportMarkdown(const std::vector<ConditionOutcome>& outcomes, const std::string& thesisWorkCsv,
                                const std::string& thesisDifferentialCsv, const std::string& setupText) {
  const CsvTable thesisWork = CsvTable::readFile(thesisWorkCsv);
  const CsvTable diff = CsvTable::readFile(thesisDifferentialCsv);
  std::string md = "# Spartan payload study: emusim against the thesis\n\n" + setupText + "\n";
  md += "> The suit's elbow, shoulder and knee loops are **placeholder estimates** (models/emu/*.csv), "
        "and every passive-joint constant is an estimate (models/astronaut). Every suited number below "
        "rests on them; see the discussion at the end.\n\n";

  // Tables 4.1 and 4.3.
  auto workTable = [&](const std::string& table, const std::string& lower, const std::string& title) {
    const ConditionOutcome* u = find(outcomes, lower, "unsuited");
    const ConditionOutcome* s = find(outcomes, lower, "suited");
    md += "## Table " + table + ": " + title + "\n\n";
    if (!u || !s) {
      md += "(not run: needs both " + lower + " conditions)\n\n";
      return;
    }
    md += "| joint | thesis unsuited (J) | thesis suited (J) | thesis premium | emusim unsuited (J) | emusim suited (J) | "
          "emusim premium |\n|---|---:|---:|---:|---:|---:|---:|\n";
    const auto t = thesisWork.textColumn("table"), j = thesisWork.textColumn("joint");
    const auto tu = thesisWork.column("unsuited_work_J"), ts = thesisWork.column("suited_work_J");
    for (std::size_t r = 0; r < thesisWork.rowCount(); ++r) {
      if (t[r] != table) continue;
      const double eu = jointWork(*u, j[r], table), es = jointWork(*s, j[r], table);
      const auto premium = [](double a, double b) { return a >= b ? percent(a, b) + " (suited)" : percent(b, a) + " (unsuited)"; };
      md += "| " + j[r] + " | " + fmt(tu[r]) + " | " + fmt(ts[r]) + " | " + premium(ts[r], tu[r]) + " | " + fmt(eu) + " | " +
            fmt(es) + " | " + premium(es, eu) + " |\n";
    }
    md += "\nWork = integral of |tau * qdot| dt (thesis eq. 4.1-4.2), right side, sagittal flexion coordinate; "
          "premium = (larger - smaller) / smaller.\n\n";
  };
  workTable("4.1", "rigid", "shoulder and elbow work, rigid lower body");

  // Table 4.2: at the instant of the largest summed |tau_s - tau_u| over the six joints.
  md += "## Table 4.2: maximum torque differential, compliant lower body\n\n";
  const ConditionOutcome* cu = find(outcomes, "compliant", "unsuited");
  const ConditionOutcome* cs = find(outcomes, "compliant", "suited");
  if (cu && cs) {
    // Compared at the thesis's instant, t = 8.05 s of the 10 s pull (deceleration phase), which
    // also keeps clear of a start-up transient at t = 0.
    const auto& times = cu->result->time_s;
    const double target = 0.805 * times.back();
    std::size_t best = 0;
    for (std::size_t f = 0; f < times.size(); ++f)
      if (std::abs(times[f] - target) < std::abs(times[best] - target)) best = f;
    md += "Both at t = " + fmt(times[best]) + " s, the thesis's instant of peak differential (t = 8.05 s, deceleration); "
          "differential = (larger - smaller) / smaller of |torque|.\n\n";
    md += "| joint | thesis larger | thesis differential | emusim larger | emusim differential | emusim unsuited (N m) | "
          "emusim suited (N m) |\n|---|---|---:|---|---:|---:|---:|\n";
    const auto dj = diff.textColumn("joint"), dl = diff.textColumn("larger_condition");
    const auto dp = diff.column("differential_percent");
    for (std::size_t r = 0; r < diff.rowCount(); ++r) {
      const double tu = joint(*cu, dj[r]).torque_Nm[best], ts = joint(*cs, dj[r]).torque_Nm[best];
      const bool suitedLarger = std::abs(ts) > std::abs(tu);
      const double larger = std::max(std::abs(ts), std::abs(tu)), smaller = std::min(std::abs(ts), std::abs(tu));
      const bool neither = larger < 1e-6;
      md += "| " + dj[r] + " | " + dl[r] + " | " + (dl[r] == "neither" ? "--" : fmt(dp[r], 1) + " %") + " | " +
            (neither ? "neither" : (suitedLarger ? "suited" : "unsuited")) + " | " + (neither ? "--" : percent(larger, smaller)) +
            " | " + fmt(tu, 3) + " | " + fmt(ts, 3) + " |\n";
    }
    md += "\n";
  } else {
    md += "(not run: needs both compliant conditions)\n\n";
  }
  workTable("4.3", "compliant", "total work, compliant lower body");

  // Qualitative findings.
  md += "## Qualitative findings of thesis sections 4.2 and 5.2-5.3\n\n| # | thesis finding | rule applied to emusim's numbers | emusim | verdict |\n|---|---|---|---|---|\n";
  const ConditionOutcome* ru = find(outcomes, "rigid", "unsuited");
  const ConditionOutcome* rs = find(outcomes, "rigid", "suited");
  int n = 0;
  auto row = [&](const std::string& finding, const std::string& rule, const std::string& ours, bool ok) {
    md += "| " + std::to_string(++n) + " | " + finding + " | " + rule + " | " + ours + " | " + yesNo(ok) + " |\n";
  };
  if (ru && rs) {
    double lowMax = 0;
    for (const ConditionOutcome* c : {ru, rs})
      for (const char* j : {"ankle", "knee", "hip", "wrist"}) lowMax = std::max(lowMax, jointWork(*c, j));
    const double active = std::min({jointWork(*ru, "shoulder"), jointWork(*ru, "elbow"), jointWork(*rs, "shoulder"), jointWork(*rs, "elbow")});
    row("Rigid: ankle, knee, hip and wrist do no net work; shoulder and elbow do appreciable work (4.2.1)",
        "max work of ankle/knee/hip/wrist < 5 % of the smaller shoulder/elbow work (ankle, knee, hip: true by "
        "construction, they are locked; the wrist is the real test)", fmt(lowMax, 4) + " J vs " + fmt(active, 3) + " J",
        lowMax < 0.05 * active);
    const double rsh = jointWork(*rs, "shoulder") / std::max(jointWork(*ru, "shoulder"), 1e-12);
    const double rel = jointWork(*rs, "elbow") / std::max(jointWork(*ru, "elbow"), 1e-12);
    const double rtot = jointWork(*rs, "total") / std::max(jointWork(*ru, "total"), 1e-12);
    row("Rigid: the suit multiplies shoulder work (27x), raises elbow work (3.1x) and total work (4.7x) (Table 4.1, 5.2)",
        "suited/unsuited: shoulder >= 3, elbow > 1, total >= 2",
        "shoulder " + fmt(rsh, 1) + "x, elbow " + fmt(rel, 1) + "x, total " + fmt(rtot, 1) + "x", rsh >= 3 && rel > 1 && rtot >= 2);
    double dq = 0;
    for (std::size_t k = 0; k < ru->joints.size(); ++k)
      for (std::size_t f = 0; f < std::min(ru->joints[k].angle_deg.size(), rs->joints[k].angle_deg.size()); ++f)
        dq = std::max(dq, std::abs(ru->joints[k].angle_deg[f] - rs->joints[k].angle_deg[f]));
    row("Rigid: suited and unsuited postures are identical (Figure 4.3)",
        "max angle difference < 0.01 deg (expected by construction: the locks and axial holds leave the arms "
        "no free degree of freedom; this checks the integration)", fmt(dq, 6) + " deg", dq < 0.01);
  }
  if (cu && cs) {
    const double dk = std::abs(joint(*cs, "knee").finalAngle_deg - joint(*cu, "knee").finalAngle_deg);
    const double dh = std::abs(joint(*cs, "hip").finalAngle_deg - joint(*cu, "hip").finalAngle_deg);
    row("Compliant: knee and hip angles differ by less than 2 deg suited vs unsuited (4.2.2)", "final |difference| < 2 deg",
        "knee " + fmt(dk, 2) + " deg, hip " + fmt(dh, 2) + " deg", dk < 2 && dh < 2);
    const double plantar = joint(*cu, "ankle").finalAngle_deg - joint(*cs, "ankle").finalAngle_deg;
    row("Compliant: the suited ankle ends about 12 deg more plantar-flexed than the unsuited (4.2.2)",
        "suited final ankle angle at least 6 deg below unsuited (+ = dorsiflexion)", fmt(plantar, 2) + " deg more plantar-flexed",
        plantar >= 6);
    bool pattern = true;
    std::string ours;
    const ConditionOutcome* c2[2] = {cu, cs};
    const auto& times = cu->result->time_s;
    std::size_t at = 0;  // the Table 4.2 instant
    for (std::size_t f = 0; f < times.size(); ++f)
      if (std::abs(times[f] - 0.805 * times.back()) < std::abs(times[at] - 0.805 * times.back())) at = f;
    for (const char* j : {"ankle", "knee", "hip", "shoulder", "elbow"}) {
      double peak[2];
      for (int k = 0; k < 2; ++k) peak[k] = std::abs(joint(*c2[k], j).torque_Nm[at]);
      const bool suitedLarger = peak[1] > peak[0];
      const bool expected = std::string(j) != "elbow";
      pattern = pattern && suitedLarger == expected;
      ours += std::string(j) + (suitedLarger ? " S" : " U") + "; ";
    }
    row("Compliant: peak torques larger suited at ankle, knee, hip and shoulder, unsuited at the elbow (Table 4.2, 5.2)",
        "which condition has the larger |torque| per joint at the Table 4.2 instant (S/U)", ours, pattern);
    const double tu = jointWork(*cu, "total"), ts = jointWork(*cs, "total");
    row("Compliant: total work lower suited than unsuited (2.01 vs 2.55 J, Table 4.3)", "suited total < unsuited total",
        fmt(ts, 2) + " vs " + fmt(tu, 2) + " J", ts < tu);
    const double ankleRatio = jointWork(*cs, "ankle") / std::max(jointWork(*cu, "ankle"), 1e-12);
    const double ankleShare = jointWork(*cs, "ankle") / std::max(ts, 1e-12);
    row("Compliant: suited ankle work about 3x unsuited and most of the suited work (85 %) (Table 4.3, 5.3)",
        "suited/unsuited ankle work >= 2 and ankle share of suited work >= 50 %",
        fmt(ankleRatio, 2) + "x, share " + fmt(100 * ankleShare, 0) + " %", ankleRatio >= 2 && ankleShare >= 0.5);
    const double elbowShare = jointWork(*cu, "elbow") / std::max(tu, 1e-12);
    row("Compliant, unsuited: the elbow does most of the work (60 %) (5.3)", "elbow share of unsuited work >= 50 %",
        fmt(100 * elbowShare, 0) + " %", elbowShare >= 0.5);
  }
  if (ru && cu && rs && cs) {
    bool reduced = true;
    std::string ours;
    for (auto pair : {std::make_pair(ru, cu), std::make_pair(rs, cs)}) {
      const double rigid = jointWork(*pair.first, "shoulder") + jointWork(*pair.first, "elbow");
      const double compliant = jointWork(*pair.second, "shoulder") + jointWork(*pair.second, "elbow");
      reduced = reduced && compliant < rigid;
      ours += pair.first->suit + ": " + fmt(rigid, 2) + " -> " + fmt(compliant, 2) + " J; ";
    }
    row("A compliant lower body substantially reduces shoulder and elbow work (5.2)", "shoulder+elbow work compliant < rigid, both suits",
        ours, reduced);
  }
  md += "\n## Self-checks\n\n| condition | payload displacement (m) | max hand error (mm) | max constraint error | "
        "max payload residual (N) | replay max angle error (deg) |\n|---|---:|---:|---:|---:|---:|\n";
  for (const ConditionOutcome& c : outcomes)
    md += "| " + c.lowerBody + " " + c.suit + " | " + fmt(c.payloadDisplacement_m, 6) + " | " + fmt(c.maxHandError_mm, 6) + " | " +
          fmt(c.maxConstraintError, 12) + " | " + fmt(c.maxPayloadResidual_N, 12) + " | " +
          (c.replayMaxAngleError_deg < 0 ? std::string("not run") : fmt(c.replayMaxAngleError_deg, 6)) + " |\n";
  md += "\n## Discussion: what rests on which estimate\n\n"
        "- **Suited minus unsuited** (every suited number, the premiums, Table 4.2) rests on the placeholder suit loops "
        "(models/emu/elbow.csv, shoulder.csv, knee.csv [E]; only the elbow has anchors) and on the generated reversal-curve "
        "family (PowerLaw, p = 2 [E]), the suit damping (10 N m s/rad, thesis [M]) and the thesis's linear ankle fit (0.068 N m/deg [M], "
        "sign [E]). The thesis's own loops (from NASA / Hamilton Standard data) were not available to us; where a suited "
        "finding is not reproduced, the first suspect is these loops, whose magnitude and neutral angles set the suit torques.\n"
        "- **The compliant posture** (ankle plantar-flexion, which joints do the work) rests on the passive joint constants "
        "(stiffness, bias posture, damping: all [E], models/astronaut/passive_joints.xml). The thesis's constants "
        "(jointcontrol.h) are not printed; different constants move the compliant posture and hence its work split.\n"
        "- **Unsuited rigid work** rests only on the kinematics (segment lengths from the thesis's code, de Leva inertias, the "
        "1200 kg payload [M] and its box inertia [E]) and the minimum-norm split rule; it is the least estimate-dependent result.\n"
        "- **The split between the two hands and the two feet** is our documented rule (least squares of joint torques), "
        "not the thesis's (its rule is not stated); it is symmetric for this symmetric task.\n"
        "- **Start-up transient** (compliant lower body): the thesis's initial posture is not an equilibrium of the "
        "estimated passive joints (and of the suit), so the body starts moving at t = 0 with large accelerations; the "
        "first frames' joint torques and the maxima of the summary include that transient. `--hold S` lets the body settle "
        "first, at the price of a posture far from the thesis's.\n"
        "- **Posture mapping**: the thesis's initial angles are mapped to our coordinates (models/astronaut/initial_posture.xml); "
        "in the rigid case the shoulder's axial rotation is held to remove the arms' redundancy.\n";
  return md;
}

}  // namespace emusim
