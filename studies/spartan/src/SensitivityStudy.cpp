#include "emusim/spartan/SensitivityStudy.h"

#include "StudyReportSupport.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/tasks/TaskBatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace emusim {
namespace {

std::string percentText(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.0f %%", 100 * fraction);
  return b;
}

const ConditionOutcome* findOutcome(const std::vector<ConditionOutcome>& o, const std::string& lower, const std::string& suit) {
  for (const ConditionOutcome& c : o)
    if (c.lowerBody == lower && c.suit == suit) return &c;
  return nullptr;
}

double jointFinal(const ConditionOutcome& c, const std::string& joint) {
  for (const JointSummary& j : c.joints)
    if (j.joint == joint) return j.finalAngle_deg;
  throw Error("sensitivity: no joint '" + joint + "'");
}

}  // namespace

std::vector<SensitivityVariant> standardSensitivityVariants(double fraction) {
  if (!(fraction > 0 && fraction < 1)) throw Error("sensitivity: the fraction must be in (0, 1)");
  std::vector<SensitivityVariant> v{{"baseline", "baseline", [](PayloadTaskOptions&) {}}};
  using Apply = std::function<void(PayloadTaskOptions&, double)>;
  struct Group {
    std::string name;
    Apply apply;
    bool affectsUnsuited;
  };
  const std::vector<Group> groups{
      {"lower-body passive k, b", [](PayloadTaskOptions& o, double f) { o.scaling.lowerBodyPassive *= f; }, true},
      {"arm passive k, b", [](PayloadTaskOptions& o, double f) { o.scaling.armPassive *= f; }, true},
      {"shoulder suit loop amplitude", [](PayloadTaskOptions& o, double f) { o.scaling.suitLoopAmplitude["shoulder"] = f; }, false},
      {"elbow suit loop amplitude", [](PayloadTaskOptions& o, double f) { o.scaling.suitLoopAmplitude["elbow"] = f; }, false},
      {"knee suit loop amplitude", [](PayloadTaskOptions& o, double f) { o.scaling.suitLoopAmplitude["knee"] = f; }, false},
      {"ankle suit stiffness", [](PayloadTaskOptions& o, double f) { o.scaling.suitLoopAmplitude["ankle"] = f; }, false},
      {"suit damping c", [](PayloadTaskOptions& o, double f) { o.scaling.suitDamping *= f; }, false},
      {"arm passive biases", [](PayloadTaskOptions& o, double f) { o.scaling.armBias *= f; }, true},
      {"payload rotational inertia (box size)", [](PayloadTaskOptions& o, double f) { o.payload.inertiaScale *= f; }, true},
      {"payload mass", [](PayloadTaskOptions& o, double f) { o.payload.mass_kg *= f; }, true},
  };
  for (const Group& g : groups)
    for (double sign : {-1.0, 1.0}) {
      const double f = 1 + sign * fraction;
      v.push_back({g.name, percentText(sign * fraction), [apply = g.apply, f](PayloadTaskOptions& o) { apply(o, f); },
                   g.affectsUnsuited});
    }
  v.push_back({"ankle suit torque sign", "flipped (code as printed)",
               [](PayloadTaskOptions& o) { o.scaling.suitLoopAmplitude["ankle"] = -1.0; }, false});
  v.push_back({"shoulder suit angle mapping", "flipped (flexion - 90 deg)",
               [](PayloadTaskOptions& o) { o.scaling.suitAngleMapping["shoulder"] = {1.0, -M_PI / 2}; }, false});
  v.push_back({"diagnostic: start", "the thesis's posture as it is", [](PayloadTaskOptions& o) { o.equilibriumStart = false; },
               true, true});
  v.push_back({"diagnostic: knee suit loop", "off", [](PayloadTaskOptions& o) { o.scaling.suitLoopAmplitude["knee"] = 0.0; },
               false, true});
  v.push_back({"diagnostic: every suit loop", "off (mass and damping only)",
               [](PayloadTaskOptions& o) {
                 for (const char* loop : {"shoulder", "elbow", "knee", "ankle"}) o.scaling.suitLoopAmplitude[loop] = 0.0;
               },
               false, true});
  return v;
}

std::vector<std::pair<std::string, double>> headlineFigures(const std::vector<ConditionOutcome>& outcomes) {
  std::vector<std::pair<std::string, double>> h;
  for (const ConditionOutcome& c : outcomes) {
    const std::string name = c.lowerBody + "_" + c.suit;
    for (const JointSummary& j : c.joints) h.emplace_back(name + " " + j.joint + " work_J", j.work.work_J);
    const std::string table = c.lowerBody == "rigid" ? "4.1" : "4.3";
    h.emplace_back(name + " total (Table " + table + ") work_J", thesisTotalWork_J(c, table));
  }
  const ConditionOutcome* cu = findOutcome(outcomes, "compliant", "unsuited");
  const ConditionOutcome* cs = findOutcome(outcomes, "compliant", "suited");
  if (cu && cs)
    for (const char* j : {"ankle", "knee", "hip", "shoulder", "elbow"})
      h.emplace_back(std::string("compliant final ") + j + " angle suited - unsuited deg", jointFinal(*cs, j) - jointFinal(*cu, j));
  return h;
}

