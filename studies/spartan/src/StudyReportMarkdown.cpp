#include "emusim/spartan/StudyReport.h"

#include "StudyReportSupport.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/Units.h"
#include "emusim/spartan/SensitivityStudy.h"
#include "emusim/spartan/StudyBreakPoints.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace emusim {
namespace {

using detail::find;
using detail::fmt;
using detail::frameNear;
using detail::joined;
using detail::sci;
using detail::work;
using detail::joint;

// Integral of c * thetadot^2 dt of one suit joint (trapezoidal over the frames).
double dampingWork_J(const TaskResult& r, std::size_t j) {
  double w = 0;
  for (std::size_t f = 1; f < r.time_s.size(); ++f) {
    const double p0 = r.suitDampingTorque_Nm[f - 1][j] * r.suitAngleRate_radPerS[f - 1][j];
    const double p1 = r.suitDampingTorque_Nm[f][j] * r.suitAngleRate_radPerS[f][j];
    w += 0.5 * (p0 + p1) * (r.time_s[f] - r.time_s[f - 1]);
  }
  return w;
}

// Index of a suit joint in the result's suit columns; throws if there is none.
std::size_t suitIndex(const TaskResult& r, const std::string& name) {
  const auto it = std::find(r.suitJoints.begin(), r.suitJoints.end(), name);
  if (it == r.suitJoints.end()) throw Error("payload study report: no suit joint '" + name + "'");
  return static_cast<std::size_t>(it - r.suitJoints.begin());
}

// Table 4.1 or 4.3 (`table`) for the `lower` lower body: the thesis's values and premium as printed,
// ours computed one way.
void appendWorkTable(std::string& md, const std::vector<ConditionOutcome>& outcomes, const CsvTable& thesisWork,
                     const std::string& table, const std::string& lower, const std::string& title) {
  const ConditionOutcome* u = find(outcomes, lower, "unsuited");
  const ConditionOutcome* s = find(outcomes, lower, "suited");
  md += "## Table " + table + ": " + title + "\n\n";
  if (!u || !s) {
    md += "(not run: needs both " + lower + " conditions)\n\n";
    return;
  }
  md += "| joint | thesis unsuited (J) | thesis suited (J) | thesis premium as printed | that premium checked | "
        "emusim unsuited (J) | emusim suited (J) | emusim premium, suited / unsuited |\n|---|---:|---:|---:|---|---:|---:|---:|\n";
  const auto t = thesisWork.textColumn("table"), j = thesisWork.textColumn("joint");
  const auto tu = thesisWork.column("unsuited_work_J"), ts = thesisWork.column("suited_work_J");
  const auto printed = thesisWork.textColumn("premium_as_printed"), note = thesisWork.textColumn("consistency");
  for (std::size_t r = 0; r < thesisWork.rowCount(); ++r) {
    if (t[r] != table) continue;
    const bool total = j[r] == "total";
    const double eu = total ? thesisTotalWork_J(*u, table) : work(*u, j[r]);
    const double es = total ? thesisTotalWork_J(*s, table) : work(*s, j[r]);
    md += "| " + j[r] + " | " + fmt(tu[r]) + " | " + fmt(ts[r]) + " | " + printed[r] + " | " + note[r] + " | " + fmt(eu) +
          " | " + fmt(es) + " | " + premiumText(es, eu, kPremiumBaseThreshold_J) + " |\n";
  }
  if (table == "4.3")
    md += "| lumbar (in neither total) | -- | -- | -- | the thesis does not report it | " + fmt(work(*u, "lumbar")) + " | " +
          fmt(work(*s, "lumbar")) + " | " + premiumText(work(*s, "lumbar"), work(*u, "lumbar"), kPremiumBaseThreshold_J) + " |\n";
  md += "\nWork = integral of |tau * qdot| dt, right side, sagittal flexion coordinate. Total = " +
        std::string(table == "4.1" ? "shoulder + elbow" : "ankle + knee + hip + shoulder + elbow + wrist") +
        ", the joints the thesis's total sums. emusim premium = suited / unsuited work, a ratio (1x: none; below 1x the "
        "suited condition does less work), the one form of a premium in this report; \"--\" where either value is below " +
        fmt(kPremiumBaseThreshold_J) + " J (the thesis's printed resolution). The thesis's premiums are quoted as printed "
        "(in %), the column beside them says what each is.\n\n";
}

// Why the work is integral |P| dt: the signed and unsigned work of the rigid unsuited elbow.
void appendWorkFormulaNote(std::string& md, const ConditionOutcome& ru) {
  const JointWork& e = joint(ru, "elbow").work;
  md += "The work formula: eq. 4.2 is printed signed, W = integral P dt, but only integral |P| dt reproduces the "
        "tables: for the rigid unsuited elbow emusim gets a signed " + fmt(e.signedWork_J, 3) + " J and an unsigned " +
        fmt(e.work_J, 3) + " J, against the thesis's 1.37 J. emusim uses |P| throughout.\n\n";
}

// The thesis's torque ranges of section 4.2.1 (rigid lower body) against ours.
void appendTorqueRanges(std::string& md, const std::string& thesisTorqueRangeCsv, const ConditionOutcome* ru,
                        const ConditionOutcome* rsu) {
  const CsvTable ranges = CsvTable::readFile(thesisTorqueRangeCsv);
  const auto rj = ranges.textColumn("joint"), rc = ranges.textColumn("suit");
  const auto lo = ranges.column("min_torque_Nm"), hi = ranges.column("max_torque_Nm");
  md += "## Rigid lower body: torque ranges (thesis section 4.2.1)\n\nemusim's torques are on its flexion "
        "coordinates; for the shoulder the thesis's coordinate has the opposite sense (models/emu/suit.csv), so its "
        "range is also given negated.\n\n| joint | condition | thesis (N m) | emusim (N m) | emusim in the thesis's "
        "sense (N m) |\n|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < ranges.rowCount(); ++r) {
    const JointSummary& j = joint(rc[r] == "suited" ? *rsu : *ru, rj[r]);
    const bool flip = rj[r] == "shoulder";
    md += "| " + rj[r] + " | " + rc[r] + " | " + fmt(lo[r]) + " to " + fmt(hi[r]) + " | " + fmt(j.minTorque_Nm) + " to " +
          fmt(j.maxTorque_Nm) + " | " +
          (flip ? fmt(-j.maxTorque_Nm) + " to " + fmt(-j.minTorque_Nm) : fmt(j.minTorque_Nm) + " to " + fmt(j.maxTorque_Nm)) +
          " |\n";
  }
  md += "\n";
}

