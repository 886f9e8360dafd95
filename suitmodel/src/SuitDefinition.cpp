#include "emusim/suitmodel/SuitDefinition.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Units.h"

#include <map>
#include <memory>

namespace emusim {
namespace {

// A model file named in the suit file: absolute, or relative to the suit file's folder.
std::string modelPath(const std::string& folder, const std::string& file) {
  return file.rfind('/', 0) == 0 ? file : folder + "/" + file;
}

// The joint's model: from measured reversal curves if the row names them (errors then carry
// the suit file's line), else generated from the major loop. Keyed by kind and path so that
// joints naming the same file share one model.
std::shared_ptr<const PreisachModel> jointModel(std::map<std::string, std::shared_ptr<const PreisachModel>>& models,
                                                const std::string& where, const std::string& loopPath,
                                                const std::string& curvesPath, const FamilyOptions& family,
                                                const SurfaceOptions& surface, const HistoryOptions& history) {
  auto& model = models[(curvesPath.empty() ? "loop:" + loopPath : "curves:" + curvesPath)];
  if (model) return model;
  if (curvesPath.empty()) {
    model = std::make_shared<const PreisachModel>(PreisachModel::fromMajorLoopFile(loopPath, family, surface, history));
    return model;
  }
  try {
    model = std::make_shared<const PreisachModel>(PreisachModel::fromReversalCurveFile(curvesPath, surface, history));
  } catch (const Error& e) {
    throw Error(where + ": reversal_curve_file: " + e.what());
  }
  return model;
}

}  // namespace

SuitDefinition SuitDefinition::readFile(const std::string& path, const FamilyOptions& family,
                                        const SurfaceOptions& surface, const HistoryOptions& history) {
  const CsvTable table = CsvTable::readFile(path);
  const auto name = table.textColumn("suit_joint");
  const auto coordinate = table.textColumn("coordinate");
  const auto loopFile = table.textColumn("major_loop_file");
  const auto branch = table.textColumn("initial_branch");
  const auto sign = table.column("sign");
  const auto offset_deg = table.column("offset_deg");
  const auto damping = table.column("damping_Nms_per_rad");
  // Optional column: empty (or absent) = the family generated from major_loop_file.
  const auto curvesFile = table.hasColumn("reversal_curve_file") ? table.textColumn("reversal_curve_file")
                                                                 : std::vector<std::string>(table.rowCount());
  const std::string folder = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));

  SuitDefinition def;
  def.source_ = path;
  def.provenance_ = table.comments();
  std::map<std::string, std::shared_ptr<const PreisachModel>> models;
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const std::string where = path + ":" + std::to_string(table.lineOfRow(r)) + ": suit joint '" + name[r] + "'";
    SuitJoint j;
    j.name = name[r];
    j.coordinate = coordinate[r];
    if (j.name.empty() || j.coordinate.empty()) throw Error(where + ": empty suit_joint or coordinate");
    for (const SuitJoint& earlier : def.joints_)
      if (earlier.coordinate == j.coordinate) throw Error(where + ": coordinate '" + j.coordinate + "' already has a suit joint");
    if (sign[r] != 1.0 && sign[r] != -1.0) throw Error(where + ": sign must be 1 or -1");
    if (damping[r] < 0.0) throw Error(where + ": damping_Nms_per_rad must be >= 0");
    if (branch[r] == "ascending") j.initialBranch = InitialBranch::Ascending;
    else if (branch[r] == "descending") j.initialBranch = InitialBranch::Descending;
    else throw Error(where + ": initial_branch must be ascending or descending, found '" + branch[r] + "'");
    j.sign = sign[r];
    j.offset_rad = offset_deg[r] * kRadPerDeg;
    j.damping_NmsPerRad = damping[r];
    if (loopFile[r].empty() && curvesFile[r].empty())
      throw Error(where + ": major_loop_file is empty and no reversal_curve_file is given");
    const std::string curvesPath = curvesFile[r].empty() ? "" : modelPath(folder, curvesFile[r]);
    j.model = jointModel(models, where, modelPath(folder, loopFile[r]), curvesPath, family, surface, history);
    def.joints_.push_back(std::move(j));
  }
  return def;
}

}  // namespace emusim
