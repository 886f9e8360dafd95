#include "emusim/replay/WriteReplay.h"

#include "emusim/foundation/FileOutput.h"
#include "emusim/replay/ReplayGlb.h"

namespace emusim {

std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene, const std::string& stem) {
  const std::vector<std::uint8_t> glb = replayGlb(scene);
  const std::string path = folder + "/" + stem + ".glb";
  writeFileAtomically(path, std::string(glb.begin(), glb.end()));
  return {path};
}

}  // namespace emusim