// Table 4.2: the torque differential at the thesis's instant, compliant lower body.
void appendTable42(std::string& md, const CsvTable& diff, const ConditionOutcome* cu, const ConditionOutcome* cs) {
  md += "## Table 4.2: maximum torque differential, compliant lower body\n\n";
  if (cu && cs) {
    const auto& times = cu->result->time_s;
    const std::size_t best = frameNear(times, 0.805 * times.back());
    md += "Both at t = " + fmt(times[best]) + " s, the thesis's instant of peak differential (t = 8.05 s, deceleration); "
          "differential = (larger - smaller) / smaller of |torque| in %, as the thesis gives it (a torque differential, not a "
          "work premium), \"--\" where the smaller is below 0.01 N m.\n\n";
    md += "| joint | thesis larger | thesis differential | emusim larger | emusim differential | emusim unsuited (N m) | "
          "emusim suited (N m) |\n|---|---|---:|---|---:|---:|---:|\n";
    const auto dj = diff.textColumn("joint"), dl = diff.textColumn("larger_condition");
    const auto dp = diff.column("differential_percent");
    for (std::size_t r = 0; r < diff.rowCount(); ++r) {
      const double tu = joint(*cu, dj[r]).torque_Nm[best], ts = joint(*cs, dj[r]).torque_Nm[best];
      const double larger = std::max(std::abs(ts), std::abs(tu)), smaller = std::min(std::abs(ts), std::abs(tu));
      const bool neither = larger < 0.01;
      md += "| " + dj[r] + " | " + dl[r] + " | " + (dl[r] == "neither" ? "--" : fmt(dp[r], 1) + " %") + " | " +
            (neither ? "neither" : (std::abs(ts) > std::abs(tu) ? "suited" : "unsuited")) + " | " +
            (smaller < 0.01 ? std::string("--") : fmt(100.0 * (larger - smaller) / smaller, 0) + " %") + " | " + fmt(tu, 3) +
            " | " + fmt(ts, 3) + " |\n";
    }
    md += "\n";
  } else {
    md += "(not run: needs both compliant conditions)\n\n";
  }
}

