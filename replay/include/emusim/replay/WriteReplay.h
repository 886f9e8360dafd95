#pragma once
// Writes a result's replay into its folder: <stem>.glb (ReplayGlb.h) and, with the result's curves,
// the self-contained page <stem>.html (ReplayPage.h) beside it. This is the one place the replay's
// files are written.
#include "emusim/replay/ReplayPage.h"
#include "emusim/replay/ReplayScene.h"

#include <string>
#include <vector>

namespace emusim {

// Writes folder/<stem>.glb atomically and, when `curves` is given, folder/<stem>.html; with
// videoFrames > 0 also folder/<stem>.mp4, that many frames of the page spread over the motion
// and played in real time (ReplayPage::renderVideo: headless chromium and ffmpeg). Returns the
// paths written. The page needs the page's files built at build time (npm, replay/web): without
// them neither page nor video is written and replayPageMissing() says why. Throws emusim::Error
// for a malformed scene, a file that cannot be written or a video that fails.
std::vector<std::string> writeReplay(const std::string& folder, const ReplayScene& scene,
                                     const std::string& stem = "replay", const replay::ReplayCurves* curves = nullptr,
                                     int videoFrames = 0);

// The --video-frames default: 60 frames (about 80 s of rendering at 1.3 s a frame on this
// machine's software WebGL, docs/replay.md), spread over the motion.
constexpr int kDefaultVideoFrames = 60;

// Empty when replay pages can be written; else why not (for the tools' message).
std::string replayPageMissing();

}  // namespace emusim
