// The replay page writer (emusim/replay/ReplayPage.h) on a template and bundle of the test's own: the
// one-pass filling of the placeholders, the escapes that keep the embedded texts inside their
// <script> elements, the base64 of the .glb, the curves JSON, and one clear error per bad input.
#include "emusim/foundation/Error.h"
#include "emusim/replay/ReplayPage.h"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using emusim::replay::ReplayCurves;
using emusim::replay::ReplayPage;

// A fresh folder holding a page template and bundle of the test's own.
fs::path assetFolder(const std::string& name, const std::string& templ, const std::string& bundle) {
  const fs::path dir = fs::temp_directory_path() / ("emusim-replay-page-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "replay.html.in") << templ;
  std::ofstream(dir / "replay.bundle.js") << bundle;
  return dir;
}

const std::string kTemplate =
    "<title>@TITLE@</title>\n<s id=g>@GLB_BASE64@</s>\n<s id=c>@CURVES_JSON@</s>\n<script>@BUNDLE@</script>\n"
    "mail@example @ @NOT_A_PLACEHOLDER@\n";

// The glTF header of an empty binary: magic "glTF", version 2, length 12.
const std::string kGlb("glTF\x02\x00\x00\x00\x0c\x00\x00\x00", 12);

ReplayCurves twoFrames() {
  ReplayCurves c;
  c.time_s = {0.0, 0.5};
  c.joints = {{"r_elbow_flexion", {1.5, -2.25}, {0.0, 0.125}}};
  return c;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("replay page: each placeholder is filled once, and what is inserted is not scanned again") {
  // The bundle holds a placeholder's text and a "</script": neither may change the page's structure.
  const fs::path dir = assetFolder("fill", kTemplate, "var a='@TITLE@', b='</SCRIPT>', c='</scripts';");
  const ReplayPage page(dir);
  const std::string html = page.render(kGlb, twoFrames(), "Handwheel <suited> & \"quoted\"");
  CHECK(html ==
        "<title>Handwheel &lt;suited&gt; &amp; &quot;quoted&quot;</title>\n"
        "<s id=g>Z2xURgIAAAAMAAAA</s>\n"
        "<s id=c>{\"time_s\":[0,0.5],\"joints\":[{\"name\":\"r_elbow_flexion\",\"torque_Nm\":[1.5,-2.25],"
        "\"work_J\":[0,0.125]}]}</s>\n"
        "<script>var a='@TITLE@', b='<\\/SCRIPT>', c='<\\/scripts';</script>\n"
        "mail@example @ @NOT_A_PLACEHOLDER@\n");
  fs::remove_all(dir);
}

TEST_CASE("replay page: the .glb is base64 with padding, every byte value kept") {
  const fs::path dir = assetFolder("base64", "@GLB_BASE64@|@TITLE@@CURVES_JSON@@BUNDLE@", ";");
  const ReplayPage page(dir);
  const ReplayCurves none;
  // Expected texts from Python's base64.b64encode of the same bytes.
  CHECK(page.render(kGlb + "A", none, "") == "Z2xURgIAAAAMAAAAQQ==|{\"time_s\":[],\"joints\":[]};");
  CHECK(page.render(kGlb + "AB", none, "") == "Z2xURgIAAAAMAAAAQUI=|{\"time_s\":[],\"joints\":[]};");
  CHECK(page.render(std::string("glTF\xff\xfe\x00\x80\x0c\x00\x00\x00", 12), none, "") ==
        "Z2xURv/+AIAMAAAA|{\"time_s\":[],\"joints\":[]};");
  fs::remove_all(dir);
}

TEST_CASE("replay page: curves JSON escapes names and keeps 9 significant digits") {
  ReplayCurves c;
  c.time_s = {0.1, 1.0 / 3.0};
  c.joints = {{"a\"b\\c</script>\n", {1e-12, 123456789.0}, {-0.0, 2.5}}};
  CHECK(ReplayPage::curvesJson(c) ==
        "{\"time_s\":[0.1,0.333333333],\"joints\":[{\"name\":\"a\\\"b\\\\c\\u003c/script>\\u000a\","
        "\"torque_Nm\":[1e-12,123456789],\"work_J\":[-0,2.5]}]}");
}

TEST_CASE("replay page: inconsistent curves are refused with what and where") {
  ReplayCurves c = twoFrames();
  SECTION("a series shorter than time_s") {
    c.joints[0].work_J.pop_back();
    CHECK_THROWS_WITH(ReplayPage::curvesJson(c),
                      "replay page: joint 'r_elbow_flexion' has 2 torque and 1 work values for 2 times");
  }
  SECTION("a time that does not increase") {
    c.time_s[1] = 0.0;
    CHECK_THROWS_WITH(ReplayPage::curvesJson(c), Catch::Contains("time_s[1] = 0.000000 follows 0.000000"));
  }
  SECTION("a value that is not finite") {
    c.joints[0].torque_Nm[1] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(ReplayPage::curvesJson(c),
                      "replay page: joint 'r_elbow_flexion' torque_Nm [1] is not a finite number");
  }
  SECTION("more joints than the page can draw") {
    c.joints.assign(ReplayPage::kMaxJoints + 1, c.joints[0]);
    CHECK_THROWS_WITH(ReplayPage::curvesJson(c), Catch::StartsWith("replay page: 9 joints given, at most 8"));
  }
  SECTION("a joint without a name") {
    c.joints[0].name.clear();
    CHECK_THROWS_WITH(ReplayPage::curvesJson(c), "replay page: a joint curve has no name");
  }
}

TEST_CASE("replay page: a scene that is not a .glb, a missing file or placeholder is refused") {
  const fs::path dir = assetFolder("errors", kTemplate, ";");
  const ReplayPage page(dir);
  CHECK_THROWS_WITH(page.render("{\"asset\":{}}", twoFrames(), "t"), Catch::Contains("not a glTF binary (.glb)"));
  fs::remove(dir / "replay.bundle.js");
  CHECK_THROWS_WITH(ReplayPage(dir), Catch::Contains((dir / "replay.bundle.js").string() + " not found"));
  const fs::path noTitle = assetFolder("no-title", "@GLB_BASE64@@CURVES_JSON@@BUNDLE@", ";");
  CHECK_THROWS_WITH(ReplayPage(noTitle), Catch::EndsWith("replay.html.in has no placeholder @TITLE@"));
  fs::remove_all(dir);
  fs::remove_all(noTitle);
}

TEST_CASE("replay page: write puts the rendered page at the path, and EMUSIM_REPLAY_WEB_DIR chooses the files") {
  const fs::path dir = assetFolder("write", kTemplate, "bundle();");
  ::setenv("EMUSIM_REPLAY_WEB_DIR", dir.c_str(), 1);
  CHECK(ReplayPage::findAssets() == dir);
  const ReplayPage page;
  CHECK(page.assetDir() == dir);
  page.write(dir / "replay.html", kGlb, twoFrames(), "t");
  CHECK(readAll(dir / "replay.html") == page.render(kGlb, twoFrames(), "t"));
  // A folder without the page's files: none found, and the default constructor says how to get them.
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  ::setenv("EMUSIM_REPLAY_WEB_DIR", empty.c_str(), 1);
  CHECK(ReplayPage::findAssets().empty());
  CHECK_THROWS_WITH(ReplayPage(), Catch::Contains("apt-get install npm"));
  ::unsetenv("EMUSIM_REPLAY_WEB_DIR");
  fs::remove_all(dir);
}

TEST_CASE("replay video: bad frame counts and rates are refused before anything runs") {
  const fs::path dir = assetFolder("video", kTemplate, ";");
  const ReplayPage page(dir);
  CHECK_THROWS_WITH(page.renderVideo(dir / "replay.html", dir / "v.mp4", 1, 30),
                    "replay video: at least 2 frames are needed, 1 asked");
  CHECK_THROWS_WITH(page.renderVideo(dir / "replay.html", dir / "v.mp4", 10, 0),
                    Catch::StartsWith("replay video: fps must be in (0, 240]"));
  CHECK_THROWS_WITH(page.renderVideo(dir / "replay.html", dir / "v.mp4", 10, 30),
                    Catch::EndsWith("render_video.mjs not found"));
  fs::remove_all(dir);
}

TEST_CASE("replay page: the joints with the most work are chosen, largest peak first") {
  using emusim::replay::ReplayJointCurve;
  const std::vector<double> t = {0, 1, 2};
  const std::vector<ReplayJointCurve> all = {
      {"locked", {0, 0, 0}, {0, 0, 0}},           // no work: left out
      {"small", {1, 1, 1}, {0, 0.5, 1.0}},
      {"cyclic", {2, -2, 2}, {0, -3.0, 0.0}},     // ends at 0 J but reached 3 J: counts by its peak
      {"large", {4, 4, 4}, {0, 2.0, 4.0}},
      {"small_too", {1, 1, 1}, {0, 1.0, 0.5}}};
  const ReplayCurves top = ReplayPage::curvesWithMostWork(t, all, 3);
  REQUIRE(top.joints.size() == 3);
  CHECK(top.joints[0].name == "large");
  CHECK(top.joints[1].name == "cyclic");
  CHECK(top.joints[2].name == "small");  // ties with small_too at 1 J: the given order
  CHECK(top.time_s == t);
  CHECK(ReplayPage::curvesWithMostWork(t, all).joints.size() == 4);
  std::vector<ReplayJointCurve> bad = all;
  bad[1].work_J.pop_back();
  CHECK_THROWS_WITH(ReplayPage::curvesWithMostWork(t, bad), Catch::Contains("joint 'small' has 3 torque and 2 work"));
}
