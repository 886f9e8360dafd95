// Writes a replay page (and its video) through emusim::replay::ReplayPage, for the browser tests
// (test/replay_page) and for a real run's page until the tools write it themselves:
//   replay_test_page GLB CURVES_CSV TITLE OUT_HTML [--video MP4 FRAMES FPS]
//     CURVES_CSV as test/replay_page/make_test_glb.py writes it: time_s, then <joint>:torque_Nm,<joint>:work_J
//   replay_test_page --condition DIR TITLE OUT_HTML [--video MP4 FRAMES FPS]
//     an emusim_task condition folder written with --replay-page: DIR/replay.glb, the torques of
//     DIR/inverse_dynamics.sto and the work of DIR/cumulative_work.csv (the joints with the most work).
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/StorageTable.h"
#include "emusim/foundation/TextFile.h"
#include "emusim/replay/ReplayPage.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

emusim::replay::ReplayCurves readCurves(const std::string& path) {
  std::istringstream in(emusim::readTextFile(path, "curves CSV"));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  if (header.empty() || header[0] != "time_s" || header.size() % 2 != 1)
    throw emusim::Error(path + ": the header must be time_s, then <joint>:torque_Nm,<joint>:work_J pairs");
  emusim::replay::ReplayCurves curves;
  for (std::size_t k = 1; k < header.size(); k += 2)
    curves.joints.push_back({header[k].substr(0, header[k].find(':')), {}, {}});
  for (int row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw emusim::Error(path + ":" + std::to_string(row) + ": " + std::to_string(cells.size()) + " cells, " +
                          std::to_string(header.size()) + " expected");
    curves.time_s.push_back(std::stod(cells[0]));
    for (std::size_t j = 0; j < curves.joints.size(); ++j) {
      curves.joints[j].torque_Nm.push_back(std::stod(cells[1 + 2 * j]));
      curves.joints[j].work_J.push_back(std::stod(cells[2 + 2 * j]));
    }
  }
  return curves;
}

// The torque and cumulative work of every coordinate of an emusim_task condition folder.
emusim::replay::ReplayCurves conditionCurves(const std::string& dir) {
  const emusim::StorageTable torques = emusim::StorageTable::readFile(dir + "/inverse_dynamics.sto");
  const emusim::CsvTable work = emusim::CsvTable::readFile(dir + "/cumulative_work.csv");
  std::vector<double> time_s;
  for (const std::vector<double>& row : torques.rows) time_s.push_back(row.at(0));
  std::vector<emusim::replay::ReplayJointCurve> joints;
  const std::string suffix = "_moment";
  for (std::size_t k = 1; k < torques.labels.size(); ++k) {
    const std::string& label = torques.labels[k];
    if (label.size() <= suffix.size() || label.compare(label.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    emusim::replay::ReplayJointCurve joint;
    joint.name = label.substr(0, label.size() - suffix.size());
    for (const std::vector<double>& row : torques.rows) joint.torque_Nm.push_back(row.at(k));
    joint.work_J = work.column(joint.name + "_work_J");
    joints.push_back(std::move(joint));
  }
  return emusim::replay::ReplayPage::curvesWithMostWork(time_s, joints);
}

std::string readBinary(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw emusim::Error(path + ": cannot be opened");
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
  const bool video = argc == 9 && std::string(argv[5]) == "--video";
  if (argc != 5 && !video) {
    std::cerr << "usage: replay_test_page GLB CURVES_CSV TITLE OUT_HTML [--video MP4 FRAMES FPS]\n"
                 "       replay_test_page --condition DIR TITLE OUT_HTML [--video MP4 FRAMES FPS]\n";
    return 2;
  }
  try {
    const bool condition = std::string(argv[1]) == "--condition";
    const std::string glb = readBinary(condition ? std::string(argv[2]) + "/replay.glb" : argv[1]);
    const emusim::replay::ReplayCurves curves = condition ? conditionCurves(argv[2]) : readCurves(argv[2]);
    const emusim::replay::ReplayPage page;
    page.write(argv[4], glb, curves, argv[3]);
    std::cout << "replay_test_page: " << argv[4] << " (page files from " << page.assetDir().string() << ")\n";
    if (video) page.renderVideo(argv[4], argv[6], std::atoi(argv[7]), std::atof(argv[8]));
  } catch (const std::exception& e) {
    std::cerr << "replay_test_page: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
