// StudyReport: the totals sum the thesis's joints; premiums are ratios, none on a near-zero value.
#include "emusim/foundation/Error.h"
#include "emusim/spartan/StudyReport.h"

#include <catch2/catch.hpp>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {
ConditionOutcome outcomeWithWork(const std::vector<std::pair<std::string, double>>& work) {
  ConditionOutcome c;
  for (const auto& [joint, w] : work) {
    JointSummary j;
    j.joint = joint;
    j.work.work_J = w;
    c.joints.push_back(j);
  }
  return c;
}
}  // namespace

TEST_CASE("The report's totals sum exactly the joints the thesis's tables sum") {
  // Distinct powers of two: any missing or extra joint changes the sum.
  const ConditionOutcome c = outcomeWithWork({{"ankle", 1}, {"knee", 2}, {"hip", 4}, {"shoulder", 8}, {"elbow", 16},
                                              {"wrist", 32}, {"lumbar", 64}});
  CHECK(thesisTotalWork_J(c, "4.1") == 8 + 16);                 // Table 4.1: shoulder + elbow
  CHECK(thesisTotalWork_J(c, "4.3") == 1 + 2 + 4 + 8 + 16 + 32);  // Table 4.3: six joints, no lumbar
  CHECK_THROWS_WITH(thesisTotalWork_J(c, "4.2"), Contains("no thesis table '4.2'"));
  CHECK_THROWS_WITH(thesisTotalWork_J(outcomeWithWork({{"ankle", 1}}), "4.3"), Contains("no joint 'knee'"));
  // The thesis's own Table 4.3 rows add up to its printed totals (2.55 and 2.01 J).
  const ConditionOutcome u = outcomeWithWork({{"ankle", 0.56}, {"knee", 0.24}, {"hip", 0.10}, {"shoulder", 0.12}, {"elbow", 1.53}, {"wrist", 0}});
  const ConditionOutcome s = outcomeWithWork({{"ankle", 1.71}, {"knee", 0.11}, {"hip", 0.11}, {"shoulder", 0.02}, {"elbow", 0.06}, {"wrist", 0}});
  CHECK(thesisTotalWork_J(u, "4.3") == Approx(2.55).margin(1e-12));
  CHECK(thesisTotalWork_J(s, "4.3") == Approx(2.01).margin(1e-12));
}

TEST_CASE("Premiums: one form, the ratio suited / unsuited, none on a value below the threshold") {
  CHECK(premiumText(4.40, 0.16, kPremiumBaseThreshold_J) == "27.5x");  // 4.40 / 0.16: from 10x on, one decimal
  CHECK(premiumText(8.65, 1.53, kPremiumBaseThreshold_J) == "5.65x");  // below 10x, two decimals
  CHECK(premiumText(0.06, 1.53, kPremiumBaseThreshold_J) == "0.04x");  // the suited condition does less work
  CHECK(premiumText(1.0, 1.0, kPremiumBaseThreshold_J) == "1.00x");
  CHECK(premiumText(1.0, 0.009, kPremiumBaseThreshold_J) == "--");      // unsuited below the thesis's 0.01 J
  CHECK(premiumText(0.009, 1.0, kPremiumBaseThreshold_J) == "--");      // suited below it
  CHECK(premiumText(0.0, 0.0, kPremiumBaseThreshold_J) == "--");
  CHECK(premiumText(1.0, 0.01, kPremiumBaseThreshold_J) == "100.0x");  // at the threshold: formed
}
