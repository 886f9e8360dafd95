// replay_test_page GLB CURVES_CSV TITLE OUT_HTML [--video MP4 FRAMES FPS]: writes a replay page (and
// its video) through emusim::replay::ReplayPage, for the browser tests (test/replay). The curves CSV
// is the one test/replay/make_test_glb.py writes: time_s, then <joint>:torque_Nm,<joint>:work_J.
#include "emusim/foundation/Error.h"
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

}  // namespace

int main(int argc, char** argv) {
  const bool video = argc == 9 && std::string(argv[5]) == "--video";
  if (argc != 5 && !video) {
    std::cerr << "usage: replay_test_page GLB CURVES_CSV TITLE OUT_HTML [--video MP4 FRAMES FPS]\n";
    return 2;
  }
  try {
    std::ifstream glbFile(argv[1], std::ios::binary);
    if (!glbFile) throw emusim::Error(std::string(argv[1]) + ": cannot be opened");
    const std::string glb((std::istreambuf_iterator<char>(glbFile)), std::istreambuf_iterator<char>());
    const emusim::replay::ReplayPage page;
    page.write(argv[4], glb, readCurves(argv[2]), argv[3]);
    std::cout << "replay_test_page: " << argv[4] << " (page files from " << page.assetDir().string() << ")\n";
    if (video) page.renderVideo(argv[4], argv[6], std::atoi(argv[7]), std::atof(argv[8]));
  } catch (const std::exception& e) {
    std::cerr << "replay_test_page: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
