#include "emusim/replay/WriteReplay.h"

#include "emusim/foundation/FileOutput.h"
#include "emusim/replay/ReplayGlb.h"

namespace emusim {

std::string replayPageMissing() {
  if (!replay::ReplayPage::findAssets().empty()) return "";
  return "the replay page's files (replay/web: three.js bundled with npm at build time) were not built, "
         "so only the .glb is written (install npm and build again for replay.html)";
}

std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene, const std::string& stem,
                                     const replay::ReplayCurves* curves) {
  const std::vector<std::uint8_t> glb = replayGlb(scene);
  const std::string glbText(glb.begin(), glb.end());
  const std::string path = folder + "/" + stem + ".glb";
  writeFileAtomically(path, glbText);
  std::vector<std::string> written{path};
  if (curves && replayPageMissing().empty()) {
    const std::string page = folder + "/" + stem + ".html";
    replay::ReplayPage().write(page, glbText, *curves, scene.task + " - " + scene.condition);
    written.push_back(page);
  }
  return written;
}

}  // namespace emusim