// The thesis's other figures, checked against its own tables.
void appendOtherFiguresNote(std::string& md) {
  md += "Other figures of the thesis, checked against its own tables: section 5.3's \"26.7 % lower\" (see the total "
        "row above); section 5.3's \"a full 77% lower than the rigid condition\" is 2.01 J (Table 4.3, six joints) "
        "against 8.65 J (Table 4.1, shoulder and elbow only) = 76.8 % lower, totals over different joints, and section "
        "5.4 attributes the same 77 % to \"the shoulder and elbow joints\", whose compliant suited work (0.08 J) is 99 % "
        "lower; the 85 % ankle share (1.71 / 2.01) and the unsuited 60 % elbow and 22 % ankle shares (of 2.55 J) follow "
        "from Table 4.3.\n\n";
}

// The findings that hold by construction (the break-point table labels them too).
std::string findingByConstructionNote(int finding) {
  if (finding == 1) return "holds by construction (a rigid lower body does no work)";
  if (finding == 3) return "holds by construction (the hand path fixes the rigid posture)";
  return "";
}

// Every finding with its rule, verdict and (if the break points or the sensitivity study ran)
// where it breaks or how robust it is.
void appendFindings(std::string& md, const std::vector<ConditionOutcome>& outcomes,
                    const SensitivitySummary* sensitivity, const StudyBreakPoints* breakPoints) {
  md += "## Qualitative findings of thesis sections 4.2 and 5.2-5.3\n\nOne rule throughout: a number the thesis states "
        "is matched when ours is within a factor of 2 of it (the suit loops are placeholders: the band tells a result of "
        "the same size from a different one), a bound is relaxed to twice its value, a stated direction is matched by "
        "direction, \"no work\" means under 5 % of the working joints' work.\n\n| # | thesis finding | rule applied to emusim's "
        "numbers | emusim | verdict | " +
        (breakPoints ? std::string("where it breaks (multipliers of each estimated group in [0, 3], the break points below)")
                     : "robustness (+/-" +
                           (sensitivity ? std::to_string(static_cast<int>(std::lround(100 * sensitivity->fraction))) : std::string("30")) +
                           " %)") +
        " |\n|---|---|---|---|---|---|\n";
  for (const Finding& f : evaluateFindings(outcomes)) {
    std::string robust = "not run (spartan_payload --breakpoints DIR, DIR from emusim_sweep --breakpoints)";
    if (breakPoints) {
      robust = (findingByConstructionNote(f.number).empty() ? "" : findingByConstructionNote(f.number) + "; ") +
               breakPointCell(*breakPoints, f.number);
    } else if (sensitivity) {
      std::string flips;
      const Robustness r = findingRobustness(*sensitivity, f.number, &flips);
      robust = std::string("**") + robustnessName(r) + "**" + (flips.empty() ? "" : ": " + std::string(f.holds ? "fails" : "holds") + " with " + flips);
    }
    md += "| " + std::to_string(f.number) + " | " + f.thesis + " | " + f.rule + " | " + f.ours + " | " +
          (f.holds ? "**reproduced**" : "**not reproduced**") + " | " + robust + " |\n";
  }
  md += "\n";
  if (breakPoints) {
    std::string table = breakPoints->markdown;
    if (table.rfind("# ", 0) == 0) table = "#" + table;  // a section of the report
    md += table + "\n(from " + breakPoints->folder + ")\n\n";
  }
  if (sensitivity) md += sensitivityMarkdown(*sensitivity);
}

