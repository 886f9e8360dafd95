#include "emusim/suitmodel/IdentifiedSuitFile.h"

#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/suitmodel/SuitDefinition.h"

#include <filesystem>
#include <map>
#include <vector>

namespace emusim {

namespace {

namespace fs = std::filesystem;

// The name a loop file the suit names gets in `folder`; one name, one source file.
std::string copyName(const fs::path& suitFolder, const std::string& file, const std::vector<std::string>& reserved,
                     std::map<std::string, fs::path>& copies) {
  if (file.empty()) return file;
  const fs::path source = (suitFolder / file).lexically_normal();
  const std::string name = source.filename().string();
  for (const std::string& r : reserved)
    if (name == r) throw Error(source.string() + ": has the name of an identified file; rename it in the suit file");
  const auto [it, inserted] = copies.emplace(name, source);
  if (!inserted && it->second != source)
    throw Error(source.string() + " and " + it->second.string() + " would both be copied as " + name +
                "; rename one in the suit file");
  return name;
}

}  // namespace

std::string suitJointWithoutSide(const std::string& suitJoint) {
  return suitJoint.rfind("r_", 0) == 0 || suitJoint.rfind("l_", 0) == 0 ? suitJoint.substr(2) : suitJoint;
}

bool writeSuitFileWithIdentifiedJoint(const std::string& suitFile, const std::string& joint,
                                      const std::string& majorLoopFile, const std::string& reversalCurveFile,
                                      const std::string& folder) {
  const CsvTable table = CsvTable::readFile(suitFile);
  const std::vector<std::string> names = table.textColumn("suit_joint");
  bool found = false;
  for (const std::string& n : names) found = found || suitJointWithoutSide(n) == joint;
  if (!found) return false;
  const std::size_t loopCol = table.columnIndex("major_loop_file");
  const bool hasCurves = table.hasColumn("reversal_curve_file");
  const std::size_t curvesCol = hasCurves ? table.columnIndex("reversal_curve_file") : table.header().size();
  std::vector<std::string> header = table.header();
  if (!hasCurves) header.push_back("reversal_curve_file");
  std::string text;
  for (const std::string& c : table.comments()) text += "# " + c + "\n";  // comments() drops the "#"
  text += "# identify_suit_joint: the " + joint + " rows use " + majorLoopFile + " and " + reversalCurveFile +
          " (identified, see report.md); the other loop files are copies of those of " + suitFile + ".\n";
  for (std::size_t c = 0; c < header.size(); ++c) text += (c ? "," : "") + header[c];
  text += "\n";
  const fs::path suitFolder = fs::path(suitFile).parent_path();
  const std::vector<std::string> reserved{majorLoopFile, reversalCurveFile, "suit.csv"};
  std::map<std::string, fs::path> copies;  // every row is checked before anything is copied
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < table.header().size(); ++c) row.push_back(table.text(r, c));
    if (!hasCurves) row.push_back("");
    if (suitJointWithoutSide(names[r]) == joint) {
      row[loopCol] = majorLoopFile;
      row[curvesCol] = reversalCurveFile;
    } else {
      row[loopCol] = copyName(suitFolder, row[loopCol], reserved, copies);
      row[curvesCol] = copyName(suitFolder, row[curvesCol], reserved, copies);
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (row[c].find_first_of(",\"\n") != std::string::npos)
        throw Error(suitFile + ": row " + std::to_string(r + 1) + ": a field with a comma or quote cannot be rewritten");
      text += (c ? "," : "") + row[c];
    }
    text += "\n";
  }
  for (const auto& [name, source] : copies)
    if (!fs::exists(fs::path(folder) / name)) fs::copy_file(source, fs::path(folder) / name);
  const std::string out = (fs::path(folder) / "suit.csv").string();
  writeFileAtomically(out, text);
  SuitDefinition::readFile(out);  // the written suit must read back
  return true;
}

}  // namespace emusim
