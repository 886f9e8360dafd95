#include "emusim/replay/ReplayPage.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/TextFile.h"

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <utility>

namespace emusim::replay {
namespace {

namespace fs = std::filesystem;

const char* const kTemplateFile = "replay.html.in";
const char* const kBundleFile = "replay.bundle.js";
const char* const kVideoScript = "render_video.mjs";

// An object of this library, whose address dladdr maps back to the library file.
const char libraryAnchor = 0;

bool holdsAssets(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kTemplateFile, ec) && fs::is_regular_file(dir / kBundleFile, ec);
}

// <folder of this shared library>/EMUSIM_LIBDIR_TO_REPLAY_WEB (the install's share/emusim/replay).
fs::path besideLibrary() {
  Dl_info info{};
  if (dladdr(&libraryAnchor, &info) == 0 || !info.dli_fname || !*info.dli_fname) return {};
  std::error_code ec;
  const fs::path library = fs::absolute(info.dli_fname, ec);
  if (ec) return {};
  return (library.parent_path() / EMUSIM_LIBDIR_TO_REPLAY_WEB).lexically_normal();
}

std::string base64(const std::string& bytes) {
  static const char* const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += alphabet[v >> 6 & 63];
    out += alphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += i + 1 < bytes.size() ? alphabet[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// A JSON string; '<' as \u003c so that no "</script" can appear in the page's script element.
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\u%04x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void appendNumbers(std::string& out, const std::vector<double>& values, const std::string& what) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      throw Error("replay page: " + what + " [" + std::to_string(i) + "] is not a finite number");
    char number[32];
    std::snprintf(number, sizeof number, "%.9g", values[i]);
    if (i) out += ',';
    out += number;
  }
  out += ']';
}

void checkCurves(const ReplayCurves& curves) {
  if (curves.joints.size() > ReplayPage::kMaxJoints)
    throw Error("replay page: " + std::to_string(curves.joints.size()) + " joints given, at most " +
                std::to_string(ReplayPage::kMaxJoints) + " can be drawn (pass the ones with the most work)");
  for (std::size_t i = 1; i < curves.time_s.size(); ++i)
    if (!(curves.time_s[i] > curves.time_s[i - 1]))
      throw Error("replay page: time_s must increase, but time_s[" + std::to_string(i) + "] = " +
                  std::to_string(curves.time_s[i]) + " follows " + std::to_string(curves.time_s[i - 1]));
  for (const ReplayJointCurve& joint : curves.joints) {
    if (joint.name.empty()) throw Error("replay page: a joint curve has no name");
    if (joint.torque_Nm.size() != curves.time_s.size() || joint.work_J.size() != curves.time_s.size())
      throw Error("replay page: joint '" + printable(joint.name) + "' has " + std::to_string(joint.torque_Nm.size()) +
                  " torque and " + std::to_string(joint.work_J.size()) + " work values for " +
                  std::to_string(curves.time_s.size()) + " times");
  }
}

std::string readAsset(const fs::path& dir, const char* name) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw Error("replay page: " + path.string() + " not found (the page's files are built from replay/web when npm "
                "is found at configure time; set EMUSIM_REPLAY_WEB_DIR to the folder holding them)");
  return readTextFile(path.string(), std::string("replay page's ") + name);
}

// A text inside <script> must not hold "</script" (any case): written "<\/script", the same in JS.
std::string scriptSafe(std::string text) {
  for (std::size_t i = 0; (i = text.find("</", i)) != std::string::npos; i += 2) {
    if (strncasecmp(text.c_str() + i + 2, "script", 6) == 0) text.insert(i + 1, "\\");
  }
  return text;
}

}  // namespace

fs::path ReplayPage::findAssets() {
  if (const char* env = std::getenv("EMUSIM_REPLAY_WEB_DIR"); env && *env) return holdsAssets(env) ? fs::path(env) : fs::path();
  if (const fs::path installed = besideLibrary(); !installed.empty() && holdsAssets(installed)) return installed;
  if (holdsAssets(EMUSIM_REPLAY_WEB_BUILD_DIR)) return EMUSIM_REPLAY_WEB_BUILD_DIR;
  return {};
}

ReplayPage::ReplayPage(const fs::path& assetDir)
    : assetDir_(assetDir), template_(readAsset(assetDir, kTemplateFile)),
      bundle_(scriptSafe(readAsset(assetDir, kBundleFile))) {
  for (const char* placeholder : {"@TITLE@", "@GLB_BASE64@", "@CURVES_JSON@", "@BUNDLE@"})
    if (template_.find(placeholder) == std::string::npos)
      throw Error("replay page: " + (assetDir / kTemplateFile).string() + " has no placeholder " + placeholder);
}

ReplayPage::ReplayPage() : ReplayPage([] {
  const fs::path dir = findAssets();
  if (dir.empty())
    throw Error("replay page: its files (replay.html.in, replay.bundle.js) were not found: they are built from "
                "replay/web only when npm is found at configure time (apt-get install npm, then configure again), "
                "or set EMUSIM_REPLAY_WEB_DIR to the folder holding them");
  return dir;
}()) {}