// Start-up evidence per condition, and the compliant conditions' start postures.
void appendStartUp(std::string& md, const std::vector<ConditionOutcome>& outcomes, const ConditionOutcome* cu,
                   const ConditionOutcome* cs) {
  md += "## Start: equilibrium, no transient\n\nCompliant conditions start from the static equilibrium of the whole body "
        "with the payload held at its start (passive joints and suit; the thesis's posture is the initial guess). "
        "Rigid conditions have no free degree of freedom at the start. Evidence per condition: the largest |joint torque| "
        "in the first 0.5 s against the largest over 0.5-10 s (all coordinates; the worst single coordinate among those "
        "above 0.05 N m), the work of the reported joints in the first 0.5 s against the whole task, the largest joint "
        "acceleration at t = 0, and how far the start lies from the thesis's posture.\n\n";
  md += "| condition | max torque 0-0.5 s (N m) | max torque 0.5-10 s (N m) | worst coordinate early/late | work 0-0.5 s (J) | "
        "work total (J) | max udot(0) (rad/s^2) | start shift from the thesis's posture |\n"
        "|---|---:|---:|---|---:|---:|---:|---|\n";
  for (const ConditionOutcome& c : outcomes) {
    const StartUpCheck s = checkStartUp(c);
    md += "| " + c.lowerBody + " " + c.suit + " | " + fmt(s.maxTorqueEarly_Nm, 3) + " | " + fmt(s.maxTorqueLate_Nm, 3) + " | " +
          s.worstCoordinate + " " + fmt(s.worstRatio, 2) + " | " + fmt(s.workEarly_J, 4) + " | " + fmt(s.workTotal_J, 3) + " | " +
          sci(s.maxAbsUDotAtStart) + " | " +
          (s.maxStartShiftCoordinate.empty() ? std::string("none") : fmt(s.maxStartShift_deg, 2) + " deg (" + s.maxStartShiftCoordinate + ")") +
          " |\n";
  }
  md += "\n";
  for (const ConditionOutcome* c : {cu, cs}) {
    if (!c) continue;
    std::vector<std::string> items;
    for (const JointSummary& j : c->joints) {
      const std::size_t i = coordinateIndex(*c->result, j.coordinate);
      const double shift = c->result->startShift_rad.empty() ? 0.0 : c->result->startShift_rad[i] * kDegPerRad;
      items.push_back(j.joint + " " + fmt(j.initialAngle_deg - shift, 1) + " -> " + fmt(j.initialAngle_deg, 1));
    }
    md += "Start posture, " + c->lowerBody + " " + c->suit + " (right side, deg; thesis -> emusim start): " +
          joined(items, "; ") + ".\n\n";
  }
}

// The work done on each right-side suit joint, with its damping part.
void appendSuitShare(std::string& md, const ConditionOutcome* rs, const ConditionOutcome* cs) {
  md += "## The suit's own share (right side)\n\nWork the astronaut does on each suit joint, integral (f + c thetadot) "
        "thetadot dt: its hysteresis part (stored or dissipated by the loop) and its damping part (always dissipated). "
        "Time series per condition in <condition>/suit_joints.csv; the loops traversed in figures/figure_suit_loops.png.\n\n"
        "| condition | suit joint | suit angle start -> end (deg) | total (J) | damping part (J) |\n|---|---|---|---:|---:|\n";
  for (const ConditionOutcome* c : {rs, cs}) {
    if (!c) continue;
    const TaskResult& r = *c->result;
    for (std::size_t j = 0; j < r.suitJoints.size(); ++j) {
      if (r.suitJoints[j].rfind("r_", 0) != 0) continue;
      md += "| " + c->lowerBody + " " + c->suit + " | " + r.suitJoints[j] + " | " + fmt(r.suitAngle_rad.front()[j] * kDegPerRad, 1) +
            " -> " + fmt(r.suitAngle_rad.back()[j] * kDegPerRad, 1) + " | " + fmt(r.suitJointWork_J.back()[j], 3) + " | " +
            fmt(dampingWork_J(r, j), 3) + " |\n";
    }
  }
  md += "\n";
}

