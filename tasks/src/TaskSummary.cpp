#include "emusim/tasks/TaskSummary.h"

#include "emusim/tasks/TaskCondition.h"
#include "emusim/tasks/TaskWork.h"

#include <cmath>

namespace emusim {

std::vector<ConditionSummary> summarizeConditions(const std::vector<TaskRun>& runs) {
  std::vector<ConditionSummary> out;
  for (const TaskRun& run : runs) {
    const TaskResult& r = run.result;
    ConditionSummary s;
    s.condition = r.condition;
    bool valid = true;
    for (const ValidityCheck& c : r.validity) valid = valid && c.pass();
    s.verdict = valid ? "valid" : "invalid";
    // In coordinate order, as summary.csv lists them, so the sums are those of its column.
    for (std::size_t i = 0; i < r.coordinates.size(); ++i) {
      const CoordinateWorkSplit w = coordinateWorkSplit(r, i);
      s.work_J += w.net.work_J;
      s.suitWork_J += w.suit_J;
      for (const auto& frame : r.jointTorque_Nm)
        if (std::abs(frame[i]) > s.peakAbsTorque_Nm) {
          s.peakAbsTorque_Nm = std::abs(frame[i]);
          s.peakJoint = r.coordinates[i];
        }
    }
    out.push_back(s);
  }
  for (ConditionSummary& s : out) {
    const TaskCondition c = TaskCondition::fromName(s.condition);
    if (!c.suited) continue;
    for (const ConditionSummary& u : out) {
      const TaskCondition cu = TaskCondition::fromName(u.condition);
      if (!cu.suited && cu.lowerBody == c.lowerBody) {
        s.hasPremium = true;
        s.premium_J = s.work_J - u.work_J;
      }
    }
  }
  return out;
}

ConsoleTable conditionSummaryTable(const std::vector<ConditionSummary>& rows) {
  ConsoleTable t;
  t.textColumn("condition").textColumn("verdict").numberColumn("peak_abs_torque_Nm").textColumn("peak_joint");
  t.numberColumn("work_J").numberColumn("suit_work_J").numberColumn("premium_J");
  for (const ConditionSummary& s : rows)
    t.addRow({s.condition, s.verdict, s.peakAbsTorque_Nm, s.peakJoint.empty() ? std::string("n/a") : s.peakJoint, s.work_J,
              s.suitWork_J, s.hasPremium ? ConsoleTable::Cell(s.premium_J) : ConsoleTable::Cell("n/a")});
  return t;
}

}  // namespace emusim
