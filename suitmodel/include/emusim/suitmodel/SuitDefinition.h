#pragma once
// A whole suit: which suit joint acts on which joint coordinate, with its major loop,
// angle mapping, damping and initial history. Read from a CSV (models/emu/suit.csv):
//   suit_joint,coordinate,major_loop_file,sign,offset_deg,damping_Nms_per_rad,initial_branch
// plus an optional column reversal_curve_file: measured first-order reversal curves
// (TransitionFamily::fromCsvFile, e.g. written by identify_suit_joint); when a row gives one,
// that joint's model comes from it (PreisachModel::fromReversalCurveFile) instead of the family
// generated from major_loop_file (which may then be empty). File names are relative to the suit
// file's folder (or absolute); joints that share a file share one immutable PreisachModel.
// Leading '#' lines are the provenance note.
#include "emusim/suitmodel/FamilyOptions.h"
#include "emusim/suitmodel/SuitJoint.h"
#include "emusim/suitmodel/SurfaceOptions.h"

#include <string>
#include <vector>

namespace emusim {

class SuitDefinition {
public:
  // Throws emusim::Error naming the file and line of a bad row (unknown initial branch, sign
  // not +-1, negative damping, a coordinate listed twice, no model file, an unreadable or invalid
  // reversal-curve file) or the loop file that is invalid.
  static SuitDefinition readFile(const std::string& path, const FamilyOptions& family = {},
                                 const SurfaceOptions& surface = {}, const HistoryOptions& history = {});

  const std::string& sourceName() const { return source_; }
  const std::vector<std::string>& provenance() const { return provenance_; }
  const std::vector<SuitJoint>& joints() const { return joints_; }

private:
  std::string source_;
  std::vector<std::string> provenance_;
  std::vector<SuitJoint> joints_;
};

}  // namespace emusim