// The rigid suited elbow's damping work against the thesis's whole suited elbow work.
void appendRigidElbowDamping(std::string& md, const CsvTable& thesisWork, const ConditionOutcome& rs) {
  const TaskResult& r = *rs.result;
  const std::size_t e = suitIndex(r, "r_elbow");
  const double sweep = std::abs(r.suitAngle_rad.back()[e] - r.suitAngle_rad.front()[e]);
  const double T = r.time_s.back() - r.time_s.front();
  const double c = r.suitDampingTorque_Nm.size() > 1 && std::abs(r.suitAngleRate_radPerS[r.time_s.size() / 2][e]) > 0
                       ? r.suitDampingTorque_Nm[r.time_s.size() / 2][e] / r.suitAngleRate_radPerS[r.time_s.size() / 2][e]
                       : 0.0;
  double thesisElbow = 0;
  {
    const auto t = thesisWork.textColumn("table"), j = thesisWork.textColumn("joint");
    const auto ts = thesisWork.column("suited_work_J");
    for (std::size_t k = 0; k < thesisWork.rowCount(); ++k)
      if (t[k] == "4.1" && j[k] == "elbow") thesisElbow = ts[k];
  }
  const std::size_t sh = suitIndex(r, "r_shoulder");
  md += "**The rigid elbow and the thesis's suit damping.** In the rigid case the elbow's motion is fixed by the hand "
        "path and the segment lengths (the thesis's, from its code), so it is the thesis's motion too: the elbow sweeps " +
        fmt(sweep * kDegPerRad, 1) + " deg in " + fmt(T, 1) + " s. With c = " + fmt(c, 1) +
        " N m s/rad (Appendix E) the elbow's suit damping alone absorbs " + fmt(dampingWork_J(r, e), 2) +
        " J along that motion (a closed form for an angle following the payload's sinusoidal velocity profile, "
        "1.5 c dtheta^2 / T, gives " + fmt(1.5 * c * sweep * sweep / T, 2) + " J; a constant rate, the least any profile "
        "can absorb, c dtheta^2 / T = " + fmt(c * sweep * sweep / T, 2) + " J). That is more than the " + fmt(thesisElbow) +
        " J the thesis prints for the whole suited elbow (Table 4.1). It is no strict contradiction: in the closed "
        "hands-payload loop the energy the elbow's damper absorbs can come through the shoulder, and over shoulder and "
        "elbow the thesis's " + fmt(8.65) + " J exceeds their damping (" +
        fmt(dampingWork_J(r, e) + dampingWork_J(r, sh), 2) + " J here). It does suggest that the thesis's damping did not "
        "act in full in its inverse dynamics, or that its elbow moved less than its hand path implies; the printed "
        "numbers cannot tell which. emusim keeps the printed damping; its suited rigid elbow work is " + fmt(work(rs, "elbow"), 2) + " J.\n\n";
}

// The self-checks of every condition.
void appendSelfChecks(std::string& md, const std::vector<ConditionOutcome>& outcomes) {
  md += "## Self-checks\n\n| condition | payload displacement (m) | max hand error (mm) | max constraint error | "
        "max payload residual (N) | replay max angle error (deg) |\n|---|---:|---:|---:|---:|---:|\n";
  for (const ConditionOutcome& c : outcomes)
    md += "| " + c.lowerBody + " " + c.suit + " | " + fmt(c.payloadDisplacement_m, 6) + " | " + sci(c.maxHandError_mm) + " | " +
          sci(c.maxConstraintError) + " | " + sci(c.maxPayloadResidual_N) + " | " +
          (c.replayMaxAngleError_deg < 0 ? std::string("not run") : sci(c.replayMaxAngleError_deg)) + " |\n";
}

