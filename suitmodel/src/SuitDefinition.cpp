#include "emusim/suitmodel/SuitDefinition.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Units.h"

#include <map>
#include <memory>

namespace emusim {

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
    const std::string loopPath = loopFile[r].rfind('/', 0) == 0 ? loopFile[r] : folder + "/" + loopFile[r];
    auto& model = models[loopPath];
    if (!model)
      model = std::make_shared<const PreisachModel>(PreisachModel::fromMajorLoopFile(loopPath, family, surface, history));
    j.model = model;
    def.joints_.push_back(std::move(j));
  }
  return def;
}

}  // namespace emusim
