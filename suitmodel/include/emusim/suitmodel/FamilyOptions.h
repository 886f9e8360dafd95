#pragma once
// How a family of first-order reversal curves is generated from a major loop when no
// measured reversal curves exist (thesis section 3.1.3.5, eq. 3.11-3.12, Appendix A).

namespace emusim {

enum class FamilyConstruction {
  // Default. Reversal curve from angle a_r, for angles b between the minimum angle m and a_r:
  //   torque(b) = decreasing(b) + width(a_r) * ((b - m) / (a_r - m))^p,
  // with width = increasing - decreasing. Each curve starts on the increasing branch at its
  // reversal angle, ends at negative saturation, and stays inside the loop. Valid
  // (Preisach density of the thesis's sign, eq. 3.11, non-negative) exactly when
  // width(a) / (a - m)^p does not increase with a; the exponent p plays the role of the
  // thesis's bunching (larger p packs the curves toward the decreasing branch).
  PowerLaw,
  // The thesis's Appendix A algorithm re-implemented: `curveCount` curves rise from negative
  // saturation with slopes between the two branches' slopes (eq. 3.12, grouping factor
  // (slope_inc - slope_dec) / (curveCount + 1) / bunching), and break off one by one toward
  // the increasing branch, their slope multiplied by `risetime` per 1-degree step.
  ThesisAppendixA,
};

struct FamilyOptions {
  FamilyConstruction construction = FamilyConstruction::PowerLaw;
  double powerLawExponent = 2.0;      // p (dimensionless), PowerLaw only; must be >= 1
  double curveSpacing_deg = 2.0;      // PowerLaw: one curve per this many degrees (thesis grid)
  int curveCount = 8;                 // ThesisAppendixA: number of generated curves (thesis: 8)
  double bunching = 2.0;              // ThesisAppendixA: thesis default 2
  double risetime = 1.25;             // ThesisAppendixA: thesis default 1.25 (per 1-deg step)
};

}  // namespace emusim