// What rests on which estimate.
void appendDiscussion(std::string& md) {
  md += "\n## Discussion: what rests on which estimate\n\n"
        "- **Suited minus unsuited** (every suited number, the premiums, Table 4.2) rests on the placeholder suit loops "
        "(models/emu/elbow.csv, shoulder.csv, knee.csv [E]; only the elbow has anchors), the generated reversal-curve "
        "family (PowerLaw, p = 2 [E]), the suit damping (10 N m s/rad, thesis [M]) and the thesis's linear ankle fit "
        "(0.068 N m/deg [M], sign [E]). The thesis's own loops (from NASA / Hamilton Standard data) were not available.\n"
        "- **The suit angle mappings** follow the thesis's Appendix E (models/emu/suit.csv says which line): knee and elbow "
        "meshes are indexed by flexion, the shoulder's by 90 deg - flexion (0 with the arm forward), all starting ascending.\n"
        "- **The compliant posture** (ankle plantar-flexion, which joints do the work) rests on the passive stiffness and "
        "damping (all [E], models/astronaut/passive_joints.xml). The lower-body biases are the thesis's initial posture "
        "(section 3.3.2: it coincides with the zero-g neutral posture); the arm biases are the zero-g neutral body posture [E].\n"
        "- **Unsuited rigid work** rests only on the kinematics (segment lengths from the thesis's code, de Leva inertias, the "
        "1200 kg payload [M] and its box inertia [E]) and the minimum-norm split rule; it is the least estimate-dependent result.\n"
        "- **The split between the two hands and the two feet** is our documented rule (least squares of the active joint "
        "torques, net minus passive), not the thesis's (its rule is not stated); it is symmetric for this symmetric task.\n"
        "- **The start** (compliant) is the static equilibrium reached from the thesis's posture, not that posture: the "
        "arms settle toward their estimated zero-g biases [E] (the unsuited elbow from 5 to about 86 deg), so the compliant "
        "comparisons start from a different arm posture than the thesis's (section above).\n";
}

// "#2, #5" of the numbers, or "none".
std::string numberList(const std::vector<int>& numbers) {
  std::vector<std::string> items;
  for (int n : numbers) items.push_back("#" + std::to_string(n));
  return items.empty() ? std::string("none") : joined(items, ", ");
}

// The thesis's total work of one table and suit, as printed (spartan_thesis_work.csv), or NaN.
double thesisTotal_J(const CsvTable& thesisWork, const std::string& table, const std::string& suit) {
  const auto t = thesisWork.textColumn("table"), j = thesisWork.textColumn("joint");
  const auto v = thesisWork.column(suit == "suited" ? "suited_work_J" : "unsuited_work_J");
  for (std::size_t r = 0; r < thesisWork.rowCount(); ++r)
    if (t[r] == table && j[r] == "total") return v[r];
  return std::nan("");
}

