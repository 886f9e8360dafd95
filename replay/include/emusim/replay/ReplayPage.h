#pragma once
// The self-contained replay page of a result (issue 24): replay.html, beside the result's .glb, holds
// the three.js bundle, the .glb (base64) and the joint curves (JSON), so it opens from file:// with
// no network. The page's code and template are built from replay/web/ (npm + esbuild, at build time);
// this class fills the template and writes the page, and renders the page's frames to an MP4 (--video).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace emusim::replay {

// One joint's curves on the page: torque (N m) and cumulative work (J) at ReplayCurves::time_s.
struct ReplayJointCurve {
  std::string name;  // the coordinate, e.g. "r_elbow_flexion"
  std::vector<double> torque_Nm;
  std::vector<double> work_J;
};

// The curves the page draws beside the 3D view (at most kMaxJoints joints: the ones with the most work).
struct ReplayCurves {
  std::vector<double> time_s;
  std::vector<ReplayJointCurve> joints;
};

class ReplayPage {
public:
  // More joints than this make the curves unreadable (8 colours of the page's palette).
  static constexpr std::size_t kMaxJoints = 8;

  // The folder holding replay.html.in, replay.bundle.js and render_video.mjs: $EMUSIM_REPLAY_WEB_DIR
  // if set, else the install's share/emusim/replay beside this library, else the build tree's
  // build/replay/. Empty when none holds the page's files (npm was not found at build time).
  static std::filesystem::path findAssets();

  // Uses the page's files of `assetDir` (throws emusim::Error naming the folder and the missing file).
  explicit ReplayPage(const std::filesystem::path& assetDir);
  // Uses findAssets(); throws emusim::Error saying the page was not built (no npm) if it found none.
  ReplayPage();

  // The page's text: the template with @TITLE@ (HTML-escaped), @GLB_BASE64@, @CURVES_JSON@ and
  // @BUNDLE@ replaced in one pass (an inserted text is never scanned again for placeholders).
  // Throws emusim::Error if the curves are inconsistent (a joint's series not as long as time_s, a
  // time not increasing, more than kMaxJoints joints) or a value is not finite.
  std::string render(const std::string& glb, const ReplayCurves& curves, const std::string& title) const;

  // render() written to `htmlPath` atomically (a failed write leaves no half page).
  void write(const std::filesystem::path& htmlPath, const std::string& glb, const ReplayCurves& curves,
             const std::string& title) const;

  // Renders `frames` frames of the page at `htmlPath` evenly over its animation in headless chromium
  // and encodes them into `mp4Path` at `fps` (Debian's ffmpeg: libx264 if it has it, else mpeg4),
  // through render_video.mjs. Throws emusim::Error with the renderer's message if it fails (no
  // chromium, no ffmpeg, the page shows an error).
  void renderVideo(const std::filesystem::path& htmlPath, const std::filesystem::path& mp4Path, int frames,
                   double fps) const;

  // The page's curves from every joint's: the (at most maxJoints) joints whose cumulative work reaches
  // the largest magnitude at any time, largest first (equal ones in their given order); joints that
  // do no work at all (locked or motionless coordinates) are left out. Throws emusim::Error, as
  // render() does, if a joint's series is not as long as time_s.
  static ReplayCurves curvesWithMostWork(const std::vector<double>& time_s, const std::vector<ReplayJointCurve>& joints,
                                         std::size_t maxJoints = kMaxJoints);

  // The curves as the page's JSON ({"time_s": [...], "joints": [{"name", "torque_Nm", "work_J"}]}),
  // with '<' written as \u003c so the text cannot close the page's <script> element.
  static std::string curvesJson(const ReplayCurves& curves);

  const std::filesystem::path& assetDir() const { return assetDir_; }

private:
  std::filesystem::path assetDir_;
  std::string template_;
  std::string bundle_;
};

}  // namespace emusim::replay
