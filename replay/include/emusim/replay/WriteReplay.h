#pragma once
// Writes a result's replay into its folder: replay.glb (ReplayGlb.h). This is the one place the
// replay's files are written, so the web page (replay.html, beside the .glb) joins here.
#include "emusim/replay/ReplayScene.h"

#include <string>
#include <vector>

namespace emusim {

// Writes folder/<stem>.glb atomically (emusim::writeFileAtomically) and returns the paths
// written. Throws emusim::Error for a malformed scene or a file that cannot be written.
std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene,
                                     const std::string& stem = "replay");

}  // namespace emusim