// The five-line headline: how many findings are reproduced, how robust they are, what they rest on,
// the suit's premium of the two totals and the premium form. From the same findings and totals as
// the body below.
void appendHeadline(std::string& md, const std::vector<ConditionOutcome>& outcomes, const CsvTable& thesisWork,
                    const SensitivitySummary* sensitivity, const StudyBreakPoints* breakPoints) {
  const std::vector<Finding> findings = evaluateFindings(outcomes);
  std::vector<int> held, failed;
  for (const Finding& f : findings) (f.holds ? held : failed).push_back(f.number);
  md += "- **" + std::to_string(held.size()) + " of " + std::to_string(findings.size()) + " findings reproduced**" +
        (findings.size() == 10 ? std::string() : " (of those whose conditions ran; all four conditions give 10)") +
        ": " + numberList(held) + "; not reproduced: " + numberList(failed) + " (the findings section).\n";
  if (sensitivity) {
    std::vector<int> robust, fragile;
    for (int n : held) (findingRobustness(*sensitivity, n) == Robustness::Robust ? robust : fragile).push_back(n);
    md += "- **How robust**: with every estimated group at -/+" +
          std::to_string(static_cast<int>(std::lround(100 * sensitivity->fraction))) + " %, " + std::to_string(robust.size()) +
          " of the " + std::to_string(held.size()) + " reproduced hold in every variant (" + numberList(robust) +
          "); fragile: " + numberList(fragile) + ".\n";
  } else if (breakPoints) {
    std::vector<int> atBaseline;
    for (int n : held)
      if (holdsAtBaseline(*breakPoints, n)) atBaseline.push_back(n);
    md += "- **How robust**: where each finding breaks, as multipliers of each estimated group, is in the findings "
          "section (break points); " + std::to_string(atBaseline.size()) + " of the " + std::to_string(held.size()) +
          " reproduced hold there at the shipped values.\n";
  } else {
    md += "- **How robust**: not measured in this run (spartan_payload --sensitivity, or --breakpoints BPDIR).\n";
  }
  // Findings 2 and 4-8, 10 compare suited with unsuited; 4-10 need the compliant (passive) lower body.
  std::vector<int> suit, passive, neither;
  for (int n : held) {
    const bool s = n == 2 || (n >= 4 && n <= 8) || n == 10, p = n >= 4;
    if (s) suit.push_back(n);
    if (p) passive.push_back(n);
    if (!s && !p) neither.push_back(n);
  }
  md += "- **Rests on estimates**: of the reproduced, " + numberList(suit) + " compare suited with unsuited, so rest on "
        "the placeholder suit loops [E]; " + numberList(passive) + " rest on the estimated passive joints [E] (compliant "
        "lower body); " + numberList(neither) + " on neither (the discussion at the end).\n";
  std::vector<std::string> premiums;
  for (const auto& [table, lower] : {std::pair<std::string, std::string>{"4.1", "rigid"}, {"4.3", "compliant"}}) {
    const ConditionOutcome* u = find(outcomes, lower, "unsuited");
    const ConditionOutcome* s = find(outcomes, lower, "suited");
    if (!u || !s) continue;
    const double tu = thesisTotal_J(thesisWork, table, "unsuited"), ts = thesisTotal_J(thesisWork, table, "suited");
    premiums.push_back(lower + " total (Table " + table + ") " +
                       premiumText(thesisTotalWork_J(*s, table), thesisTotalWork_J(*u, table), kPremiumBaseThreshold_J) +
                       " against the thesis's " + premiumText(ts, tu, kPremiumBaseThreshold_J));
  }
  md += "- **The suit's premium**: " + (premiums.empty() ? std::string("not formed (needs both conditions of a lower body)")
                                                          : joined(premiums, "; ")) + ".\n";
  md += "- **One premium form**: a premium is the ratio suited / unsuited work (x; 1x: none) throughout; the thesis's own "
        "premiums are quoted as printed (%), and Table 4.2's torque differentials are in % as the thesis gives them.\n\n";
}

// The final paths of folders that were built under a temporary name and then renamed: a sweep's
// DIR.tmp-PID and runs/<id>.tmp-PID-TID, an emusim output's .NAME.emusim-staging-PID. Text copied
// from such a folder's files (e.g. a failed run's error in breakpoints.md) names the final one.
// (A plain scan: std::regex trips GCC 12's -Wmaybe-uninitialized in the sanitizer lane.)
std::size_t digitsEnd(const std::string& s, std::size_t i) {
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

// Drops every ".tmp-[old-]PID[-TID]".
std::string withoutTmpSuffixes(const std::string& md) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t i = md.find(".tmp-"); i != std::string::npos; i = md.find(".tmp-", i + 1)) {
    std::size_t j = i + 5;
    if (md.compare(j, 4, "old-") == 0) j += 4;
    std::size_t end = digitsEnd(md, j);
    if (end == j || i < from) continue;
    if (end < md.size() && md[end] == '-' && digitsEnd(md, end + 1) > end + 1) end = digitsEnd(md, end + 1);
    out.append(md, from, i - from);
    from = end;
  }
  return out + md.substr(from);
}