ReplayCurves ReplayPage::curvesWithMostWork(const std::vector<double>& time_s,
                                            const std::vector<ReplayJointCurve>& joints, std::size_t maxJoints) {
  std::vector<std::pair<double, std::size_t>> peaks;  // (peak |work|, index)
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const ReplayJointCurve& joint = joints[j];
    if (joint.torque_Nm.size() != time_s.size() || joint.work_J.size() != time_s.size())
      throw Error("replay page: joint '" + printable(joint.name) + "' has " + std::to_string(joint.torque_Nm.size()) +
                  " torque and " + std::to_string(joint.work_J.size()) + " work values for " +
                  std::to_string(time_s.size()) + " times");
    double peak = 0;
    for (const double w : joint.work_J) peak = std::max(peak, std::fabs(w));
    if (peak > 0) peaks.emplace_back(peak, j);
  }
  std::stable_sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  ReplayCurves out;
  out.time_s = time_s;
  for (std::size_t k = 0; k < peaks.size() && k < maxJoints; ++k) out.joints.push_back(joints[peaks[k].second]);
  return out;
}

std::string ReplayPage::curvesJson(const ReplayCurves& curves) {
  checkCurves(curves);
  std::string out = "{\"time_s\":";
  appendNumbers(out, curves.time_s, "time_s");
  out += ",\"joints\":[";
  for (std::size_t j = 0; j < curves.joints.size(); ++j) {
    const ReplayJointCurve& joint = curves.joints[j];
    if (j) out += ',';
    out += "{\"name\":" + jsonString(joint.name) + ",\"torque_Nm\":";
    appendNumbers(out, joint.torque_Nm, "joint '" + printable(joint.name) + "' torque_Nm");
    out += ",\"work_J\":";
    appendNumbers(out, joint.work_J, "joint '" + printable(joint.name) + "' work_J");
    out += '}';
  }
  return out + "]}";
}

std::string ReplayPage::render(const std::string& glb, const ReplayCurves& curves, const std::string& title) const {
  if (glb.size() < 12 || glb.compare(0, 4, "glTF") != 0)
    throw Error("replay page: the scene given is not a glTF binary (.glb): it does not start with 'glTF'");
  const std::string curvesText = curvesJson(curves);
  const std::string glbText = base64(glb);
  const std::string titleText = htmlEscape(title);
  std::string out;
  out.reserve(template_.size() + bundle_.size() + glbText.size() + curvesText.size());
  // One pass: each '@NAME@' of the template is replaced; what is inserted is not scanned again.
  std::size_t from = 0;
  for (std::size_t at; (at = template_.find('@', from)) != std::string::npos;) {
    const std::size_t end = template_.find('@', at + 1);
    const std::string name = end == std::string::npos ? "" : template_.substr(at + 1, end - at - 1);
    const std::string* value = name == "TITLE" ? &titleText
                               : name == "GLB_BASE64" ? &glbText
                               : name == "CURVES_JSON" ? &curvesText
                               : name == "BUNDLE" ? &bundle_
                                                  : nullptr;
    if (!value) {  // a lone '@' of the template's text
      out.append(template_, from, at + 1 - from);
      from = at + 1;
      continue;
    }
    out.append(template_, from, at - from);
    out += *value;
    from = end + 1;
  }
  out.append(template_, from, std::string::npos);
  return out;
}

void ReplayPage::write(const fs::path& htmlPath, const std::string& glb, const ReplayCurves& curves,
                       const std::string& title) const {
  writeFileAtomically(htmlPath.string(), render(glb, curves, title));
}

void ReplayPage::renderVideo(const fs::path& htmlPath, const fs::path& mp4Path, int frames, double fps) const {
  if (frames < 2) throw Error("replay video: at least 2 frames are needed, " + std::to_string(frames) + " asked");
  if (!(fps > 0 && fps <= 240)) throw Error("replay video: fps must be in (0, 240], got " + std::to_string(fps));
  const fs::path script = assetDir_ / kVideoScript;
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) throw Error("replay video: " + script.string() + " not found");
  char fpsText[32];
  std::snprintf(fpsText, sizeof fpsText, "%.6g", fps);
  std::vector<std::string> args = {"node", script.string(), "--page", htmlPath.string(), "--out", mp4Path.string(),
                                   "--frames", std::to_string(frames), "--fps", fpsText};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("replay video: cannot start node: ") + std::strerror(errno));
  if (pid == 0) {
    execvp("node", argv.data());
    std::fprintf(stderr, "replay video: cannot run node (apt-get install nodejs): %s\n", std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(std::string("replay video: waiting for node: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("replay video: " + script.string() + " failed (" +
                (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                   : "signal " + std::to_string(WTERMSIG(status))) +
                ") writing " + mp4Path.string() + "; its messages are above");
}

}  // namespace emusim::replay