SensitivitySummary runSensitivityStudy(const PayloadTaskOptions& base, int jobs, double fraction,
                                       const Progress::Options* progressOptions) {
  const auto t0 = std::chrono::steady_clock::now();
  SensitivitySummary summary;
  summary.fraction = fraction;
  const std::vector<SensitivityVariant> variants = standardSensitivityVariants(fraction);
  // Every (variant, condition) that needs its own run; the others reuse the baseline's run.
  const std::size_t nc = studyConditions().size();
  std::vector<PayloadTaskOptions> all, toRun;
  std::vector<std::size_t> runOf;  // (variant, condition) -> index into toRun
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (std::size_t c = 0; c < nc; ++c) {
      PayloadTaskOptions o = base.withCondition(studyConditions()[c]);
      variants[v].apply(o);
      all.push_back(o);
      if (v > 0 && !o.condition.suited && !variants[v].affectsUnsuited) {
        runOf.push_back(runOf[c]);
      } else {
        runOf.push_back(toRun.size());
        toRun.push_back(std::move(o));
      }
    }
  std::vector<TaskJob> jobList;
  for (const PayloadTaskOptions& o : toRun) jobList.push_back({o.makeTask(), o});
  std::unique_ptr<Progress> progress;
  if (progressOptions) progress = std::make_unique<Progress>("sensitivity", jobList.size(), "task runs", *progressOptions);
  const std::vector<TaskRun> runs = runTasks(jobList, jobs, false, {}, progress.get());
  if (progress) progress->finish();
  summary.runCount = runs.size();
  for (std::size_t v = 0; v < variants.size(); ++v) {
    auto results = std::make_shared<std::vector<TaskResult>>();
    for (std::size_t c = 0; c < nc; ++c) results->push_back(runs[runOf[v * nc + c]].result);
    SensitivityRun run;
    run.variant = variants[v];
    for (std::size_t c = 0; c < nc; ++c) {
      const PayloadTaskOptions& o = all[v * nc + c];
      run.outcomes.push_back(makeConditionOutcome((*results)[c], o.condition.lowerBodyName(), o.condition.suitName()));
    }
    run.results = results;
    for (const ConditionOutcome& c : run.outcomes) {
      try {
        requireFiniteSummary(c.joints);
      } catch (const Error& e) {
        throw Error("sensitivity variant " + variants[v].group + " " + variants[v].change + ": " + e.what());
      }
    }
    run.findings = evaluateFindings(run.outcomes);
    run.headline = headlineFigures(run.outcomes);
    summary.runs.push_back(std::move(run));
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

Robustness findingRobustness(const SensitivitySummary& summary, int finding, std::string* flips) {
  if (summary.runs.empty()) throw Error("sensitivity: no runs");
  auto verdict = [&](const SensitivityRun& r) -> int {
    for (const Finding& f : r.findings)
      if (f.number == finding) return f.holds ? 1 : 0;
    return -1;
  };
  const int base = verdict(summary.runs.front());
  if (base < 0) throw Error("sensitivity: finding " + std::to_string(finding) + " was not evaluated");
  std::string list;
  for (std::size_t k = 1; k < summary.runs.size(); ++k)
    if (!summary.runs[k].variant.diagnostic && verdict(summary.runs[k]) != base)
      list += (list.empty() ? "" : "; ") + summary.runs[k].variant.group + " " + summary.runs[k].variant.change;
  if (flips) *flips = list;
  if (!base) return Robustness::NotReproduced;
  return list.empty() ? Robustness::Robust : Robustness::Fragile;
}

const char* robustnessName(Robustness r) {
  switch (r) {
    case Robustness::Robust: return "robust";
    case Robustness::Fragile: return "fragile";
    case Robustness::NotReproduced: return "not reproduced";
  }
  return "?";
}

std::string sensitivityCsv(const SensitivitySummary& s) {
  std::string out = "group,change,figure,value,baseline_value,change_percent\n";
  const auto& base = s.runs.front().headline;
  for (const SensitivityRun& r : s.runs)
    for (std::size_t i = 0; i < r.headline.size(); ++i) {
      const double b = base[i].second, v = r.headline[i].second;
      const std::string pct = std::abs(b) > 1e-12 ? formatFullPrecision(100 * (v - b) / std::abs(b)) : "";
      out += "\"" + r.variant.group + "\",\"" + r.variant.change + "\",\"" + r.headline[i].first + "\"," +
             formatFullPrecision(v) + "," + formatFullPrecision(b) + "," + pct + "\n";
    }
  return out;
}

std::string sensitivityFindingsCsv(const SensitivitySummary& s) {
  std::string out = "group,change,finding,holds\n";
  for (const SensitivityRun& r : s.runs)
    for (const Finding& f : r.findings)
      out += "\"" + r.variant.group + "\",\"" + r.variant.change + "\"," + std::to_string(f.number) + "," +
             (f.holds ? "1" : "0") + "\n";
  return out;
}

std::string sensitivityMarkdown(const SensitivitySummary& s) {
  char b[256];
  std::string md = "## Sensitivity to the estimated parameters\n\n";
  std::snprintf(b, sizeof b,
                "%zu variants x 4 conditions: %zu simulations (a variant that changes only the suit reuses the "
                "baseline's unsuited conditions), %.0f s wall. ",
                s.runs.size(), s.runCount, s.wall_s);
  md += b;
  md += "Each estimated parameter group scaled by 1 -/+ " + std::to_string(static_cast<int>(std::lround(100 * s.fraction))) +
        " %; one more variant flips the ankle suit torque's sign. Per variant: which findings hold (Y/n), and the largest "
        "change of any work figure relative to the baseline (figures below 0.01 J in the baseline left out: their relative "
        "change says nothing). Full figures: sensitivity.csv, sensitivity_findings.csv.\n\n";
  const SensitivityRun& base = s.runs.front();
  md += "| group | change |";
  for (const Finding& f : base.findings) md += " " + std::to_string(f.number) + " |";
  md += " largest work change |\n|---|---|";
  for (std::size_t k = 0; k < base.findings.size(); ++k) md += "---|";
  md += "---|\n";
  for (const SensitivityRun& r : s.runs) {
    if (r.variant.diagnostic) continue;
    md += "| " + r.variant.group + " | " + r.variant.change + " |";
    for (const Finding& f : r.findings) md += f.holds ? " Y |" : " n |";
    double worst = 0;
    std::string which;
    for (std::size_t i = 0; i < r.headline.size(); ++i) {
      const auto& [name, v] = r.headline[i];
      const double bv = base.headline[i].second;
      if (name.find("work_J") == std::string::npos || std::abs(bv) < 0.01) continue;
      const double rel = (v - bv) / std::abs(bv);
      if (std::abs(rel) > std::abs(worst)) {
        worst = rel;
        which = name;
      }
    }
    md += r.variant.change == "baseline" ? std::string(" - |\n")
                                         : " " + detail::fmtSigned(100 * worst, 0) + " % (" + (which.empty() ? "-" : which) + ") |\n";
  }
  md += "\n";
  // Diagnostic variants: what a finding that is not reproduced hinges on.
  md += "Diagnostic variants (not part of the robustness marks): which findings hold, and the figures the "
        "differing findings rest on.\n\n| variant | findings that hold | knee, hip, ankle final difference suited - "
        "unsuited (deg) | compliant totals unsuited, suited (J) | unsuited elbow work (J), share | suited ankle work (J), "
        "x unsuited |\n|---|---|---|---|---|---|\n";
  for (const SensitivityRun& r : s.runs) {
    if (!r.variant.diagnostic && r.variant.change != "baseline") continue;
    std::string holds;
    for (const Finding& f : r.findings)
      if (f.holds) holds += (holds.empty() ? "" : ", ") + std::to_string(f.number);
    auto fig = [&](const std::string& name) {
      for (const auto& [n, v] : r.headline)
        if (n == name) return v;
      return std::nan("");
    };
    const double tu = fig("compliant_unsuited total (Table 4.3) work_J"), ts = fig("compliant_suited total (Table 4.3) work_J");
    const double eu = fig("compliant_unsuited elbow work_J"), au = fig("compliant_unsuited ankle work_J"),
                 as = fig("compliant_suited ankle work_J");
    using detail::fmt;
    using detail::fmtSigned;
    md += "| " + r.variant.group + " " + r.variant.change + " | " + holds + " | " +
          fmtSigned(fig("compliant final knee angle suited - unsuited deg")) + ", " +
          fmtSigned(fig("compliant final hip angle suited - unsuited deg")) + ", " +
          fmtSigned(fig("compliant final ankle angle suited - unsuited deg")) + " | " + fmt(tu) + ", " + fmt(ts) + " | " +
          fmt(eu) + ", " + fmt(100 * eu / tu, 0) + " % | " + fmt(as) + ", " + detail::ratioText(as / au) + " |\n";
  }
  md += "\n";
  return md;
}

}  // namespace emusim