// Turns every ".NAME.emusim-staging-PID" (after a start, '/', a space or an opening mark) into NAME.
std::string withoutStagingNames(const std::string& md) {
  const std::string marker = ".emusim-staging-";
  auto isSpace = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::string out;
  std::size_t from = 0;
  for (std::size_t p = md.find(marker); p != std::string::npos; p = md.find(marker, p + 1)) {
    const std::size_t end = digitsEnd(md, p + marker.size());
    if (end == p + marker.size() || p < from) continue;
    std::size_t r = p;
    while (r > from && !isSpace(md[r - 1]) && md[r - 1] != '/') --r;
    for (std::size_t s = r; s + 1 < p; ++s) {
      const bool opens = s == 0 || isSpace(md[s - 1]) || std::string("/(`'\"").find(md[s - 1]) != std::string::npos;
      if (md[s] == '.' && opens) {
        // NAME runs to the token's last marker (NAME has no '/' and no space, as in a path).
        std::size_t last = p, lastEnd = end;
        for (std::size_t q = md.find(marker, p + 1); q != std::string::npos; q = md.find(marker, q + 1)) {
          bool sameToken = true;
          for (std::size_t c = p; c < q && sameToken; ++c) sameToken = !isSpace(md[c]) && md[c] != '/';
          const std::size_t qEnd = digitsEnd(md, q + marker.size());
          if (!sameToken) break;
          if (qEnd > q + marker.size()) last = q, lastEnd = qEnd;
        }
        out.append(md, from, s - from);
        out.append(md, s + 1, last - s - 1);
        from = lastEnd;
        p = last;
        break;
      }
    }
  }
  return out + md.substr(from);
}

std::string withFinalPaths(const std::string& md) { return withoutStagingNames(withoutTmpSuffixes(md)); }

}  // namespace

std::string studyReportMarkdown(const std::vector<ConditionOutcome>& outcomes, const std::string& thesisWorkCsv,
                                const std::string& thesisDifferentialCsv, const std::string& setupText,
                                const SensitivitySummary* sensitivity, const std::string& thesisTorqueRangeCsv,
                                const std::string& leadingSections, const StudyBreakPoints* breakPoints) {
  const CsvTable thesisWork = CsvTable::readFile(thesisWorkCsv);
  const CsvTable diff = CsvTable::readFile(thesisDifferentialCsv);
  std::string md = "# Spartan payload study: emusim against the thesis\n\n";
  appendHeadline(md, outcomes, thesisWork, sensitivity, breakPoints);
  md += setupText + "\n";
  md += "> The suit's elbow, shoulder and knee loops are **placeholder estimates** (models/emu/*.csv), "
        "and every passive-joint stiffness and damping is an estimate (models/astronaut). Every suited number below "
        "rests on them; the sensitivity section says how much each finding depends on them.\n\n";
  md += leadingSections;
  appendWorkTable(md, outcomes, thesisWork, "4.1", "rigid", "shoulder and elbow work, rigid lower body");
  const ConditionOutcome* ru = find(outcomes, "rigid", "unsuited");
  if (ru) appendWorkFormulaNote(md, *ru);

  const ConditionOutcome* rsu = find(outcomes, "rigid", "suited");
  if (!thesisTorqueRangeCsv.empty() && ru && rsu) appendTorqueRanges(md, thesisTorqueRangeCsv, ru, rsu);

  const ConditionOutcome* cu = find(outcomes, "compliant", "unsuited");
  const ConditionOutcome* cs = find(outcomes, "compliant", "suited");
  appendTable42(md, diff, cu, cs);
  appendWorkTable(md, outcomes, thesisWork, "4.3", "compliant", "total work, compliant lower body");
  appendOtherFiguresNote(md);
  appendFindings(md, outcomes, sensitivity, breakPoints);
  appendStartUp(md, outcomes, cu, cs);

  const ConditionOutcome* rs = find(outcomes, "rigid", "suited");
  appendSuitShare(md, rs, cs);
  if (rs) appendRigidElbowDamping(md, thesisWork, *rs);
  appendSelfChecks(md, outcomes);
  appendDiscussion(md);
  return withFinalPaths(md);
}

}  // namespace emusim
