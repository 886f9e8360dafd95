#pragma once
// Internal to the payload study's report: the number formats and the look-ups shared by the
// findings (StudyReport.cpp) and the markdown writer (StudyReportMarkdown.cpp). Defined in
// StudyReport.cpp.
#include "emusim/spartan/StudyReport.h"

#include <cstddef>
#include <string>
#include <vector>

namespace emusim {
namespace detail {

// Every number of the report: a value that rounds to zero is printed without a sign (no "-0.0").
std::string withoutNegativeZero(const std::string& text);
std::string fmt(double v, int digits = 2);        // fixed, `digits` decimals
std::string fmtSigned(double v, int digits = 1);  // fixed with a sign ("+1.5", "-0.3"; zero: "0.0")
std::string sci(double v);                        // %.2e: self-checks, small numbers stay visible
// A ratio, the report's one form of a premium: "14.8x" (1 decimal from 10 on, else 2: "1.89x").
std::string ratioText(double ratio);
// The items with `separator` between them (none after the last).
std::string joined(const std::vector<std::string>& items, const std::string& separator);

// The outcome of one condition, or null if it did not run.
const ConditionOutcome* find(const std::vector<ConditionOutcome>& o, const std::string& lower, const std::string& suit);
// The summary of a reported joint; throws if there is none.
const JointSummary& joint(const ConditionOutcome& c, const std::string& name);
double work(const ConditionOutcome& c, const std::string& name);  // that joint's work, J
// The frame whose time is nearest t (the first of equally near ones).
std::size_t frameNear(const std::vector<double>& times, double t);

}  // namespace detail
}  // namespace emusim
