#include "emusim/replay/WriteReplay.h"

#include "emusim/foundation/FileOutput.h"
#include "emusim/replay/ReplayGlb.h"

#include <algorithm>

namespace emusim {

std::string replayPageMissing() {
  if (!replay::ReplayPage::findAssets().empty()) return "";
  return "the replay page's files (replay/web: three.js bundled with npm at build time) were not built, "
         "so only the .glb is written (install npm and build again for replay.html)";
}

std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene, const std::string& stem,
                                     const replay::ReplayCurves* curves, int videoFrames) {
  const std::vector<std::uint8_t> glb = replayGlb(scene);
  const std::string glbText(glb.begin(), glb.end());
  const std::string path = folder + "/" + stem + ".glb";
  writeFileAtomically(path, glbText);
  std::vector<std::string> written{path};
  if (curves && replayPageMissing().empty()) {
    const std::string page = folder + "/" + stem + ".html";
    const replay::ReplayPage writer;
    writer.write(page, glbText, *curves, scene.task + " - " + scene.condition);
    written.push_back(page);
    if (videoFrames > 0) {
      const double duration_s = scene.time_s.empty() ? 0 : scene.time_s.back() - scene.time_s.front();
      const double fps = duration_s > 0 ? std::min(60.0, std::max(1.0, videoFrames / duration_s)) : 1.0;
      const std::string video = folder + "/" + stem + ".mp4";
      writer.renderVideo(page, video, videoFrames, fps);
      written.push_back(video);
    }
  }
  return written;
}

}  // namespace emusim
