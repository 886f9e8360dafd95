#pragma once
// Writes a result's replay into its folder: <stem>.glb (ReplayGlb.h) and, with the result's curves,
// the self-contained page <stem>.html (ReplayPage.h) beside it. This is the one place the replay's
// files are written.
#include "emusim/replay/ReplayPage.h"
#include "emusim/replay/ReplayScene.h"

#include <string>
#include <vector>

namespace emusim {

// Writes folder/<stem>.glb atomically and, when `curves` is given, folder/<stem>.html; returns the
// paths written. The page needs the page's files built at build time (npm, replay/web): without
// them it is not written and replayPageMissing() says why. Throws emusim::Error for a malformed
// scene or a file that cannot be written.
std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene,
                                     const std::string& stem = "replay", const replay::ReplayCurves* curves = nullptr);

// Empty when replay pages can be written; else why not (for the tools' message).
std::string replayPageMissing();

}  // namespace emusim
